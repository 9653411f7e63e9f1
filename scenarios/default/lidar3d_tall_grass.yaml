# The 3-D LiDAR in tall grass (issue 13): a Husky with a VLP-16 on top (0.75 m) instead of the
# LMS111, its clouds in both costmaps' voxel layers (scenarios/params/husky_vlp16_nav2_params.yaml).
# 0.7 m grass lies across the way: the VLP-16's rings below the horizon end in the blades from
# ~1 m to ~3 m ahead and mark them (above min_obstacle_height 0.2 m) as a wall the planner goes
# round; the camera's traversable points clear them with the layer on. A 0.45 m rock stands in the
# grass on the straight line, lower than the blades (hidden): with the paper's `clear` policy it
# is cleared with the grass over it; `respect_obstacles` keeps cells where LiDAR returns lie
# above max_clear_height (0.6 m, the rock is lower) or the camera saw obstacle pixels.
name: lidar3d_tall_grass
description: A VLP-16 on top instead of the planar LiDAR; tall grass and a hidden rock across the way.
include: _base.yaml
costmap: ../params/husky_vlp16_nav2_params.yaml

world:
  ground:
    size: [26, 16]
  patches:
    - kind: grass
      rectangle: {min: [8, 3], max: [14, 13]}
      height: 0.7               # [m] tall grass, near the VLP-16's height
      height_std: 0.1
      density: 100              # [blades/m²]
  obstacles:
    - kind: rock
      position: [11, 8]
      size: [0.6, 0.5, 0.45]    # [m] x, y extents, height: lower than the grass
  robot:
    start: [3, 8, 0]

sensors:
  lidar:
    enabled: false              # the VLP-16 is the only LiDAR (see the params file)
  lidar3d:
    enabled: true               # VLP-16 defaults: 16 rings ±15°, 0.2°, 10 Hz, 0.75 m up

goals:
  - {x: 21, y: 8, yaw: 0}

variants:
  - {name: layer_off, layer: off}
  - {name: layer_on, layer: on, clearing_policy: clear}
  - {name: respect, layer: on, clearing_policy: respect_obstacles}
