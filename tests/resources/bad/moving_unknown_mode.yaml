format: planbench-scene/1
name: bad
bounds: {width: 100, height: 100}
robot: {radius: 2, wheel_base: 4, max_wheel_speed: 5}
start: {x: 10, y: 10}
goal: {x: 90, y: 90, tolerance: 1}
moving:
  - circle: [50, 50, 3]
    waypoints: [[50, 50], [60, 50]]
    speed: 2
    mode: pingpong
