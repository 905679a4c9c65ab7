format: planbench-scene/1
name: mixed
bounds: {width: 50, height: 40}
robot: {radius: 1, wheel_base: 2, max_wheel_speed: 1}
start: {x: 2, y: 2, theta: 1.5}
goal: {x: 45, y: 35, tolerance: 1}
lattice: {spacing: 2}
obstacles:
  - box: [10, 0, 12, 30]
  - circle: [30, 20, 4]
  - polygon: [[20, 30], [25, 30], [22, 36]]
