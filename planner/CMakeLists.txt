# ob_planner: global planners (grid A*, OMPL), Regulated Pure Pursuit and the navigator, on a
# pipeline/costmap Costmap2D.
