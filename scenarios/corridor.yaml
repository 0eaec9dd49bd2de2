name: corridor
description: "Thesis 6.3 (table 3): a 2 m wide indoor corridor with three 90° turns"

# Box walls 0.2 m thick whose inner faces are 1.3 m from the centreline
# (0,0) -> (6,0) -> (6,6) -> (12,6) -> (12,-1): left, right, right turn. The corridor is 2.6 m
# wide so the migration circle of table 3's formation (radius 0.7 m) plus robot radius and safety
# distance fits at each corner; solid blocks close the outside so the corridor is the only route.
map:
  obstacles:
    - {name: s1_left, type: box, center: [1.500, 1.400, 1.5], size: [6.400, 0.200, 3.0]}
    - {name: s1_right, type: box, center: [2.900, -1.400, 1.5], size: [9.200, 0.200, 3.0]}
    - {name: s2_left, type: box, center: [4.600, 4.400, 1.5], size: [0.200, 6.200, 3.0]}
    - {name: s2_right, type: box, center: [7.400, 1.700, 1.5], size: [0.200, 6.000, 3.0]}
    - {name: s3_left, type: box, center: [9.100, 7.400, 1.5], size: [8.800, 0.200, 3.0]}
    - {name: s3_right, type: box, center: [9.000, 4.600, 1.5], size: [3.400, 0.200, 3.0]}
    - {name: s4_left, type: box, center: [13.400, 2.400, 1.5], size: [0.200, 9.800, 3.0]}
    - {name: s4_right, type: box, center: [10.600, 1.100, 1.5], size: [0.200, 7.200, 3.0]}
    - {name: back_wall, type: box, center: [-1.7, 0.0, 1.5], size: [0.2, 3.0, 3.0]}
    - {name: inner_block, type: box, center: [9.0, 0.5, 1.5], size: [3.4, 8.0, 3.0]}
    - {name: outer_block, type: box, center: [6.0, -3.0, 1.5], size: [16.0, 3.0, 3.0]}
    - {name: corner_block, type: box, center: [2.5, 5.0, 1.5], size: [4.0, 7.0, 3.0]}
start: {position: [0, 0, 1.5], yaw: 0}
goal: {position: [12, -1, 1.5], tolerance: 0.3}

formation:
  followers:  # table 3
    - {p: 0.5, q: 0.4, r: 0}
    - {p: 0.5, q: -0.4, r: 0}
    - {p: 0.9, q: 0.4, r: 0}
    - {p: 0.9, q: -0.4, r: 0}

robot_radius: 0.15
safety_distance: 0.2
min_separation: 0.3

limits: {vt_min: 0.0, vt_max: 1.0, vn_max: 0.5, omega_max: 1.0, accel_max: 1.0, omega_accel_max: 2.0}

planner:
  horizon_fixed: 6
  horizon_variable: 10
  dt: 0.25
  # A global plan runs to its KKT test (vleader plan: `not_converged` otherwise); this course's
  # needs ~240 iterations.
  max_iterations: 400

initial:
  type: waypoints
  waypoints: [[6, 0, 1.5], [6, 6, 1.5], [12, 6, 1.5], [12, -1, 1.5]]
  corners: maneuver
  speed: 0.8

simulation: {max_time: 90, seed: 1}
