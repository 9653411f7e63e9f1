# CI: the paper's main case with the user's own segmenter as its own process: the NumPy
# reference client (tools/segmenters/numpy_segmenter.py; Debian's python3-numpy, which
# scripts/setup installs) behind the external protocol (docs/segmenter-protocol.md), with the
# paper's 32.9 ms inference as the simulated latency. The client's files are the "model": their
# SHA-256 is in the suite identity and the report.
include: ../default/open_grass_crossing.yaml
name: ci_external_open_grass
seeds: 2
pipeline:
  segmenter: external
  external:
    # Debian's interpreter by path: another python3 first on PATH (pyenv, a venv) may lack NumPy.
    command: [/usr/bin/python3, ../../tools/segmenters/numpy_segmenter.py]
    model_files: [../../tools/segmenters/numpy_segmenter.py, ../../tools/segmenters/ob_segmenter.py]
    send_depth: true
    latency: 0.0329             # [s] the paper's YOLOv8n-seg inference (Table I)
    timeout: 10.0               # [s] per frame: generous, CI boxes are shared
    min_instance_area: 20       # [px] its class image's specks are not instances (as the forest's)
