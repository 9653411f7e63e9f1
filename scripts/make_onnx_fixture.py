#!/usr/bin/python3
"""Writes the YOLOv8-seg ONNX test fixture of the `yolov8-onnx` segmenter.

No YOLOv8 weights can be downloaded here, so the decoder is tested on a tiny network with exactly
the output layout of an Ultralytics YOLOv8-seg export, whose detections are designed in advance:

  input   images  [1, 3, 160, 160]  float32 RGB / 255, letterboxed
  output0         [1, 4 + 2 + 32, 525]  rows cx, cy, w, h [input px], 2 class scores, 32 mask
                                         coefficients; 525 = 20^2 + 10^2 + 5^2 (strides 8, 16, 32)
  output1         [1, 32, 40, 40]   mask prototypes (stride 4)

output0 is a linear function of the image's mean R, G, B (GlobalAveragePool -> Gemm -> Reshape):
most anchors score 0; a few carry designed boxes whose class scores are constants or depend on the
mean colour (so the test also checks preprocessing: RGB order, / 255, letterbox padding 114).
output1 is a 1x1 convolution of the 4x4-average-pooled image: prototype 0 is an excess-green map
(2G - R - B - 0.25, positive on green), prototype 1 is constant +1, prototype 2 constant -1.

The same script renders the test images the C++ test renders, runs the network on them with an
independent letterbox + decode (numpy / torch, following Ultralytics' LetterBox,
non_max_suppression, scale_boxes and process_mask) and writes the expected detections, with their
masks at input resolution, to yolov8_seg_fixture.json next to the model. Metadata as Ultralytics writes it (names, imgsz,
stride, task) is stored in the model's metadata_props.

A second file, opencv46_yolov8_head.onnx, reproduces the part of the real YOLOv8 head that
OpenCV 4.5/4.6's ONNX importer rejects (the anchor-point Add of the DFL box decoding, broadcast
over a non-constant input: "blob_0.size == blob_1.size in function 'parseBias'", as in
ultralytics issues #1277, #1836, #7840); the C++ test checks that loading it gives the one-line
"need OpenCV >= 4.7.0" error on this Debian's OpenCV 4.6. A third, dynamic_input.onnx, has a
dynamic input shape, which the segmenter refuses with a clear message.

Usage, with Debian 12's own Python and packages (apt-get install python3-torch python3-onnx; they are
needed only to regenerate the committed fixture, not to build or test):
  scripts/make_onnx_fixture.py [--out tests/fixtures/perception]
"""

import argparse
import json
import os

import numpy as np
import onnx
import torch
from torch import nn

IMGSZ = 160
NC = 2  # 0 obstacle, 1 traversable (the paper's class ids)
NM = 32
STRIDES = (8, 16, 32)
N_ANCHORS = sum((IMGSZ // s) ** 2 for s in STRIDES)
PROTO = IMGSZ // 4
ROWS = 4 + NC + NM

# Designed detections: anchor, box (cx, cy, w, h) [input px], class, score = a + b . mean(RGB),
# mask coefficients {prototype: weight}.
DETECTIONS = [
    # A: traversable, score 3 G - 0.6 (high on green images), mask = green part of the box.
    dict(name="A", anchor=10, box=(60, 70, 40, 30), cls=1, score=(-0.6, (0, 3, 0)), coeffs={0: 1.0, 2: 0.2},
         other=0.1),
    # A': a near-duplicate of A (IoU 0.85), 0.9 of its score: NMS removes it.
    dict(name="A_dup", anchor=11, box=(62, 71, 40, 30), cls=1, score=(-0.54, (0, 2.7, 0)), coeffs={0: 1.0, 2: 0.2},
         other=0.0),
    # B: obstacle, constant 0.7, mask = whole box.
    dict(name="B", anchor=450, box=(120, 100, 30, 40), cls=0, score=(0.7, (0, 0, 0)), coeffs={1: 1.0}, other=0.0),
    # C: obstacle on A's box: class-aware NMS keeps it next to A.
    dict(name="C", anchor=200, box=(60, 70, 40, 30), cls=0, score=(0.5, (0, 0, 0)), coeffs={1: 1.0}, other=0.0),
    # D: below the 0.25 confidence threshold.
    dict(name="D", anchor=300, box=(100, 50, 20, 20), cls=1, score=(0.2, (0, 0, 0)), coeffs={1: 1.0}, other=0.0),
    # E: traversable, 3 R - 1.2: only on reddish images.
    dict(name="E", anchor=520, box=(30, 40, 24, 16), cls=1, score=(-1.2, (3, 0, 0)), coeffs={1: 1.0}, other=0.0),
]

# Test images (the C++ test draws the same): WxH, background RGB, optional disk (centre, radius, RGB).
TEST_IMAGES = {
    "green_disk": dict(size=(320, 200), background=(128, 90, 50), disk=((120, 80), 30, (0, 200, 0))),
    "red": dict(size=(320, 200), background=(220, 30, 30), disk=None),
}


class Fixture(nn.Module):
    def __init__(self):
        super().__init__()
        self.pool = nn.AdaptiveAvgPool2d(1)
        self.head = nn.Linear(3, ROWS * N_ANCHORS)
        self.proto_pool = nn.AvgPool2d(4)
        self.proto = nn.Conv2d(3, NM, 1)
        w = torch.zeros(ROWS, N_ANCHORS, 3)
        b = torch.zeros(ROWS, N_ANCHORS)
        for d in DETECTIONS:
            a = d["anchor"]
            for k in range(4):
                b[k, a] = d["box"][k]
            offset, gains = d["score"]
            b[4 + d["cls"], a] = offset
            w[4 + d["cls"], a] = torch.tensor(gains, dtype=torch.float32)
            b[4 + (1 - d["cls"]), a] = d["other"]
            for p, c in d["coeffs"].items():
                b[4 + NC + p, a] = c
        with torch.no_grad():
            self.head.weight.copy_(w.reshape(ROWS * N_ANCHORS, 3))
            self.head.bias.copy_(b.reshape(ROWS * N_ANCHORS))
            pw = torch.zeros(NM, 3, 1, 1)
            pb = torch.zeros(NM)
            pw[0, :, 0, 0] = torch.tensor([-1.0, 2.0, -1.0])
            pb[0] = -0.25
            pb[1] = 1.0
            pb[2] = -1.0
            self.proto.weight.copy_(pw)
            self.proto.bias.copy_(pb)

    def forward(self, x):
        mean_rgb = torch.flatten(self.pool(x), 1)
        output0 = self.head(mean_rgb).reshape(1, ROWS, N_ANCHORS)
        output1 = self.proto(self.proto_pool(x))
        return output0, output1


class Opencv46Head(nn.Module):
    """The DFL box decoding of YOLOv8's Detect head: anchor points (a constant) minus / plus
    distances computed from the input, as in ultralytics.utils.tal.dist2bbox."""

    def __init__(self):
        super().__init__()
        self.conv = nn.Conv2d(3, 4, 1)
        g = torch.arange(4, dtype=torch.float32) + 0.5
        self.register_buffer("anchors", torch.stack(torch.meshgrid(g, g, indexing="ij")).reshape(1, 2, 16))

    def forward(self, x):
        d = self.conv(x).reshape(1, 4, 16)
        lt, rb = d.chunk(2, 1)
        x1y1 = self.anchors - lt
        x2y2 = self.anchors + rb
        return torch.cat(((x1y1 + x2y2) / 2, x2y2 - x1y1), 1)


def render(spec):
    w, h = spec["size"]
    img = np.empty((h, w, 3), np.uint8)
    img[:] = spec["background"]
    if spec["disk"]:
        (cx, cy), r, colour = spec["disk"]
        v, u = np.mgrid[0:h, 0:w]
        img[(u - cx) ** 2 + (v - cy) ** 2 <= r * r] = colour
    return img


def letterbox(img):
    """Ultralytics LetterBox(auto=False): scale to fit, pad (114, 114, 114) split evenly. The test
    images are exactly twice the model size across, so the resize is a 2x2 average (what
    cv2.resize INTER_LINEAR does for an exact halving)."""
    h, w = img.shape[:2]
    r = min(IMGSZ / h, IMGSZ / w)
    assert r == 0.5, "the fixture's images are 2x the model size"
    small = img.reshape(h // 2, 2, w // 2, 2, 3).astype(np.float64).mean(axis=(1, 3))
    small = np.floor(small + 0.5).astype(np.uint8)
    nh, nw = small.shape[:2]
    dh, dw = (IMGSZ - nh) / 2, (IMGSZ - nw) / 2
    top, bottom = int(round(dh - 0.1)), int(round(dh + 0.1))
    left, right = int(round(dw - 0.1)), int(round(dw + 0.1))
    out = np.full((nh + top + bottom, nw + left + right, 3), 114, np.uint8)
    out[top:top + nh, left:left + nw] = small
    return out, r, (left, top)


def iou(a, b):
    iw = min(a[2], b[2]) - max(a[0], b[0])
    ih = min(a[3], b[3]) - max(a[1], b[1])
    if iw <= 0 or ih <= 0:
        return 0.0
    inter = iw * ih
    return inter / ((a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter)


def process_mask(protos, coeffs, box):
    """Ultralytics process_mask(upsample=True) for one detection: the binary mask at the model's
    input resolution, as packed bits (numpy.packbits of the row-major 0/1 mask) in hex."""
    c, mh, mw = protos.shape
    masks = (torch.tensor(coeffs, dtype=torch.float32)[None] @ protos.reshape(c, -1)).reshape(1, mh, mw)
    b = torch.tensor(box, dtype=torch.float32)[None] * torch.tensor([mw / IMGSZ, mh / IMGSZ, mw / IMGSZ, mh / IMGSZ])
    x1, y1, x2, y2 = torch.chunk(b[:, :, None], 4, 1)
    r = torch.arange(mw, dtype=x1.dtype)[None, None, :]
    cc = torch.arange(mh, dtype=x1.dtype)[None, :, None]
    masks = masks * ((r >= x1) * (r < x2) * (cc >= y1) * (cc < y2))
    masks = torch.nn.functional.interpolate(masks[None], (IMGSZ, IMGSZ), mode="bilinear", align_corners=False)[0]
    return np.packbits(masks.gt(0.0).numpy().astype(np.uint8).reshape(-1)).tobytes().hex()


def decode(model, img, conf=0.25, iou_thres=0.7):
    lb, r, (padx, pady) = letterbox(img)
    x = torch.from_numpy(lb.astype(np.float32) / 255.0).permute(2, 0, 1)[None]
    with torch.no_grad():
        out0, out1 = model(x)
    pred = out0[0].T.numpy().astype(np.float64)  # [N, 4 + nc + nm]
    cand = []
    for row in pred:
        scores = row[4:4 + NC]
        c = int(np.argmax(scores))
        if scores[c] > conf:
            cx, cy, w, h = row[:4]
            cand.append((float(scores[c]), c, [cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2], row[4 + NC:]))
    cand.sort(key=lambda t: -t[0])
    keep = []
    for s, c, b, m in cand:  # class-aware NMS
        if all(k[1] != c or iou(k[2], b) <= iou_thres for k in keep):
            keep.append((s, c, b, m))
    h0, w0 = img.shape[:2]
    result = []
    for s, c, b, m in keep:
        x1 = min(max((b[0] - padx) / r, 0), w0)
        y1 = min(max((b[1] - pady) / r, 0), h0)
        x2 = min(max((b[2] - padx) / r, 0), w0)
        y2 = min(max((b[3] - pady) / r, 0), h0)
        result.append(dict(class_id=c, score=s, box=[x1, y1, x2, y2],
                           input_mask_bits=process_mask(out1[0], m, b)))
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    here = os.path.dirname(os.path.abspath(__file__))
    parser.add_argument("--out", default=os.path.join(here, "..", "tests", "fixtures", "perception"))
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    torch.manual_seed(0)

    model = Fixture().eval()
    path = os.path.join(args.out, "yolov8_seg_fixture.onnx")
    torch.onnx.export(model, torch.zeros(1, 3, IMGSZ, IMGSZ), path, opset_version=12, input_names=["images"],
                      output_names=["output0", "output1"], do_constant_folding=True)
    m = onnx.load(path)
    meta = {"description": "orchard-bench YOLOv8-seg decoder fixture (scripts/make_onnx_fixture.py)",
            "task": "segment", "batch": "1", "stride": "32", "imgsz": f"[{IMGSZ}, {IMGSZ}]",
            "names": "{0: 'obstacle', 1: 'traversable'}"}
    for k, v in meta.items():
        p = m.metadata_props.add()
        p.key, p.value = k, v
    onnx.checker.check_model(m)
    onnx.save(m, path)

    expected = {"imgsz": IMGSZ, "num_anchors": N_ANCHORS, "proto_size": PROTO, "images": {}}
    for name, spec in TEST_IMAGES.items():
        expected["images"][name] = dict(spec=spec, detections=decode(model, render(spec)),
                                        detections_iou_0_9=decode(model, render(spec), iou_thres=0.9))
    expected["designed"] = DETECTIONS
    with open(os.path.join(args.out, "yolov8_seg_fixture.json"), "w") as f:
        json.dump(expected, f, indent=1)

    head = Opencv46Head().eval()
    torch.onnx.export(head, torch.zeros(1, 3, 4, 4), os.path.join(args.out, "opencv46_yolov8_head.onnx"),
                      opset_version=12, input_names=["images"], output_names=["output0"])
    # A model exported with dynamic shapes, which the segmenter must refuse with a clear message.
    torch.onnx.export(nn.Conv2d(3, 4, 1), torch.zeros(1, 3, 8, 8), os.path.join(args.out, "dynamic_input.onnx"),
                      opset_version=12, input_names=["images"], output_names=["output0"],
                      dynamic_axes={"images": {0: "batch", 2: "height", 3: "width"}})
    for f in ("yolov8_seg_fixture.onnx", "yolov8_seg_fixture.json", "opencv46_yolov8_head.onnx", "dynamic_input.onnx"):
        print(f, os.path.getsize(os.path.join(args.out, f)), "bytes")


if __name__ == "__main__":
    main()
