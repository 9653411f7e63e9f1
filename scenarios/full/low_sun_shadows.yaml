# Full suite: scenarios/default/low_sun_shadows.yaml with 30 seeds (for statistics; minutes, not seconds).
include: ../default/low_sun_shadows.yaml
seeds: 30
