# An orchard lane with tall grass between two tree rows, a few rocks (one hidden in the grass),
# a post and a crate. The `world:` and `sensors:` sections are the simulator's (docs/sim.md);
# a full scenario adds goals and variants around them.
seed: 7

world:
  ground:
    origin: [0, 0]          # [m] lower-left corner
    size: [40, 24]          # [m] along x, y
    slope_x: 0.0            # [m/m]
    slope_y: 0.0
  rows:
    count: 3                # rows along x, 5 m apart: two lanes
    origin: [4, 4]          # [m] first tree of the first row
    heading: 0.0            # [rad]
    row_spacing: 5.0        # [m]
    tree_spacing: 4.0       # [m]
    trees_per_row: 8
    trunk_radius: 0.12      # [m]
    trunk_height: 1.0       # [m] ground to canopy
    canopy_radius: 1.4      # [m]
    canopy_height: 1.8      # [m]
    jitter: 0.1             # [m] std dev of tree positions
    missing: 0.05           # probability of a missing tree
  patches:
    - kind: grass           # tall grass in the first lane
      rectangle: {min: [6, 5.4], max: [30, 7.6]}
      height: 0.45          # [m] mean blade height
      height_std: 0.1       # [m]
      density: 120          # [blades/m²]
      blade_width: 0.01     # [m]
    - kind: weeds           # a weed patch in the second lane
      polygon: [[10, 10.5], [18, 10.2], [19, 12.6], [11, 12.8]]
      density: 60
    - kind: bush            # a few bushes at the end of the second lane
      rectangle: {min: [24, 10.5], max: [30, 12.5]}
      density: 0.6          # [plants/m²]
  obstacles:
    - kind: rock            # visible rock in the first lane
      position: [32, 6.5]
      size: [0.5, 0.4, 0.3]  # [m] x, y extents, height
    - kind: rock            # hidden in the grass (lower than it)
      position: [18, 6.2]
      size: [0.4, 0.35, 0.2]
    - kind: post
      position: [34, 11.5]
      radius: 0.05
      height: 1.2
    - kind: crate
      position: [8, 11.6]
      yaw: 0.4
  robot:
    start: [2.0, 6.5, 0.0]  # [m, m, rad] in the first lane, facing +x

sensors:
  camera:
    rate: 15                # [Hz]
    depth_encoding: 16UC1
  lidar:
    rate: 25                # [Hz], LMS111 at 0.5°
