# Full suite: scenarios/default/drift_grass_crossing.yaml with 30 seeds (for statistics; minutes, not seconds).
include: ../default/drift_grass_crossing.yaml
seeds: 30
