name: corridor
description: "Thesis 6.3 (table 3): a 2 m wide indoor corridor with three 90° turns"

# Box walls 0.2 m thick whose inner faces are 1 m from the centreline
# (0,0) -> (5,0) -> (5,5) -> (10,5) -> (10,-0.5): left, right, right turn.
map:
  obstacles:
    - {name: left_1, type: box, center: [1.25, 1.1, 1.5], size: [5.7, 0.2, 3.0]}
    - {name: left_2, type: box, center: [3.9, 3.5, 1.5], size: [0.2, 5.2, 3.0]}
    - {name: left_3, type: box, center: [7.5, 6.1, 1.5], size: [7.2, 0.2, 3.0]}
    - {name: left_4, type: box, center: [11.1, 2.25, 1.5], size: [0.2, 7.7, 3.0]}
    - {name: right_1, type: box, center: [2.25, -1.1, 1.5], size: [7.7, 0.2, 3.0]}
    - {name: right_2, type: box, center: [6.1, 1.5, 1.5], size: [0.2, 5.2, 3.0]}
    - {name: right_3, type: box, center: [7.5, 3.9, 1.5], size: [3.2, 0.2, 3.0]}
    - {name: right_4, type: box, center: [8.9, 1.25, 1.5], size: [0.2, 5.7, 3.0]}

start: {position: [0, 0, 1.5], yaw: 0}
goal: {position: [10, -0.5, 1.5], tolerance: 0.3}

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

initial:
  type: waypoints
  waypoints: [[5, 0, 1.5], [5, 5, 1.5], [10, 5, 1.5], [10, -0.5, 1.5]]
  corners: maneuver
  speed: 0.8

simulation: {max_time: 90, seed: 1}
