# Shared settings of the default suite (a leading underscore: included, never run on its own).
# Each scenario of the folder includes this file and overrides what differs (maps merge key by
# key, lists and scalars are replaced).
mode: closed_loop
seeds: 10                         # seeds 0..9 (enough pairs for the exact tests to conclude); `suite --seeds K` overrides
costmap: ../params/orchard_nav2_params.yaml   # Nav2 params: both costmaps, planner, controller, perception

sensors:
  camera:
    rate: 10                      # [Hz] RGB-D, OAK-D at 640x400
  lidar:
    rate: 25                      # [Hz] SICK LMS111, 0.5 deg

limits:
  goal_timeout: 150               # [s] sim time per goal before the navigator aborts

# Paired arms: identical world and sensor noise, the TraversabilityLayer off and on.
variants:
  - {name: layer_off, layer: off}
  - {name: layer_on, layer: on}
