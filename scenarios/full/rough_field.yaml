# Full suite: scenarios/default/rough_field.yaml with 30 seeds (for statistics; minutes, not seconds).
include: ../default/rough_field.yaml
seeds: 30
