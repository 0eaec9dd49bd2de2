name: slalom
description: "Thesis 6.4 (table 4): weaving between three pillars, then a 90° turn between a wall and a block, where the SQP keeps the initial trajectory's maneuver"

# Pillars 0.5 m square alternate 0.5 m either side of y = 0, so flying straight leaves too little
# room; the waypoints pass each pillar 1.2 m from its centre. After the last pillar the course
# turns north between a wall and a block on the inside of the turn (from y = 1.8). The initial
# trajectory flies its corners as maneuvers; the SQP removes those of the weave and keeps a 61°
# one after the last pillar (thesis 6.4: "a highly curved trajectory combined with the rotation
# maneuver"). That maneuver is a local minimum around the guess, not what the course demands: a
# plan that flies the turn as a curve is feasible and cheaper (Ipopt from this guess: 3793.4
# against the SQP's 4403.4; `planner.try_arc_for_maneuver: true` gives the SQP the same), and it
# flies (`vleader run --solver ipopt`: success). Narrower corners do not change that: wherever the
# leader's migration circle fits, a curve pivoting just behind the leader fits too and costs less
# than the maneuver's penalty and hover (docs/thesis-experiments.md, "Maneuvers and curves
# measured"). The start yaw points along the first leg, so the initial trajectory has no
# maneuver at rest.
map:
  obstacles:
    - {name: pillar_1, type: box, center: [2.5, 0.5, 1.5], size: [0.5, 0.5, 3.0]}
    - {name: pillar_2, type: box, center: [5.0, -0.5, 1.5], size: [0.5, 0.5, 3.0]}
    - {name: pillar_3, type: box, center: [7.5, 0.5, 1.5], size: [0.5, 0.5, 3.0]}
    - {name: end_wall, type: box, center: [11.5, 1.0, 1.5], size: [0.4, 8.0, 3.0]}
    - {name: inner_block, type: box, center: [7.4, 4.9, 1.5], size: [2.8, 6.2, 3.0]}

start: {position: [0, 0, 1.5], yaw: -0.27}  # atan2(-0.7, 2.5): along the first leg
goal: {position: [10, 5, 1.5], tolerance: 0.3}

formation:
  followers:  # table 4
    - {p: 0.5, q: 0.3, r: 0}
    - {p: 0.5, q: -0.3, r: 0}
    - {p: 1.1, q: 0.3, r: 0}
    - {p: 1.1, q: -0.3, r: 0}

robot_radius: 0.15
safety_distance: 0.2
min_separation: 0.3

limits: {vt_min: 0.0, vt_max: 1.0, vn_max: 0.5, omega_max: 1.0, accel_max: 1.0, omega_accel_max: 2.0}

planner:
  # The settings and weights of 6.1 (scenarios/rotation_maneuver.yaml says why).
  horizon_fixed: 6
  horizon_variable: 14
  dt: 0.25
  dt_max: 2.5
  feasible_iterates: true
  formation_rows: true
  weights: {obstacle: 450, curvature: 150, length: 15, time: 150, goal: 1500, smoothness: 7.5}

initial:
  type: waypoints
  waypoints: [[2.5, -0.7, 1.5], [5, 0.7, 1.5], [7.5, -0.7, 1.5], [10, -0.7, 1.5], [10, 5, 1.5]]
  corners: maneuver
  speed: 0.8

simulation: {max_time: 90, seed: 1}
