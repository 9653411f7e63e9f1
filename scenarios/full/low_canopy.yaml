# Full suite: scenarios/default/low_canopy.yaml with 30 seeds (for statistics; minutes, not seconds).
include: ../default/low_canopy.yaml
seeds: 30
