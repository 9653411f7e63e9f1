# Full suite: scenarios/default/sensor_drops_latency.yaml with 30 seeds (for statistics; minutes, not seconds).
include: ../default/sensor_drops_latency.yaml
seeds: 30
