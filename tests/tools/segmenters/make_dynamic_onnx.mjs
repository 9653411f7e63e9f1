// Writes a copy of an ONNX model whose first graph input has dynamic dims: every dim_value of
// its shape becomes a dim_param ("batch", "height", "width" for NCHW), as Ultralytics'
// `export dynamic=True` declares them. Only the input's declared shape changes (the graph, the
// weights and the metadata are copied byte for byte), so the same frames must give the same
// instances. Test helper of onnx_yolo_seg_test:  node make_dynamic_onnx.mjs IN.onnx OUT.onnx
import fs from 'node:fs';

function varint(buf, pos) {
  let v = 0, shift = 0, b;
  do { b = buf[pos++]; v += (b & 0x7f) * 2 ** shift; shift += 7; } while (b & 0x80);
  return [v, pos];
}
function encVarint(v) {
  const out = [];
  do { let b = v % 128; v = Math.floor(v / 128); if (v > 0) b |= 0x80; out.push(b); } while (v > 0);
  return Buffer.from(out);
}
//! [{field, wire, bytes (the whole field, key included), body (wire 2: the payload)}]
function fields(buf) {
  const out = [];
  let pos = 0;
  while (pos < buf.length) {
    const start = pos;
    let key;
    [key, pos] = varint(buf, pos);
    const field = Math.floor(key / 8), wire = key & 7;
    let body = null;
    if (wire === 0) [, pos] = varint(buf, pos);
    else if (wire === 1) pos += 8;
    else if (wire === 5) pos += 4;
    else if (wire === 2) { let len; [len, pos] = varint(buf, pos); body = buf.subarray(pos, pos + len); pos += len; }
    else throw new Error(`wire type ${wire}`);
    out.push({ field, wire, bytes: buf.subarray(start, pos), body });
  }
  return out;
}
const lenField = (field, body) => Buffer.concat([encVarint(field * 8 + 2), encVarint(body.length), body]);
//! Rewrites the wire-2 fields numbered `field` (the first only when `first`) with f(body).
function rewrite(buf, field, f, first = false) {
  let done = false;
  return Buffer.concat(fields(buf).map((x) => {
    if (x.field !== field || x.wire !== 2 || (first && done)) return x.bytes;
    done = true;
    return lenField(field, f(x.body));
  }));
}
const names = ['batch', 'channels', 'height', 'width'];
let dimIndex = 0;
const dim = (d) => {
  const i = dimIndex++;
  if (i === 1) return d; // keep the 3 channels
  const rest = fields(d).filter((x) => x.field !== 1 && x.field !== 2).map((x) => x.bytes);
  return Buffer.concat([lenField(2, Buffer.from(names[i] ?? `d${i}`)), ...rest]);
};
const [input, output] = process.argv.slice(2);
const model = fs.readFileSync(input);
// ModelProto.graph (7) > GraphProto.input (11, the first) > ValueInfoProto.type (2) >
// TypeProto.tensor_type (1) > Tensor.shape (2) > TensorShapeProto.dim (1, each).
const out = rewrite(model, 7, (g) => rewrite(g, 11, (vi) => rewrite(vi, 2, (t) => rewrite(t, 1, (tt) =>
  rewrite(tt, 2, (shape) => rewrite(shape, 1, dim)))), true));
fs.writeFileSync(output, out);
