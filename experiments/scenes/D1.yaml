# Scene D1: P1 with three moving obstacles that cross the routes A* and RRT* take there (the
# lower corridor, the middle band, the left passage). The robot's top speed is 10 (max_wheel_speed).
format: planbench-scene/1
name: D1
bounds: {width: 200, height: 200}
robot: {radius: 5, wheel_base: 8, max_wheel_speed: 10}
start: {x: 5, y: 5, theta: 0}
goal: {x: 5, y: 195, tolerance: 2.5}
lattice: {spacing: 5}
obstacles:
  - box: [0, 40, 120, 55]
  - box: [80, 90, 200, 105]
  - box: [20, 135, 60, 165]
  - box: [100, 140, 140, 180]
  - box: [150, 20, 180, 60]
moving:
  - circle: [70, 8, 5]                 # up and down across the lower corridor, 0.5 x top speed
    waypoints: [[70, 8], [70, 32]]
    speed: 5
    mode: yoyo
  - circle: [100, 72, 6]               # along the middle band, bouncing off the side walls
    velocity: [-7, 0]
  - polygon: [[11, 116], [19, 116], [15, 128]]   # across the passage to the left column
    waypoints: [[15, 120], [75, 120]]
    speed: 4
    mode: yoyo
