# Scene D2: P2 with two moving obstacles that cross the routes A* and RRT* take there (the gap
# between the two middle boxes, the band above them). The robot's top speed is 10.
format: planbench-scene/1
name: D2
bounds: {width: 200, height: 200}
robot: {radius: 5, wheel_base: 8, max_wheel_speed: 10}
start: {x: 5, y: 5, theta: 0}
goal: {x: 5, y: 195, tolerance: 2.5}
lattice: {spacing: 5}
obstacles:
  - box: [30, 30, 70, 70]
  - box: [0, 95, 85, 110]
  - box: [110, 60, 150, 130]
  - box: [40, 140, 200, 155]
  - box: [150, 165, 185, 190]
moving:
  - circle: [97, 60, 5]                # up and down through the gap at x = 85..110, bouncing
    velocity: [0, 7]
  - box: [55, 122, 65, 128]            # to and fro along the band at y = 110..140
    waypoints: [[60, 125], [100, 125], [20, 125]]
    speed: 5
    mode: yoyo
