# Full suite: scenarios/default/rock_in_grass.yaml with 30 seeds (for statistics; minutes, not seconds).
include: ../default/rock_in_grass.yaml
seeds: 30
