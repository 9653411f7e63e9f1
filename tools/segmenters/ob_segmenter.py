"""The orchard-bench external segmenter protocol, version 1, for Python clients.

docs/segmenter-protocol.md is the specification. Python 3 standard library and NumPy only.

    import ob_segmenter as obs

    def segment(frame):            # frame.rgb: HxWx3 uint8, frame.depth: HxW float32 [m] or None
        classes = ...              # HxW uint8 of obs.OBSTACLE / obs.TRAVERSABLE / obs.BACKGROUND
        return classes

    obs.serve(segment, name="my-model", reply="classes")

With reply="instances", segment() returns a list of obs.Instance (seg_class, score, mask: a
full-size HxW bool array, or a crop with `roi=(x, y, w, h)`).

serve() moves the process's stdout (file descriptor 1) to stderr before anything else runs, so
that print() and libraries that log to stdout cannot corrupt the protocol stream; the protocol
uses a private duplicate of the original stdout.
"""

import json
import os
import struct
import sys
import time
import traceback

import numpy as np

VERSION = 1
MAGIC = b"OBSG"
HEADER = struct.Struct("<4sHHI")  # magic, version, type, payload length

HELLO, READY, FRAME, RESULT_CLASSES, RESULT_INSTANCES, ERROR, BYE = 1, 2, 3, 4, 5, 6, 7
OBSTACLE, TRAVERSABLE, BACKGROUND = 0, 1, 2
SEG_CLASSES = {"obstacle": OBSTACLE, "traversable": TRAVERSABLE, "background": BACKGROUND}

_FRAME_FIXED = struct.Struct("<QqIIII")  # seq, stamp_ns, width, height, rgb_len, depth_len
_RESULT_FIXED = struct.Struct("<QII")  # seq, width, height
_INSTANCES_FIXED = struct.Struct("<QIII")  # seq, width, height, count
_INSTANCE = struct.Struct("<B3xifiiII")  # seg_class, class_id, score, x, y, w, h


class ProtocolError(Exception):
    pass


class Hello:
    """What the harness said: width, height, depth (bool), fx, fy, cx, cy, seed, classes."""

    def __init__(self, d):
        self.raw = d
        self.protocol = d.get("protocol")
        self.width = int(d["width"])
        self.height = int(d["height"])
        self.depth = bool(d.get("depth", False))
        self.fx, self.fy = float(d.get("fx", 0)), float(d.get("fy", 0))
        self.cx, self.cy = float(d.get("cx", 0)), float(d.get("cy", 0))
        self.seed = int(d.get("seed", 0))
        self.classes = list(d.get("classes", []))


class Frame:
    """One FRAME: seq, stamp_ns, width, height, rgb (HxWx3 uint8), depth (HxW float32 [m], NaN =
    no return) or None. The arrays are read-only views of the received bytes."""

    def __init__(self, seq, stamp_ns, width, height, rgb, depth):
        self.seq, self.stamp_ns, self.width, self.height = seq, stamp_ns, width, height
        self.rgb, self.depth = rgb, depth


class Instance:
    """One instance: seg_class (OBSTACLE / TRAVERSABLE), score in [0, 1], class_id (the model's
    own class, -1 if none) and a mask: a full-size HxW bool/uint8 array (roi=None; it is cropped
    to its bounding box when sent), or the crop at roi=(x, y, w, h)."""

    def __init__(self, seg_class, score, mask, class_id=-1, roi=None):
        self.seg_class, self.score, self.mask, self.class_id, self.roi = seg_class, score, mask, class_id, roi


def _read_exact(stream, n):
    chunks, left = [], n
    while left > 0:
        b = stream.read(left)
        if not b:
            return None
        chunks.append(b)
        left -= len(b)
    return b"".join(chunks)


def read_message(stream):
    """(type, payload bytes), or None at EOF."""
    h = _read_exact(stream, HEADER.size)
    if h is None:
        return None
    magic, version, mtype, length = HEADER.unpack(h)
    if magic != MAGIC or version != VERSION:
        raise ProtocolError("bad header %r version %d" % (magic, version))
    payload = _read_exact(stream, length) if length else b""
    if payload is None:
        raise ProtocolError("EOF inside a message")
    return mtype, payload


def write_message(stream, mtype, *parts):
    length = sum(len(p) for p in parts)
    stream.write(HEADER.pack(MAGIC, VERSION, mtype, length))
    for p in parts:
        stream.write(p)
    stream.flush()


def parse_frame(payload):
    seq, stamp, w, h, rgb_len, depth_len = _FRAME_FIXED.unpack_from(payload, 0)
    if rgb_len != w * h * 3 or depth_len not in (0, w * h * 4) or len(payload) != _FRAME_FIXED.size + rgb_len + depth_len:
        raise ProtocolError("FRAME %d: inconsistent lengths" % seq)
    off = _FRAME_FIXED.size
    rgb = np.frombuffer(payload, np.uint8, rgb_len, off).reshape(h, w, 3)
    depth = None
    if depth_len:
        depth = np.frombuffer(payload, "<f4", w * h, off + rgb_len).reshape(h, w)
    return Frame(seq, stamp, w, h, rgb, depth)


def encode_classes(seq, classes):
    classes = np.ascontiguousarray(classes, dtype=np.uint8)
    if classes.ndim != 2 or int(classes.max(initial=0)) > 2:
        raise ValueError("a class image is HxW uint8 of 0 (obstacle), 1 (traversable), 2 (background)")
    h, w = classes.shape
    return [_RESULT_FIXED.pack(seq, w, h), classes.tobytes()]


def encode_instances(seq, width, height, instances):
    parts = [_INSTANCES_FIXED.pack(seq, width, height, len(instances))]
    for inst in instances:
        mask = np.asarray(inst.mask)
        if inst.roi is None:
            if mask.shape != (height, width):
                raise ValueError("a full-size instance mask is %dx%d, got %s" % (height, width, mask.shape))
            ys, xs = np.nonzero(mask)
            if len(xs) == 0:
                x = y = w = h = 0
            else:
                x, y = int(xs.min()), int(ys.min())
                w, h = int(xs.max()) - x + 1, int(ys.max()) - y + 1
            crop = mask[y : y + h, x : x + w]
        else:
            x, y, w, h = (int(v) for v in inst.roi)
            crop = mask
            if crop.shape != (h, w):
                raise ValueError("an ROI mask is %dx%d, got %s" % (h, w, crop.shape))
        score = float(inst.score)
        parts.append(_INSTANCE.pack(int(inst.seg_class), int(inst.class_id), score, x, y, w, h))
        parts.append(np.where(np.asarray(crop) != 0, 255, 0).astype(np.uint8).tobytes())
    return parts


def _private_stdout():
    """A binary stream on a duplicate of fd 1; fd 1 and sys.stdout then point at stderr."""
    sys.stdout.flush()
    out = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    return out


def serve(segment, name, reply="classes", classes=None, on_hello=None, stdin=None, stdout=None, timing=False):
    """Runs the protocol until BYE or EOF; returns the exit code (0, or 1 after sending ERROR).

    segment(frame) returns a class image (reply="classes") or a list of Instance
    (reply="instances"). classes: the model's class names -> "obstacle" | "traversable" |
    "background", sent in READY (or a function returning them, called after on_hello). on_hello(hello) runs before READY (load the model there); an
    exception in it or in segment() is sent as ERROR with its text and the client exits 1.
    timing: write "ob_segmenter: frame SEQ segment_ms=X" to stderr after each frame (the
    model's own time, which the harness's benchmark subtracts from the round trip).
    """
    if reply not in ("classes", "instances"):
        raise ValueError("reply is 'classes' or 'instances'")
    inp = stdin if stdin is not None else sys.stdin.buffer
    out = stdout if stdout is not None else _private_stdout()

    def fail(exc):
        sys.stderr.write(traceback.format_exc())
        text = ("%s: %s" % (type(exc).__name__, exc)).replace("\n", " ")
        write_message(out, ERROR, text.encode("utf-8", "replace"))
        return 1

    msg = read_message(inp)
    if msg is None:
        return 0
    if msg[0] != HELLO:
        raise ProtocolError("expected HELLO, got type %d" % msg[0])
    hello = Hello(json.loads(msg[1].decode("utf-8")))
    try:
        if on_hello is not None:
            on_hello(hello)
    except Exception as exc:  # noqa: BLE001 - the harness gets the text
        return fail(exc)
    if callable(classes):
        classes = classes()
    ready = {"protocol": VERSION, "name": name, "reply": reply,
             "classes": classes if classes is not None else {k: k for k in SEG_CLASSES}}
    write_message(out, READY, json.dumps(ready).encode("utf-8"))
    while True:
        msg = read_message(inp)
        if msg is None or msg[0] == BYE:
            return 0
        if msg[0] != FRAME:
            raise ProtocolError("expected FRAME, got type %d" % msg[0])
        frame = parse_frame(msg[1])
        try:
            t0 = time.perf_counter()
            result = segment(frame)
            if timing:
                sys.stderr.write("ob_segmenter: frame %d segment_ms=%.3f\n" % (frame.seq, 1e3 * (time.perf_counter() - t0)))
                sys.stderr.flush()
            if reply == "classes":
                parts = encode_classes(frame.seq, result)
                mtype = RESULT_CLASSES
            else:
                parts = encode_instances(frame.seq, frame.width, frame.height, result)
                mtype = RESULT_INSTANCES
        except Exception as exc:  # noqa: BLE001
            return fail(exc)
        write_message(out, mtype, *parts)
