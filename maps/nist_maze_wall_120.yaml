# Written by `vleader import`; re-run the import rather than editing by hand.
# pieces: 1 -> hulls 1, decompositions 0 (0 parts), slab pieces 0 (0 slabs), skipped 0
# coverage: worst uncovered distance 0.000000 m over 140 samples
name: "nist_maze_wall_120"
description: "Imported from nist_maze_wall_120.dae: 1 convex obstacles"
source:
  file: "nist_maze_wall_120.dae"
  sha256: 40f62daa0463997737a08ad1af1a3928d70f30c08c7591ffd9571b229877ae47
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
    vertices: [[-0.600000, 0.600000, 1.200000], [-0.600000, 0.600000, 0.000000], [-0.590000, 0.595000, 1.200000], [-0.590000, 0.605000, 1.200000], [-0.590000, 0.595000, 0.000000], [-0.590000, 0.605000, 0.000000], [0.590000, 0.595000, 1.200000], [0.590000, 0.605000, 1.200000], [0.590000, 0.595000, 0.000000], [0.590000, 0.605000, 0.000000], [0.600000, 0.600000, 1.200000], [0.600000, 0.600000, 0.000000]]
