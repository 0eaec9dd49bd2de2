# Written by `vleader import`; re-run the import rather than editing by hand.
# pieces: 1 -> hulls 1, decompositions 0 (0 parts), slab pieces 0 (0 slabs), skipped 0
# coverage: worst uncovered distance 0.000000 m over 140 samples
name: "nist_maze_wall_240"
description: "Imported from nist_maze_wall_240.dae: 1 convex obstacles"
source:
  file: "nist_maze_wall_240.dae"
  sha256: 80b3e3abf400dbe7fb7fac913381a7d0cd2f8427d32fdb1a69772d6fe522b788
  format: "dae"
  unit_scale: 1.000000
  up_axis: z
options:
  up: auto
  scale: 1.000000
  tolerance: 0.050000
  slab_thickness: 0.050000
  min_size: 0.000000
  drop_floor: false
  nef_max_faces: 2000
  nef_time_limit: 20.000000
obstacles:
  - name: piece_0
    type: convex
    vertices: [[-0.600000, 0.600000, 2.400000], [-0.600000, 0.600000, -0.000000], [-0.590000, 0.595000, 2.400000], [-0.590000, 0.605000, 2.400000], [-0.590000, 0.595000, -0.000000], [-0.590000, 0.605000, -0.000000], [0.590000, 0.595000, 2.400000], [0.590000, 0.605000, 2.400000], [0.590000, 0.595000, 0.000000], [0.590000, 0.605000, 0.000000], [0.600000, 0.600000, 2.400000], [0.600000, 0.600000, 0.000000]]
