# Rough field: the open grass crossing on uneven ground (issue 13 §3). The ground is a seeded
# Gaussian height field (4 cm std dev, 2.5 m correlation length) on a 2 % slope, so the robot
# pitches and rolls by a degree or two as it drives, its sensors with it: the LMS111's level
# plane at 0.40 m dips into the bumps ahead (ground returns, up to the range limit) and lifts
# over the grass. The question: do ground returns on bumps turn into obstacles, and does the
# layer still clear the grass when the camera looks at it from a rocking body?
name: rough_field
description: Tall grass across the straight line to the goal, on bumpy, gently sloping ground.
include: _base.yaml

world:
  ground:
    size: [30, 16]              # [m]
    slope_x: 0.02               # [m/m]
    roughness:
      std: 0.04                 # [m] height std dev
      correlation_length: 2.5   # [m] 1/e distance of the height correlation (grid cell 0.25 m)
  patches:
    - kind: grass
      rectangle: {min: [10, 3], max: [16, 13]}
      height: 0.45              # [m] above the LiDAR's 0.40 m
      height_std: 0.08
      density: 150              # [blades/m²]
  robot:
    start: [3, 8, 0]            # [m, m, rad]

goals:
  - {x: 25, y: 8, yaw: 0}
