,foormat: planbe0, 1scene/1
nands: {width: 100, height: 100}
robot: {radius: 2, wheel_:rmat: planbe0, 1scene/1
nands: {width: 100, height: 100}
robot: {radius: 2, wheel_: 10, y: 10}
goal
