name: large_formation
description: "Thesis 6.5 (table 5): ten followers on two levels; of the initial trajectory's two maneuvers the optimiser keeps one and replaces the other by a curve"

# The Z course of 6.1 (scenarios/rotation_maneuver.yaml), its corridor 3 m wide at the first turn,
# without the block ahead of its second leg and with block_b ending at y = 4: the first turn faces
# block_b 1.5 m ahead, with block_a on its inside, so no curve fits and the optimiser keeps the
# maneuver; at the second turn nothing stands ahead or on the inside (the nearest corner is 2.1 m
# off), the formation has room to curve, and the optimiser replaces that maneuver by a curve
# (thesis figure 23) — the same from starts moved by 0.1 mm, 1 mm or 1 cm
# (scripts/perturbation-probe). Ten followers (r = ±0.25 m: two levels, table 5), bounding
# radius 0.9 m.
map:
  obstacles:
    - {name: block_a, type: box, center: [1.75, 5.95, 1.5], size: [9.5, 8.9, 3.0]}
    - {name: block_b, type: box, center: [14.25, -0.7, 1.5], size: [9.5, 9.4, 3.0]}

start: {position: [0, 0, 1.5], yaw: 0}
goal: {position: [16, 8, 1.5], tolerance: 0.3}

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
  horizon_variable: 14  # 14 elements of at most 2.5 s: the 24 m initial trajectory at 0.8 m/s
  dt: 0.25
  dt_max: 2.5
  # Every accepted SQP iterate keeps the obstacle and formation rows, as the thesis' CFSQP does
  # (thesis 4.2), and the followers' desired positions are constrained too.
  feasible_iterates: true
  formation_rows: true
  # The weights of 6.1 (scenarios/rotation_maneuver.yaml says why).
  weights: {obstacle: 450, curvature: 150, length: 15, time: 150, goal: 1500, smoothness: 7.5}

initial:
  type: waypoints
  waypoints: [[8, 0, 1.5], [8, 8, 1.5], [16, 8, 1.5]]
  corners: maneuver
  speed: 0.8

simulation: {max_time: 80, seed: 1}
