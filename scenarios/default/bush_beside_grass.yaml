# A bush beside the grass: the lane is half grass, half bush. The bush's woody core is SOLID and
# the segmenter calls it an obstacle, so the layer must clear the grass and leave the bush — the
# robot should pass through the grass, beside the bush, and touch nothing.
name: bush_beside_grass
description: Grass and a bush side by side across the way; only the grass may be cleared.
include: _base.yaml

world:
  ground:
    size: [26, 14]
  patches:
    - kind: grass
      rectangle: {min: [9, 2], max: [14, 7.2]}
      height: 0.5
      height_std: 0.08
      density: 150
    - kind: bush
      rectangle: {min: [9, 7.4], max: [14, 12]}
      height: 0.9
      density: 1.2                # [plants/m²]
  robot:
    start: [3, 6, 0]

goals:
  - {x: 21, y: 6, yaw: 0}
