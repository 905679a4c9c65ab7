# The crossing scene, after CrowdNav's circle crossing (Chen et al., "Crowd-Robot Interaction",
# ICRA 2019): an open 200 x 200 room, five discs on a circle of radius 70 about its centre, each
# going to the opposite point and back at 0.6 x the robot's top speed (10), so that all five
# converge through the middle at t = 70 / 6 s, where the robot has to cross.
format: planbench-scene/1
name: crossing
bounds: {width: 200, height: 200}
robot: {radius: 5, wheel_base: 8, max_wheel_speed: 10}
start: {x: 100, y: 20, theta: 1.5707963267948966}
goal: {x: 100, y: 180, tolerance: 2.5}
lattice: {spacing: 5}
obstacles: []
moving:
  - circle: [168.937, 112.155, 5]
    waypoints: [[168.937, 112.155], [31.063, 87.845]]
    speed: 6
    mode: yoyo
  - circle: [135, 160.622, 5]
    waypoints: [[135, 160.622], [65, 39.378]]
    speed: 6
    mode: yoyo
  - circle: [55.005, 153.623, 5]
    waypoints: [[55.005, 153.623], [144.995, 46.377]]
    speed: 6
    mode: yoyo
  - circle: [34.222, 76.059, 5]
    waypoints: [[34.222, 76.059], [165.778, 123.941]]
    speed: 6
    mode: yoyo
  - circle: [153.623, 55.005, 5]
    waypoints: [[153.623, 55.005], [46.377, 144.995]]
    speed: 6
    mode: yoyo
