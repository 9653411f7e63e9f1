# Full suite: scenarios/default/bush_beside_grass.yaml with 30 seeds (for statistics; minutes, not seconds).
include: ../default/bush_beside_grass.yaml
seeds: 30
