# The old P2 (before issue 8 widened it): its corridor between x = 90 and x = 110 holds one
# lattice point column (x = 100), which is not congruent to the start's x = 5 modulo 3 lattice
# units (15 px). With step 3 the robot stands only on x = 5 + 15 k, so no step-3 move sequence
# passes; step 1 does. A test scene for "proved infeasible on the sub-lattice".
format: planbench-scene/1
name: sublattice_corridor
bounds: {width: 200, height: 200}
robot: {radius: 5, wheel_base: 8, max_wheel_speed: 10}
start: {x: 5, y: 5, theta: 0}
goal: {x: 5, y: 195, tolerance: 2.5}
lattice: {spacing: 5}
obstacles:
  - box: [30, 30, 70, 70]
  - box: [0, 95, 90, 110]
  - box: [110, 60, 150, 130]
  - box: [40, 140, 200, 155]
  - box: [150, 165, 185, 190]
