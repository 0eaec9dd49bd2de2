name: office
description: "Imported OSRF first office (846 convex obstacles): from the north-west room around the wall end into the east wing, initial path found automatically"

# The office at flight height (z 1.0-2.2) is one hall x -11.5..11.5, y -6..6 whose north-east
# corner (x > 3.27, y > 2.3) is cut out by two walls: the north-west room (x < 3.27, y > 2.3) and
# the east wing (x > 3.27, y < 2.3) meet only around the wall end at (3.27, 2.3), so the straight
# line from start to goal is blocked. There is no floor slab in the hall; the lowest roof pieces
# are at z 2.76 (along the outer walls) and 3.1, so the formation flies at z = 1.55, midway.
map:
  include: [../maps/osrf_first_office.yaml]

start: {position: [0.5, 4.2, 1.55], yaw: 0}
goal: {position: [7.0, -1.0, 1.55], tolerance: 0.3}

formation:
  followers:  # thesis table 3
    - {p: 0.5, q: 0.4, r: 0}
    - {p: 0.5, q: -0.4, r: 0}
    - {p: 0.9, q: 0.4, r: 0}
    - {p: 0.9, q: -0.4, r: 0}

robot_radius: 0.15
safety_distance: 0.15
min_separation: 0.3

limits: {vt_min: 0.0, vt_max: 1.0, vn_max: 0.5, omega_max: 1.0, accel_max: 1.0, omega_accel_max: 2.0}

planner:
  horizon_fixed: 6
  horizon_variable: 10
  dt: 0.25
  max_iterations: 400  # the global plan (vleader plan) runs to its KKT test: ~250 iterations here

initial:
  type: auto
  corners: maneuver
  speed: 0.8
  time_limit: 5.0
  margin: 0.2

simulation: {max_time: 90, seed: 1}
