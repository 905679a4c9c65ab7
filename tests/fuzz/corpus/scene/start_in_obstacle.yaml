format: planbench-scene/1
name: bad
bounds: {width: 100, height: 100}
robot: {radius: 2, wheel_base: 4, max_wheel_speed: 5}
start: {x: 50, y: 50}
goal: {x: 90, y: 90, tolerance: 1}
lattice: {spacing: 5}
obstacles:
  - box: [40, 40, 60, 60]
