# Full suite: scenarios/default/lidar3d_tall_grass.yaml with 30 seeds (for statistics; minutes, not seconds).
include: ../default/lidar3d_tall_grass.yaml
seeds: 30
