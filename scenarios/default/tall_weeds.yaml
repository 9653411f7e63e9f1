# Tall weeds in a lane: 0.8 m weeds with broad blades fill lane 0 between two tree rows. The
# LiDAR paints them as a wall; the segmenter calls them traversable. Without the layer the way
# round is out of the lane, through the neighbouring lane and back in at the far end.
name: tall_weeds
description: A lane blocked by tall, dense weeds; the next lane is clear.
include: _base.yaml

world:
  ground:
    size: [40, 22]
  rows:
    count: 3
    origin: [7, 3]
    row_spacing: 6.0
    tree_spacing: 3.0
    trees_per_row: 7              # x = 7 .. 25
    canopy_radius: 1.7
    trunk_height: 0.3             # the rows are walls to the LiDAR
    jitter: 0.05
  patches:
    - kind: weeds
      rectangle: {min: [13, 4.4], max: [19, 7.6]}   # across lane 0 (y = 6), up to the canopies
      height: 0.8
      height_std: 0.15
      density: 60
  robot:
    start: [3, 6, 0]

goals:
  - {x: 30, y: 6, yaw: 0}
