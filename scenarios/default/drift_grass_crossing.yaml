# The open crossing driven on wheel odometry alone: no localiser corrects map → odom after the
# (exact) start fix, and the Husky's skid-steer odometry drifts — a per-run scale error, noise, and
# slip that grows in the grass (its drag makes the wheels over-read) and in turns. The costmaps,
# the layer's clears and the controller all use that estimate; ground truth only measures it.
# The question: does the layer still help when its clouds are placed with a pose that is off?
name: drift_grass_crossing
description: The open grass crossing on drifting wheel odometry, with no localiser.
include: open_grass_crossing.yaml

world:
  robot:
    start: [3, 8, 0]
    odometry_drift: true          # Husky on grass: 2–5 % of distance (shared/reference/realism.md)
    odom_linear_scale_std: 0.02   # [-] per run
    odom_angular_scale_std: 0.03  # [-] per run
    odom_drag_slip: 0.4           # [-] grass (slow-down 0.9) over-reads by 4 %, weeds (0.8) by 8 %
    odom_turn_slip: 0.05          # [-] 5 % more yaw than turned

localisation:
  mode: odometry                  # map → odom fixed at the start
