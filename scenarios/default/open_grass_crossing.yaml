# Open grass crossing — the paper's main case (its Fig. 8): a patch of tall grass lies across
# the straight line to the goal. The LMS111 at 0.40 m sees the 0.45 m grass as a wall of
# returns, so without the layer the planner detours around the patch; with it, the camera's
# traversable points clear the cells and the robot drives through.
name: open_grass_crossing
description: Tall grass across the straight line to the goal, open ground around it.
include: _base.yaml

world:
  ground:
    size: [26, 16]              # [m]
  patches:
    - kind: grass
      rectangle: {min: [8, 3], max: [14, 13]}
      height: 0.45              # [m] above the LiDAR's 0.40 m
      height_std: 0.08
      density: 150              # [blades/m²]
  robot:
    start: [3, 8, 0]            # [m, m, rad]

goals:
  - {x: 21, y: 8, yaw: 0}

