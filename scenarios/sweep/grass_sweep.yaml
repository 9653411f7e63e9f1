# Segmenter sweep on the paper's main case (scenarios/default/open_grass_crossing.yaml): how good
# must the segmentation be before the layer stops paying off? The oracle degrades the true labels
# in controlled, seeded ways (docs/perception.md, "oracle"); every arm of a seed sees the identical
# world and sensor noise, so each is paired with `layer_off`, the baseline.
#  - recall: `miss_rate` drops traversable pixels in 16 px tiles (0 / 0.2 / 0.4 / 0.6 / 0.8);
#  - precision: the open crossing has no obstacle in view for `false_traversable_rate` to turn
#    traversable, so precision falls here by masks that bleed past the grass (`boundary_px`
#    growth 0 / 2 / 4 / 8 / 16 px, YOLOv8-seg's soft edges) — onto ground, which costs nothing.
# The report draws the arms against the recall and precision each one measured.
name: grass_sweep
description: The open crossing with the oracle's recall and precision each swept over five levels.
include: ../default/open_grass_crossing.yaml
seeds: 10

variants:
  - {name: layer_off, layer: off}
  - {name: layer_on, layer: on}                                       # recall 1, precision 1
  - {name: miss_0.2, layer: on, set: {pipeline: {oracle: {miss_rate: 0.2}}}}
  - {name: miss_0.4, layer: on, set: {pipeline: {oracle: {miss_rate: 0.4}}}}
  - {name: miss_0.6, layer: on, set: {pipeline: {oracle: {miss_rate: 0.6}}}}
  - {name: miss_0.8, layer: on, set: {pipeline: {oracle: {miss_rate: 0.8}}}}
  - {name: grow_2px, layer: on, set: {pipeline: {oracle: {boundary_px: 2}}}}
  - {name: grow_4px, layer: on, set: {pipeline: {oracle: {boundary_px: 4}}}}
  - {name: grow_8px, layer: on, set: {pipeline: {oracle: {boundary_px: 8}}}}
  - {name: grow_16px, layer: on, set: {pipeline: {oracle: {boundary_px: 16}}}}
