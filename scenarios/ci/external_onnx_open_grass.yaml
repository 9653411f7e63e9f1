# CI: the paper's main case with a YOLOv8-seg ONNX export run by ONNX Runtime in its own process:
# tools/segmenters/onnx_yolo_seg (Node.js + onnxruntime-node, installed by scripts/setup from its
# lock file) behind the external protocol (docs/segmenter-protocol.md). The model is the test
# fixture tests/fixtures/perception/yolov8_seg_fixture.onnx (scripts/make_onnx_fixture.py): a
# hand-designed network with YOLOv8-seg's exact input/output layout, NOT a trained model, so
# nothing this scenario measures is a segmentation result. Its detections sit at fixed places of
# the 160x160 input: two obstacle boxes (scores 0.7, 0.5), a traversable box whose score is
# -0.6 + 3 x the input's mean green (0.10..0.28 on these rendered frames) with a mask of the green
# pixels in it, and a traversable box at 0.2. --conf 0.1 lets the traversable ones through, so the
# closed loop carries traversable masks from ONNX Runtime to the layer's clearing (at Ultralytics'
# 0.25 they rarely pass and layer_on drives as layer_off). They cover a strip of the view only:
# the layer clears part of the grass and the robot stops in front of the rest (aborted,
# collision_ahead); that outcome is the fixture's design, and is not gated. CI gates that every
# run runs (errors 0) and that its traversable masks reach the scoring (seg_recall > 0,
# scenarios/thresholds/ci.yaml). The client and the net are the "model": their SHA-256 is in the
# suite identity.
include: ../default/open_grass_crossing.yaml
name: ci_external_onnx_open_grass
description: "Tall grass across the line to the goal, segmented by the YOLOv8-seg test fixture net (NOT a trained model: its detections are designed) through ONNX Runtime (onnx_yolo_seg)."
seeds: 1
pipeline:
  segmenter: external
  external:
    command: [node, ../../tools/segmenters/onnx_yolo_seg/onnx_yolo_seg.mjs,
              --model, ../../tests/fixtures/perception/yolov8_seg_fixture.onnx, --threads, "1", --conf, "0.1"]
    model_files: [../../tools/segmenters/onnx_yolo_seg/onnx_yolo_seg.mjs,
                  ../../tools/segmenters/onnx_yolo_seg/package-lock.json,
                  ../../tests/fixtures/perception/yolov8_seg_fixture.onnx]
    send_depth: false           # YOLO looks at RGB only
    latency: 0.0329             # [s] the paper's YOLOv8n-seg inference (Table I)
    timeout: 10.0               # [s] per frame: generous, CI boxes are shared
    startup_timeout: 60.0       # [s] node + ONNX Runtime load and one warm-up forward
