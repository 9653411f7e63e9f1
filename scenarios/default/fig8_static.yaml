# The paper's Fig. 8 experiment: the robot stands still in front of the open grass crossing while
# the sensors fill the costmaps, then the global planner runs once. Without the layer the LiDAR's
# returns from the grass make the patch a wall and the plan goes around it; with the layer the
# camera's traversable points clear the cells it sees and the plan goes through. The report shows
# both costmaps and plans side by side; nothing drives, so nothing can collide.
name: fig8_static
description: Standing 1.5 m before the grass for 3 s, then one plan on the global costmap.
include: open_grass_crossing.yaml
mode: static

world:
  robot:
    start: [6.5, 8, 0]          # [m, m, rad] 1.5 m before the patch, facing it

static:
  duration: 3.0                 # [s] of sensor data before the plan (30 camera frames at 10 Hz)
