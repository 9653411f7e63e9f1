# Full suite: scenarios/default/open_grass_crossing.yaml with 30 seeds (for statistics; minutes, not seconds).
include: ../default/open_grass_crossing.yaml
seeds: 30
