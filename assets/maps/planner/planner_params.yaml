# A global costmap and a planner_server for `orchard-bench plan` / `plan-bench` on two_rows.yaml
# (tests/planner). Planner sections by Nav2 plugin id (GridBased, NavFn) or by planner name.
global_costmap:
  global_costmap:
    ros__parameters:
      global_frame: map
      robot_base_frame: base_link
      resolution: 0.05              # [m/cell]
      track_unknown_space: true
      robot_radius: 0.3             # [m]
      plugins: ["static_layer", "inflation_layer"]
      static_layer:
        plugin: "nav2_costmap_2d::StaticLayer"
      inflation_layer:
        plugin: "nav2_costmap_2d::InflationLayer"
        inflation_radius: 0.7       # [m]
        cost_scaling_factor: 3.0

planner_server:
  ros__parameters:
    expected_planner_frequency: 20.0
    planner_plugins: ["GridBased"]
    GridBased:
      plugin: "nav2_smac_planner/SmacPlanner2D"
      tolerance: 0.125
      cost_travel_multiplier: 2.0
      allow_unknown: true
      max_iterations: 1000000
      max_planning_time: 2.0
      smoother:
        max_iterations: 1000
        w_smooth: 0.3
        w_data: 0.2
        tolerance: 1.0e-10
    NavFn:
      plugin: "nav2_navfn_planner/NavfnPlanner"
      tolerance: 0.5
      use_astar: false
      allow_unknown: true
    rrtstar:
      max_iterations: 1500
      cost_travel_multiplier: 2.0
    lazyprmstar:
      max_iterations: 1000
      cost_travel_multiplier: 2.0
