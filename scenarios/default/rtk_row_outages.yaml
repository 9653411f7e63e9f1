# RTK-GNSS in a row: a 10 Hz fix with 1.5 cm noise in the open, none between the hedges — the
# canopies block the sky, so within 1.5 m of a canopy there is no fix (shared/reference/realism.md:
# row interiors are the hard case). The lane is driven on the wheel odometry alone, slipping in the
# grass that lies in it; the fix comes back in the far headland and map → odom jumps.
name: rtk_row_outages
description: One lane between hedges with grass in it, RTK lost under the canopies.
include: _base.yaml

world:
  ground:
    size: [36, 16]
  rows:
    count: 2                      # one lane at y = 8 between rows at y = 5 and y = 11
    origin: [8, 5]
    row_spacing: 6.0
    tree_spacing: 3.0             # canopies overlap: rows are hedges
    trees_per_row: 7              # x = 8 .. 26
    canopy_radius: 1.7
    jitter: 0.08
    trunk_height: 0.3             # canopies down to 0.3 m: the LiDAR sees the rows as walls
  patches:
    - kind: grass
      rectangle: {min: [13, 6.4], max: [20, 9.6]}
      height: 0.5
      height_std: 0.08
      density: 150
  robot:
    start: [3, 8, 0]
    odometry_drift: true
    odom_linear_scale_std: 0.02
    odom_angular_scale_std: 0.03
    odom_drag_slip: 0.4           # [-] grass (slow-down 0.9): 4 % over-read
    odom_turn_slip: 0.05

localisation:
  mode: corrected
  rate: 10                        # [Hz] RTK receiver
  sigma_xy: 0.015                 # [m] with a fix
  sigma_yaw: 0.01                 # [rad] dual-antenna heading
  update_min_d: 0.0               # a receiver, not AMCL: every fix is used
  update_min_a: 0.0
  outages:
    under_canopy: true
    canopy_margin: 1.5            # [m] the whole lane interior

goals:
  - {x: 32, y: 8, yaw: 0}
