# Full suite: scenarios/default/tall_weeds.yaml with 30 seeds (for statistics; minutes, not seconds).
include: ../default/tall_weeds.yaml
seeds: 30
