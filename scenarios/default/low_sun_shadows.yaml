# Low sun with long shadows — segmenter stress: the sun 14° above the horizon behind the trees
# throws long shadows over the grass, and the segmenter is the learned `forest` back-end (colour,
# excess-green, texture), trained on other simulated frames (assets/models/forest_orchard.yml),
# not the oracle. Shadowed grass is darker and less green: the layer clears less of it.
name: low_sun_shadows
description: Grass in long tree shadows, segmented by the trained forest classifier.
include: _base.yaml

world:
  ground:
    size: [34, 16]
  rows:
    count: 2
    origin: [5, 4]
    row_spacing: 7.0
    trees_per_row: 6
    jitter: 0.05
  patches:
    - kind: grass
      rectangle: {min: [11, 5], max: [17, 10]}
      height: 0.5
      height_std: 0.08
      density: 150
  robot:
    start: [2, 7.5, 0]

sensors:
  camera:
    sun: {azimuth: 1.3, elevation: 0.25, intensity: 1.2}

pipeline:
  segmenter: forest
  model: ../../assets/models/forest_orchard.yml

goals:
  - {x: 29, y: 7.5, yaw: 0}
