# Low canopy: the canopies come down to 0.55 m, above the robot (0.39 m) and the LiDAR plane
# (0.40 m) but well inside the camera's view. The segmenter calls canopy an obstacle; the layer
# must still clear the grass under and between the trees of the lane.
name: low_canopy
description: Grass in a lane under low canopies (canopy obstacle pixels above traversable grass).
include: _base.yaml

world:
  ground:
    size: [34, 14]
  rows:
    count: 2
    origin: [5, 3]
    row_spacing: 6.0
    trees_per_row: 6
    trunk_height: 0.55            # [m] ground to the canopy's lower edge
    canopy_radius: 1.8
    canopy_height: 1.6
    jitter: 0.05
  patches:
    - kind: grass
      rectangle: {min: [11, 4.6], max: [19, 7.4]}
      height: 0.5
      height_std: 0.08
      density: 150
  robot:
    start: [2, 6, 0]

goals:
  - {x: 29, y: 6, yaw: 0}
