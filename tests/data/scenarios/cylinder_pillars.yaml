name: cylinder_pillars
description: "Round pillars (cylinder obstacles) to weave between, the last one sensed within 2 m (the slalom of thesis 6.4 with Gazebo-style cylinders)"

# Pillars of radius 0.3 m alternate 0.5 m either side of y = 0; the waypoints pass each 1.2 m from
# its axis. A low drum (length 1 m, top at z = 1) stands on the way to the goal below the flight
# height: the formation flies over it.
map:
  obstacles:
    - {name: pillar_1, type: cylinder, center: [2.5, 0.5, 1.5], radius: 0.3, length: 3.0}
    - {name: pillar_2, type: cylinder, center: [5.0, -0.5, 1.5], radius: 0.3, length: 3.0}
    - {name: pillar_3, type: cylinder, center: [7.5, 0.5, 1.5], radius: 0.3, length: 3.0, discovered_within: 2.0}
    - {name: drum, type: cylinder, center: [9.0, -0.7, 0.5], radius: 0.4, length: 1.0}

start: {position: [0, 0, 1.5], yaw: -0.27}
goal: {position: [10, -0.7, 1.5], tolerance: 0.3}

formation:
  followers:
    - {p: 0.5, q: 0.3, r: 0}
    - {p: 0.5, q: -0.3, r: 0}

robot_radius: 0.15
safety_distance: 0.2
min_separation: 0.3

initial:
  type: waypoints
  waypoints: [[2.5, -0.7, 1.5], [5, 0.7, 1.5], [7.5, -0.7, 1.5], [10, -0.7, 1.5]]
  corners: arc
  speed: 0.8

simulation: {max_time: 90, seed: 1}
