// pano4d's offline viewer: plays a .p4d stream embedded in the page, decoded in the page (p4d.js).
// Built into ../vendor/viewer.bundle.js (three.js and the decoders inlined) by `npm run build`; the
// page works from file:// with no network.  In the page:
//   <script id="pano4d-stream" type="application/octet-stream">base64 of the .p4d file</script>
//   <script id="pano4d-data" type="application/json">
//     {title, up, reference, names[T] | null, scans: ["viewer_scans/frame_0000.js", ...] | null}
// A scan file calls window.pano4dScan(index, {vertices, faces, origin, step[, colors]}) (uint16
// positions, position = origin + q * step, uint32 faces, uint8 RGB colours, base64).
// For tests and for anyone embedding the page: window.pano4d = {ready, error, frames, vertices,
// fps, positions(n) -> Float32Array (V*3, metres), colors(n) -> Float32Array (V*3, sRGB in [0, 1])
// or null (a stream without colour), decode(bytes) -> Promise of a decoded stream}.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { MeshoptDecoder } from "three/examples/jsm/libs/meshopt_decoder.module.js";
import { decodeP4D, warmUp } from "./p4d.js";

const errors = (window.pano4dErrors = window.pano4dErrors || []);
window.addEventListener("error", (e) => errors.push(String(e.message || e)));
window.addEventListener("unhandledrejection", (e) => errors.push(String(e.reason)));

function bytes(b64) {
  const s = atob(b64);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}
const u16 = (b64) => new Uint16Array(bytes(b64).buffer);
const u32 = (b64) => new Uint32Array(bytes(b64).buffer);

function dequantise(q, origin, step, out) {
  for (let i = 0; i < q.length; i += 3) {
    out[i] = origin[0] + q[i] * step[0];
    out[i + 1] = origin[1] + q[i + 1] * step[1];
    out[i + 2] = origin[2] + q[i + 2] * step[2];
  }
  return out;
}

// Loads sequence.glb or sequence.meshopt.glb (any glTF) with three.js' GLTFLoader and its
// MeshoptDecoder: {meshes, morphTargets, animations, vertices}; with ``frame``, also the first
// mesh's world positions with morph target ``frame`` at weight 1 (base64 float32, V*3).
async function checkGLB(url, frame) {
  const gltf = await new GLTFLoader().setMeshoptDecoder(MeshoptDecoder).loadAsync(url);
  let meshes = 0, morphs = 0, vertices = 0, first = null;
  gltf.scene.updateMatrixWorld(true);
  gltf.scene.traverse((o) => {
    if (o.isMesh) {
      meshes++;
      vertices += o.geometry.attributes.position.count;
      morphs += (o.geometry.morphAttributes.position || []).length;
      if (first === null) first = o;
    }
  });
  const tracks = gltf.animations.map((a) => ({ name: a.name, duration: a.duration, tracks: a.tracks.length }));
  const out = { meshes, morphTargets: morphs, animations: tracks, vertices };
  if (frame !== undefined && first !== null) {
    const pos = first.geometry.attributes.position, d = first.geometry.morphAttributes.position[frame];
    const rel = first.geometry.morphTargetsRelative !== false;
    const p = new Float32Array(pos.count * 3), v = new THREE.Vector3();
    for (let i = 0; i < pos.count; i++) {
      v.set(pos.getX(i), pos.getY(i), pos.getZ(i));
      if (rel) v.add(new THREE.Vector3(d.getX(i), d.getY(i), d.getZ(i)));
      else v.set(d.getX(i), d.getY(i), d.getZ(i));
      v.applyMatrix4(first.matrixWorld);
      p[3 * i] = v.x; p[3 * i + 1] = v.y; p[3 * i + 2] = v.z;
    }
    const u = new Uint8Array(p.buffer);
    let s = "";
    for (let i = 0; i < u.length; i += 8192) s += String.fromCharCode.apply(null, u.subarray(i, i + 8192));
    out.positions = btoa(s);
  }
  return out;
}

// The correspondence texture: a fixed colour per vertex from its position on the reference frame,
// hue from the position in the box, modulated by a 3-D checker of ``cell`` metres
// (pano4d.viz.track.reference_texture, the same colours as the report's pictures).
function referenceTexture(p, cell = 0.08) {
  const V = p.length / 3, lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i++) {
    lo[i % 3] = Math.min(lo[i % 3], p[i]);
    hi[i % 3] = Math.max(hi[i % 3], p[i]);
  }
  const out = new Float32Array(3 * V);
  for (let i = 0; i < V; i++) {
    let sum = 0;
    for (let c = 0; c < 3; c++) sum += Math.floor((p[3 * i + c] - lo[c]) / cell);
    const m = 0.55 + 0.45 * (((sum % 2) + 2) % 2);
    for (let c = 0; c < 3; c++) {
      const base = 0.2 + (0.7 * (p[3 * i + c] - lo[c])) / Math.max(hi[c] - lo[c], 1e-12);
      out[3 * i + c] = Math.min(1, Math.max(0, base * m));
    }
  }
  return out;
}

// three.js takes vertex colours as linear values (its output is sRGB): sRGB colours (the captured
// ones, the scans', the correspondence texture's) are linearised first, as a texture in
// THREE.SRGBColorSpace is, so a vertex colour and a texel of the same sRGB value look the same
const SRGB_LUT = new Float32Array(256).map((_, i) => {
  const c = i / 255;
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
});
function srgbToLinear(src, out = new Float32Array(src.length)) {
  for (let i = 0; i < src.length; i++) {
    const c = Math.min(1, Math.max(0, src[i]));
    out[i] = c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  }
  return out;
}

function showMessage(text) {
  const el = document.getElementById("message");
  if (el !== null) {
    el.textContent = text;
    el.style.display = "block";
  }
}

async function start() {
  const el = document.getElementById("pano4d-data");
  if (el === null) return;  // a page that only uses checkGLB
  const data = JSON.parse(el.textContent);
  const api = window.pano4d;
  api.startMs = performance.now();
  const text = document.getElementById("pano4d-stream").textContent.replace(/\s+/g, "");
  const got = await decodeP4D(bytes(text), { verify: false }).then((s) => ({ s }), (e) => ({ e }));
  if (got.e !== undefined) {
    api.error = String(got.e.message || got.e);
    showMessage(`cannot play this stream: ${api.error}`);
    return;
  }
  const stream = got.s;
  api.decodedMs = performance.now();
  try {
    play(data, api, stream);
  } catch (e) {  // a frame the stream cannot give (a forged stream that overflows)
    api.error = String(e.message || e);
    api.ready = false;
    showMessage(`cannot play this stream: ${api.error}`);
  }
}

function play(data, api, stream) {
  const T = stream.frames, V = stream.vertices, segs = stream.segments;
  Object.assign(api, { frames: T, vertices: V, fps: stream.fps, positions: (n, out) => stream.positions(n, out),
    colors: stream.colors ? (n, out) => stream.colors(n, out) : null, timings: stream.timings, simd: stream.simd,
    segments: segs.length, segmentOf: stream.segmentOf });
  const ref = Math.min(Math.max(data.reference | 0, 0), T - 1);
  // per segment (a stream in segments: each its own mesh), the correspondence texture of its
  // reference frame and the buffers of its size, made when the segment is first shown
  const refs = Array.isArray(data.references) ? data.references : null;
  const textures = {};
  function textureOf(k) {
    if (textures[k] === undefined) {
      const s = segs[k], r = refs && Number.isInteger(refs[k]) ? refs[k] : (stream.segmentOf(ref) === k ? ref : s.start);
      textures[k] = srgbToLinear(referenceTexture(stream.positions(Math.min(Math.max(r, s.start), s.start + s.frames - 1))));
    }
    return textures[k];
  }
  let seg = 0, colors = textureOf(0);
  let captured = stream.colors ? new Float32Array(3 * V) : null;  // the frame's decoded colour (sRGB)
  let capturedLin = captured ? new Float32Array(3 * V) : null;  // ... linearised, what the mesh shows
  const hasTexture = segs.some((s) => s.texture);  // a textured stream: an atlas video per segment
  api.texture = hasTexture ? { codec: segs.find((s) => s.texture).texture.codec,
    size: segs.find((s) => s.texture).texture.size } : null;
  data.fps = stream.fps;

  // The renderer and the scene, once the stream has decoded (made while it decodes, the
  // renderer's start and shader compilation compete with the decoder for the same cores:
  // the first frame came later, bench/viewer.py).
  const canvas = document.getElementById("view");
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f4f4);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(2, -3, 4);
  scene.add(sun);
  const plain = new THREE.MeshStandardMaterial({ color: 0xc8b8a8, roughness: 0.8, side: THREE.DoubleSide });
  const textured = new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.8, side: THREE.DoubleSide });
  const camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);

  // A segment's texture: its atlas video in a <video> (the browser's own decoder), shown through
  // its one UV layout on a geometry with a vertex per triangle corner (seams split the UVs);
  // frame n of the segment is the video's frame n (a seek when stepping, the video's own clock
  // when playing).
  const videos = {};
  function videoOf(k) {
    const t = segs[k].texture;
    if (!t) return null;
    if (videos[k] === undefined) {
      const el = document.createElement("video");
      el.muted = true;
      el.playsInline = true;
      el.preload = "auto";
      el.src = URL.createObjectURL(new Blob([t.video], { type: t.type }));
      const v = { el, wanted: -1, shown: -1, faces: segs[k].faces };
      el.addEventListener("error", () => errors.push(`cannot play the texture video (${t.codec}): `
        + (el.error ? el.error.message || el.error.code : "unknown error")));
      el.addEventListener("seeked", () => { v.shown = v.wanted; state.atlasFrame = segs[k].start + v.shown; });
      const tex = new THREE.VideoTexture(el);
      tex.colorSpace = THREE.SRGBColorSpace;
      tex.minFilter = THREE.LinearFilter;
      tex.generateMipmaps = false;
      v.mat = new THREE.MeshStandardMaterial({ map: tex, roughness: 0.8, side: THREE.DoubleSide });
      const n3 = segs[k].faces.length;
      v.geom = new THREE.BufferGeometry();
      v.geom.setAttribute("position", new THREE.BufferAttribute(new Float32Array(3 * n3), 3));
      v.geom.setAttribute("normal", new THREE.BufferAttribute(new Float32Array(3 * n3), 3));
      v.geom.setAttribute("uv", new THREE.BufferAttribute(t.uv, 2));
      videos[k] = v;
    }
    return videos[k];
  }
  function cornerCopy(v) {  // the indexed mesh's positions and normals, per triangle corner
    if (geom.attributes.normal === undefined) geom.computeVertexNormals();
    const p = geom.attributes.position.array, nr = geom.attributes.normal.array;
    const cp = v.geom.attributes.position.array, cn = v.geom.attributes.normal.array, f = v.faces;
    for (let i = 0; i < f.length; i++) {
      const a = 3 * f[i], b = 3 * i;
      cp[b] = p[a]; cp[b + 1] = p[a + 1]; cp[b + 2] = p[a + 2];
      cn[b] = nr[a]; cn[b + 1] = nr[a + 1]; cn[b + 2] = nr[a + 2];
    }
    v.geom.attributes.position.needsUpdate = true;
    v.geom.attributes.normal.needsUpdate = true;
    v.geom.computeBoundingSphere();
  }
  function showingTexture() {
    return hasTexture && capBox !== null && capBox.checked && videoOf(seg) !== null;
  }
  function seekAtlas(n) {  // the atlas of frame n (sequence index) into the segment's video
    const v = videoOf(seg);
    const j = n - segs[seg].start;
    if (v.wanted === j && !state.playing) return;
    v.wanted = j;
    if (!v.el.paused) v.el.pause();
    v.el.currentTime = (j + 0.5) / stream.fps;
  }

  let positions = new Float32Array(V * 3);
  const geom = new THREE.BufferGeometry();
  geom.setAttribute("position", new THREE.BufferAttribute(positions, 3));
  const colorAttr = new THREE.BufferAttribute(capturedLin || colors, 3);
  geom.setAttribute("color", colorAttr);
  geom.setIndex(new THREE.BufferAttribute(stream.faces, 1));
  const mesh = new THREE.Mesh(geom, textured);
  scene.add(mesh);

  // the input scan stands beside the decoded frame (an overlay z-fights with it)
  const scanMat = new THREE.MeshStandardMaterial({ color: 0x8fa8c8, roughness: 0.85, side: THREE.DoubleSide });
  const scanColored = new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.85, side: THREE.DoubleSide });
  const scanMesh = new THREE.Mesh(new THREE.BufferGeometry(), scanMat);
  scanMesh.visible = false;
  scene.add(scanMesh);
  const scans = {};  // index -> BufferGeometry
  window.pano4dScan = (i, s) => {
    const g = new THREE.BufferGeometry();
    const q = u16(s.vertices);
    g.setAttribute("position", new THREE.BufferAttribute(dequantise(q, s.origin, s.step, new Float32Array(q.length)), 3));
    g.setIndex(new THREE.BufferAttribute(u32(s.faces), 1));
    if (s.colors) {
      const c8 = bytes(s.colors), c = new Float32Array(c8.length);
      for (let j = 0; j < c8.length; j++) c[j] = SRGB_LUT[c8[j]];
      g.setAttribute("color", new THREE.BufferAttribute(c, 3));
    }
    g.computeVertexNormals();
    scans[i] = g;
    if (i === state.frame) showScan();
  };

  // frame the sequence's box (from its first, middle, last and reference frames): z (or y) up
  const box = new THREE.Box3(), centre = new THREE.Vector3(), size = new THREE.Vector3();
  for (const n of new Set([0, ref, T >> 1, T - 1])) {
    const p = stream.positions(n);
    for (let i = 0; i < p.length; i += 3) box.expandByPoint(centre.set(p[i], p[i + 1], p[i + 2]));
  }
  box.getCenter(centre);
  box.getSize(size);
  const up = data.up === "y" ? new THREE.Vector3(0, 1, 0) : new THREE.Vector3(0, 0, 1);
  camera.up.copy(up);
  const dist = 1.8 * Math.max(size.x, size.y, size.z);
  camera.position.copy(centre).add(data.up === "y" ? new THREE.Vector3(0, 0, dist) : new THREE.Vector3(0, -dist, 0));
  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(centre);
  controls.update();
  const beside = new THREE.Vector3(1.15 * Math.max(size.x, 0.5 * size.z), 0, 0);  // the scan's offset, metres
  scanMesh.position.copy(beside);
  function frameView(both) {  // move the camera so that one body, or both side by side, fill the view
    const target = centre.clone().addScaledVector(beside, both ? 0.5 : 0);
    const dir = camera.position.clone().sub(controls.target);
    dir.setLength(dir.length() * (both ? 1.35 : 1 / 1.35));
    controls.target.copy(target);
    camera.position.copy(target).add(dir);
    controls.update();
  }

  const slider = document.getElementById("frame");
  const label = document.getElementById("label");
  const play = document.getElementById("play");
  const fpsIn = document.getElementById("fps");
  const scanBox = document.getElementById("scan");
  const texBox = document.getElementById("texture");
  const capBox = document.getElementById("captured");
  if ((captured || hasTexture) && capBox) document.getElementById("captured-label").style.display = "";
  slider.max = String(T - 1);
  fpsIn.value = String(data.fps);

  const state = (window.pano4dViewer = { ready: false, frame: -1, drawn: 0, playing: false, nFrames: T,
    setFrame, checkGLB, errors, atlasFrame: -1, atlasPixels });

  // the atlas the video shows now, as RGBA bytes (base64): for tests and for anyone checking
  // what the browser's decoder gives
  function atlasPixels() {
    const v = videoOf(seg);
    if (v === null || v.el.readyState < 2) return null;
    const c = document.createElement("canvas");
    c.width = v.el.videoWidth;
    c.height = v.el.videoHeight;
    const ctx = c.getContext("2d");
    ctx.drawImage(v.el, 0, 0);
    const u = ctx.getImageData(0, 0, c.width, c.height).data;
    let out = "";
    for (let i = 0; i < u.length; i += 8192) out += String.fromCharCode.apply(null, u.subarray(i, i + 8192));
    return btoa(out);
  }

  function showScan() {
    const g = scans[state.frame];
    scanMesh.visible = scanBox.checked && g !== undefined;
    if (g !== undefined) {
      scanMesh.geometry = g;
      scanMesh.material = g.attributes.color ? scanColored : scanMat;
    }
    if (scanBox.checked && g === undefined && data.scans && data.scans[state.frame]) {
      const el = document.createElement("script");  // a classic script loads from file:// too
      el.src = data.scans[state.frame];
      el.onerror = () => errors.push("cannot load " + el.src);
      document.head.appendChild(el);
    }
  }

  function useSegment(k) {  // the mesh of segment k (its vertex count and triangles)
    if (k === seg) return;
    seg = k;
    const Vk = segs[k].vertices;
    positions = new Float32Array(3 * Vk);
    geom.setAttribute("position", new THREE.BufferAttribute(positions, 3));
    geom.setIndex(new THREE.BufferAttribute(segs[k].faces, 1));
    colors = textureOf(k);
    captured = stream.colors ? new Float32Array(3 * Vk) : null;
    capturedLin = captured ? new Float32Array(3 * Vk) : null;
    geom.deleteAttribute("color");
    paint();
  }

  function setFrame(n, fromVideo = false) {
    n = Math.max(0, Math.min(T - 1, n | 0));
    if (n === state.frame) return;
    state.frame = n;
    useSegment(stream.segmentOf(n));
    state.segment = seg;
    stream.positions(n, positions);
    geom.attributes.position.needsUpdate = true;
    if (captured) {
      srgbToLinear(stream.colors(n, captured), capturedLin);
      if (geom.attributes.color.array === capturedLin) geom.attributes.color.needsUpdate = true;
    }
    geom.computeVertexNormals();
    if (showingTexture()) {
      cornerCopy(videoOf(seg));
      if (!fromVideo) seekAtlas(n);
    }
    slider.value = String(n);
    label.textContent = `frame ${n + 1} / ${T}  ${data.names ? data.names[n] : ""}`
      + (segs.length > 1 ? `  (segment ${seg + 1} / ${segs.length})` : "");
    showScan();
  }

  function resize() {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) || canvas.height !== Math.floor(h * renderer.getPixelRatio())) {
      renderer.setSize(w, h, false);
      camera.aspect = w / Math.max(h, 1);
      camera.updateProjectionMatrix();
    }
  }

  slider.addEventListener("input", () => setFrame(Number(slider.value)));
  play.addEventListener("click", () => {
    state.playing = !state.playing;
    play.textContent = state.playing ? "pause" : "play";
    if (showingTexture()) {  // the video's clock drives the frames while it plays
      const v = videoOf(seg);
      if (state.playing) {
        v.el.playbackRate = Math.max(0.0625, Math.min(16, (Number(fpsIn.value) || data.fps) / stream.fps));
        v.el.play().catch((e) => errors.push(String(e)));
      } else {
        v.el.pause();
        seekAtlas(state.frame);
      }
    }
  });
  scanBox.addEventListener("change", () => { frameView(scanBox.checked); showScan(); });
  // the mesh's colour: the captured colour (a stream with colour), else the correspondence
  // texture, else plain; the two colour boxes exclude each other
  function paint() {
    if (showingTexture()) {
      const v = videoOf(seg);
      cornerCopy(v);
      seekAtlas(state.frame);
      mesh.geometry = v.geom;
      mesh.material = v.mat;
      return;
    }
    mesh.geometry = geom;
    const cap = captured !== null && capBox !== null && capBox.checked;
    const src = cap ? capturedLin : colors;
    if (geom.attributes.color === undefined || geom.attributes.color.array !== src) {
      geom.setAttribute("color", new THREE.BufferAttribute(src, 3));
    }
    mesh.material = cap || texBox.checked ? textured : plain;
  }
  if (captured || hasTexture) texBox.checked = false;
  texBox.addEventListener("change", () => { if (texBox.checked && capBox) capBox.checked = false; paint(); });
  if (capBox) capBox.addEventListener("change", () => { if (capBox.checked) texBox.checked = false; paint(); });
  paint();
  window.addEventListener("keydown", (e) => {
    if (e.key === " ") play.click();
    if (e.key === "ArrowRight") setFrame(state.frame + 1);
    if (e.key === "ArrowLeft") setFrame(state.frame - 1);
  });

  let last = performance.now(), acc = 0;
  function tick(now) {
    if (api.error !== null) return;  // a stream refused after its first frame: stop
    const fps = Math.max(0.1, Number(fpsIn.value) || data.fps);
    if (state.playing && showingTexture()) {
      const v = videoOf(seg), s = segs[seg];
      if (v.el.ended) {  // the segment's end: the next segment (or the first) from its first frame
        setFrame((s.start + s.frames) % T);
        const w = videoOf(seg);
        w.el.currentTime = 0.5 / stream.fps;
        w.el.play().catch((e) => errors.push(String(e)));
      } else if (!v.el.paused) {
        const j = Math.min(s.frames - 1, Math.floor(v.el.currentTime * stream.fps));
        v.wanted = v.shown = j;
        state.atlasFrame = s.start + j;
        setFrame(s.start + j, true);
      }
    } else if (state.playing) {
      acc += (now - last) / 1000;
      if (acc >= 1 / fps) {
        acc %= 1 / fps;
        setFrame((state.frame + 1) % T);
      }
    }
    last = now;
    resize();
    controls.update();
    renderer.render(scene, camera);
    state.drawn++;
    state.drawnFrame = state.frame;
    if (!state.ready) api.firstFrameMs = performance.now();
    state.ready = true;
    api.ready = true;
    requestAnimationFrame(tick);
  }
  setFrame(0);
  tick(performance.now());  // the first frame now, not at the next animation frame
  // then the overflow check decodeP4D was told to leave (a forged stream): the message, no body
  setTimeout(() => {
    try {
      stream.verify();
    } catch (e) {
      api.error = String(e.message || e);
      api.ready = false;
      state.playing = false;
      mesh.visible = false;
      showMessage(`cannot play this stream: ${api.error}`);
    }
  }, 0);
}

window.pano4dCheckGLB = checkGLB;
if (document.getElementById("pano4d-stream") !== null) warmUp();
window.pano4d = { ready: false, error: null, frames: 0, vertices: 0, fps: 0, positions: null,
  decode: (b) => decodeP4D(b instanceof Uint8Array ? b : bytes(b)) };
if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
else start();
