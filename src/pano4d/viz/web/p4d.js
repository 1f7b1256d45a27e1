// pano4d's .p4d decoder in the browser: the format of docs/format.md (versions 2 and 3), read the
// way pano4d.codec.decode reads it.  Bundled into ../vendor/viewer.bundle.js by `npm run build`.
//
//   const s = await decodeP4D(bytes);          // Uint8Array of a whole .p4d file
//   s.frames, s.vertices, s.fps, s.faces       // Uint32Array (F*3), input vertex order
//   s.positions(n, out?)                       // Float32Array (V*3) of frame n, metres
//   s.colors && s.colors(n, out?)              // Float32Array (V*3) sRGB in [0, 1] (version 3, COLR)
//   s.texture                                  // null, or {codec, type, size, uv (F*3*2), video} (TXTR):
//                                              // a <video> plays s.texture.video, frame n the atlas of frame n
//
// Libraries, from the npm registry (licences in ../vendor/):
// - LZMA: the stream's sections are raw LZMA2 (Python's lzma, FORMAT_RAW).  xz-decompress
//   (xz-embedded compiled to WebAssembly, MIT / public domain) decodes .xz files, so each
//   section is wrapped in a minimal .xz container first (a stream header, one block with the
//   LZMA2 filter, an index and a footer; the xz file format 1.2.1) -- no LZMA decoder of our own.
// - Connectivity: Google's Draco decoder (WebAssembly, Apache-2.0) from three.js' examples.
// The code predictor and the decoder's forward pass are this project's own (pano4d.codec.predict
// and pano4d.codec.decode), ported line for line: integers agree bit for bit with Python's, the
// float32 forward pass to well under 0.1 mm.
import { XzReadableStream } from "xz-decompress";
import dracoWrapper from "three/examples/jsm/libs/draco/gltf/draco_wasm_wrapper.js" with { type: "text" };
import dracoWasm from "three/examples/jsm/libs/draco/gltf/draco_decoder.wasm";
import frameWasm from "./frame.wasm";  // built from frame.wat by wabt (build.sh)

export const VERSION = 3;
const READS = [2, 3];
const MAGIC = [0x50, 0x34, 0x44, 0x1a];
const HEADER_LENGTH = 29;
const LIMITS = { frames: 1e6, vertices: 5e7, faces: 1e8, code_size: 1024, hidden1: 8192, hidden2: 8192,
  n_sections: 64 };
const MAX_VALUES = 2e9;
const MAX_Q_CODE = 24;
const FLAG_TEXTURE = 1;  // pano4d.codec.container.FLAG_TEXTURE
const FLAG_UV_PREDICTED = 2;  // pano4d.codec.container.FLAG_UV_PREDICTED

/** A stream the decoder refuses: one line saying what is wrong (the Python decoder's words). */
export class P4DError extends Error {
  constructor(message) {
    super(message);
    this.name = "P4DError";
  }
}
const fail = (msg) => { throw new P4DError(msg); };

// --- CRC32 (the container's and the .xz wrapper's) -------------------------------------------
const CRC_TABLE = (() => {
  const t = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    t[n] = c >>> 0;
  }
  return t;
})();
export function crc32(bytes) {
  let c = 0xffffffff;
  for (let i = 0; i < bytes.length; i++) c = CRC_TABLE[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

// --- the container -----------------------------------------------------------------------
/** Parse and verify the container: {header, sections: Map(tag -> Uint8Array)}. */
export function readContainer(data) {
  const n = data.length;
  if (n < 8 || MAGIC.some((b, i) => data[i] !== b)) fail("not a pano4d .p4d file (bad magic)");
  const dv = new DataView(data.buffer, data.byteOffset, data.byteLength);
  const version = dv.getUint16(4, true), hlen = dv.getUint16(6, true);
  if (!READS.includes(version)) fail(`unsupported .p4d version ${version} (this viewer reads ${READS.join(", ")})`);
  if (hlen !== HEADER_LENGTH) fail(`corrupt header length ${hlen}`);
  if (n < 8 + hlen + 4) fail("truncated file (header)");
  if (crc32(data.subarray(0, 8 + hlen)) !== dv.getUint32(8 + hlen, true)) fail("corrupt header (CRC mismatch)");
  const h = {
    frames: dv.getUint32(8, true), vertices: dv.getUint32(12, true), faces: dv.getUint32(16, true),
    fps: dv.getFloat32(20, true), code_size: dv.getUint16(24, true), hidden1: dv.getUint16(26, true),
    hidden2: dv.getUint16(28, true), q_code: dv.getUint8(30), q_weight: dv.getUint8(31), q_linear: dv.getUint8(32),
    flags: dv.getUint16(33, true), n_sections: dv.getUint16(35, true),
  };
  for (const [name, lim] of Object.entries(LIMITS)) {
    if (!(h[name] >= 1 && h[name] <= lim)) fail(`corrupt header: ${name} = ${h[name]} outside [1, ${lim}]`);
  }
  if (!(h.q_code >= 1 && h.q_code <= MAX_Q_CODE && h.q_weight >= 2 && h.q_weight <= 16 && h.q_linear >= 2
        && h.q_linear <= 16)) fail(`corrupt header: quantisation bits (${h.q_code}, ${h.q_weight}, ${h.q_linear})`);
  if (!(h.fps > 0 && h.fps < 10000)) fail(`corrupt header: fps = ${h.fps}`);
  // flag 1: a TXTR section (texture: UV layout + atlas video, pano4d.codec.texture, readTexture);
  // flag 2: its UV layout's new UVs are predicted (parallelogram), not differences
  if (h.flags & ~(FLAG_TEXTURE | FLAG_UV_PREDICTED)) {
    fail(`unknown header flags 0x${h.flags.toString(16)} (newer pano4d?)`);
  }
  if (h.vertices * h.frames > Math.floor(MAX_VALUES / 3)) fail("corrupt header: frames x vertices too large");
  let pos = 8 + hlen + 4;
  const sections = new Map();
  for (let i = 0; i < h.n_sections; i++) {
    if (pos + 12 > n) fail(`truncated file (section ${i} of ${h.n_sections})`);
    const tag = String.fromCharCode(...data.subarray(pos, pos + 4));
    const length = dv.getUint32(pos + 4, true), crc = dv.getUint32(pos + 8, true);
    pos += 12;
    if (length > n - pos) fail(`truncated file (section '${tag}' claims ${length} bytes, ${n - pos} left)`);
    const payload = data.subarray(pos, pos + length);
    pos += length;
    if (crc32(payload) !== crc) fail(`corrupt section '${tag}' (CRC mismatch)`);
    if (sections.has(tag)) fail(`duplicate section '${tag}'`);
    sections.set(tag, payload);
  }
  if (pos !== n) fail(`${n - pos} trailing bytes after the last section`);
  if (version < 3 && sections.has("COLR")) fail("a version 2 file cannot hold a COLR section");
  if (Boolean(h.flags & FLAG_TEXTURE) !== sections.has("TXTR")) {
    fail("corrupt stream (the texture flag and the TXTR section disagree)");
  }
  if ((h.flags & FLAG_UV_PREDICTED) && !(h.flags & FLAG_TEXTURE)) {
    fail("corrupt stream (a UV-prediction flag without a texture)");
  }
  return { header: h, sections };
}

// --- LZMA: raw LZMA2 inside a minimal .xz file --------------------------------------------
function varint(x) {
  const out = [];
  while (x >= 0x80) {
    out.push((x % 0x80) | 0x80);
    x = Math.floor(x / 0x80);
  }
  out.push(x);
  return out;
}
const le32 = (x) => [x & 0xff, (x >>> 8) & 0xff, (x >>> 16) & 0xff, (x >>> 24) & 0xff];

/** ``raw`` (a raw LZMA2 stream) as a .xz file (no integrity check: the container's CRC32 already
 * covers the section) whose LZMA2 dictionary holds ``expected`` bytes. */
export function xzWrap(raw, expected) {
  let prop = 0;  // the smallest dictionary that holds the whole output (LZMA2's size code)
  while (prop < 40 && (2 | (prop & 1)) * 2 ** (Math.floor(prop / 2) + 11) < expected) prop++;
  const flags = [0x00, 0x00];  // check type: none
  const head = [0xfd, 0x37, 0x7a, 0x58, 0x5a, 0x00, ...flags, ...le32(crc32(flags))];
  const bh = [0x02, 0x00, 0x21, 0x01, prop, 0x00, 0x00, 0x00];  // 12-byte block header: one filter, LZMA2
  const block = [...bh, ...le32(crc32(bh))];
  const pad = (4 - (raw.length % 4)) % 4;
  const index = [0x00, ...varint(1), ...varint(block.length + raw.length), ...varint(expected)];
  while (index.length % 4) index.push(0);
  const indexAll = [...index, ...le32(crc32(index))];
  const back = [...le32(indexAll.length / 4 - 1), ...flags];
  const foot = [...le32(crc32(back)), ...back, 0x59, 0x5a];
  const out = new Uint8Array(head.length + block.length + raw.length + pad + indexAll.length + foot.length);
  let o = 0;
  for (const part of [head, block, raw, new Uint8Array(pad), indexAll, foot]) {
    out.set(part, o);
    o += part.length;
  }
  return out;
}

/** Inverse of pano4d.codec.container.lzma_pack: refuses anything but exactly ``expected`` bytes. */
export async function lzmaUnpack(blob, expected, what) {
  if (blob.length < 8) fail(`corrupt ${what} section (too short)`);
  const dv = new DataView(blob.buffer, blob.byteOffset, 8);
  const size = dv.getUint32(0, true) + 2 ** 32 * dv.getUint32(4, true);
  if (size !== expected) fail(`corrupt ${what} section (holds ${size} bytes, header implies ${expected})`);
  const xz = xzWrap(blob.subarray(8), expected);
  // the bytes as a stream in this thread (a Blob's stream would read them back through the browser's blob store)
  const source = new ReadableStream({ start(c) { c.enqueue(xz); c.close(); } });
  const reader = new XzReadableStream(source).getReader();
  const out = new Uint8Array(expected);
  let got = 0;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      if (got + value.length > expected) {  // more than the header justifies: stop, never grow
        reader.cancel().catch(() => {});
        fail(`corrupt ${what} section (decompresses to more than ${expected} bytes)`);
      }
      out.set(value, got);
      got += value.length;
    }
  } catch (e) {
    if (e instanceof P4DError) throw e;
    fail(`corrupt ${what} section (LZMA: ${e.message || e})`);
  }
  if (got !== expected) fail(`corrupt ${what} section (decompressed to ${got} bytes, expected ${expected})`);
  return out;
}

// --- connectivity ---------------------------------------------------------------------------
let dracoModule = null;
export function draco() {
  if (dracoModule === null) {
    // Emscripten's classic-script wrapper (no ES export), run as such: it defines DracoDecoderModule
    const factory = new Function(`${dracoWrapper}\nreturn DracoDecoderModule;`)();
    dracoModule = factory({ wasmBinary: dracoWasm });
  }
  return dracoModule;
}

async function decodeDraco(blob) {
  const m = await draco();
  const dec = new m.Decoder(), mesh = new m.Mesh();
  try {
    if (dec.GetEncodedGeometryType(blob) !== m.TRIANGULAR_MESH) fail("corrupt CONN section (Draco: not a mesh)");
    const st = dec.DecodeArrayToMesh(blob, blob.byteLength, mesh);
    if (!st.ok() || mesh.ptr === 0) fail(`corrupt CONN section (Draco: ${st.error_msg()})`);
    const nf = mesh.num_faces(), np = mesh.num_points();
    const fptr = m._malloc(nf * 12);
    dec.GetTrianglesUInt32Array(mesh, nf * 12, fptr);
    const faces = new Uint32Array(m.HEAPF32.buffer, fptr, nf * 3).slice();
    m._free(fptr);
    const id = dec.GetAttributeId(mesh, m.POSITION);
    if (id < 0) fail("corrupt CONN section (Draco: no position attribute)");
    const att = dec.GetAttribute(mesh, id);
    if (att.num_components() !== 3) fail("corrupt CONN section (Draco: index digits are not 3)");
    const pptr = m._malloc(np * 12);
    dec.GetAttributeDataArrayForAllPoints(mesh, att, m.DT_FLOAT32, np * 12, pptr);
    const points = new Float32Array(m.HEAPF32.buffer, pptr, np * 3).slice();
    m._free(pptr);
    return { faces, points };
  } catch (e) {
    if (e instanceof P4DError) throw e;
    fail(`corrupt CONN section (Draco: ${e.message || e})`);
  } finally {
    m.destroy(mesh);
    m.destroy(dec);
  }
}

/** {faces (input order, Uint32Array F*3), order (stream vertex -> input vertex, Int32Array V)}. */
async function decodeConnectivity(blob, V, F) {
  if (blob.length === 0) fail("corrupt CONN section (empty)");
  if (blob[0] === 0x49) {  // "I": Draco, the input order riding on the positions
    if (blob.length < 3) fail("corrupt CONN section (too short)");
    const base = blob[1] | (blob[2] << 8);
    if (base !== 256 && base !== 4096) fail("corrupt CONN section (index base)");
    const { faces, points } = await decodeDraco(blob.slice(3));
    if (points.length !== 3 * V || faces.length !== 3 * F) fail("corrupt CONN section (counts differ from the header)");
    const order = new Int32Array(V), seen = new Uint8Array(V);
    for (let i = 0; i < V; i++) {
      const j = Math.round(points[3 * i]) + base * Math.round(points[3 * i + 1])
        + base * base * Math.round(points[3 * i + 2]);
      if (!(j >= 0 && j < V) || seen[j]) fail("corrupt CONN section (vertex order is not a permutation)");
      seen[j] = 1;
      order[i] = j;
    }
    const out = new Uint32Array(3 * F);
    for (let i = 0; i < 3 * F; i++) out[i] = order[faces[i]];
    return { faces: out, order };
  }
  if (blob[0] === 0x4c) {  // "L": zig-zag deltas of the faces, LZMA
    const raw = await lzmaUnpack(blob.subarray(1), F * 12, "CONN");
    const z = new Uint32Array(raw.buffer, raw.byteOffset, 3 * F);
    const out = new Uint32Array(3 * F);
    let s = 0;
    for (let i = 0; i < 3 * F; i++) {
      s += (z[i] >>> 1) ^ -(z[i] & 1);
      if (s < 0 || s >= V) fail("corrupt CONN section (indices out of range)");
      out[i] = s;
    }
    const order = new Int32Array(V);
    for (let i = 0; i < V; i++) order[i] = i;
    return { faces: out, order };
  }
  fail("corrupt CONN section (unknown kind)");
}

// --- code prediction (pano4d.codec.predict) -----------------------------------------------
/** CSR of the parallelograms and earlier neighbours of every vertex, ``faces`` in stream order. */
export function predictor(faces, V) {
  const C = faces.length;  // corners: opposite vertex o of edge (a, b), grouped by the edge's low end
  const lo = new Int32Array(C), hi = new Int32Array(C), opp = new Int32Array(C);
  for (let f = 0; f < C; f += 3) {
    for (let j = 0; j < 3; j++) {
      const o = faces[f + j], a = faces[f + ((j + 1) % 3)], b = faces[f + ((j + 2) % 3)];
      lo[f + j] = a < b ? a : b;
      hi[f + j] = a < b ? b : a;
      opp[f + j] = o;
    }
  }
  const ptr = new Int32Array(V + 1);
  for (let c = 0; c < C; c++) ptr[lo[c] + 1]++;
  for (let v = 0; v < V; v++) ptr[v + 1] += ptr[v];
  const fill = ptr.slice(0, V), byLo = new Int32Array(C);
  for (let c = 0; c < C; c++) byLo[fill[lo[c]]++] = c;
  // records (target, a, b, m) of the parallelograms and (target, j) of the earlier neighbours
  const triT = new Int32Array(C), triA = new Int32Array(C), triB = new Int32Array(C), triM = new Int32Array(C);
  const nbrT = new Int32Array(C), nbrJ = new Int32Array(C);
  let nt = 0, nn = 0;
  for (let v = 0; v < V; v++) {
    const s = ptr[v], e = ptr[v + 1];
    for (let x = s + 1; x < e; x++) {  // the bucket's corners by their edge's high end (insertion sort: a few each)
      const c = byLo[x], h = hi[c];
      let y = x - 1;
      for (; y >= s && hi[byLo[y]] > h; y--) byLo[y + 1] = byLo[y];
      byLo[y + 1] = c;
    }
    for (let x = s; x < e;) {  // each distinct edge (v, h) once, with its corners
      const c1 = byLo[x], h = hi[c1];
      let y = x + 1;
      while (y < e && hi[byLo[y]] === h) y++;
      if (v !== h) { nbrT[nn] = h; nbrJ[nn++] = v; }
      if (y - x === 2) {  // manifold interior edge: a parallelogram for either opposite vertex
        const o1 = opp[c1], o2 = opp[byLo[x + 1]];
        if (o1 > v && o1 > h && o1 > o2) { triT[nt] = o1; triA[nt] = v; triB[nt] = h; triM[nt++] = o2; }
        if (o2 > v && o2 > h && o2 > o1) { triT[nt] = o2; triA[nt] = v; triB[nt] = h; triM[nt++] = o1; }
      }
      x = y;
    }
  }
  const csr = (T, n, cols) => {
    const p = new Int32Array(V + 1);
    for (let i = 0; i < n; i++) p[T[i] + 1]++;
    for (let v = 0; v < V; v++) p[v + 1] += p[v];
    const at = p.slice(0, V), out = cols.map(() => new Int32Array(n));
    for (let i = 0; i < n; i++) {
      const q = at[T[i]]++;
      for (let c = 0; c < cols.length; c++) out[c][q] = cols[c][i];
    }
    return [p, ...out];
  };
  const [triPtr, ta, tb, tm] = csr(triT, nt, [triA, triB, triM]);
  const [nbrPtr, nj] = csr(nbrT, nn, [nbrJ]);
  return { V, triPtr, ta, tb, tm, nbrPtr, nj };
}

/** Residuals ``r`` (column-major, r[c*V + i]) -> codes ``q`` (row-major, stream order), the
 * prediction of every row reading only the rows before it (pano4d.codec.predict._kernel). */
export function reconstruct(P, r, k, hi, what = "CODE") {
  const V = P.V, q = new Int32Array(V * k);
  for (let i = 0; i < V; i++) {
    const t0 = P.triPtr[i], t1 = P.triPtr[i + 1], n0 = P.nbrPtr[i], n1 = P.nbrPtr[i + 1];
    for (let c = 0; c < k; c++) {
      let p = 0, cnt = 0;
      if (t1 > t0) {
        for (let j = t0; j < t1; j++) p += q[P.ta[j] * k + c] + q[P.tb[j] * k + c] - q[P.tm[j] * k + c];
        cnt = t1 - t0;
      } else if (n1 > n0) {
        for (let j = n0; j < n1; j++) p += q[P.nj[j] * k + c];
        cnt = n1 - n0;
      } else if (i > 0) {
        p = q[(i - 1) * k + c];
      }
      if (cnt > 1) p = Math.floor((2 * p + cnt) * (1.0 / (2.0 * cnt)));  // as Python: times the reciprocal
      p = p < 0 ? 0 : p > hi ? hi : p;
      const v = r[c * V + i] + p;
      if (v < 0 || v > hi) fail(`corrupt ${what} section (values out of range)`);
      q[i * k + c] = v;
    }
  }
  return q;
}

// --- the decoder's weights (pano4d.codec.layout) --------------------------------------------
function layout(k, h1, h2, N, qw, ql) {
  return [["dec1.weight", [3, k, h2], qw], ["dec1.bias", [3, h2], 0], ["dec2.weight", [3, h2, h1], qw],
    ["dec2.bias", [3, h1], 0], ["dec3.weight", [3, h1, N], qw], ["dec3.bias", [3, N], 0],
    ["lin.weight", [3, k, N], ql], ["lin.bias", [3, N], 0]];
}
function layoutBytes(specs) {
  let n = 0;
  for (const [, shape, bits] of specs) {
    const count = shape.reduce((a, b) => a * b, 1);
    n += bits ? 4 * (count / shape[shape.length - 1]) + count * (bits <= 8 ? 1 : 2) : 4 * count;
  }
  return n;
}
function unpackWeights(raw, specs, what = "DECW") {
  const w = {}, dv = new DataView(raw.buffer, raw.byteOffset, raw.byteLength);
  let pos = 0;
  for (const [name, shape, bits] of specs) {
    const count = shape.reduce((a, b) => a * b, 1), cols = shape[shape.length - 1], rows = count / cols;
    const a = new Float32Array(count);
    if (bits) {
      const sc = new Float32Array(rows);
      for (let r = 0; r < rows; r++) sc[r] = dv.getFloat32(pos + 4 * r, true);
      pos += 4 * rows;
      const size = bits <= 8 ? 1 : 2, bytes = raw.slice(pos, pos + count * size);  // aligned copy
      const ints = size === 1 ? new Int8Array(bytes.buffer) : new Int16Array(bytes.buffer);  // little-endian
      for (let r = 0, i = 0; r < rows; r++) for (let c = 0; c < cols; c++, i++) a[i] = ints[i] * sc[r];
      pos += count * size;
    } else {
      a.set(new Float32Array(raw.slice(pos, pos + 4 * count).buffer));
      pos += 4 * count;
    }
    for (let i = 0; i < count; i++) if (!Number.isFinite(a[i])) fail(`corrupt ${what} section (${name} not finite)`);
    w[name] = a;
  }
  return w;
}

// --- the per-frame kernel (frame.wat) ----------------------------------------------------
let kernelModule = null;  // Promise of a WebAssembly.Module, or of null where the browser has no WebAssembly SIMD
function kernelCompiled() {
  if (kernelModule === null) {
    kernelModule = WebAssembly.validate(frameWasm) ? WebAssembly.compile(frameWasm).catch(() => null)
      : Promise.resolve(null);
  }
  return kernelModule;
}
/** Start compiling the WebAssembly modules (Draco, the kernel) in the background, before any stream arrives. */
export function warmUp() {
  draco();
  kernelCompiled();
  // xz-decompress instantiates its module on first use: an empty LZMA2 stream does it now
  const empty = xzWrap(new Uint8Array([0]), 0);
  new XzReadableStream(new ReadableStream({ start(c) { c.enqueue(empty); c.close(); } })).getReader().read()
    .catch(() => {});
}
/** An instance of the frame kernel with memory for ``floats`` float32 values, or null. */
async function kernel(floats) {
  const mod = await kernelCompiled();
  if (mod === null || 4 * floats > 2 ** 31) return null;
  const inst = await WebAssembly.instantiate(mod);
  const memory = inst.exports.memory;
  const pages = Math.ceil((4 * floats) / 65536);
  if (pages > memory.buffer.byteLength / 65536) memory.grow(pages - memory.buffer.byteLength / 65536);
  return { memory, frame: inst.exports.frame, dense: inst.exports.dense };
}

// --- the whole stream -------------------------------------------------------------------------
/** A section's codes: per-entry minimum and step (f32 each), then the element width and the
 * LZMA-packed byte planes (pano4d.codec.bitstream). */
function parseCodes(code, k, what) {
  if (code.length < 8 * k + 1) fail(`corrupt ${what} section (too short)`);
  const cdv = new DataView(code.buffer, code.byteOffset, code.byteLength);
  const lo = new Float64Array(k), step = new Float64Array(k);
  for (let c = 0; c < k; c++) {
    lo[c] = cdv.getFloat32(4 * c, true);
    step[c] = cdv.getFloat32(4 * k + 4 * c, true);
    if (!(Number.isFinite(lo[c]) && Number.isFinite(step[c]) && step[c] >= 0)) {
      fail(`corrupt ${what} section (code ranges not finite)`);
    }
  }
  const width = code[8 * k];
  if (width !== 1 && width !== 2 && width !== 4) fail(`corrupt ${what} section (element width)`);
  return { lo, step, width, planes: code.subarray(8 * k + 1) };
}

const COLR_HEAD = 30;  // pano4d.codec.container.COLR_HEAD: <HHHBBBBffffI
const COLOR_SPACE_BT709 = 1;
/** The COLR section (version 3): its head, codes and weights (pano4d.codec.decode._colors). */
function parseColr(blob, V, N) {
  if (blob.length < COLR_HEAD) fail("corrupt COLR section (too short)");
  const dv = new DataView(blob.buffer, blob.byteOffset, blob.byteLength);
  const c = { k: dv.getUint16(0, true), h1: dv.getUint16(2, true), h2: dv.getUint16(4, true), qc: dv.getUint8(6),
    qw: dv.getUint8(7), ql: dv.getUint8(8), space: dv.getUint8(9),
    offset: [dv.getFloat32(10, true), dv.getFloat32(14, true), dv.getFloat32(18, true)],
    scale: dv.getFloat32(22, true), clen: dv.getUint32(26, true) };
  if (c.space !== COLOR_SPACE_BT709) fail(`corrupt COLR section (unknown colour space ${c.space})`);
  for (const [name, val, lo, hi] of [["code_size", c.k, 1, LIMITS.code_size], ["hidden1", c.h1, 1, LIMITS.hidden1],
    ["hidden2", c.h2, 1, LIMITS.hidden2], ["q_code", c.qc, 1, MAX_Q_CODE], ["q_weight", c.qw, 2, 16],
    ["q_linear", c.ql, 2, 16]]) {
    if (!(val >= lo && val <= hi)) fail(`corrupt COLR section (${name} = ${val} outside [${lo}, ${hi}])`);
  }
  if (!(c.offset.every(Number.isFinite) && Number.isFinite(c.scale) && c.scale > 0)) {
    fail("corrupt COLR section (offset or scale not finite, or scale not positive)");
  }
  if (c.clen > blob.length - COLR_HEAD) fail(`corrupt COLR section (codes claim ${c.clen} bytes, ${blob.length - COLR_HEAD} left)`);
  c.codes = parseCodes(blob.subarray(COLR_HEAD, COLR_HEAD + c.clen), c.k, "COLR codes");
  c.weights = blob.subarray(COLR_HEAD + c.clen);
  c.specs = layout(c.k, c.h1, c.h2, N, c.qw, c.ql);
  return c;
}

/**
 * One set of decoded trajectories (the geometry's, or the colour's): the codes reconstructed,
 * the hidden layers run once for every vertex, and frame(n, out) one small product per vertex.
 */
async function trajectories(pred, order, cd, planes, wraw, specs, V, N, k, h1, h2, qc, offset, scale, whatCode,
  whatW, overflowMsg) {
  // byte planes -> zig-zag values -> signed residuals, column-major (all vertices of entry 0 first)
  const width = cd.width, count = V * k, r = new Float64Array(count);
  for (let i = 0; i < count; i++) {
    let z = 0;
    for (let b = width - 1; b >= 0; b--) z = z * 256 + planes[b * count + i];
    r[i] = z % 2 ? -(z + 1) / 2 : z / 2;
  }
  const q = reconstruct(pred, r, k, 2 ** qc, whatCode);
  const C = new Float32Array(V * k);  // codes in input order
  for (let i = 0; i < V; i++) {
    const dst = order[i] * k;
    for (let c = 0; c < k; c++) C[dst + c] = q[i * k + c] * cd.step[c] + cd.lo[c];
  }
  const w = unpackWeights(wraw, specs, whatW);
  // Hidden state, computed once: per vertex i a row of S = 3 hp + kp floats,
  // [h_x(i) | h_y(i) | h_z(i) | C(i)] with h_c = relu(relu(C W1_c + b1_c) W2_c + b2_c), each block
  // padded to a multiple of 4 floats for the SIMD kernel (frame.wat).
  const hp = Math.ceil(h1 / 4) * 4, kp = Math.ceil(k / 4) * 4, h2p = Math.ceil(h2 / 4) * 4, S = 3 * hp + kp;
  // float offsets in the kernel's memory: feat, wts, res, then the hidden layers' scratch
  const oW = V * S, oR = oW + 3 * hp + 3 * kp, oT = oR + 3 * V, oW1 = oT + V * h2p, oB1 = oW1 + k * h2p;
  const oW2 = oB1 + h2p, oB2 = oW2 + h2 * hp, total = oB2 + hp;
  const kern = await kernel(total);
  const mem = kern ? new Float32Array(kern.memory.buffer) : new Float32Array(oR);
  const feat = mem.subarray(0, V * S), wts = mem.subarray(oW, oW + 3 * hp + 3 * kp);
  const res = kern ? mem.subarray(oR, oR + 3 * V) : null;
  for (let i = 0; i < V; i++) for (let c = 0; c < k; c++) feat[i * S + 3 * hp + c] = C[i * k + c];
  for (let ch = 0; ch < 3; ch++) {
    const W1 = w["dec1.weight"].subarray(ch * k * h2, (ch + 1) * k * h2), b1 = w["dec1.bias"].subarray(ch * h2);
    const W2 = w["dec2.weight"].subarray(ch * h2 * h1, (ch + 1) * h2 * h1), b2 = w["dec2.bias"].subarray(ch * h1);
    if (kern) {  // the two layers in WebAssembly SIMD, weights padded to multiples of 4 columns
      mem.fill(0, oW1, total);
      for (let c = 0; c < k; c++) mem.set(W1.subarray(c * h2, (c + 1) * h2), oW1 + c * h2p);
      mem.set(b1.subarray(0, h2), oB1);
      for (let c = 0; c < h2; c++) mem.set(W2.subarray(c * h1, (c + 1) * h1), oW2 + c * hp);
      mem.set(b2.subarray(0, h1), oB2);
      kern.dense(4 * 3 * hp, V, k, 4 * S, 4 * oW1, 4 * oB1, h2p, 4 * oT, 4 * h2p);
      kern.dense(4 * oT, V, h2, 4 * h2p, 4 * oW2, 4 * oB2, hp, 4 * ch * hp, 4 * S);
      continue;
    }
    const t1 = new Float32Array(h2);
    for (let i = 0; i < V; i++) {
      const ci = i * k, fi = i * S + ch * hp;
      for (let j = 0; j < h2; j++) t1[j] = b1[j];
      for (let c = 0; c < k; c++) {
        const x = C[ci + c], row = c * h2;
        for (let j = 0; j < h2; j++) t1[j] += x * W1[row + j];
      }
      for (let j = 0; j < h2; j++) if (t1[j] < 0) t1[j] = 0;
      for (let j = 0; j < h1; j++) feat[fi + j] = b2[j];
      for (let c = 0; c < h2; c++) {
        const x = t1[c], row = c * h1;
        if (x !== 0) for (let j = 0; j < h1; j++) feat[fi + j] += x * W2[row + j];
      }
      for (let j = 0; j < h1; j++) if (feat[fi + j] < 0) feat[fi + j] = 0;
    }
  }
  // per frame: the columns of W3 and L of frame n, scaled, and their bias
  const W3 = w["dec3.weight"], L = w["lin.weight"], b3 = w["dec3.bias"], lb = w["lin.bias"];
  const bias = new Float32Array(3);
  function frameWeights(n) {
    for (let ch = 0; ch < 3; ch++) {
      for (let j = 0; j < h1; j++) wts[ch * hp + j] = W3[(ch * h1 + j) * N + n] * scale;
      for (let c = 0; c < k; c++) wts[3 * hp + ch * kp + c] = L[(ch * k + c) * N + n] * scale;
      bias[ch] = (b3[ch * N + n] + lb[ch * N + n]) * scale + offset[ch];
    }
  }
  function scalarFrame(out) {  // the kernel's arithmetic in plain JavaScript (no WebAssembly SIMD)
    for (let i = 0, fi = 0; i < V; i++, fi += S) {
      for (let ch = 0; ch < 3; ch++) {
        let s = bias[ch];
        for (let j = 0; j < h1; j++) s += feat[fi + ch * hp + j] * wts[ch * hp + j];
        for (let c = 0; c < k; c++) s += feat[fi + 3 * hp + c] * wts[3 * hp + ch * kp + c];
        out[3 * i + ch] = s;
      }
    }
  }
  function frame(n, out) {
    n = n | 0;
    if (n < 0 || n >= N) throw new RangeError(`frame ${n} outside the ${N} frames of the stream`);
    if (out === undefined) out = new Float32Array(V * 3);
    frameWeights(n);
    if (kern) {
      kern.frame(0, V, hp, kp, 4 * oW, bias[0], bias[1], bias[2], 4 * oR);
      out.set(res);
    } else {
      scalarFrame(out);
    }
    for (let i = 0; i < 3 * V; i++) if (!Number.isFinite(out[i])) fail(overflowMsg);
    return out;
  }
  // A forged stream whose output overflows float32 is refused by verify(): a bound on every
  // frame's |value| from the features' largest magnitudes (O(V S + N S)), and the frames the
  // bound cannot clear decoded and checked.
  function verify() {
    const fmax = new Float64Array(S);
    for (let i = 0; i < V * S; i += S) for (let j = 0; j < S; j++) fmax[j] = Math.max(fmax[j], Math.abs(feat[i + j]));
    for (let n = 0; n < N; n++) {
      frameWeights(n);
      let bound = 0;
      for (let ch = 0; ch < 3; ch++) {
        let b = Math.abs(bias[ch]);
        for (let j = 0; j < h1; j++) b += fmax[ch * hp + j] * Math.abs(wts[ch * hp + j]);
        for (let c = 0; c < k; c++) b += fmax[3 * hp + c] * Math.abs(wts[3 * hp + ch * kp + c]);
        bound = Math.max(bound, b);
      }
      if (!(bound < 1e38)) frame(n);
    }
  }
  return { frame, verify, simd: kern !== null };
}

// BT.709 Y'CbCr -> R'G'B' (pano4d.ops.color.ycbcr_to_rgb)
const KR = 0.2126, KB = 0.0722, KG = 1 - KR - KB;
const TXTR_HEAD = 8;  // pano4d.codec.texture.TXTR_HEAD: <BHBI
const TXTR_CODECS = { 1: "H.264", 2: "HEVC", 3: "AV1", 4: "VP9" };
const TXTR_TYPES = { 1: "video/mp4", 2: "video/mp4", 3: "video/webm", 4: "video/webm" };

/** The TXTR section (pano4d.codec.texture.read_texture): {codec, type, size, uv: Float32Array
 * (F * 3 * 2, per corner of ``faces``, v = 0 at the image's bottom), video: Uint8Array (the file)};
 * ``predicted``: the header's FLAG_UV_PREDICTED (how the new UVs are coded). */
export async function readTexture(blob, faces, predicted) {
  if (blob.length < TXTR_HEAD) fail("corrupt TXTR section (too short)");
  const dv = new DataView(blob.buffer, blob.byteOffset, blob.byteLength);
  const cid = dv.getUint8(0), size = dv.getUint16(1, true), bits = dv.getUint8(3), ulen = dv.getUint32(4, true);
  if (!(cid in TXTR_CODECS)) fail(`corrupt TXTR section (unknown video codec ${cid})`);
  if (size % 2 || size < 2 || size > 8192 || bits < 1 || bits > 16) {
    fail(`corrupt TXTR section (atlas side ${size}, UV bits ${bits})`);
  }
  if (ulen > blob.length - TXTR_HEAD) fail(`corrupt TXTR section (UV layout claims ${ulen} bytes)`);
  const ub = blob.subarray(TXTR_HEAD, TXTR_HEAD + ulen);
  const nc = faces.length;
  if (ub.length < 8) fail("corrupt TXTR section (UV layout too short)");
  const udv = new DataView(ub.buffer, ub.byteOffset, 8);
  const raw8 = udv.getUint32(0, true) + 2 ** 32 * udv.getUint32(4, true);
  const rest = raw8 - nc;
  if (rest < 0 || rest % 4 || rest / 4 > nc) {
    fail(`corrupt TXTR section (UV layout of ${raw8} bytes for ${nc} corners)`);
  }
  const raw = await lzmaUnpack(ub, raw8, "TXTR UV");
  const nUv = rest / 4;
  // per corner the rank of its UV among its vertex's (order of first appearance: one above the
  // vertex's highest so far brings the next new UV) -- pano4d.codec.texture.pack_uv
  const seen = new Map();  // vertex -> [UV index of rank 0, 1, ...]
  const cuv = new Int32Array(nc);  // each corner's UV index
  const firstCorner = new Int32Array(nUv);
  let next = 0;
  for (let i = 0; i < nc; i++) {
    const w = raw[i], vert = faces[i];
    let list = seen.get(vert);
    if (list === undefined) seen.set(vert, (list = []));
    if (w > list.length) fail("corrupt TXTR section (a corner takes a UV its vertex does not have yet)");
    if (w === list.length) {
      if (next >= nUv) fail("corrupt TXTR section (UV counts do not add up)");
      firstCorner[next] = i;
      list.push(next++);
    }
    cuv[i] = list[w];
  }
  if (next !== nUv) fail("corrupt TXTR section (UV counts do not add up)");
  // then the new UVs in two byte planes each (high bytes of u then v, low bytes likewise): with
  // the flag, zigzag residuals of pano4d.codec.texture.uv_predictors' prediction, else
  // differences from the previous new UV; both modulo 2^16
  const p = nc, us = new Int32Array(2 * nUv);
  const word = (j, c) => (raw[p + c * nUv + j] << 8) | raw[p + (2 + c) * nUv + j];
  if (predicted) {
    const edges = new Map();  // UV edge (lo * nUv + hi) -> [face, third UV, ...] in face order
    for (let g = 0; g < nc / 3; g++) {
      for (let k = 0; k < 3; k++) {
        const x = cuv[3 * g + k], y = cuv[3 * g + (k + 1) % 3], t = cuv[3 * g + (k + 2) % 3];
        const key = x < y ? x * nUv + y : y * nUv + x;
        let l = edges.get(key);
        if (l === undefined) edges.set(key, (l = []));
        l.push(g, t);
      }
    }
    for (let j = 0; j < nUv; j++) {
      const i = firstCorner[j], f = (i / 3) | 0, k = i % 3;
      const a = cuv[3 * f + (k + 1) % 3], b = cuv[3 * f + (k + 2) % 3];
      let pu = 0, pv = 0;
      if (a < j && b < j) {
        let c = -1;
        const l = edges.get(a < b ? a * nUv + b : b * nUv + a);
        for (let e = 0; e < l.length; e += 2) {
          if (l[e] !== f && l[e + 1] < j) { c = l[e + 1]; break; }
        }
        if (c >= 0) {
          pu = us[2 * a] + us[2 * b] - us[2 * c];
          pv = us[2 * a + 1] + us[2 * b + 1] - us[2 * c + 1];
        } else {
          pu = (us[2 * a] + us[2 * b]) >> 1;
          pv = (us[2 * a + 1] + us[2 * b + 1]) >> 1;
        }
      } else if (a < j || b < j) {
        const o = a < j ? a : b;
        pu = us[2 * o];
        pv = us[2 * o + 1];
      } else if (j > 0) {
        pu = us[2 * j - 2];
        pv = us[2 * j - 1];
      }
      const zu = word(j, 0), zv = word(j, 1);
      us[2 * j] = (pu + ((zu >>> 1) ^ -(zu & 1))) & 0xffff;
      us[2 * j + 1] = (pv + ((zv >>> 1) ^ -(zv & 1))) & 0xffff;
    }
  } else {
    let u = 0, v = 0;
    for (let j = 0; j < nUv; j++) {
      u = (u + word(j, 0)) & 0xffff;
      v = (v + word(j, 1)) & 0xffff;
      us[2 * j] = u;
      us[2 * j + 1] = v;
    }
  }
  const q = 2 ** bits - 1, uv = new Float32Array(2 * nc);
  for (let i = 0; i < nc; i++) {
    uv[2 * i] = us[2 * cuv[i]] / q;
    uv[2 * i + 1] = us[2 * cuv[i] + 1] / q;
  }
  return { codec: TXTR_CODECS[cid], type: TXTR_TYPES[cid], size, uv, video: blob.subarray(TXTR_HEAD + ulen) };
}

function yccToRgb(ycc, out) {
  for (let i = 0; i < ycc.length; i += 3) {
    const y = ycc[i], cb = ycc[i + 1], cr = ycc[i + 2];
    const r = y + 2 * (1 - KR) * cr, b = y + 2 * (1 - KB) * cb;
    const g = (y - KR * r - KB * b) / KG;
    out[i] = r < 0 ? 0 : r > 1 ? 1 : r;
    out[i + 1] = g < 0 ? 0 : g > 1 ? 1 : g;
    out[i + 2] = b < 0 ? 0 : b > 1 ? 1 : b;
  }
  return out;
}

/**
 * Decode a .p4d stream.  The hidden layers run once for every vertex here; each frame is then
 * one small product per vertex (positions(), and colors() where the stream has colour).
 * @param {Uint8Array} data the file's bytes
 * @param {{verify?: boolean}} options verify: false leaves the overflow check to the caller (verify())
 * @returns {Promise<{header, frames, vertices, fps, faces: Uint32Array, positions: Function,
 *   colors: Function|null, verify: Function}>}
 */
// --- segments (version 4): a table, then one version-3 stream per segment ---------------------
const VERSION_SEGMENTS = 4, SEG_HEAD = 10, SEG_ENTRY = 12, MAX_SEGMENTS = 4096;

/** The segments of a stream, as pano4d.codec.container.segments_of: [{start, frames, data}]
 * (one for a version 2 or 3 file). Every entry is checked before anything is decoded. */
export function readSegments(data) {
  const n = data.length;
  if (n < 8 || MAGIC.some((b, i) => data[i] !== b)) fail("not a pano4d .p4d file (bad magic)");
  const dv = new DataView(data.buffer, data.byteOffset, data.byteLength);
  const version = dv.getUint16(4, true), hlen = dv.getUint16(6, true);
  if (version !== VERSION_SEGMENTS) return [{ start: 0, frames: readContainer(data).header.frames, data }];
  if (hlen !== SEG_HEAD) fail(`corrupt header length ${hlen}`);
  if (n < 8 + hlen + 4) fail("truncated file (header)");
  if (crc32(data.subarray(0, 8 + hlen)) !== dv.getUint32(8 + hlen, true)) fail("corrupt header (CRC mismatch)");
  const count = dv.getUint16(8, true), frames = dv.getUint32(10, true), fps = dv.getFloat32(14, true);
  if (!(count >= 2 && count <= MAX_SEGMENTS)) fail(`corrupt header: ${count} segments outside [2, ${MAX_SEGMENTS}]`);
  if (!(frames >= 1 && frames <= LIMITS.frames && fps > 0 && fps < 10000)) {
    fail(`corrupt header: frames = ${frames}, fps = ${fps}`);
  }
  let pos = 8 + hlen + 4;
  const tlen = count * SEG_ENTRY;
  if (pos + tlen + 4 > n) fail(`truncated file (segment table of ${count} entries)`);
  if (crc32(data.subarray(pos, pos + tlen)) !== dv.getUint32(pos + tlen, true)) {
    fail("corrupt segment table (CRC mismatch)");
  }
  const table = pos;
  pos += tlen + 4;
  const out = [];
  let start = 0;
  for (let k = 0; k < count; k++) {
    const a = dv.getUint32(table + k * SEG_ENTRY, true), c = dv.getUint32(table + k * SEG_ENTRY + 4, true);
    const length = dv.getUint32(table + k * SEG_ENTRY + 8, true);
    if (a !== start || c < 1) {
      fail(`corrupt segment table (segment ${k} starts at frame ${a} with ${c} frames, expected to start at ${start})`);
    }
    if (length > n - pos) fail(`truncated file (segment ${k} claims ${length} bytes, ${n - pos} left)`);
    const sub = data.subarray(pos, pos + length);
    let h;
    try {
      h = readContainer(sub).header;
    } catch (e) {
      fail(`segment ${k}: ${e.message}`);
    }
    if (h.frames !== c || Math.abs(h.fps - fps) > 1e-3 * fps) {
      fail(`corrupt segment table (segment ${k}: ${c} frames at ${fps} fps, its stream ${h.frames} at ${h.fps})`);
    }
    out.push({ start: a, frames: c, data: sub });
    start += c;
    pos += length;
  }
  if (start !== frames) fail(`corrupt segment table (segments hold ${start} frames, the header ${frames})`);
  if (pos !== n) fail(`${n - pos} trailing bytes after the last segment`);
  return out;
}

/** Decode a .p4d stream: {header, frames, vertices, fps, faces, positions(n[, out]), colors(n[, out]) | null,
 * verify(), simd, timings, segments: [{start, frames, vertices, faces}], segmentOf(n)}. A stream in
 * segments (each its own mesh) gives each frame its segment's positions (3 * segments[k].vertices
 * floats); ``vertices`` and ``faces`` are the first segment's. */
export async function decodeP4D(data, options = {}) {
  if (!(data instanceof Uint8Array)) data = new Uint8Array(data);
  const segs = readSegments(data);
  const parts = [];
  for (const s of segs) {  // one after another: the cores go to one segment's kernels at a time
    try {
      parts.push(await decodeOne(s.data, options));
    } catch (e) {
      if (segs.length === 1 || !(e instanceof P4DError)) throw e;
      fail(`segment ${parts.length}: ${e.message}`);
    }
  }
  const first = parts[0];
  const segments = segs.map((s, k) => ({ start: s.start, frames: s.frames, vertices: parts[k].vertices,
    faces: parts[k].faces, texture: parts[k].texture }));
  const T = segs[segs.length - 1].start + segs[segs.length - 1].frames;
  const segmentOf = (n) => {
    let k = segments.length - 1;
    while (k > 0 && segments[k].start > n) k--;
    return k;
  };
  if (parts.length === 1) return { ...first, segments, segmentOf };
  const timings = {};
  parts.forEach((p, k) => { for (const [key, v] of Object.entries(p.timings)) timings[`segment${k}_${key}`] = v; });
  const at = (n) => { const k = segmentOf(n); return [parts[k], n - segments[k].start]; };
  return { header: first.header, frames: T, vertices: first.vertices, fps: first.fps, faces: first.faces,
    positions: (n, out) => { const [p, j] = at(n); return p.positions(j, out); },
    colors: parts.every((p) => p.colors) ? (n, out) => { const [p, j] = at(n); return p.colors(j, out); } : null,
    verify: () => parts.forEach((p) => p.verify()), simd: first.simd, timings, segments, segmentOf };
}

async function decodeOne(data, options) {
  const timings = {}, clock = (() => {
    let t = performance.now();
    return (name) => { const now = performance.now(); timings[name] = now - t; t = now; };
  })();
  const { header: h, sections } = readContainer(data);
  clock("container");
  for (const tag of ["NORM", "CONN", "CODE", "DECW"]) if (!sections.has(tag)) fail(`missing section ${tag}`);
  const V = h.vertices, N = h.frames, k = h.code_size, h1 = h.hidden1, h2 = h.hidden2;
  const normB = sections.get("NORM");
  if (normB.length !== 16) fail("corrupt NORM section");
  const norm = new DataView(normB.buffer, normB.byteOffset, 16);
  const offset = [0, 1, 2].map((i) => norm.getFloat32(4 * i, true)), scale = norm.getFloat32(12, true);
  if (!(offset.every(Number.isFinite) && Number.isFinite(scale) && scale > 0)) {
    fail("corrupt NORM section (offset or scale not finite, or scale not positive)");
  }
  const cd = parseCodes(sections.get("CODE"), k, "CODE");
  const specs = layout(k, h1, h2, N, h.q_weight, h.q_linear);
  const col = sections.has("COLR") ? parseColr(sections.get("COLR"), V, N) : null;
  // Draco and the LZMA sections at once: the WebAssembly modules compile in the background
  const [{ faces, order }, planes, wraw, cplanes, cwraw] = await Promise.all([
    decodeConnectivity(sections.get("CONN"), V, h.faces),
    lzmaUnpack(cd.planes, V * k * cd.width, "CODE"),
    lzmaUnpack(sections.get("DECW"), layoutBytes(specs), "DECW"),
    col ? lzmaUnpack(col.codes.planes, V * col.k * col.codes.width, "COLR codes") : null,
    col ? lzmaUnpack(col.weights, layoutBytes(col.specs), "COLR weights") : null]);
  clock("connectivity_and_lzma");
  // stream order -> faces in stream indexing for the predictor
  const inv = new Int32Array(V);
  for (let i = 0; i < V; i++) inv[order[i]] = i;
  const fs = new Int32Array(faces.length);
  for (let i = 0; i < faces.length; i++) fs[i] = inv[faces[i]];
  const pred = predictor(fs, V);
  clock("predictor");
  const geo = await trajectories(pred, order, cd, planes, wraw, specs, V, N, k, h1, h2, h.q_code, offset, scale,
    "CODE", "DECW", "corrupt stream (decoded positions overflow: weights or scale out of any real range)");
  clock("geometry");
  let colors = null, colorVerify = () => {};
  if (col) {
    const ct = await trajectories(pred, order, col.codes, cplanes, cwraw, col.specs, V, N, col.k, col.h1, col.h2,
      col.qc, col.offset, col.scale, "COLR codes", "COLR weights", "corrupt COLR section (decoded colours overflow)");
    const ycc = new Float32Array(3 * V);
    colors = (n, out) => yccToRgb(ct.frame(n, ycc), out === undefined ? new Float32Array(3 * V) : out);
    colorVerify = ct.verify;
    clock("colour");
  }
  const texture = sections.has("TXTR") ? await readTexture(sections.get("TXTR"), faces,
    Boolean(h.flags & FLAG_UV_PREDICTED)) : null;
  if (texture) clock("texture_layout");
  const positions = geo.frame;
  const verify = () => { geo.verify(); colorVerify(); };
  if (options.verify !== false) verify();
  if (options.verify !== false) clock("overflow_check");
  return { header: h, frames: N, vertices: V, fps: h.fps, faces, positions, colors, texture, verify, simd: geo.simd,
    timings };
}
