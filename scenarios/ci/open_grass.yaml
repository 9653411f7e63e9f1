# CI: the paper's main case, two seeds. With the layer the robot crosses the grass; without it,
# it detours. The thresholds (thresholds.yaml) gate aborted goals with the layer, collisions and
# false clears without it.
include: ../default/open_grass_crossing.yaml
name: ci_open_grass
seeds: 2
