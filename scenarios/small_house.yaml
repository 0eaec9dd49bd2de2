name: small_house
description: "A flight through a real Gazebo world: AWS RoboMaker's small house (87 models, imported with vleader import), from the bedroom through its doorway and the living room to the kitchen"

# The map is the whole world imported (maps/aws_small_house.yaml: `vleader import
# tests/data/worlds/aws_small_house/worlds/small_house.world --model-path
# tests/data/worlds/aws_small_house/models -o maps/aws_small_house.yaml --name aws_small_house`):
# outer and room walls, doors, furniture, the floor. At the flight height of 1.5 m the bedroom
# (x < −2.5) opens to the living room through a doorway 2 m wide at x ≈ −2.5, y ∈ [−2.25, −0.25],
# between a shelf along y ≈ −1.4 and a cabinet at x ≈ −0.5; the living room is open to the
# kitchen (x > 4) south of its dining table.
map:
  include: [../maps/aws_small_house.yaml]

start: {position: [-6.5, -3.0, 1.5], yaw: 0.14}  # facing the first leg
goal: {position: [7.5, -3.0, 1.5], tolerance: 0.3}

formation:  # three followers in a compact wedge: 0.8 m wide
  followers:
    - {p: 0.5, q: 0.3, r: 0}
    - {p: 0.5, q: -0.3, r: 0}
    - {p: 0.9, q: 0.0, r: 0}

robot_radius: 0.15
safety_distance: 0.15
min_separation: 0.3

limits: {vt_min: 0.0, vt_max: 0.8, vn_max: 0.4, omega_max: 1.0, accel_max: 1.0, omega_accel_max: 2.0}

planner:
  horizon_fixed: 6
  horizon_variable: 16
  dt: 0.25
  dt_max: 2.5

initial:
  type: waypoints
  waypoints: [[-3.6, -2.6, 1.5], [-2.5, -1.25, 1.5], [-1.6, 0.6, 1.5], [3.0, 0.6, 1.5], [4.6, -1.6, 1.5], [7.5, -3.0, 1.5]]
  speed: 0.6

simulation: {max_time: 120, seed: 1}
