name: statistics
description: "Thesis 6.6 (table 6): fixed start, goal and initial trajectory with two maneuvers; two random obstacles per run"

# The 6.1 course (table 1 formation) with two random boxes per run inside the channel. In open
# space our optimiser bends the two legs into a diagonal even at weight 0 (unlike the thesis'
# CFSQP runs), so the course is walled: curves must fit the channel to replace a maneuver.
# Two tall blocks leave a Z-shaped channel, at least 1 m wide on every leg: east along y = 0,
# north along x = 4, east along y = 4. The straight line start -> goal crosses both blocks.
map:
  obstacles:
    - {name: block_a, type: box, center: [1.5, 3.25, 1.5], size: [3.0, 3.5, 3.0]}
    - {name: block_b, type: box, center: [7.0, 0.75, 1.5], size: [4.0, 3.5, 3.0]}
    # Boundary walls close the channel, so the Z is the only way.
    - {name: wall_south, type: box, center: [4.0, -1.1, 1.5], size: [11.0, 0.2, 3.0]}
    - {name: wall_north, type: box, center: [5.0, 5.1, 1.5], size: [11.0, 0.2, 3.0]}
    - {name: wall_west, type: box, center: [-1.6, 0.25, 1.5], size: [0.2, 2.5, 3.0]}
    - {name: wall_east, type: box, center: [10.1, 3.75, 1.5], size: [0.2, 2.5, 3.0]}

start: {position: [0, 0, 1.5], yaw: 0}
goal: {position: [8, 4, 1.5], tolerance: 0.3}

formation:
  followers:  # table 1
    - {p: 0.3, q: 0.3, r: 0}
    - {p: 0.3, q: -0.3, r: 0}
    - {p: 0.8, q: 0.3, r: 0}
    - {p: 0.8, q: -0.3, r: 0}

robot_radius: 0.15
safety_distance: 0.2
min_separation: 0.3

limits: {vt_min: 0.0, vt_max: 1.0, vn_max: 0.5, omega_max: 1.0, accel_max: 1.0, omega_accel_max: 2.0}

planner:
  # 6.1 tests the maneuver itself: the initial trajectory's two maneuvers are flown as given
  # (with weight 75 the optimiser would replace them by arcs, thesis 6.6).
  horizon_fixed: 6
  horizon_variable: 10
  dt: 0.25

initial:
  type: waypoints
  waypoints: [[4, 0, 1.5], [4, 4, 1.5], [8, 4, 1.5]]
  corners: maneuver
  speed: 0.8

simulation: {max_time: 60, seed: 1}

statistics:
  obstacles_per_run: 2
  region: {min: [-1.0, -0.9, 1.0], max: [9.8, 4.9, 2.0]}
  size: {min: [0.2, 0.2, 0.5], max: [0.5, 0.5, 1.5]}
  min_clearance: 0.5
  weights: [0, 25, 50, 75, 150, 300, 1000]
  runs: 300
