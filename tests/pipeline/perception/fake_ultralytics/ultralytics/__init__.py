"""A stand-in for the `ultralytics` package, for tests/pipeline/perception/external_segmenter_test.cpp
only: YOLO(weights, task) with `names` and predict() returning Results-like objects with known
masks, so that ultralytics_segmenter.py's argument handling, class mapping, BGR order and
protocol code run without Ultralytics. It is not Ultralytics and says nothing about a real model.

predict() logs its keyword arguments to stderr as one line ("fake-ultralytics predict: ...").
Masks (at the image's size, as retina_masks=True gives them):
  class 1 ("grass")  score 0.9  where the BGR image's blue channel (index 0) > 128
  class 0 ("trunk")  score 0.6  where the BGR image's red channel (index 2) > 128
  class 2 ("sky")    score 0.8  the top row (mapped to nothing unless --map says so)
"""

import sys

import numpy as np


class _Masks:
    def __init__(self, data):
        self.data = data


class _Boxes:
    def __init__(self, cls, conf):
        self.cls = cls
        self.conf = conf


class _Result:
    def __init__(self, masks, boxes):
        self.masks = masks
        self.boxes = boxes


class YOLO:
    def __init__(self, weights, task=None):
        if task != "segment":
            raise ValueError("fake-ultralytics: expected task='segment', got %r" % task)
        with open(weights, "rb") as f:
            f.read(1)
        self.names = {0: "trunk", 1: "grass", 2: "sky"}
        sys.stderr.write("fake-ultralytics: loaded %s\n" % weights)

    def predict(self, source, **kw):
        sys.stderr.write("fake-ultralytics predict: %s\n" % " ".join("%s=%s" % (k, kw[k]) for k in sorted(kw)))
        img = np.asarray(source)
        h, w = img.shape[:2]
        grass = (img[..., 0] > 128).astype(np.float32)
        trunk = (img[..., 2] > 128).astype(np.float32)
        sky = np.zeros((h, w), np.float32)
        sky[0, :] = 1
        masks = np.stack([grass, trunk, sky])
        return [_Result(_Masks(masks), _Boxes(np.array([1.0, 0.0, 2.0]), np.array([0.9, 0.6, 0.8])))]
