name: large_formation
description: "Thesis 6.5 (table 5): ten followers on two levels (r = ±0.25 m) in a corridor with one turn"

# A 2.4 m wide corridor of 0.2 m box walls: east along y = 0, then north along x = 6.
map:
  obstacles:
    - {name: left_1, type: box, center: [1.65, 1.3, 1.5], size: [6.5, 0.2, 3.0]}
    - {name: left_2, type: box, center: [4.7, 3.6, 1.5], size: [0.2, 5.0, 3.0]}
    - {name: right_1, type: box, center: [2.85, -1.3, 1.5], size: [8.9, 0.2, 3.0]}
    - {name: right_2, type: box, center: [7.3, 2.4, 1.5], size: [0.2, 7.4, 3.0]}

start: {position: [0, 0, 1.5], yaw: 0}
goal: {position: [6, 5, 1.5], tolerance: 0.3}

formation:
  followers:  # table 5
    - {p: 0.55, q: 0.0, r: -0.25}
    - {p: 0.55, q: 0.0, r: 0.25}
    - {p: 0.3, q: -0.4, r: 0.25}
    - {p: 0.3, q: -0.4, r: -0.25}
    - {p: 0.3, q: 0.4, r: 0.25}
    - {p: 0.3, q: 0.4, r: -0.25}
    - {p: 0.8, q: 0.4, r: 0.25}
    - {p: 0.8, q: 0.4, r: -0.25}
    - {p: 0.8, q: -0.4, r: 0.25}
    - {p: 0.8, q: -0.4, r: -0.25}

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
  waypoints: [[6, 0, 1.5], [6, 5, 1.5]]
  corners: maneuver
  speed: 0.8

simulation: {max_time: 60, seed: 1}
