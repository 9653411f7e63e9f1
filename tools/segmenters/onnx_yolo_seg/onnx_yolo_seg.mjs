#!/usr/bin/env node
// onnx_yolo_seg: an Ultralytics YOLOv8 / YOLO11 segmentation ONNX export through ONNX Runtime
// (CPU, the npm package onnxruntime-node), as an orchard-bench external segmenter
// (docs/segmenter-protocol.md). It replies instance masks with scores.
//
//   node onnx_yolo_seg.mjs --model best.onnx [--conf 0.25] [--iou 0.7] [--max-det 300]
//        [--imgsz 640 | --imgsz 480,640] [--stride 32] [--names a,b,c]
//        [--map grass=traversable --map trunk=obstacle ...] [--threads 1] [--timing] [--null]
//
// Per frame, as Ultralytics' predict (and the C++ yolov8-onnx back-end, pipeline/perception/
// yolo_decode.hpp, whose decode tests are this client's specification):
//   1. LetterBox(auto=False, scaleup=True, center=True): bilinear resize (OpenCV's INTER_LINEAR in
//      its 8-bit fixed point; an exact 2x reduction is a 2x2 average, as OpenCV does), grey 114
//      padding, RGB, /255, NCHW float32;
//   2. output0 [1, 4 + nc + nm, N] (cx, cy, w, h, nc class scores, nm mask coefficients) and
//      output1 [1, nm, mh, mw] (prototypes);
//   3. best class per anchor, score > --conf, class-aware NMS at --iou, highest scores first, at
//      most --max-det; boxes back to the frame (padding off, gain undone, clipped);
//   4. process_mask: coefficients . prototypes, zero outside the box at prototype resolution,
//      bilinear to the input size, > 0; scale_image: padding off, bilinear to the frame, > 127.
// Model input size: the ONNX input's own static H x W; a dynamic input takes --imgsz, else the
// export's `imgsz` metadata, else 640, rounded up to a multiple of the stride (--stride, else the
// `stride` metadata, else 32). Class names: the `names` metadata, else --names, else class0, ...
//
// Classes: --map NAME=traversable|obstacle|background (repeatable; a model class name or id).
// Without --map, classes named "traversable" and "obstacle" map to themselves and the rest are
// dropped; a model without such names uses the paper's ids (0 obstacle, 1 traversable), as the
// C++ yolov8-onnx back-end does.
//
// ONNX Runtime: --threads intra-op threads (default 1, so the harness's --jobs stays meaningful),
// one inter-op thread, sequential execution: the same frame gives the same bytes.
//
// stdout is the protocol: this file writes messages to fd 1 with fs.writeSync and points
// console.log / process.stdout.write at stderr, so that a stray log line cannot corrupt it.
// Bad arguments: one line on stderr, exit 2. A model that cannot be loaded or run, or a --map
// name the model lacks: an ERROR message with one line, exit 1. BYE or EOF: exit 0.

import fs from 'node:fs';
import path from 'node:path';
import { performance } from 'node:perf_hooks';

// ---------------------------------------------------------------------------------------------
// stdout belongs to the protocol.
const PROTOCOL_FD = 1;
process.stdout.write = (chunk, encoding, cb) => process.stderr.write(chunk, encoding, cb);
console.log = console.error;
console.info = console.error;
console.debug = console.error;

const PROG = 'onnx_yolo_seg';

class UsageError extends Error {}

// ---------------------------------------------------------------------------------------------
// Arguments.

const USAGE = `usage: ${PROG}.mjs --model FILE.onnx [--conf 0.25] [--iou 0.7] [--max-det 300]
       [--imgsz N | --imgsz H,W] [--stride 32] [--names a,b,...] [--map NAME=CLASS ...]
       [--threads 1] [--timing] [--null]`;

export function parseArgs(argv) {
  const a = { model: '', conf: 0.25, iou: 0.7, maxDet: 300, imgsz: null, stride: null, names: null,
    map: new Map(), threads: 1, timing: false, null: false };
  const num = (flag, v, lo, hi, integer) => {
    const x = Number(v);
    if (v === undefined || v === '' || !Number.isFinite(x) || x < lo || x > hi || (integer && !Number.isInteger(x)))
      throw new UsageError(`${flag}: expected ${integer ? 'an integer' : 'a number'} in [${lo}, ${hi}], got '${v ?? ''}'`);
    return x;
  };
  for (let i = 0; i < argv.length; ++i) {
    const flag = argv[i];
    const value = () => {
      if (i + 1 >= argv.length) throw new UsageError(`${flag}: expected a value, got none`);
      return argv[++i];
    };
    switch (flag) {
      case '--model': a.model = value(); break;
      case '--conf': a.conf = num(flag, value(), 0, 1, false); break;
      case '--iou': a.iou = num(flag, value(), 0, 1, false); break;
      case '--max-det': a.maxDet = num(flag, value(), 1, 100000, true); break;
      case '--stride': a.stride = num(flag, value(), 1, 1024, true); break;
      case '--threads': a.threads = num(flag, value(), 1, 256, true); break;
      case '--timing': a.timing = true; break;
      case '--null': a.null = true; break;
      case '--imgsz': {
        const v = value();
        const parts = v.split(',');
        if (parts.length > 2) throw new UsageError(`--imgsz: expected N or H,W, got '${v}'`);
        const s = parts.map((p) => num('--imgsz', p.trim(), 32, 16384, true));
        a.imgsz = s.length === 1 ? [s[0], s[0]] : s;
        break;
      }
      case '--names': {
        const v = value();
        a.names = v.split(',').map((s) => s.trim());
        if (a.names.some((n) => n === '')) throw new UsageError(`--names: expected NAME,NAME,..., got '${v}'`);
        break;
      }
      case '--map': {
        const v = value();
        const eq = v.lastIndexOf('=');
        const cls = eq > 0 ? v.slice(eq + 1) : '';
        if (eq <= 0 || !['traversable', 'obstacle', 'background'].includes(cls))
          throw new UsageError(`--map: expected NAME=traversable|obstacle|background, got '${v}'`);
        a.map.set(v.slice(0, eq), cls);
        break;
      }
      case '-h': case '--help':
        process.stderr.write(USAGE + '\n');
        process.exit(0);
        break;
      default:
        throw new UsageError(`${flag}: expected one of --model --conf --iou --max-det --imgsz --stride --names --map --threads --timing --null, got '${flag}'`);
    }
  }
  if (!a.model && !a.null) throw new UsageError('--model: expected an ONNX file, got none');
  return a;
}

// ---------------------------------------------------------------------------------------------
// The ONNX file's metadata_props (ModelProto field 14: StringStringEntryProto key 1, value 2), read
// with a minimal protobuf scanner: ONNX Runtime's Node API does not expose custom metadata.

function readVarint(buf, pos) {
  let result = 0, shift = 0, b;
  do {
    if (pos >= buf.length) throw new Error('truncated varint');
    b = buf[pos++];
    result += (b & 0x7f) * 2 ** shift;
    shift += 7;
  } while (b & 0x80);
  return [result, pos];
}

//! Calls visit(field, wireType, start, end) for each field of the message buf[start, end).
function scanFields(buf, start, end, visit) {
  let pos = start;
  while (pos < end) {
    let key;
    [key, pos] = readVarint(buf, pos);
    const field = Math.floor(key / 8), wire = key & 7;
    if (wire === 0) { [, pos] = readVarint(buf, pos); continue; }
    if (wire === 1) { pos += 8; continue; }
    if (wire === 5) { pos += 4; continue; }
    if (wire !== 2) throw new Error(`unsupported protobuf wire type ${wire}`);
    let len;
    [len, pos] = readVarint(buf, pos);
    if (pos + len > end) throw new Error('truncated protobuf field');
    visit(field, pos, pos + len);
    pos += len;
  }
}

export function onnxMetadata(buf) {
  const meta = {};
  scanFields(buf, 0, buf.length, (field, s, e) => {
    if (field !== 14) return;
    let key = '', value = '';
    scanFields(buf, s, e, (f, s2, e2) => {
      if (f === 1) key = buf.toString('utf8', s2, e2);
      if (f === 2) value = buf.toString('utf8', s2, e2);
    });
    meta[key] = value;
  });
  return meta;
}

//! Ultralytics' `names` metadata, a Python dict's repr: "{0: 'person', 1: "it's"}" -> Map(id -> name).
export function parseNames(text) {
  const names = new Map();
  const re = /(\d+)\s*:\s*('((?:[^'\\]|\\.)*)'|"((?:[^"\\]|\\.)*)")/g;
  let m;
  while ((m = re.exec(text ?? '')) !== null) names.set(Number(m[1]), (m[3] ?? m[4]).replace(/\\(.)/g, '$1'));
  return names;
}

// ---------------------------------------------------------------------------------------------
// Letterbox and OpenCV's INTER_LINEAR.

// Python's round(): half to even.
function roundHalfEven(x) {
  const r = Math.round(x);
  return Math.abs(x % 1) === 0.5 && r % 2 !== 0 ? r - 1 : r;
}

export function computeLetterbox(iw, ih, inW, inH) {
  const gain = Math.min(inH / ih, inW / iw);
  const rw = roundHalfEven(iw * gain), rh = roundHalfEven(ih * gain);
  const dw = (inW - rw) / 2, dh = (inH - rh) / 2;
  return { iw, ih, inW, inH, gain, rw, rh,
    top: roundHalfEven(dh - 0.1), bottom: roundHalfEven(dh + 0.1),
    left: roundHalfEven(dw - 0.1), right: roundHalfEven(dw + 0.1) };
}

//! OpenCV's linear interpolation table for one axis: source index pairs and the two weights.
function linearTable(src, dst) {
  const scale = src / dst;
  const i0 = new Int32Array(dst), i1 = new Int32Array(dst), w0 = new Float32Array(dst), w1 = new Float32Array(dst);
  for (let d = 0; d < dst; ++d) {
    let f = Math.fround((d + 0.5) * scale - 0.5);
    let s = Math.floor(f);
    f = Math.fround(f - s);
    if (s < 0) { s = 0; f = 0; }
    if (s >= src - 1) { s = src - 1; f = 0; }
    i0[d] = s;
    i1[d] = Math.min(s + 1, src - 1);
    w0[d] = Math.fround(1 - f);
    w1[d] = f;
  }
  return { i0, i1, w0, w1 };
}

//! cv::resize(INTER_LINEAR) of an 8-bit image with `ch` interleaved channels. OpenCV turns an exact
//! 2x reduction into INTER_AREA (a rounded 2x2 mean); otherwise 11-bit fixed-point weights.
//! `win` [x0, y0, x1, y1): compute only these destination pixels (the rest stay 0), e.g. where a
//! mask's source pixels can reach.
export function resizeU8(src, sw, sh, ch, dw, dh, win = null) {
  const dst = new Uint8Array(dw * dh * ch);
  const [wx0, wy0, wx1, wy1] = win ?? [0, 0, dw, dh];
  if (sw === 2 * dw && sh === 2 * dh) {
    for (let y = wy0; y < wy1; ++y) {
      const r0 = 2 * y * sw * ch, r1 = (2 * y + 1) * sw * ch;
      for (let x = wx0; x < wx1; ++x) {
        for (let c = 0; c < ch; ++c) {
          const k = 2 * x * ch + c;
          dst[(y * dw + x) * ch + c] = (src[r0 + k] + src[r0 + k + ch] + src[r1 + k] + src[r1 + k + ch] + 2) >> 2;
        }
      }
    }
    return dst;
  }
  const tx = win?.tx ?? linearTable(sw, dw), ty = win?.ty ?? linearTable(sh, dh);
  const ax0 = new Int32Array(dw), ax1 = new Int32Array(dw);
  for (let x = 0; x < dw; ++x) {
    ax0[x] = Math.round(tx.w0[x] * 2048);
    ax1[x] = Math.round(tx.w1[x] * 2048);
  }
  // Each source row is filtered horizontally once (two row buffers, reused while the output rows
  // step through the same pair of source rows).
  const n = dw * ch;
  const rows = [new Int32Array(n), new Int32Array(n)];
  const held = [-1, -1];
  const hrow = (sy, keep) => {
    if (held[0] === sy) return rows[0];
    if (held[1] === sy) return rows[1];
    const slot = held[0] === keep ? 1 : 0;  // never overwrite the other row this output row needs
    const out = rows[slot];
    held[slot] = sy;
    const base = sy * sw * ch;
    for (let x = wx0; x < wx1; ++x) {
      const p0 = base + tx.i0[x] * ch, p1 = base + tx.i1[x] * ch, a0 = ax0[x], a1 = ax1[x];
      for (let c = 0; c < ch; ++c) out[x * ch + c] = src[p0 + c] * a0 + src[p1 + c] * a1;
    }
    return out;
  };
  for (let y = wy0; y < wy1; ++y) {
    const b0 = Math.round(ty.w0[y] * 2048), b1 = Math.round(ty.w1[y] * 2048);
    const s0 = hrow(ty.i0[y], ty.i1[y]);
    const s1 = hrow(ty.i1[y], ty.i0[y]);
    const o = y * n;
    for (let k = wx0 * ch; k < wx1 * ch; ++k) {
      // VResizeLinear's 8-bit rounding: ((b0 * (S0 >> 4)) >> 16) + ((b1 * (S1 >> 4)) >> 16), + 2 >> 2
      // (all within int32: |b * (S >> 4)| < 2048 * 32640).
      const v = (((b0 * (s0[k] >> 4)) >> 16) + ((b1 * (s1[k] >> 4)) >> 16) + 2) >> 2;
      dst[o + k] = v < 0 ? 0 : v > 255 ? 255 : v;
    }
  }
  return dst;
}

//! cv::resize(INTER_LINEAR) of a one-channel float32 image, in float arithmetic.
export function resizeF32(src, sw, sh, dw, dh) {
  const tx = linearTable(sw, dw), ty = linearTable(sh, dh);
  const dst = new Float32Array(dw * dh);
  const r0 = new Float32Array(dw), r1 = new Float32Array(dw);
  const f = Math.fround;
  const hrow = (sy, out) => {
    const base = sy * sw;
    for (let x = 0; x < dw; ++x) out[x] = f(f(src[base + tx.i0[x]] * tx.w0[x]) + f(src[base + tx.i1[x]] * tx.w1[x]));
  };
  for (let y = 0; y < dh; ++y) {
    hrow(ty.i0[y], r0);
    hrow(ty.i1[y], r1);
    const b0 = ty.w0[y], b1 = ty.w1[y];
    for (let x = 0; x < dw; ++x) dst[y * dw + x] = f(f(r0[x] * b0) + f(r1[x] * b1));
  }
  return dst;
}

//! The letterboxed NCHW float32 input of an RGB frame.
export function letterboxTensor(rgb, lb) {
  const resized = lb.rw === lb.iw && lb.rh === lb.ih ? rgb : resizeU8(rgb, lb.iw, lb.ih, 3, lb.rw, lb.rh);
  const plane = lb.inW * lb.inH;
  const out = new Float32Array(3 * plane);
  const scale = Math.fround(1 / 255);
  const grey = Math.fround(114 * scale);
  out.fill(grey);
  for (let y = 0; y < lb.rh; ++y) {
    const dy = y + lb.top;
    for (let x = 0; x < lb.rw; ++x) {
      const s = (y * lb.rw + x) * 3, d = dy * lb.inW + x + lb.left;
      out[d] = Math.fround(resized[s] * scale);
      out[plane + d] = Math.fround(resized[s + 1] * scale);
      out[2 * plane + d] = Math.fround(resized[s + 2] * scale);
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Decode (Ultralytics non_max_suppression, scale_boxes, process_mask, scale_image).

function boxIou(a, b) {
  const f = Math.fround;
  const iw = f(Math.min(a[2], b[2]) - Math.max(a[0], b[0]));
  const ih = f(Math.min(a[3], b[3]) - Math.max(a[1], b[1]));
  if (iw <= 0 || ih <= 0) return 0;
  const inter = f(iw * ih);
  const area = (r) => f(f(r[2] - r[0]) * f(r[3] - r[1]));
  const uni = f(f(area(a) + area(b)) - inter);
  return uni > 0 ? f(inter / uni) : 0;
}

//! Detections {classId, score, boxInput [x1 y1 x2 y2], box (frame px), coeffs}, best first.
export function decodeDetections(out0, rows, anchors, nm, lb, p) {
  const nc = rows - 4 - nm;
  const f = Math.fround;
  const at = (r, a) => out0[r * anchors + a];
  const cand = [];
  for (let a = 0; a < anchors; ++a) {
    let best = 0, score = at(4, a);
    for (let c = 1; c < nc; ++c) if (at(4 + c, a) > score) { score = at(4 + c, a); best = c; }
    if (!(score > p.conf)) continue;
    const cx = at(0, a), cy = at(1, a), w = at(2, a), h = at(3, a);
    const hw = f(w / 2), hh = f(h / 2);
    const coeffs = new Float32Array(nm);
    for (let k = 0; k < nm; ++k) coeffs[k] = at(4 + nc + k, a);
    cand.push({ classId: best, score, boxInput: [f(cx - hw), f(cy - hh), f(cx + hw), f(cy + hh)], coeffs });
  }
  cand.sort((x, y) => y.score - x.score); // stable: ties keep anchor order
  if (cand.length > 30000) cand.length = 30000;
  const kept = [];
  for (const d of cand) {
    if (kept.length >= p.maxDet) break;
    if (!kept.some((k) => k.classId === d.classId && boxIou(k.boxInput, d.boxInput) > p.iou)) kept.push(d);
  }
  const clamp = (v, hi) => Math.min(Math.max(v, 0), hi);
  for (const d of kept) {
    const [x1, y1, x2, y2] = d.boxInput;
    d.box = [clamp(f((x1 - lb.left) / lb.gain), lb.iw), clamp(f((y1 - lb.top) / lb.gain), lb.ih),
      clamp(f((x2 - lb.left) / lb.gain), lb.iw), clamp(f((y2 - lb.top) / lb.gain), lb.ih)];
  }
  return kept;
}

//! A detection's mask at the model input's resolution: Uint8Array inW x inH of 0/255.
export function inputMask(d, protos, nm, mh, mw, inW, inH) {
  const n = mh * mw;
  const logits = new Float32Array(n);
  for (let k = 0; k < nm; ++k) {
    const c = d.coeffs[k];
    if (c === 0) continue;
    const base = k * n;
    for (let i = 0; i < n; ++i) logits[i] = Math.fround(logits[i] + Math.fround(c * protos[base + i]));
  }
  const sx = mw / inW, sy = mh / inH;
  const x1 = d.boxInput[0] * sx, x2 = d.boxInput[2] * sx, y1 = d.boxInput[1] * sy, y2 = d.boxInput[3] * sy;
  for (let r = 0; r < mh; ++r) {
    const rowIn = r >= y1 && r < y2;
    for (let c = 0; c < mw; ++c) if (!(rowIn && c >= x1 && c < x2)) logits[r * mw + c] = 0;
  }
  const up = resizeF32(logits, mw, mh, inW, inH);
  const out = new Uint8Array(inW * inH);
  for (let i = 0; i < out.length; ++i) out[i] = up[i] > 0 ? 255 : 0;
  return out;
}

//! The instances of the frame: {segClass, classId, score, roi [x y w h], mask (w*h bytes 0/255)}.
export function instances(dets, protos, nm, mh, mw, lb, segClassOf) {
  const padW = (lb.inW - lb.iw * lb.gain) / 2, padH = (lb.inH - lb.ih * lb.gain) / 2;
  const ux = Math.trunc(padW), uy = Math.trunc(padH);
  const uw = Math.trunc(lb.inW - padW) - ux, uh = Math.trunc(lb.inH - padH) - uy;
  const out = [];
  for (const d of dets) {
    const segClass = segClassOf.get(d.classId);
    if (segClass === undefined || segClass === BACKGROUND) continue;
    const full = inputMask(d, protos, nm, mh, mw, lb.inW, lb.inH);
    const crop = new Uint8Array(uw * uh);
    for (let y = 0; y < uh; ++y) crop.set(full.subarray((y + uy) * lb.inW + ux, (y + uy) * lb.inW + ux + uw), y * uw);
    // Only the frame pixels that the crop's non-zero pixels reach are resized (the rest are 0
    // either way): the same mask as resizing the whole crop, in a fraction of the time.
    let sx0 = uw, sy0 = uh, sx1 = -1, sy1 = -1;
    for (let y = 0; y < uh; ++y) {
      for (let x = 0; x < uw; ++x) {
        if (crop[y * uw + x]) {
          if (x < sx0) sx0 = x;
          if (x > sx1) sx1 = x;
          if (y < sy0) sy0 = y;
          if (y > sy1) sy1 = y;
        }
      }
    }
    if (sx1 < 0) continue;
    let win = [0, 0, lb.iw, lb.ih];
    if (!(uw === 2 * lb.iw && uh === 2 * lb.ih)) {
      const tx = linearTable(uw, lb.iw), ty = linearTable(uh, lb.ih);
      const reach = (t, lo, hi, n) => {
        let a = 0, b = n;
        while (a < n && !(t.i1[a] >= lo && t.i0[a] <= hi)) ++a;
        while (b > a && !(t.i1[b - 1] >= lo && t.i0[b - 1] <= hi)) --b;
        return [a, b];
      };
      const [ax, bx] = reach(tx, sx0, sx1, lb.iw), [ay, by] = reach(ty, sy0, sy1, lb.ih);
      win = Object.assign([ax, ay, bx, by], { tx, ty });
    } else {
      win = [sx0 >> 1, sy0 >> 1, (sx1 >> 1) + 1, (sy1 >> 1) + 1];
    }
    const m = uw === lb.iw && uh === lb.ih ? crop : resizeU8(crop, uw, uh, 1, lb.iw, lb.ih, win);
    let x0 = lb.iw, y0 = lb.ih, x1 = -1, y1 = -1;
    for (let y = win[1]; y < win[3]; ++y) {
      for (let x = win[0]; x < win[2]; ++x) {
        if (m[y * lb.iw + x] > 127) {
          if (x < x0) x0 = x;
          if (x > x1) x1 = x;
          if (y < y0) y0 = y;
          if (y > y1) y1 = y;
        }
      }
    }
    if (x1 < 0) continue;
    const w = x1 - x0 + 1, h = y1 - y0 + 1;
    const mask = new Uint8Array(w * h);
    for (let y = 0; y < h; ++y)
      for (let x = 0; x < w; ++x) mask[y * w + x] = m[(y + y0) * lb.iw + x + x0] > 127 ? 255 : 0;
    out.push({ segClass, classId: d.classId, score: Math.min(Math.max(d.score, 0), 1), roi: [x0, y0, w, h], mask });
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// The model.

const OBSTACLE = 0, TRAVERSABLE = 1, BACKGROUND = 2;
const SEG_CLASSES = { obstacle: OBSTACLE, traversable: TRAVERSABLE, background: BACKGROUND };

function isStatic(dim) { return Number.isInteger(dim) && dim > 0; }

export class YoloSegModel {
  static async load(args) {
    const m = new YoloSegModel();
    m.args = args;
    let ort;
    try {
      ort = (await import('onnxruntime-node')).default;
    } catch (e) {
      throw new Error(`onnxruntime-node is not installed (run tools/segmenters/onnx_yolo_seg/install): ${e.message}`);
    }
    let bytes;
    try {
      bytes = fs.readFileSync(args.model);
    } catch (e) {
      throw new Error(`${args.model}: cannot read the model (${e.code ?? e.message})`);
    }
    try {
      m.meta = onnxMetadata(bytes);
    } catch (e) {
      throw new Error(`${args.model}: expected an ONNX model file (${e.message})`);
    }
    try {
      m.session = await ort.InferenceSession.create(bytes, {
        executionProviders: ['cpu'], intraOpNumThreads: args.threads, interOpNumThreads: 1,
        executionMode: 'sequential', graphOptimizationLevel: 'all', logSeverityLevel: 3 });
    } catch (e) {
      throw new Error(`${args.model}: ONNX Runtime cannot load this model: ${String(e.message).split('\n')[0]}`);
    }
    m.ort = ort;
    const s = m.session;
    if (s.inputNames.length !== 1 || s.outputNames.length !== 2)
      throw new Error(`${args.model}: expected a YOLOv8/11-seg model with one input and two outputs (output0 detections, output1 mask prototypes), got ${s.inputNames.length} and ${s.outputNames.length}`);
    m.inputName = s.inputNames[0];
    const shape = s.inputMetadata?.[0]?.shape ?? [];
    if (shape.length !== 4 || (isStatic(shape[1]) && shape[1] !== 3))
      throw new Error(`${args.model}: input '${m.inputName}': expected [1, 3, H, W], got [${shape.join(', ')}]`);
    m.stride = args.stride ?? (Number(m.meta.stride) || 32);
    if (isStatic(shape[2]) && isStatic(shape[3])) {
      m.inH = shape[2];
      m.inW = shape[3];
      if (args.imgsz && (args.imgsz[0] !== m.inH || args.imgsz[1] !== m.inW))
        throw new Error(`--imgsz: the model's input is static ${m.inH}x${m.inW} (HxW), got ${args.imgsz.join('x')}`);
    } else {
      let size = args.imgsz;
      if (!size && m.meta.imgsz) {
        const v = (m.meta.imgsz.match(/\d+/g) ?? []).map(Number);
        size = v.length === 1 ? [v[0], v[0]] : v.length === 2 ? v : null;
      }
      size = size ?? [640, 640];
      [m.inH, m.inW] = size.map((v) => Math.ceil(v / m.stride) * m.stride);
    }
    // Class names and the harness class of each model class id.
    m.names = parseNames(m.meta.names);
    if (m.names.size === 0 && args.names) args.names.forEach((n, i) => m.names.set(i, n));
    m.namedByMetadata = m.names.size > 0;
    m.segClassOf = new Map();
    return m;
  }

  //! Fixes the class mapping once nc is known (the first forward, or the names).
  mapClasses(nc) {
    for (let i = 0; i < nc; ++i) if (!this.names.has(i)) this.names.set(i, `class${i}`);
    const map = this.args.map;
    const known = new Set([...this.names.entries()].flatMap(([i, n]) => [n, String(i)]));
    for (const key of map.keys()) {
      if (!known.has(key)) {
        const list = [...this.names.entries()].map(([i, n]) => `${i}=${n}`).join(', ');
        throw new Error(`--map ${key}: the model has no such class (its classes: ${list})`);
      }
    }
    const named = [...this.names.values()].some((n) => n === 'traversable' || n === 'obstacle');
    for (const [i, n] of this.names) {
      let cls = map.get(n) ?? map.get(String(i));
      if (cls === undefined && map.size === 0) {
        if (named) cls = n === 'traversable' || n === 'obstacle' ? n : undefined;
        else cls = i === 0 ? 'obstacle' : i === 1 ? 'traversable' : undefined;
      }
      if (cls !== undefined && cls !== 'background') this.segClassOf.set(i, SEG_CLASSES[cls]);
    }
  }

  //! The READY class map: model class name -> harness class.
  readyClasses() {
    const inv = ['obstacle', 'traversable', 'background'];
    const out = {};
    for (const [i, n] of this.names) out[n] = inv[this.segClassOf.get(i) ?? BACKGROUND];
    return out;
  }

  //! Runs one RGB frame; returns {instances, ortMs}.
  async segment(rgb, width, height) {
    const lb = computeLetterbox(width, height, this.inW, this.inH);
    const input = new this.ort.Tensor('float32', letterboxTensor(rgb, lb), [1, 3, this.inH, this.inW]);
    const t0 = performance.now();
    let outputs;
    try {
      outputs = await this.session.run({ [this.inputName]: input });
    } catch (e) {
      throw new Error(`${this.args.model}: ONNX Runtime cannot run this model: ${String(e.message).split('\n')[0]}`);
    }
    const ortMs = performance.now() - t0;
    let det = null, proto = null;
    for (const name of this.session.outputNames) {
      const t = outputs[name];
      if (t.dims.length === 3) det = t;
      if (t.dims.length === 4) proto = t;
    }
    const expected = 'expected YOLOv8-seg outputs [1, 4 + nc + nm, N] and [1, nm, H/4, W/4]';
    const shapes = this.session.outputNames.map((n) => `[${outputs[n].dims.join(', ')}]`).join(' and ');
    if (!det || !proto || det.dims[0] !== 1 || proto.dims[0] !== 1) throw new Error(`${this.args.model}: ${expected}, got ${shapes}`);
    const rows = det.dims[1], anchors = det.dims[2], nm = proto.dims[1], mh = proto.dims[2], mw = proto.dims[3];
    if (rows - 4 - nm < 1) throw new Error(`${this.args.model}: ${expected}, got ${shapes}`);
    // One anchor per cell of the stride 8, 16 and 32 grids (YOLOv8/YOLO11 heads): anything else
    // is another layout, e.g. an export with nms=True ([1, max_det, 6 + nm]).
    const grid = [8, 16, 32].reduce((n, st) => n + Math.ceil(this.inH / st) * Math.ceil(this.inW / st), 0);
    if (anchors !== grid)
      throw new Error(`${this.args.model}: ${expected} with N = ${grid} anchors (strides 8, 16, 32 of ${this.inW}x${this.inH}), got ${shapes} (exports with nms=True are not supported)`);
    if (this.nc === undefined) {
      this.nc = rows - 4 - nm;
      this.mapClasses(this.nc);
    }
    const dets = decodeDetections(det.data, rows, anchors, nm, lb, { conf: this.args.conf, iou: this.args.iou, maxDet: this.args.maxDet });
    this.lastDetections = dets;
    return { instances: instances(dets, proto.data, nm, mh, mw, lb, this.segClassOf), ortMs };
  }
}

// ---------------------------------------------------------------------------------------------
// The protocol (docs/segmenter-protocol.md), blocking reads and writes on fds 0 and 1.

const MAGIC = 0x4753424f; // 'OBSG' read as a little-endian u32
const VERSION = 1;
const HELLO = 1, READY = 2, FRAME = 3, RESULT_INSTANCES = 5, ERROR = 6, BYE = 7;
const sleepBuf = new Int32Array(new SharedArrayBuffer(4));

function readExact(n) {
  const buf = Buffer.allocUnsafe(n);
  let off = 0;
  while (off < n) {
    let got;
    try {
      got = fs.readSync(0, buf, off, n - off, null);
    } catch (e) {
      if (e.code === 'EAGAIN') { Atomics.wait(sleepBuf, 0, 0, 1); continue; }
      if (e.code === 'EOF') return null;
      throw e;
    }
    if (got === 0) {
      if (off === 0) return null;
      throw new Error('EOF inside a message');
    }
    off += got;
  }
  return buf;
}

function readMessage() {
  const h = readExact(12);
  if (h === null) return null;
  if (h.readUInt32LE(0) !== MAGIC || h.readUInt16LE(4) !== VERSION)
    throw new Error(`bad message header ${h.subarray(0, 6).toString('hex')}`);
  const type = h.readUInt16LE(6), len = h.readUInt32LE(8);
  const payload = len ? readExact(len) : Buffer.alloc(0);
  if (payload === null) throw new Error('EOF inside a message');
  return { type, payload };
}

function writeAll(buf) {
  let off = 0;
  while (off < buf.length) {
    try {
      off += fs.writeSync(PROTOCOL_FD, buf, off, buf.length - off);
    } catch (e) {
      if (e.code === 'EAGAIN') { Atomics.wait(sleepBuf, 0, 0, 1); continue; }
      throw e;
    }
  }
}

function writeMessage(type, parts) {
  const len = parts.reduce((s, p) => s + p.length, 0);
  const h = Buffer.alloc(12);
  h.writeUInt32LE(MAGIC, 0);
  h.writeUInt16LE(VERSION, 4);
  h.writeUInt16LE(type, 6);
  h.writeUInt32LE(len, 8);
  writeAll(Buffer.concat([h, ...parts], 12 + len));
}

export function encodeInstances(seq, width, height, insts) {
  const head = Buffer.alloc(20);
  head.writeBigUInt64LE(seq, 0);
  head.writeUInt32LE(width, 8);
  head.writeUInt32LE(height, 12);
  head.writeUInt32LE(insts.length, 16);
  const parts = [head];
  for (const inst of insts) {
    const r = Buffer.alloc(28);
    r.writeUInt8(inst.segClass, 0);
    r.writeInt32LE(inst.classId, 4);
    r.writeFloatLE(inst.score, 8);
    r.writeInt32LE(inst.roi[0], 12);
    r.writeInt32LE(inst.roi[1], 16);
    r.writeUInt32LE(inst.roi[2], 20);
    r.writeUInt32LE(inst.roi[3], 24);
    parts.push(r, Buffer.from(inst.mask.buffer, inst.mask.byteOffset, inst.mask.length));
  }
  return parts;
}

function oneLine(s) { return String(s).replace(/\s+/g, ' ').trim(); }

async function serve(args) {
  const first = readMessage();
  if (first === null) return 0;
  if (first.type !== HELLO) throw new Error(`expected HELLO, got message type ${first.type}`);
  const hello = JSON.parse(first.payload.toString('utf8'));
  const fail = (e) => {
    const text = oneLine(e.message ?? e);
    process.stderr.write(`${PROG}: ${text}\n`);
    writeMessage(ERROR, [Buffer.from(text, 'utf8')]);
    return 1;
  };
  let model = null;
  let name = `${PROG} --null`;
  let classes = { obstacle: 'obstacle', traversable: 'traversable', background: 'background' };
  if (!args.null) {
    try {
      model = await YoloSegModel.load(args);
      // The class map needs nc: one forward of a grey frame before READY (also warms ONNX Runtime).
      const w = Number(hello.width) || model.inW, h = Number(hello.height) || model.inH;
      await model.segment(new Uint8Array(w * h * 3).fill(114), w, h);
    } catch (e) {
      return fail(e);
    }
    name = `${PROG} ${path.basename(args.model)} (onnxruntime-node ${model.ort.env.versions?.common ?? ''})`.replace(' )', ')');
    classes = model.readyClasses();
    process.stderr.write(`${PROG}: ${args.model}: input ${model.inW}x${model.inH}, ${model.nc} classes, ` +
      `${[...model.names].map(([i, n]) => `${i}=${n}->${classes[n]}`).join(', ')}; conf ${args.conf}, iou ${args.iou}, ` +
      `max-det ${args.maxDet}, ${args.threads} thread(s)\n`);
  }
  writeMessage(READY, [Buffer.from(JSON.stringify({ protocol: VERSION, name, reply: 'instances', classes }), 'utf8')]);
  for (;;) {
    const msg = readMessage();
    if (msg === null || msg.type === BYE) return 0;
    if (msg.type !== FRAME) throw new Error(`expected FRAME, got message type ${msg.type}`);
    const p = msg.payload;
    const seq = p.readBigUInt64LE(0);
    const width = p.readUInt32LE(16), height = p.readUInt32LE(20), rgbLen = p.readUInt32LE(24), depthLen = p.readUInt32LE(28);
    if (rgbLen !== width * height * 3 || p.length !== 32 + rgbLen + depthLen)
      throw new Error(`FRAME ${seq}: inconsistent lengths`);
    const rgb = new Uint8Array(p.buffer, p.byteOffset + 32, rgbLen);
    let insts = [];
    const t0 = performance.now();
    let ortMs = 0;
    if (model) {
      try {
        ({ instances: insts, ortMs } = await model.segment(rgb, width, height));
      } catch (e) {
        return fail(e);
      }
    }
    if (args.timing)
      process.stderr.write(`${PROG}: frame ${seq} segment_ms=${(performance.now() - t0).toFixed(3)} ort_ms=${ortMs.toFixed(3)}\n`);
    writeMessage(RESULT_INSTANCES, encodeInstances(seq, width, height, insts));
  }
}

async function main() {
  let args;
  try {
    args = parseArgs(process.argv.slice(2));
  } catch (e) {
    if (!(e instanceof UsageError)) throw e;
    process.stderr.write(`${USAGE}\n${PROG}: error: ${e.message}\n`);
    return 2;
  }
  return serve(args);
}

const isMain = process.argv[1] && fs.realpathSync(process.argv[1]) === fs.realpathSync(new URL(import.meta.url).pathname);
if (isMain) {
  main().then((code) => process.exit(code), (e) => {
    process.stderr.write(`${PROG}: ${oneLine(e.stack ?? e)}\n`);
    process.exit(1);
  });
}
