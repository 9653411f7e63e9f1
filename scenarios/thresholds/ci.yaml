# Bounds the CI suite (scenarios/ci/) must meet; .ci/run runs it after the tests. Thresholds live
# outside the suite folders: every *.yaml in a suite folder is a scenario.
#   orchard-bench suite ci --out results/ci --jobs 2 --check scenarios/thresholds/ci.yaml
#   orchard-bench check results/ci scenarios/thresholds/ci.yaml
# Format: docs/report.md, "Thresholds". Each rule applies to every (scenario, variant) its
# selectors match (scenario / variant globs, layer, clearing_policy); a rule that matches nothing
# fails, so a renamed scenario cannot silently drop a check.
checks:
  # Every run ran: no crash, no setup error.
  - metric: errors
    max: 0

  # With the layer on, goals are reached (issue #7: aborted-goal rate with the layer <= 10%).
  # (The hidden rock is not in this rule: there even respect_obstacles may stop in front of the
  # rock and abort — safe, and measured, but not a gate.)
  - metric: aborted_rate
    scenario: ci_open_grass
    layer: on
    max: 0.10

  # respect_obstacles keeps a rock hidden in grass an obstacle: never touched.
  - metric: hidden_rock_contacts
    clearing_policy: respect_obstacles
    max: 0

  # Without the layer nothing is cleared, so the robot never touches a SOLID object.
  - metric: collisions
    layer: off
    max: 0
  - metric: false_clears
    layer: off
    max: 0

  # No wall-clock bound here: CI never gates on timing (a shared 2-core box is noisy). `rtf` is a
  # metric like any other for a machine of your own, e.g. `- {metric: rtf, min: 30}`; the
  # project's measured figures are in results/BENCHMARKS.md.

  # The user's own segmenter as a process (the NumPy reference client): with the layer on it
  # crosses the grass as the oracle does.
  - metric: aborted_rate
    scenario: ci_external_open_grass
    layer: on
    max: 0.10

  # A YOLOv8-seg ONNX export through ONNX Runtime as its own process (tools/segmenters/onnx_yolo_seg)
  # with the test fixture net, which is NOT a trained model: its traversable masks must reach the
  # pixel scoring (measured 0.013 of the grass pixels, seed 0). Its goals are not gated: the
  # fixture clears a strip of the grass by design and the robot stops in front of the rest.
  - metric: seg_recall
    scenario: ci_external_onnx_open_grass
    layer: on
    min: 0.005
