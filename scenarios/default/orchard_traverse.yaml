# A long multi-goal orchard traverse: the robot drives three lanes as a serpentine (into a lane
# at one end, out at the other, round the headland into the next), as a monitoring robot does.
# Two lanes hold patches of tall grass, one a weed patch; the headlands are clear.
name: orchard_traverse
description: Three lanes driven as a serpentine, with grass and weed patches in them.
include: _base.yaml

world:
  ground:
    size: [46, 28]
  rows:
    count: 4                      # 3 lanes, 6 m apart (y = 7, 13, 19)
    origin: [8, 4]
    row_spacing: 6.0
    tree_spacing: 3.0             # canopies overlap: rows are hedges
    trees_per_row: 10             # x = 8 .. 35
    canopy_radius: 1.7
    jitter: 0.08
    missing: 0.03
    trunk_height: 0.3             # [m] canopies down to 0.3 m: the LiDAR sees the rows as walls, so
                                  # lanes are left only at the headlands, as in an orchard
  patches:
    - kind: grass
      rectangle: {min: [16, 5.4], max: [22, 8.6]}
      height: 0.5
      height_std: 0.08
      density: 150
    - kind: weeds
      rectangle: {min: [24, 11.4], max: [28, 14.6]}
      height: 0.7
      density: 60
    - kind: grass
      rectangle: {min: [12, 17.4], max: [20, 20.6]}
      height: 0.45
      height_std: 0.08
      density: 120
  robot:
    start: [3, 7, 0]

goals:
  traverse_rows: {margin: 3.0}    # lanes 0, 1, 2; 6 goals

limits:
  goal_timeout: 150
