# Sensor drops and latency: the open grass crossing with a camera that drops a fifth of its
# frames and delivers them 0.2 s late, a LiDAR that drops 5 % of its scans, and a segmenter that
# takes 0.3 s per frame. The sync must still pair RGB with depth, and clouds must be placed where
# the camera was at the image stamp, not where the robot is when the result arrives.
name: sensor_drops_latency
description: The open grass crossing with frame drops, delivery latency and segmenter latency.
include: open_grass_crossing.yaml

sensors:
  camera:
    drop_probability: 0.2
    latency: 0.2                  # [s] capture to delivery
    jitter: 0.005                 # [s]
  lidar:
    drop_probability: 0.05
    latency: 0.02

pipeline:
  oracle:
    latency: 0.3                  # [s] segmentation time (the paper's YOLOv8n took 33 ms on an i7)
