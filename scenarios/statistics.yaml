name: statistics
description: "Thesis 6.6 (table 6): fixed start, goal and initial trajectory with two maneuvers; random obstacles per run"

# No fixed obstacles: each run places `statistics.obstacles_per_run` random boxes in the region,
# at least `min_clearance` from the initial trajectory (east, north, east; 24 m), which is then
# optimised once per rotation-penalty weight.
start: {position: [0, 0, 1.5], yaw: 0}
goal: {position: [16, 8, 1.5], tolerance: 0.3}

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
  horizon_fixed: 6
  horizon_variable: 12
  dt: 0.25
  weights: {rotation: 75}

initial:
  type: waypoints
  waypoints: [[8, 0, 1.5], [8, 8, 1.5], [16, 8, 1.5]]
  corners: maneuver
  speed: 0.8

simulation: {max_time: 90, seed: 1}

statistics:
  obstacles_per_run: 2
  region: {min: [1, -2, 1.0], max: [15, 10, 2.0]}
  size: {min: [0.5, 0.5, 0.5], max: [1.5, 1.5, 1.5]}
  min_clearance: 0.8
  weights: [0, 25, 50, 75, 150, 300, 1000]
  runs: 300
