# Bounds the CI suite (scenarios/ci/, comes with the scenario engine) must meet:
#   orchard-bench suite ci --out results/ci --check scenarios/ci/thresholds.yaml
#   orchard-bench check results/ci scenarios/ci/thresholds.yaml
# Format: docs/report.md, "Thresholds". Each rule applies to every (scenario, variant) its
# selectors match (scenario / variant globs, layer, clearing_policy); a rule that matches nothing
# fails, so a renamed scenario cannot silently drop a check.
checks:
  # Every run ran: no crash, no setup error.
  - metric: errors
    max: 0

  # With the layer on, goals are reached (issue #7: aborted-goal rate with the layer <= 10%).
  - metric: aborted_rate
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

  # The closed loop runs at >= 30x real time on one core (issue #6). Machine-dependent: the CI
  # box is 2 cores shared with the compile; RTF is summed sim time over summed wall time.
  - metric: rtf
    min: 30
