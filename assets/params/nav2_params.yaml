# Costmap parameters for the orchard benchmark, in Nav2 Humble's format and with its parameter
# names (the layout of nav2_bringup/params/nav2_params.yaml), so that sections can be pasted to and
# from a real robot.
# Read by ob::costmap::CostmapStack::fromParams(params, "local_costmap" | "global_costmap").
# Parameters not set here take Nav2's defaults (docs/costmap.md lists them).
#
# The robot is a Clearpath Husky A200 (0.99 m x 0.67 m) with a SICK LMS111 (270 deg, 0.5 deg,
# 541 beams) and a forward-looking OAK-D whose segmented depth gives the traversable and the
# obstacle cloud (the paper's pipeline).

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
      plugins: ["voxel_layer", "traversability_layer", "inflation_layer"]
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
        min_points_per_cell: 1        # the paper clears on a single point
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
      rolling_window: false           # the static layer sizes it to the map
      resolution: 0.05                # [m/cell]
      track_unknown_space: true
      footprint: "[[0.495, 0.335], [0.495, -0.335], [-0.495, -0.335], [-0.495, 0.335]]"
      footprint_padding: 0.01
      plugins: ["static_layer", "obstacle_layer", "inflation_layer"]
      static_layer:
        plugin: "nav2_costmap_2d::StaticLayer"
        map_subscribe_transient_local: true   # no effect here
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
          obstacle_max_range: 4.5
          raytrace_max_range: 5.0
      inflation_layer:
        plugin: "nav2_costmap_2d::InflationLayer"
        inflation_radius: 0.70
        cost_scaling_factor: 3.0

# The perception pipeline that feeds the layers above (ob::perception::PerceptionPipeline,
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
