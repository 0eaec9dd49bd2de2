name: obstacle_avoidance
description: "Thesis 6.2 (table 2): a gap narrower than the formation, an obstacle discovered in flight, then a turn"

# The formation is 0.8 m wide between follower centres (1.1 m with the robots, 1.4 m with the
# safety distance); the gap between the two walls at x = 3 is 1.2 m clear, so the followers must
# leave their offsets by ~0.15 m to pass (follower.max_deviation). The pillar at x = 5.3 stands on the initial path and is only sensed
# within 2 m, i.e. just after the gap; the course then turns north.
map:
  obstacles:
    - {name: gap_left, type: box, center: [3.0, 2.1, 1.5], size: [0.4, 3.0, 3.0]}
    - {name: gap_right, type: box, center: [3.0, -2.1, 1.5], size: [0.4, 3.0, 3.0]}
    # Discovered in flight (within 2 m) on the diagonal the formation takes after the gap: the
    # leader re-plans around it (thesis 6.2, figure 17).
    - {name: surprise, type: box, center: [6.0, 2.3, 1.5], size: [0.5, 0.5, 3.0], discovered_within: 2.0}

start: {position: [0, 0, 1.5], yaw: 0}
goal: {position: [7.5, 4, 1.5], tolerance: 0.3}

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
  horizon_fixed: 6
  horizon_variable: 10
  dt: 0.25

follower:
  max_deviation: 0.5

initial:
  type: waypoints
  waypoints: [[7.5, 0, 1.5], [7.5, 4, 1.5]]
  corners: maneuver
  speed: 0.8

simulation: {max_time: 60, seed: 1}
