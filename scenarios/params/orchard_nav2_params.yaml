# The Nav2 parameters of orchard-bench's closed-loop runs: both costmaps, the planner, the
# controller, the behaviours and the perception pipeline, in Nav2 Humble's format and with its
# names (the layout of nav2_bringup/params/nav2_params.yaml; Humble's plugin type spellings, Jazzy's
# `pkg::Name` are read too), so that sections can be pasted to and from a real robot.
# A scenario names this file in `costmap:` and may override parts of it (`pipeline:`,
# `planner:`, `navigator:`); each run writes the resolved document as nav2_params.yaml.
#
# The paper's layer (orchard_bench::TraversabilityLayer) sits after the voxel / obstacle layer
# and before inflation in BOTH costmaps: the planner plans on the global costmap, so a layer in
# the local costmap alone would leave the planner detouring around grass the controller could
# drive through. A variant with `layer: off` disables every instance (enabled: false).
#
# Robot: Clearpath Husky A200 (0.99 m x 0.67 m), SICK LMS111 at 0.40 m, OAK-D at 0.62 m pitched
# 0.25 rad down. Localisation is perfect in the simulator (map == odom).

local_costmap:
  local_costmap:
    ros__parameters:
      update_frequency: 5.0
      publish_frequency: 2.0          # no effect here (nothing is published)
      global_frame: odom
      robot_base_frame: base_link
      rolling_window: true            # the window follows the robot
      width: 10                       # [m]
      height: 10                      # [m]
      resolution: 0.05                # [m/cell]
      footprint: "[[0.495, 0.335], [0.495, -0.335], [-0.495, -0.335], [-0.495, 0.335]]"
      footprint_padding: 0.01         # [m] -> inscribed radius 0.345 m
      # The paper's order: voxel layer (LiDAR), then its traversability layer, then inflation.
      plugins: ["voxel_layer", "traversability_layer", "denoise_layer", "inflation_layer"]
      voxel_layer:
        plugin: "nav2_costmap_2d::VoxelLayer"
        enabled: true
        origin_z: 0.0
        z_resolution: 0.05            # [m] 16 voxels -> 0.8 m column
        z_voxels: 16
        max_obstacle_height: 2.0      # [m]
        mark_threshold: 0
        unknown_threshold: 15
        observation_sources: scan
        scan:
          topic: /scan
          data_type: "LaserScan"
          marking: true
          clearing: true
          min_obstacle_height: 0.0    # [m], odom frame
          max_obstacle_height: 2.0    # [m] (Nav2's per-source default 0.0 would drop every return)
          obstacle_max_range: 4.5     # [m] marks inside the 10 m window
          obstacle_min_range: 0.0
          raytrace_max_range: 5.0     # [m]
          raytrace_min_range: 0.0
          inf_is_valid: false
      traversability_layer:
        plugin: "orchard_bench::TraversabilityLayer"
        enabled: true                 # false: the paired "without the layer" runs
        clearing_policy: clear        # the paper's; or reduce | respect_obstacles | decay
        reduced_cost: 100             # [0..252] for clearing_policy reduce
        max_clear_height: 0.6         # [m] LiDAR returns above it block clearing (respect_obstacles)
        expiry_time: 5.0              # [s] for clearing_policy decay
        min_points_per_cell: 1
        clear_radius: 0.1             # [m] two cells round each traversable cell (stereo error, occlusion); the paper's layer is 0
        observation_sources: traversable_cloud
        traversable_cloud:
          topic: /traversable_cloud   # the segmenter's traversable points, odom frame
          data_type: "PointCloud2"
          min_obstacle_height: -0.5   # [m] height band of points that count
          max_obstacle_height: 2.0    # [m]
          obstacle_max_range: 5.0     # [m] stereo depth is reliable to a few metres
          obstacle_min_range: 0.0
        obstacle_sources: obstacle_cloud scan
        obstacle_cloud:
          topic: /obstacle_cloud      # the segmenter's obstacle-class points, odom frame
          data_type: "PointCloud2"
          min_obstacle_height: -0.5
          max_obstacle_height: 2.0
          obstacle_max_range: 5.0
        scan:
          topic: /scan
          data_type: "LaserScan"
          min_obstacle_height: 0.0
          max_obstacle_height: 2.0
          obstacle_max_range: 4.5
      denoise_layer:
        # Nav2's salt-and-pepper filter: isolated LETHAL cells the camera's points missed (a blade
        # the LiDAR hit behind one the camera saw) are dropped before inflation turns each into a
        # 0.7 m disc. Present in both variants, so the pairs differ only in the traversability layer.
        plugin: "nav2_costmap_2d::DenoiseLayer"
        enabled: true
        minimal_group_size: 2         # [cells] groups smaller than this are removed
        group_connectivity_type: 8
      inflation_layer:
        plugin: "nav2_costmap_2d::InflationLayer"
        enabled: true
        inflation_radius: 0.70        # [m] > the inscribed radius 0.345 m
        cost_scaling_factor: 3.0      # [1/m]
        inflate_unknown: false
        inflate_around_unknown: false

global_costmap:
  global_costmap:
    ros__parameters:
      update_frequency: 1.0
      publish_frequency: 1.0          # no effect here
      global_frame: map
      robot_base_frame: base_link
      rolling_window: false           # the static layer sizes it to the orchard map
      resolution: 0.05                # [m/cell]
      track_unknown_space: true
      footprint: "[[0.495, 0.335], [0.495, -0.335], [-0.495, -0.335], [-0.495, 0.335]]"
      footprint_padding: 0.01
      plugins: ["static_layer", "obstacle_layer", "traversability_layer", "denoise_layer", "inflation_layer"]
      static_layer:
        plugin: "nav2_costmap_2d::StaticLayer"
        map_subscribe_transient_local: true   # no effect here; the runner hands the map over
      obstacle_layer:
        plugin: "nav2_costmap_2d::ObstacleLayer"
        enabled: true
        observation_sources: scan
        scan:
          topic: /scan
          data_type: "LaserScan"
          marking: true
          clearing: true
          max_obstacle_height: 2.0
          obstacle_max_range: 4.5     # [m]
          raytrace_max_range: 5.0     # [m]
      traversability_layer:
        plugin: "orchard_bench::TraversabilityLayer"
        enabled: true
        clearing_policy: clear
        reduced_cost: 100
        max_clear_height: 0.6
        expiry_time: 5.0
        min_points_per_cell: 1
        clear_radius: 0.1             # [m] two cells round each traversable cell (stereo error, occlusion)
        observation_sources: traversable_cloud
        traversable_cloud:
          topic: /traversable_cloud
          data_type: "PointCloud2"
          observation_persistence: 1.0  # [s] every cloud since the last 1 Hz update, not just the latest
          min_obstacle_height: -0.5
          max_obstacle_height: 2.0
          obstacle_max_range: 5.0
        obstacle_sources: obstacle_cloud scan
        obstacle_cloud:
          topic: /obstacle_cloud
          data_type: "PointCloud2"
          observation_persistence: 1.0  # [s] every cloud since the last 1 Hz update, not just the latest
          min_obstacle_height: -0.5
          max_obstacle_height: 2.0
          obstacle_max_range: 5.0
        scan:
          topic: /scan
          data_type: "LaserScan"
          min_obstacle_height: 0.0
          max_obstacle_height: 2.0
          obstacle_max_range: 4.5
      denoise_layer:
        # Nav2's salt-and-pepper filter: isolated LETHAL cells the camera's points missed (a blade
        # the LiDAR hit behind one the camera saw) are dropped before inflation turns each into a
        # 0.7 m disc. Present in both variants, so the pairs differ only in the traversability layer.
        plugin: "nav2_costmap_2d::DenoiseLayer"
        enabled: true
        minimal_group_size: 2         # [cells] groups smaller than this are removed
        group_connectivity_type: 8
      inflation_layer:
        plugin: "nav2_costmap_2d::InflationLayer"
        inflation_radius: 0.70        # [m]
        cost_scaling_factor: 3.0      # [1/m]

planner_server:
  ros__parameters:
    expected_planner_frequency: 1.0
    planner_plugins: ["GridBased"]
    GridBased:
      plugin: "nav2_smac_planner/SmacPlanner2D"
      tolerance: 0.125                # [m]
      cost_travel_multiplier: 2.0     # nav2_smac_planner README's "reasonable tradeoff" (Smac's default 1.0): prefer the middle of the lane
      allow_unknown: true
      max_iterations: 1000000         # the budget that ends a search here: deterministic
      max_planning_time: 2.0          # [s] Smac's default; wall clock, never reached by these plans (ms); <= 0 fails every plan on Smac
      use_final_approach_orientation: false

controller_server:
  ros__parameters:
    controller_frequency: 20.0        # [Hz]
    # failure_tolerance is not set: Nav2's 0.0 (a controller failure ends FollowPath at once) is
    # the only behaviour here. The plugin lists name the sections below (Humble's keys; Jazzy
    # has progress_checker_plugins: [...]); a section not listed is ignored, as by Nav2.
    controller_plugins: ["FollowPath"]
    progress_checker_plugin: "progress_checker"
    goal_checker_plugins: ["general_goal_checker"]
    progress_checker:
      plugin: "nav2_controller::SimpleProgressChecker"
      required_movement_radius: 0.5   # [m]
      movement_time_allowance: 10.0   # [s]
    general_goal_checker:
      plugin: "nav2_controller::SimpleGoalChecker"
      stateful: true
      xy_goal_tolerance: 0.25         # [m]
      yaw_goal_tolerance: 0.25        # [rad]
    FollowPath:
      plugin: "nav2_regulated_pure_pursuit_controller::RegulatedPurePursuitController"
      desired_linear_vel: 0.5         # [m/s]
      lookahead_dist: 0.6             # [m]
      min_lookahead_dist: 0.3
      max_lookahead_dist: 0.9
      lookahead_time: 1.5             # [s]
      rotate_to_heading_angular_vel: 1.8
      use_collision_detection: true
      max_allowed_time_to_collision_up_to_carrot: 1.0
      use_regulated_linear_velocity_scaling: true
      use_cost_regulated_linear_velocity_scaling: false
      regulated_linear_scaling_min_radius: 0.9
      regulated_linear_scaling_min_speed: 0.25
      use_rotate_to_heading: true
      rotate_to_heading_min_angle: 0.785
      max_angular_accel: 3.2
      allow_reversing: false

behavior_server:
  ros__parameters:
    cycle_frequency: 10.0             # [Hz]

# The perception pipeline that feeds the traversability layers (ob::perception::PerceptionPipeline,
# docs/perception.md): RGB + depth synchronised, segmented, the traversable mask ANDed with
# depth, the cloud placed in odom at the image stamp. The paper's node: slop 0.1 s, 2 Hz.
perception:
  ros__parameters:
    global_frame: odom
    robot_base_frame: base_link
    sync_queue_size: 10
    sync_slop: 0.1                # [s] the paper's ApproximateTime slop
    sync_age_penalty: 0.1
    segmentation_rate: 2.0        # [Hz] the paper's node segments at 2 Hz
    segmenter: oracle             # oracle | forest | yolov8-onnx (then model: <file>)
    oracle:
      instance_drop_rate: 0.0
      boundary_px: 0              # [px]
      miss_rate: 0.0
      false_traversable_rate: 0.0
      latency: 0.0                # [s]
      # The truth is region-level: ground seen between grass blades counts as grass, as an
      # annotator draws it (the paper's Fig. 6) and as YOLOv8-seg's stride-4 prototype masks
      # give it. Segmentation metrics use the same truth.
      region_closing_px: 4        # [px]
    cloud:
      min_range: 0.0              # [m]
      max_range: 5.0              # [m] the traversability layer's obstacle_max_range
      voxel_size: 0.05            # [m] the local costmap's resolution
    traversable_topic: /traversable_cloud
    obstacle_topic: /obstacle_cloud
    scan_topic: /scan
    camera_pose: [0.30, 0.0, 0.62, 0.0, 0.25, 0.0]  # camera_link in base_link [m, rad]
    laser_pose: [0.42, 0.0, 0.40, 0.0, 0.0, 0.0]    # laser in base_link [m, rad]
    pose_buffer_length: 10.0      # [s]
