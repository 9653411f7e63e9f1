# The Nav2 parameters of a Husky with a Velodyne VLP-16 on top (0.75 m above base_link, over
# the centre of the robot: the simulator's Lidar3dConfig mount) and the OAK-D as before, for
# the scenarios with `sensors.lidar3d.enabled: true`. Everything not about the LiDAR is
# orchard_nav2_params.yaml's (same controller, planner, perception, layer order).
#
# The VLP-16 is the robot's only LiDAR: the LMS111 is not fitted (a scenario using this file
# sets `sensors.lidar.enabled: false`; with it enabled, validation stops: nothing here consumes
# /scan). Keeping both would put the planar scanner's wall of grass returns into the same voxel
# layer and hide what the 3-D sensor does in grass.
#
# The voxel layers of both costmaps take the cloud (/velodyne_points, PointCloud2, odom frame
# after the pipeline placed it at its stamp) with marking and clearing. min_obstacle_height 0.2 m
# keeps the ground returns out (the flat ground and range noise 0.03 m put them at |z| < 0.1 m);
# max_obstacle_height 1.5 m is the top of the voxel column (16 × 0.1 m) and well above the
# robot. Marking to 4.5 m and raytracing to 5.0 m as the LMS111 sources did: the VLP-16 sees
# 100 m, but marks far out in grass would only fill the window with stale walls.
#
# Robot: Clearpath Husky A200 (0.99 m x 0.67 m), VLP-16 at 0.75 m, OAK-D at 0.62 m pitched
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
        z_resolution: 0.1             # [m] 16 voxels -> 1.6 m column: the VLP-16 sees above the robot
        z_voxels: 16
        max_obstacle_height: 1.5      # [m]
        mark_threshold: 0
        unknown_threshold: 15
        observation_sources: velodyne
        velodyne:
          topic: /velodyne_points
          data_type: "PointCloud2"
          marking: true
          clearing: true
          min_obstacle_height: 0.2    # [m], odom frame: above the ground returns
          max_obstacle_height: 1.5    # [m] the voxel column's top
          obstacle_max_range: 4.5     # [m] 3-D distance from the sensor
          obstacle_min_range: 0.0
          raytrace_max_range: 5.0     # [m]
          raytrace_min_range: 0.0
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
        obstacle_sources: obstacle_cloud velodyne
        obstacle_cloud:
          topic: /obstacle_cloud      # the segmenter's obstacle-class points, odom frame
          data_type: "PointCloud2"
          min_obstacle_height: -0.5
          max_obstacle_height: 2.0
          obstacle_max_range: 5.0
        velodyne:
          topic: /velodyne_points     # LiDAR evidence: returns above max_clear_height (0.6 m)
          data_type: "PointCloud2"
          min_obstacle_height: 0.6    # [m] = max_clear_height, as the LaserScan evidence counts
          max_obstacle_height: 1.5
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
      plugins: ["static_layer", "voxel_layer", "traversability_layer", "denoise_layer", "inflation_layer"]
      static_layer:
        plugin: "nav2_costmap_2d::StaticLayer"
        map_subscribe_transient_local: true   # no effect here; the runner hands the map over
      voxel_layer:
        # A voxel layer here too (orchard_nav2_params.yaml has an ObstacleLayer): a 2-D raytrace
        # to a high return would clear the low obstacle under it.
        plugin: "nav2_costmap_2d::VoxelLayer"
        enabled: true
        origin_z: 0.0
        z_resolution: 0.1             # [m] 16 voxels -> 1.6 m column
        z_voxels: 16
        max_obstacle_height: 1.5      # [m]
        mark_threshold: 0
        unknown_threshold: 15
        observation_sources: velodyne
        velodyne:
          topic: /velodyne_points
          data_type: "PointCloud2"
          marking: true
          clearing: true
          min_obstacle_height: 0.2    # [m] above the ground returns
          max_obstacle_height: 1.5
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
        obstacle_sources: obstacle_cloud velodyne
        obstacle_cloud:
          topic: /obstacle_cloud      # the segmenter's obstacle-class points, odom frame
          data_type: "PointCloud2"
          observation_persistence: 1.0  # [s] every cloud since the last 1 Hz update, not just the latest
          min_obstacle_height: -0.5
          max_obstacle_height: 2.0
          obstacle_max_range: 5.0
        velodyne:
          topic: /velodyne_points     # LiDAR evidence: returns above max_clear_height (0.6 m)
          data_type: "PointCloud2"
          min_obstacle_height: 0.6    # [m] = max_clear_height, as the LaserScan evidence counts
          max_obstacle_height: 1.5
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
    scan_topic: ""                # no LMS111 on this robot
    lidar3d_topic: /velodyne_points
    camera_pose: [0.30, 0.0, 0.62, 0.0, 0.25, 0.0]  # camera_link in base_link [m, rad]
    lidar3d_pose: [0.0, 0.0, 0.75, 0.0, 0.0, 0.0]   # VLP-16 in base_link [m, rad]
    pose_buffer_length: 10.0      # [s]
