name: rotation_maneuver
description: "Thesis 6.1 (table 1): a Z course whose two sharp turns the optimiser keeps as rotation maneuvers"

# The Z course of the thesis' statistics (6.6, scenarios/statistics.yaml), east 8 m, north 8 m,
# east 8 m (20-30 s of flight), with its three blocks moved in to leave a corridor 3 m wide (1.5 m
# either side of every leg; the statistics course's 4.8 m let a curve take most of each turn).
# Each turn faces a block (block_b ahead of the first leg, block_c ahead of the second) and the
# other block keeps the formation from turning early, so no curve fits a corner: the optimiser,
# with α free in every element, keeps both maneuvers (thesis figures 13 and 14), 66° and 58°, the
# same from starts moved by 0.1 mm, 1 mm or 1 cm (scripts/perturbation-probe). docs/statistics.md
# explains the weights.
map:
  obstacles:
    - {name: block_a, type: box, center: [1.75, 5.95, 1.5], size: [9.5, 8.9, 3.0]}
    - {name: block_b, type: box, center: [14.25, 0.55, 1.5], size: [9.5, 11.9, 3.0]}
    - {name: block_c, type: box, center: [8.0, 11.2, 1.5], size: [22.0, 3.4, 3.0]}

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
  horizon_variable: 14  # 14 elements of at most 2.5 s: the 24 m initial trajectory at 0.8 m/s
  dt: 0.25
  dt_max: 2.5
  # A global plan runs to its KKT test (vleader plan: `not_converged` otherwise); at rotation
  # weight 1000 this course's needs ~210 iterations.
  max_iterations: 400
  # Every accepted SQP iterate keeps the obstacle and formation rows, as the thesis' CFSQP does
  # (thesis 4.2), and the followers' desired positions are constrained too.
  feasible_iterates: true
  formation_rows: true
  # The thesis gives the rotation penalty (b, c, α_min) but not the other weights: these are
  # the defaults x 150 (obstacle x 450, curvature x 300), under which a curve round a 90° corner
  # costs about what a maneuver's hover does (docs/statistics.md). The rotation weight is the
  # default, 75 (thesis 6.6's middle).
  weights: {obstacle: 450, curvature: 150, length: 15, time: 150, goal: 1500, smoothness: 7.5}

initial:
  type: waypoints
  waypoints: [[8, 0, 1.5], [8, 8, 1.5], [16, 8, 1.5]]
  corners: maneuver
  speed: 0.8

simulation: {max_time: 80, seed: 1}
