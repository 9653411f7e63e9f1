# Full suite: scenarios/default/fig8_static.yaml with 30 seeds (the paper's Fig. 8, static).
include: ../default/fig8_static.yaml
seeds: 30
