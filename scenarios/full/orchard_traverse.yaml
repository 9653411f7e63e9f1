# Full suite: scenarios/default/orchard_traverse.yaml with 30 seeds (for statistics; minutes, not seconds).
include: ../default/orchard_traverse.yaml
seeds: 30
