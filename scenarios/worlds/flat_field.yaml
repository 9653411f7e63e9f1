# A bare field with one grass strip and a line of rocks: the smallest world that exercises every
# sensor. Defaults everywhere else (docs/sim.md lists them).
world:
  ground:
    size: [20, 12]
  patches:
    - kind: grass
      rectangle: {min: [6, 2], max: [10, 10]}
      height: 0.5
      height_std: 0.05
      density: 150
  obstacles:
    - kind: rock
      region: {min: [12, 2], max: [18, 10]}
      count: 6
      size: [0.4, 0.4, 0.25]
      size_jitter: 0.2
  robot:
    start: [2, 6, 0]
