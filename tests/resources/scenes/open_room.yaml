# A 100 x 100 room with one box in the middle; the start and goal keep off the walls (the
# hrl-ddpg tests of the ddpg low level: its controller cannot leave a pose that touches a wall).
format: planbench-scene/1
name: open-room
bounds: {width: 100, height: 100}
robot: {radius: 5, wheel_base: 8, max_wheel_speed: 10}
start: {x: 15, y: 15, theta: 0}
goal: {x: 85, y: 85, tolerance: 2.5}
lattice: {spacing: 5}
obstacles:
  - box: [35, 35, 65, 65]
