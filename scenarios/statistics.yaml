name: statistics
description: "Thesis 6.6 (table 6): fixed start, goal and initial trajectory with two maneuvers; two random obstacles per run"

# A Z-shaped course of the thesis' length (east 8 m, north 8 m, east 8 m; 20-30 s of flight) with
# the table 1 formation. docs/statistics.md explains every choice; in short:
# - Three blocks leave a Z corridor 4.8 m wide (2.4 m either side of the legs). Without them the
#   shortest way to the goal is nearly the straight line, and at weight 0 2 runs of 20 kept both
#   maneuvers (10 kept one, 8 none): the rotation penalty would have nothing to act on.
#   Each turn faces a block (block_b ahead of the first leg, block_c ahead of the second) and the
#   other block keeps the formation from turning early, so a maneuver is the natural way round a
#   corner, a curve the alternative (thesis 5.3, 6.3).
# - Two random boxes per run near the corners, where they change what a curve costs (statistics).
# At weight 0 both maneuvers stay at |α| 0.75-1.4 rad, on the penalty's plateau (|α| ≥ α_min).
map:
  obstacles:
    - {name: block_a, type: box, center: [1.3, 6.4, 1.5], size: [8.6, 8.0, 3.0]}
    - {name: block_b, type: box, center: [14.7, 0.1, 1.5], size: [8.6, 11.0, 3.0]}
    - {name: block_c, type: box, center: [8.0, 11.65, 1.5], size: [22.0, 2.5, 3.0]}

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
  # Every accepted SQP iterate keeps the obstacle and formation rows, as the thesis' CFSQP does
  # (thesis 4.2): the table it gives is the one beside the thesis' (docs/statistics.md).
  feasible_iterates: true
  # The followers' desired positions are constrained too: the formation must fit past the boxes.
  formation_rows: true
  # The thesis gives the rotation weights of table 6 but not the other weights. These are the
  # defaults x 150 (obstacle x 450, curvature x 300), so that the penalty's plateau
  # w (|α|/c + ln(b α_min + 1)) meets the other terms between the table's weights 25 and 1000:
  # - curvature 1 per rad against time 1 per s: a curve round a corner (≥ π/2 rad) costs about
  #   as much as a maneuver's hover (≈ 2.5 s), so at weight 0 the maneuvers are kept (thesis 5.3:
  #   a maneuver "much longer and more complex" than a curve is not used, a cheaper one is);
  # - obstacle 3 x time: the obstacle penalty keeps the plan off the walls and boxes, so a curve
  #   that cuts a corner pays for it (thesis 6.6: the min obstacle distance falls with the weight).
  weights: {obstacle: 450, curvature: 150, length: 15, time: 150, goal: 1500, smoothness: 7.5}

initial:
  type: waypoints
  waypoints: [[8, 0, 1.5], [8, 8, 1.5], [16, 8, 1.5]]
  corners: maneuver
  speed: 0.8

simulation: {max_time: 80, seed: 1}

statistics:
  obstacles_per_run: 2
  # Centres at flight level (z = 1.5), heights 1-2 m: every box spans the flight level. Centres
  # in the second leg's stretch of corridor, between the first and the third leg, where a curve
  # that replaces a maneuver cuts the corner.
  region: {min: [5.6, 0.0, 1.5], max: [10.4, 8.0, 1.5]}
  size: {min: [0.3, 0.3, 1.0], max: [2.0, 2.0, 2.0]}
  # Both boxes within 1.5 m of a corner of the initial trajectory (the formation centre where a
  # maneuver starts), in free space (never inside a block): they change what the curve replacing
  # a maneuver costs, so the weight at which a run gives a maneuver up varies from run to run.
  near: [maneuvers]
  near_distance: {min: 0.0, max: 1.5}
  min_clearance: 0.3  # the initial trajectory stays feasible (thesis 6.6)
  weights: [0, 25, 50, 75, 150, 300, 1000]
  runs: 300
