# Full suite: scenarios/default/row_end_turn.yaml with 30 seeds (for statistics; minutes, not seconds).
include: ../default/row_end_turn.yaml
seeds: 30
