#!/usr/bin/env python3
"""An Ultralytics YOLOv8/YOLO11-seg model (.pt, .onnx, or any format YOLO() loads) as an
orchard-bench external segmenter. Needs `pip install ultralytics` (and NumPy); replies instances
with their scores.

    python3 ultralytics_segmenter.py --weights best.pt [--conf 0.25] [--iou 0.7] [--imgsz 640]
        [--map grass=traversable --map trunk=obstacle ...] [--device cpu] [--max-det 300]

Class mapping: --map NAME=traversable|obstacle|background for each model class name (or id).
Without --map, classes named "traversable" and "obstacle" map to themselves (the paper's
dataset: 0 obstacle, 1 traversable) and every other class is dropped (background).
The model is loaded at the handshake; an error there or while predicting is sent to the harness
as ERROR with its text (the run fails naming it).
"""

import argparse
import os
import sys

import numpy as np

import ob_segmenter as obs


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--weights", required=True, help="model file (.pt, .onnx, ...)")
    ap.add_argument("--conf", type=float, default=0.25, help="confidence threshold, 0..1")
    ap.add_argument("--iou", type=float, default=0.7, help="NMS IoU threshold, 0..1")
    ap.add_argument("--imgsz", type=int, default=640, help="inference size [px], > 0")
    ap.add_argument("--max-det", type=int, default=300, help="most instances per frame, > 0")
    ap.add_argument("--device", default="cpu", help="cpu, 0, cuda:0, mps ... (as Ultralytics takes it)")
    ap.add_argument("--map", action="append", default=[], metavar="NAME=CLASS",
                    help="model class NAME (or id) -> traversable | obstacle | background; repeatable")
    args = ap.parse_args(argv)
    if not os.path.isfile(args.weights):
        ap.error("--weights: expected a model file, got '%s' (no such file)" % args.weights)
    if not 0.0 <= args.conf <= 1.0:
        ap.error("--conf: expected 0..1, got %g" % args.conf)
    if not 0.0 <= args.iou <= 1.0:
        ap.error("--iou: expected 0..1, got %g" % args.iou)
    if args.imgsz <= 0:
        ap.error("--imgsz: expected > 0, got %d" % args.imgsz)
    if args.max_det <= 0:
        ap.error("--max-det: expected > 0, got %d" % args.max_det)
    mapping = {}
    for m in args.map:
        name, sep, cls = m.partition("=")
        if not sep or not name or cls not in obs.SEG_CLASSES:
            ap.error("--map: expected NAME=traversable|obstacle|background, got '%s'" % m)
        mapping[name] = cls
    args.mapping = mapping
    return args


def _to_numpy(x):
    """torch tensors (on any device) and arrays alike."""
    if hasattr(x, "cpu"):
        x = x.cpu()
    if hasattr(x, "numpy"):
        x = x.numpy()
    return np.asarray(x)


def _resize_nearest(mask, height, width):
    h, w = mask.shape
    if (h, w) == (height, width):
        return mask
    ys = (np.arange(height) * h // height).clip(0, h - 1)
    xs = (np.arange(width) * w // width).clip(0, w - 1)
    return mask[ys][:, xs]


class UltralyticsSegmenter:
    def __init__(self, args):
        self.args = args
        self.model = None
        self.seg_class_of = {}  # model class id -> obs class

    def on_hello(self, hello):
        try:
            from ultralytics import YOLO
        except ImportError as exc:
            raise RuntimeError("ultralytics is not installed (pip install ultralytics): %s" % exc) from exc
        self.model = YOLO(self.args.weights, task="segment")
        names = self.model.names  # {id: name}
        if isinstance(names, (list, tuple)):
            names = dict(enumerate(names))
        known = {str(n) for n in names.values()} | {str(i) for i in names}
        for key in self.args.mapping:
            if key not in known:
                raise ValueError("--map %s: the model has no such class (its classes: %s)"
                                 % (key, ", ".join("%s=%s" % (i, n) for i, n in sorted(names.items()))))
        for i, n in names.items():
            cls = self.args.mapping.get(str(n), self.args.mapping.get(str(i)))
            if cls is None and not self.args.mapping and n in ("traversable", "obstacle"):
                cls = n
            if cls is not None and cls != "background":
                self.seg_class_of[int(i)] = obs.SEG_CLASSES[cls]
        self.names = names
        sys.stderr.write("ultralytics_segmenter: %s, classes %s -> %s\n"
                         % (self.args.weights, names, self.seg_class_of))

    def classes_for_ready(self):
        """The model's class names and what each maps to, for READY."""
        inv = {v: k for k, v in obs.SEG_CLASSES.items()}
        return {str(n): inv.get(self.seg_class_of.get(int(i)), "background") for i, n in self.names.items()}

    def segment(self, frame):
        # Ultralytics reads numpy images as BGR (OpenCV's order); the protocol sends RGB.
        bgr = np.ascontiguousarray(frame.rgb[..., ::-1])
        results = self.model.predict(bgr, conf=self.args.conf, iou=self.args.iou, imgsz=self.args.imgsz,
                                     max_det=self.args.max_det, device=self.args.device,
                                     retina_masks=True, verbose=False)
        r = results[0]
        if r.masks is None or r.boxes is None:
            return []
        masks = _to_numpy(r.masks.data)
        cls = _to_numpy(r.boxes.cls).astype(int)
        conf = _to_numpy(r.boxes.conf).astype(np.float32)
        out = []
        for k in range(len(cls)):
            seg_class = self.seg_class_of.get(int(cls[k]))
            if seg_class is None:
                continue
            m = _resize_nearest(masks[k] > 0.5, frame.height, frame.width)
            out.append(obs.Instance(seg_class, float(np.clip(conf[k], 0.0, 1.0)), m, class_id=int(cls[k])))
        return out


def main(argv=None):
    args = parse_args(argv)
    seg = UltralyticsSegmenter(args)
    return obs.serve(seg.segment, name="ultralytics " + os.path.basename(args.weights), reply="instances",
                     classes=seg.classes_for_ready, on_hello=seg.on_hello)


if __name__ == "__main__":
    sys.exit(main())
