# Scene D3: P3 with three moving obstacles that cross the routes A* and RRT* take there (the
# first corridor, the band at y = 85..115, the corridor to the goal). The robot's top speed is 10.
format: planbench-scene/1
name: D3
bounds: {width: 200, height: 200}
robot: {radius: 5, wheel_base: 8, max_wheel_speed: 10}
start: {x: 195, y: 5, theta: 1.5707963267948966}
goal: {x: 195, y: 195, tolerance: 2.5}
lattice: {spacing: 5}
obstacles:
  - box: [100, 30, 200, 45]
  - box: [0, 75, 130, 85]
  - box: [60, 115, 200, 130]
  - box: [20, 150, 50, 180]
  - box: [90, 155, 150, 175]
moving:
  - circle: [140, 8, 5]                # up and down across the first corridor
    waypoints: [[140, 8], [140, 24]]
    speed: 4
    mode: yoyo
  - circle: [30, 100, 6]               # along the band at y = 85..115, bouncing
    velocity: [8, 0]
  - box: [176, 138, 184, 146]          # west along the corridor at y = 130..155, then it stops
    waypoints: [[180, 142], [70, 142]]
    speed: 3
    mode: once
