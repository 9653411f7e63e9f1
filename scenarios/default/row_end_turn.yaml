# Grass between the rows at a row-end turn: the robot leaves lane 0 at the end of the rows and
# turns into lane 1, but the headland there is overgrown up to the edge of the field. Without
# the layer the grass is a wall across the turn and the only way round is back through the other
# headland; with it the robot turns through the grass.
name: row_end_turn
description: Tall grass in the headland where the robot turns from one lane into the next.
include: _base.yaml

world:
  ground:
    size: [40, 22]
  rows:
    count: 3                      # 2 lanes along +x, 6 m apart
    origin: [7, 3]
    row_spacing: 6.0
    tree_spacing: 3.0             # canopies overlap: a row is a hedge the robot cannot cross
    trees_per_row: 7              # trees from x = 7 to x = 25
    canopy_radius: 1.7
    trunk_height: 0.3             # [m] canopies down to 0.3 m: the LiDAR sees each row as a wall
    jitter: 0.05
  patches:
    - kind: grass                 # the headland beyond the row ends, to the edge of the field
      rectangle: {min: [28, 0.5], max: [39.5, 21.5]}
      height: 0.5
      height_std: 0.08
      density: 150
  robot:
    start: [3, 6, 0]              # in front of lane 0 (y = 6), facing +x

goals:
  - {x: 32, y: 9, yaw: 1.5708}    # in the headland grass, between the two lanes
  - {x: 20, y: 12, yaw: 3.14159}  # back down lane 1

limits:
  goal_timeout: 200
