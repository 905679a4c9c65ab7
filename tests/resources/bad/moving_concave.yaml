format: planbench-scene/1
name: bad
bounds: {width: 100, height: 100}
robot: {radius: 2, wheel_base: 4, max_wheel_speed: 5}
start: {x: 10, y: 10}
goal: {x: 90, y: 90, tolerance: 1}
moving:
  - polygon: [[40, 40], [60, 40], [50, 45], [50, 60]]
    velocity: [1, 0]
