# Segmenter sweep on the hidden rock (scenarios/default/rock_in_grass.yaml) with the paper's
# policy (`clear`): the rock stands lower than the grass, so what the camera calls it decides
# whether its cells are cleared. Every arm of a seed sees the identical world and sensor noise and
# is paired with `layer_off`, the baseline.
#  - recall: `miss_rate` drops traversable pixels in 16 px tiles (0 / 0.2 / 0.4 / 0.6 / 0.8);
#  - precision: `false_traversable_rate` turns the obstacle pixels of 16 px tiles (the rock's,
#    where it shows between the blades) traversable (0 / 0.1 / 0.2 / 0.4 / 0.8) — the error that
#    makes false clears and collisions.
name: rock_sweep
description: The hidden rock under `clear` with the oracle's recall and precision each swept over five levels.
include: ../default/rock_in_grass.yaml
seeds: 10

variants:
  - {name: layer_off, layer: off}
  - {name: layer_on, layer: on, clearing_policy: clear}               # recall 1, precision 1
  - {name: miss_0.2, layer: on, clearing_policy: clear, set: {pipeline: {oracle: {miss_rate: 0.2}}}}
  - {name: miss_0.4, layer: on, clearing_policy: clear, set: {pipeline: {oracle: {miss_rate: 0.4}}}}
  - {name: miss_0.6, layer: on, clearing_policy: clear, set: {pipeline: {oracle: {miss_rate: 0.6}}}}
  - {name: miss_0.8, layer: on, clearing_policy: clear, set: {pipeline: {oracle: {miss_rate: 0.8}}}}
  - {name: false_0.1, layer: on, clearing_policy: clear, set: {pipeline: {oracle: {false_traversable_rate: 0.1}}}}
  - {name: false_0.2, layer: on, clearing_policy: clear, set: {pipeline: {oracle: {false_traversable_rate: 0.2}}}}
  - {name: false_0.4, layer: on, clearing_policy: clear, set: {pipeline: {oracle: {false_traversable_rate: 0.4}}}}
  - {name: false_0.8, layer: on, clearing_policy: clear, set: {pipeline: {oracle: {false_traversable_rate: 0.8}}}}
