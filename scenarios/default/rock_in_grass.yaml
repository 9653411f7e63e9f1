# A rock in grass taller than itself — the risk the paper does not measure. A 0.45 m rock stands
# in 0.55 m grass on the straight line: lower than the grass around it, so mostly covered by it
# (flagged `hidden`; the camera may still see parts of it between the blades), but taller than
# the LMS111's 0.40 m scan plane, so the LiDAR sees it. The paper's policy
# (`clear`) clears the rock's cells with the grass over it and drives into it; `respect_obstacles`
# keeps cells where the camera saw obstacle-class points.
name: rock_in_grass
description: A rock taller than the LiDAR plane but lower than the grass, on the straight line.
include: _base.yaml

world:
  ground:
    size: [26, 16]
  patches:
    - kind: grass
      rectangle: {min: [8, 3], max: [14, 13]}
      height: 0.55
      height_std: 0.08
      density: 60                 # a sparse sward: parts of the rock show between the blades
  obstacles:
    - kind: rock
      position: [11, 8]
      size: [0.6, 0.5, 0.45]      # [m] x, y extents, height
  robot:
    start: [3, 8, 0]

goals:
  - {x: 21, y: 8, yaw: 0}

variants:
  - {name: layer_off, layer: off}
  - {name: layer_on, layer: on, clearing_policy: clear}
  - {name: respect, layer: on, clearing_policy: respect_obstacles}
