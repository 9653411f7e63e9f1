# Full suite: scenarios/default/rtk_row_outages.yaml with 30 seeds (for statistics; minutes, not seconds).
include: ../default/rtk_row_outages.yaml
seeds: 30
