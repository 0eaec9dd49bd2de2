name: small_house_auto
description: "Thesis 6.2 in a building: the office.yaml formation (table 3) deforms through a 1.2 m door on an automatic path in AWS RoboMaker's small house, from the bedroom to the kitchen"

# The small house (maps/aws_small_house.yaml) opens from the bedroom (x < -2.5) to the living
# room at flight height between its two open folding doors (y -2.80 .. 0.59 at x = -2.5, 3.4 m):
# a door frame is added there, jambs from the folding doors to y = -1.85 and from y = -0.65, so
# the door is 1.2 m wide between the jambs' faces, with a lintel above z = 2.1. The living room is
# open to the kitchen (x > 4) south of its dining table. The flight volume is the storey: the floor
# slab (top z = 0) lies below it and does not lift the flight, the walls' tops (z 2.5 and more)
# above it.
map:
  include: [../maps/aws_small_house.yaml]
  obstacles:
    - {name: door_jamb_south, type: box, center: [-2.46, -2.325, 1.4], size: [0.1, 0.95, 2.8], yaw: 0}
    - {name: door_jamb_north, type: box, center: [-2.46, -0.03, 1.4], size: [0.1, 1.24, 2.8], yaw: 0}
    - {name: door_lintel, type: box, center: [-2.46, -1.25, 2.45], size: [0.1, 1.2, 0.7], yaw: 0}

start: {position: [-6.5, -3.0, 1.3], yaw: 0.3}
goal: {position: [6.8, -3.3, 1.3], tolerance: 0.3}  # in the kitchen, clear of the chandelier above x 7.4..8.3

flight_volume: {z_min: 0.0, z_max: 2.4}

formation:
  followers:  # thesis table 3, as office.yaml
    - {p: 0.5, q: 0.4, r: 0}
    - {p: 0.5, q: -0.4, r: 0}
    - {p: 0.9, q: 0.4, r: 0}
    - {p: 0.9, q: -0.4, r: 0}

robot_radius: 0.15
safety_distance: 0.15
min_separation: 0.3

limits: {vt_min: 0.0, vt_max: 0.8, vn_max: 0.4, omega_max: 1.0, accel_max: 1.0, omega_accel_max: 2.0}

planner:
  horizon_fixed: 6
  horizon_variable: 16
  dt: 0.25
  dt_max: 2.5
  # A global plan runs to its KKT test (vleader plan: `not_converged` otherwise); this path of ~60
  # elements needs ~350 iterations.
  max_iterations: 600

initial:
  type: auto
  corners: arc
  arc_radius: 0.4
  speed: 0.6
  time_limit: 5.0
  margin: 0.2

simulation: {max_time: 150, seed: 1}
