name: obstacle_avoidance
description: "Thesis 6.2 (table 2): a sharp turn flown as a rotation maneuver, a gap narrower than the formation, an obstacle discovered in flight"

# The first turn of the statistics' Z course (scenarios/statistics.yaml, a corridor 4.8 m wide):
# east 8 m, then north 8 m between block_a (inside the turn), block_b (ahead of the first leg) and
# block_c (beyond the goal), where the optimiser keeps the initial trajectory's maneuver. On the second leg two walls
# at y = 4 leave a gap 1.2 m clear: the formation is 0.8 m wide between follower centres (1.4 m
# with the robots and the safety distance), so the followers leave their offsets to pass
# (thesis 6.2, figure 17). 2.3 m beyond the gap a wide pillar stands across the leader's path,
# sensed only within 2 m: the leader re-plans around it when it is discovered, on its east side,
# where 0.6 m less detour is needed than on its west (a pillar centred on the path left the side
# to round-off: the flights from starts moved by 0.1 mm went either way, some with maneuvers).
# The thesis flies the gap before the maneuver; a gap before this corner let the formation cut
# the corner on a diagonal (no maneuver), so the maneuver comes first here.
map:
  obstacles:
    - {name: block_a, type: box, center: [1.3, 6.4, 1.5], size: [8.6, 8.0, 3.0]}
    - {name: block_b, type: box, center: [14.7, 0.1, 1.5], size: [8.6, 11.0, 3.0]}
    - {name: gap_west, type: box, center: [6.5, 4.0, 1.5], size: [1.8, 0.4, 3.0]}
    - {name: gap_east, type: box, center: [9.5, 4.0, 1.5], size: [1.8, 0.4, 3.0]}
    - {name: block_c, type: box, center: [8.0, 11.65, 1.5], size: [22.0, 2.5, 3.0]}
    # Discovered in flight (within 2 m) on the leader's path beyond the gap: the leader re-plans
    # around it (thesis 6.2, figure 17).
    - {name: surprise, type: box, center: [7.6, 6.3, 1.5], size: [1.2, 0.5, 3.0], discovered_within: 2.0}

start: {position: [0, 0, 1.5], yaw: 0}
goal: {position: [8, 8, 1.5], tolerance: 0.3}

formation:
  followers:  # table 2
    - {p: 0.6, q: 0.4, r: 0}
    - {p: 0.6, q: -0.4, r: 0}
    - {p: 1.0, q: 0.4, r: 0}
    - {p: 1.0, q: -0.4, r: 0}

robot_radius: 0.15
safety_distance: 0.15
min_separation: 0.3

limits: {vt_min: 0.0, vt_max: 1.0, vn_max: 0.5, omega_max: 1.0, accel_max: 1.0, omega_accel_max: 2.0}

planner:
  # The settings and weights of 6.1 (scenarios/rotation_maneuver.yaml says why).
  horizon_fixed: 6
  horizon_variable: 10
  dt: 0.25
  dt_max: 2.5
  max_iterations: 400  # the global plan (vleader plan) runs to its KKT test, as 6.1's
  feasible_iterates: true
  formation_rows: true
  weights: {obstacle: 450, curvature: 150, length: 15, time: 150, goal: 1500, smoothness: 7.5}

follower:
  max_deviation: 0.5

initial:
  type: waypoints
  waypoints: [[8, 0, 1.5], [8, 8, 1.5]]
  corners: maneuver
  speed: 0.8

simulation: {max_time: 80, seed: 1}
