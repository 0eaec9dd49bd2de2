name: office_door
description: "Thesis 6.2 in a building: the office.yaml formation (table 3) deforms through a 1.2 m door on an automatic path, the imported OSRF first office with a partition wall across its hall"

# The imported office is one open hall at flight height (x -11.4..11.4, y -6.2..6.2; no interior
# door), so a partition with a door is added across it at x = -4: walls from the outer walls to
# the door's jambs at y = -0.6 and y = 0.6 (the door 1.2 m wide, measured between the jambs'
# faces), a lintel above z = 2.1. The straight line from start to goal is blocked by the partition;
# the nominal formation's sphere (1.49 m) does not pass the door, the formation squeezed to its
# narrowest shape (0.45 m: the rows of two followers 0.3 m apart) does (docs/scenario-format.md,
# `initial`). The flight volume keeps it below the lowest roof pieces (z 2.76).
map:
  include: [../maps/osrf_first_office.yaml]
  obstacles:
    - {name: partition_south, type: box, center: [-4.0, -3.425, 1.5], size: [0.1, 5.65, 3.0], yaw: 0}
    - {name: partition_north, type: box, center: [-4.0, 3.425, 1.5], size: [0.1, 5.65, 3.0], yaw: 0}
    - {name: partition_lintel, type: box, center: [-4.0, 0.0, 2.55], size: [0.1, 1.2, 0.9], yaw: 0}

start: {position: [-8.0, -2.5, 1.3], yaw: 0.3}
goal: {position: [-0.5, 2.0, 1.3], tolerance: 0.3}

flight_volume: {z_min: 0.0, z_max: 2.7}

formation:
  followers:  # thesis table 3, as office.yaml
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

initial:
  type: auto
  corners: maneuver
  speed: 0.8
  time_limit: 5.0
  margin: 0.2

simulation: {max_time: 90, seed: 1}
