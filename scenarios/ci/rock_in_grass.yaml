# CI: the hidden rock, without the layer and with the safe policy only (the paper's `clear` hits
# the rock by design: that arm lives in the default suite, not in a gate).
include: ../default/rock_in_grass.yaml
name: ci_rock_in_grass
seeds: 2
variants:
  - {name: layer_off, layer: off}
  - {name: respect, layer: on, clearing_policy: respect_obstacles}
