"""Exports of an animation for the tools a studio opens: glTF 2.0 with morph targets (plain, and
quantised + meshopt-compressed for the web), Blender's
Point Cache 2 and a sequence of OBJ files, and USD (``.usdc``, time-sampled points) for
Omniverse, Houdini, Maya and Blender.

All take an :class:`~pano4d.io.animation.Animation` (one connectivity, ``(N, V, 3)`` metres) and
write atomically.
"""

from __future__ import annotations

import os
import struct
from collections.abc import Iterable
from pathlib import Path

import numpy as np

from pano4d._atomic import atomic_path
from pano4d.errors import InputError
from pano4d.io.animation import Animation
from pano4d.io.mesh import save_mesh

PC2_MAGIC = b"POINTCACHE2\0"
EXPORT_FORMATS: tuple[str, ...] = ("glb", "meshopt-glb", "pc2", "obj-seq", "ply-seq", "usd")
#: Position bits of ``sequence.meshopt.glb`` (gltfpack's default, ``-vp 14``).
MESHOPT_BITS = 14


def to_y_up(points: np.ndarray, up: str = "z") -> np.ndarray:
    """``(..., 3)`` positions in glTF's frame (+Y up, right-handed) from a frame whose up axis
    is ``up``: Z-up ``(x, y, z) -> (x, z, -y)`` (a rotation about X, the inverse of what
    Blender's glTF importer applies), Y-up unchanged."""
    p = np.asarray(points)
    if up == "y":
        return p
    if up != "z":
        raise ValueError(f"up must be 'z' or 'y', got {up!r}")
    return np.stack([p[..., 0], p[..., 2], -p[..., 1]], axis=-1)


def _morph_keys(anim: Animation) -> tuple[np.ndarray, np.ndarray]:
    """The weights animation's keys: ``times (N,)`` s at ``anim.fps`` and ``weights (N, N)``,
    key ``n`` one-hot on target ``n``."""
    N = anim.n_frames
    times = np.arange(N, dtype=np.float32) / np.float32(anim.fps if anim.fps > 0 else 30.0)
    return times, np.eye(N, dtype=np.float32)


def srgb_to_linear(c: np.ndarray) -> np.ndarray:
    """sRGB-encoded values in [0, 1] -> linear light (glTF's ``COLOR_0`` is linear)."""
    c = np.clip(np.asarray(c, np.float64), 0.0, 1.0)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def _morph_mesh(g, pos: int, idx: int, targets: list[dict], t_in: int, w_out: int, names: list[str] | None,
                color: int | None = None, node: int = 0, name: str = "pano4d"):
    """``(mesh, animation)`` of both glb writers (``g``: pygltflib): one primitive with its morph
    ``targets`` (frame 0's weights by default, ``extras.targetNames``) and the LINEAR weights
    animation of node 0 from the accessors ``t_in`` (times) and ``w_out`` (weights)."""
    N = len(targets)
    init = [0.0] * N
    init[0] = 1.0
    target_names = list(names) if names is not None and len(names) == N else [f"frame_{n:04d}" for n in range(N)]
    attrs = g.Attributes(POSITION=pos) if color is None else g.Attributes(POSITION=pos, COLOR_0=color)
    mesh = g.Mesh(primitives=[g.Primitive(attributes=attrs, indices=idx, mode=g.TRIANGLES, targets=targets)],
                  weights=init, extras={"targetNames": target_names}, name=name)
    anim_g = g.Animation(name="pano4d", samplers=[g.AnimationSampler(input=t_in, output=w_out, interpolation="LINEAR")],
                         channels=[g.AnimationChannel(sampler=0, target=g.AnimationChannelTarget(node=node, path="weights"))])
    return mesh, anim_g


def glb_bytes(anim: Animation, base: int = 0, names: list[str] | None = None, up: str = "z",
              colors: np.ndarray | None = None) -> bytes:
    """glTF 2.0 binary of an animation: one mesh, one morph target per frame and a linear
    weights animation that plays them at ``anim.fps``.

    Parameters
    ----------
    anim
        ``N`` frames of ``V`` vertices.
    base
        The frame whose positions are the mesh's own (e.g. the tracking reference); target
        ``n`` holds ``vertices[n] - vertices[base]``.
    names
        Frame names, written as the targets' names (``mesh.extras.targetNames``, which
        three.js and Blender read).
    up
        The animation's up axis; positions are written in glTF's +Y-up frame
        (:func:`to_y_up`), metres, so the body stands in every glTF viewer and in Blender.
    colors
        ``(V, 3)`` sRGB in [0, 1]: the mesh's vertex colour (``COLOR_0``, converted to the linear
        values glTF stores), e.g. the decoded colour of frame ``base``. glTF morph targets
        animate positions; a colour per frame is in ``ply-seq`` / ``obj-seq`` and the stream.

    Returns
    -------
    The ``.glb`` file's bytes. Key ``n`` of the animation (time ``n / fps`` s) has weight 1 on
    target ``n`` and 0 elsewhere, so linear interpolation blends consecutive frames; the
    mesh's default weights show frame 0. Normals are left out (viewers compute them).
    """
    return _glb([(0, anim, base, names, colors)], up)


def glb_segments_bytes(parts: list[tuple[int, Animation, int, list[str] | None, np.ndarray | None]], up: str = "z"
                       ) -> bytes:
    """glTF 2.0 binary of a sequence in segments (each its own mesh, ``pano4d.track.segments``):
    one node per segment, each a :func:`glb_bytes` mesh with its morph targets, shown only in
    its own frames.

    Parameters
    ----------
    parts
        Per segment, in frame order: ``(first frame, Animation, base frame in it, frame names
        or None, (V_k, 3) sRGB colours or None)``; the segments' frames follow each other.
    up
        The animations' up axis.

    Returns
    -------
    The ``.glb``'s bytes: one animation whose channels are each node's weights (keys at the
    node's own frame times, ``start / fps`` on) and each node's scale, STEP-interpolated to
    1 in its frames and 0 outside them (a player shows one segment at a time; the default
    scene shows the first).
    """
    return _glb(parts, up)


def _glb(parts: list[tuple[int, Animation, int, list[str] | None, np.ndarray | None]], up: str) -> bytes:
    import pygltflib as g

    blobs: list[bytes] = []
    views: list[g.BufferView] = []
    accessors: list[g.Accessor] = []
    offset = 0

    def add(arr: np.ndarray, comp: int, typ: str, target: int | None, minmax: bool) -> int:
        nonlocal offset
        raw = np.ascontiguousarray(arr).tobytes()
        pad = (-len(raw)) % 4
        views.append(g.BufferView(buffer=0, byteOffset=offset, byteLength=len(raw), target=target))
        blobs.append(raw + b"\0" * pad)
        offset += len(raw) + pad
        count = arr.shape[0]
        acc = g.Accessor(bufferView=len(views) - 1, componentType=comp, count=count, type=typ)
        if minmax:
            a2 = arr.reshape(count, -1)
            acc.min = [float(x) for x in a2.min(0)]
            acc.max = [float(x) for x in a2.max(0)]
        accessors.append(acc)
        return len(accessors) - 1

    single = len(parts) == 1
    fps = float(parts[0][1].fps if parts[0][1].fps > 0 else 30.0)
    total = parts[-1][0] + parts[-1][1].n_frames
    meshes, nodes = [], []
    samplers: list = []
    channels: list = []
    for k, (start, anim, base, names, colors) in enumerate(parts):
        if not 0 <= base < anim.n_frames:
            raise InputError(f"base frame {base} out of range (0..{anim.n_frames - 1})")
        V = np.ascontiguousarray(to_y_up(anim.vertices, up), np.float32)
        N, nv, _ = V.shape
        ref = np.ascontiguousarray(V[base])
        times, weights = _morph_keys(anim)
        pos = add(ref, g.FLOAT, g.VEC3, g.ARRAY_BUFFER, True)
        idx = add(np.ascontiguousarray(anim.faces, np.uint32).ravel(), g.UNSIGNED_INT, g.SCALAR,
                  g.ELEMENT_ARRAY_BUFFER, False)
        col = None
        if colors is not None:
            c = np.asarray(colors)
            if c.shape != (nv, 3):
                raise InputError(f"expected colours of shape ({nv}, 3), got {c.shape}")
            col = add(srgb_to_linear(c).astype(np.float32), g.FLOAT, g.VEC3, g.ARRAY_BUFFER, False)
        targets = [{"POSITION": add(V[n] - ref, g.FLOAT, g.VEC3, g.ARRAY_BUFFER, True)} for n in range(N)]
        t_in = add(times + np.float32(start / fps), g.FLOAT, g.SCALAR, None, True)
        w_out = add(weights.ravel(), g.FLOAT, g.SCALAR, None, False)
        name = "pano4d" if single else f"pano4d_segment_{k}"
        mesh, anim_g = _morph_mesh(g, pos, idx, targets, t_in, w_out, names, col, node=k, name=name)
        meshes.append(mesh)
        for smp, ch in zip(anim_g.samplers, anim_g.channels, strict=True):
            ch.sampler = len(samplers)
            samplers.append(smp)
            channels.append(ch)
        node = g.Node(mesh=k, name=name)
        if not single:  # shown in frames start .. start + N - 1 only
            stop = start + N
            keys = sorted({0, start, stop} - ({total} if stop >= total else set()))
            ks = np.array([[1.0] * 3 if start <= t < stop else [0.0] * 3 for t in keys], np.float32)
            s_in = add(np.array(keys, np.float32) / np.float32(fps), g.FLOAT, g.SCALAR, None, True)
            s_out = add(ks, g.FLOAT, g.VEC3, None, False)
            channels.append(g.AnimationChannel(sampler=len(samplers),
                                               target=g.AnimationChannelTarget(node=k, path="scale")))
            samplers.append(g.AnimationSampler(input=s_in, output=s_out, interpolation="STEP"))
            node.scale = [1.0, 1.0, 1.0] if start == 0 else [0.0, 0.0, 0.0]
        nodes.append(node)
    blob = b"".join(blobs)
    gltf = g.GLTF2(asset=g.Asset(version="2.0", generator="pano4d"), scene=0,
                   scenes=[g.Scene(nodes=list(range(len(nodes))))], nodes=nodes, meshes=meshes, accessors=accessors,
                   bufferViews=views, buffers=[g.Buffer(byteLength=len(blob))],
                   animations=[g.Animation(name="pano4d", samplers=samplers, channels=channels)])
    gltf.set_binary_blob(blob)
    return b"".join(gltf.save_to_bytes())


def save_glb_segments(path: str | os.PathLike[str], parts, up: str = "z") -> Path:
    """Write :func:`glb_segments_bytes` to ``path`` atomically."""
    p = Path(path)
    data = glb_segments_bytes(parts, up)
    with atomic_path(p) as tmp:
        tmp.write_bytes(data)
    return p


def glb_meshopt_bytes(anim: Animation, base: int = 0, names: list[str] | None = None, up: str = "z") -> bytes:
    """:func:`glb_bytes` for the web: quantised and meshopt-compressed.

    The same mesh, morph targets and weights animation, with positions and targets as 14-bit
    integers in normalised shorts (``KHR_mesh_quantization``: the node's translation and
    uniform scale place the sequence's box; a step of 1/8191 of its longest side, 0.24 mm for
    a 2 m box, so at most 0.12 mm off, gltfpack's default precision, and every target delta
    fits), the vertices in Morton order of the base frame (:func:`meshopt_vertex_order`:
    neighbours in space are neighbours in the buffers, which the codec's byte deltas need;
    about 25 % smaller than the tracker's order), and every buffer view coded with
    meshoptimizer's vertex and index
    codecs (``EXT_meshopt_compression``, both
    extensions required: three.js' ``GLTFLoader`` with its ``MeshoptDecoder`` reads it, as do
    Babylon.js and gltfpack; Blender 3.4's importer does not, it takes ``sequence.glb``).
    The codecs are meshoptimizer's own (PyPI ``meshoptimizer``, MIT), vertex codec version 0
    and index codec version 1 as the extension specifies.

    Parameters and returns as :func:`glb_bytes`.
    """
    import meshoptimizer as mo
    import pygltflib as g

    if not 0 <= base < anim.n_frames:
        raise InputError(f"base frame {base} out of range (0..{anim.n_frames - 1})")
    V = np.asarray(to_y_up(anim.vertices, up), np.float64)
    N, nv, _ = V.shape
    lo, hi = V.reshape(-1, 3).min(0), V.reshape(-1, 3).max(0)
    centre, extent = (lo + hi) / 2, max(float((hi - lo).max()), 1e-9)
    Q = 32767.0  # normalised shorts: value = integer / Q
    B = 2 ** (MESHOPT_BITS - 1) - 1  # integers in [-B/2, B/2] for positions, [-B, B] for deltas
    order = meshopt_vertex_order(V[base])
    inv = np.empty(nv, np.int64)
    inv[order] = np.arange(nv)
    qv = np.rint((V[:, order] - centre) / extent * B)  # (N, V, 3)
    ref = qv[base]
    faces = np.ascontiguousarray(inv[anim.faces], np.uint32 if nv > 65535 else np.uint16)
    times, weights = _morph_keys(anim)
    mo.encode_vertex_version(0)
    mo.encode_index_version(1)
    comp: list[bytes] = []  # buffer 0 (the GLB's BIN chunk): compressed views, then the plain ones
    views: list[g.BufferView] = []
    accessors: list[g.Accessor] = []
    state = {"comp": 0, "fallback": 0}

    def put(raw: bytes) -> int:
        at = state["comp"]
        comp.append(raw + b"\0" * ((-len(raw)) % 4))
        state["comp"] += len(comp[-1])
        return at

    def view(data: np.ndarray, stride: int, mode: str, target: int | None) -> int:
        raw = np.ascontiguousarray(data)
        count = raw.size * raw.itemsize // stride
        enc = (mo.encode_index_buffer(raw.ravel(), raw.size, nv) if mode == "TRIANGLES"
               else mo.encode_vertex_buffer(raw.reshape(count, -1), count, stride))
        at = put(enc)
        ext = {"buffer": 0, "byteOffset": at, "byteLength": len(enc), "byteStride": stride, "count": count,
               "mode": mode}
        length = count * stride
        views.append(g.BufferView(buffer=1, byteOffset=state["fallback"], byteLength=length,
                                  byteStride=stride if target == g.ARRAY_BUFFER else None, target=target,
                                  extensions={"EXT_meshopt_compression": ext}))
        state["fallback"] += length + (-length) % 4
        return len(views) - 1

    def positions(q: np.ndarray) -> int:  # (V, 3) integers -> a normalised SHORT VEC3 accessor, stride 8
        pad = np.zeros((nv, 4), "<i2")
        pad[:, :3] = q
        b = view(pad, 8, "ATTRIBUTES", g.ARRAY_BUFFER)
        accessors.append(g.Accessor(bufferView=b, componentType=g.SHORT, normalized=True, count=nv, type=g.VEC3,
                                    min=[int(x) for x in q.min(0)], max=[int(x) for x in q.max(0)]))  # stored integers
        return len(accessors) - 1

    pos = positions(ref)
    iv = view(faces.ravel(), faces.itemsize, "TRIANGLES", g.ELEMENT_ARRAY_BUFFER)
    accessors.append(g.Accessor(bufferView=iv, componentType=g.UNSIGNED_INT if nv > 65535 else g.UNSIGNED_SHORT,
                                count=faces.size, type=g.SCALAR))
    idx = len(accessors) - 1
    targets = [{"POSITION": positions(qv[n] - ref)} for n in range(N)]
    wv = view(weights.ravel(), 4, "ATTRIBUTES", None)
    accessors.append(g.Accessor(bufferView=wv, componentType=g.FLOAT, count=N * N, type=g.SCALAR))
    w_out = len(accessors) - 1
    at = put(times.tobytes())  # a few bytes a frame: left as they are
    views.append(g.BufferView(buffer=0, byteOffset=at, byteLength=times.nbytes))
    accessors.append(g.Accessor(bufferView=len(views) - 1, componentType=g.FLOAT, count=N, type=g.SCALAR,
                                min=[float(times.min())], max=[float(times.max())]))
    t_in = len(accessors) - 1
    mesh, anim_g = _morph_mesh(g, pos, idx, targets, t_in, w_out, names)
    blob = b"".join(comp)
    exts = ["EXT_meshopt_compression", "KHR_mesh_quantization"]
    gltf = g.GLTF2(asset=g.Asset(version="2.0", generator="pano4d"), scene=0, scenes=[g.Scene(nodes=[0])],
                   nodes=[g.Node(mesh=0, name="pano4d", translation=[float(x) for x in centre],
                                 scale=[extent * Q / B] * 3)],
                   meshes=[mesh], accessors=accessors, bufferViews=views,
                   buffers=[g.Buffer(byteLength=len(blob)),
                            g.Buffer(byteLength=state["fallback"], extensions={"EXT_meshopt_compression": {"fallback": True}})],
                   animations=[anim_g], extensionsUsed=exts, extensionsRequired=exts)
    # The GLB container by hand: pygltflib's writer merges every buffer into the BIN chunk,
    # and the fallback buffer (no data, only a length) must stay a buffer of its own.
    js = gltf.to_json(separators=(",", ":")).encode()
    js += b" " * ((-len(js)) % 4)
    body = struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(blob), b"BIN\0") + blob
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body


def meshopt_vertex_order(points: np.ndarray, bits: int = 10) -> np.ndarray:
    """``(V,)`` the vertices of ``points (V, 3)`` in Morton (Z-curve) order of a ``2^bits`` grid
    over their box: vertex ``i`` of :func:`glb_meshopt_bytes` is vertex ``order[i]`` of the
    animation."""
    p = np.asarray(points, np.float64)
    span = max(float((p.max(0) - p.min(0)).max()), 1e-12)
    cell = np.floor((p - p.min(0)) / span * (2**bits - 1)).astype(np.uint64)
    key = np.zeros(len(p), np.uint64)
    for b in range(bits):
        for ax in range(3):
            key |= ((cell[:, ax] >> np.uint64(b)) & np.uint64(1)) << np.uint64(3 * b + ax)
    return np.argsort(key, kind="stable")


def save_meshopt_glb(path: str | os.PathLike[str], anim: Animation, base: int = 0, names: list[str] | None = None,
                     up: str = "z") -> Path:
    """Write :func:`glb_meshopt_bytes` to ``path`` atomically."""
    p = Path(path)
    data = glb_meshopt_bytes(anim, base, names, up)
    with atomic_path(p) as tmp:
        tmp.write_bytes(data)
    return p


def save_glb(path: str | os.PathLike[str], anim: Animation, base: int = 0, names: list[str] | None = None,
             up: str = "z", colors: np.ndarray | None = None) -> Path:
    """Write :func:`glb_bytes` to ``path`` atomically."""
    p = Path(path)
    data = glb_bytes(anim, base, names, up, colors)
    with atomic_path(p) as tmp:
        tmp.write_bytes(data)
    return p


def save_pc2(path: str | os.PathLike[str], anim: Animation, start_frame: float = 0.0,
             mesh_suffix: str | None = ".obj", mesh_frame: int = 0, up: str = "z") -> Path:
    """Write Blender's Point Cache 2 (``.pc2``, for the Mesh Cache modifier) and, beside it,
    frame ``mesh_frame`` as a mesh with the same vertex order (``mesh_suffix``; ``None``: no mesh).

    Both are written +Y up (:func:`to_y_up` from the animation's ``up``), OBJ's convention:
    Blender's OBJ importer (defaults: forward -Z, up Y) turns the object upright with its
    transform, and the Mesh Cache modifier (defaults: forward +Y, up +Z, i.e. no conversion)
    then moves the vertices in the same object frame, so the body stands with no flag set;
    Maya (Y up) imports the OBJ as it is.

    Layout (little endian): ``b"POINTCACHE2\\0"``, int32 version 1, int32 points, float32
    start frame, float32 sample rate (1 = every frame), int32 samples, then
    ``samples * points * 3`` float32 positions.
    """
    p = Path(path)
    V = np.ascontiguousarray(to_y_up(anim.vertices, up), "<f4")
    N, nv, _ = V.shape
    header = PC2_MAGIC + struct.pack("<iiffi", 1, nv, float(start_frame), 1.0, N)
    with atomic_path(p) as tmp:
        with open(tmp, "wb") as fh:
            fh.write(header)
            fh.write(V.tobytes())
    if mesh_suffix is not None:
        save_mesh(p.with_suffix(mesh_suffix), V[mesh_frame], anim.faces)
    return p


def load_pc2(path: str | os.PathLike[str]) -> tuple[np.ndarray, float, float]:
    """Read a ``.pc2``: ``(positions (N, V, 3) float32, start frame, sample rate)``."""
    p = Path(path)
    raw = p.read_bytes()
    if len(raw) < 32 or raw[:12] != PC2_MAGIC:
        raise InputError("not a Point Cache 2 file (bad magic)", p)
    version, nv, start, rate, n = struct.unpack("<iiffi", raw[12:32])
    if version != 1 or len(raw) != 32 + 12 * nv * n:
        raise InputError(f"Point Cache 2 header says {n} x {nv} points, file has {len(raw) - 32} bytes", p)
    return np.frombuffer(raw, "<f4", offset=32).reshape(n, nv, 3).copy(), float(start), float(rate)


def save_obj_sequence(folder: str | os.PathLike[str], anim: Animation, pattern: str = "frame_{:04d}.obj",
                      up: str = "z", colors: np.ndarray | None = None, first: int = 0) -> Path:
    """One OBJ per frame (same vertex order and faces in each) into ``folder``, +Y up as OBJ
    readers expect (:func:`to_y_up` from the animation's ``up``; see :func:`save_pc2`); with
    ``colors (N, V, 3)`` (sRGB in [0, 1]) each vertex line carries its colour (``v x y z r g b``);
    file ``n`` is numbered ``first + n``."""
    d = Path(folder)
    d.mkdir(parents=True, exist_ok=True)
    for n in range(anim.n_frames):
        save_mesh(d / pattern.format(first + n), to_y_up(anim.vertices[n], up), anim.faces,
                  colors=None if colors is None else colors[n])
    return d


def save_textured_obj_sequence(folder: str | os.PathLike[str], anim: Animation, uv: np.ndarray,
                               atlases: Iterable[np.ndarray], up: str = "z", first: int = 0,
                               pattern: str = "frame_{:04d}.obj") -> Path:
    """One textured OBJ per frame (OBJ + MTL + PNG, :func:`pano4d.io.mesh.save_textured_obj`),
    +Y up: the same UV layout in every frame, each frame its own atlas image.

    Parameters
    ----------
    folder
        Output folder.
    anim
        ``N`` frames of ``(V, 3)`` positions, metres, one connectivity.
    uv
        ``(F, 3, 2)`` corner UVs of the faces.
    atlases
        ``N`` atlas images ``(S, S, 3) uint8`` in frame order (e.g. a stream's decoded video).
    up, first, pattern
        The animation's up axis, the first file's number, the file names.
    """
    from pano4d.io.mesh import save_textured_obj

    d = Path(folder)
    d.mkdir(parents=True, exist_ok=True)
    n = -1
    for n, img in enumerate(atlases):
        if n >= anim.n_frames:
            raise ValueError(f"more atlas frames than the animation's {anim.n_frames}")
        save_textured_obj(d / pattern.format(first + n), to_y_up(anim.vertices[n], up), anim.faces, uv, img)
    if n + 1 != anim.n_frames:
        raise ValueError(f"{n + 1} atlas frames for an animation of {anim.n_frames}")
    return d


def save_ply_sequence(folder: str | os.PathLike[str], anim: Animation, pattern: str = "frame_{:04d}.ply",
                      up: str = "z", colors: np.ndarray | None = None) -> Path:
    """One binary PLY per frame into ``folder`` (+Y up, as :func:`save_obj_sequence`), with the
    vertex colour (``red green blue alpha`` uchar) when ``colors (N, V, 3)`` is given."""
    return save_obj_sequence(folder, anim, pattern, up, colors)


def save_usd(path: str | os.PathLike[str], anim: Animation | list[tuple[int, Animation]], up: str = "z",
             name: str = "sequence") -> Path:
    """Write ``anim`` as USD (``usd-core``): one ``UsdGeom.Mesh`` whose ``points`` (and
    ``extent``) carry one time sample per frame, time code ``n`` = frame ``n``. A sequence in
    segments (``[(first frame, Animation), ...]``, each its own mesh) is the same prim with
    its topology (``faceVertexCounts``, ``faceVertexIndices``) time-sampled at each segment's
    first frame, which USD holds until the next.

    The stage states what a reader needs to place it: ``upAxis`` = ``up`` (USD supports Y
    and Z up, so positions are written as they are), ``metersPerUnit`` = 1,
    ``timeCodesPerSecond`` = ``framesPerSecond`` = ``anim.fps``, start and end time codes
    ``0`` and ``N - 1``. The mesh is ``/pano4d/<name>`` (the stage's default prim is
    ``/pano4d``), triangles, no subdivision, right-handed.

    Parameters
    ----------
    path
        Output file; ``.usdc`` (crate, binary) or ``.usda`` (text) by its suffix.
    anim
        ``N`` frames of ``V`` vertices, metres.
    up
        The animation's up axis, ``"z"`` or ``"y"``.
    """
    from pxr import Sdf, Usd, UsdGeom, Vt

    if up not in ("y", "z"):
        raise ValueError(f"up must be 'z' or 'y', got {up!r}")
    p = Path(path)
    if p.suffix.lower() not in (".usdc", ".usda", ".usd"):
        raise InputError("a USD file must end in .usdc, .usda or .usd", p)
    parts = [(0, anim)] if isinstance(anim, Animation) else list(anim)
    V = [np.ascontiguousarray(a.vertices, np.float32) for _, a in parts]
    N = parts[-1][0] + len(V[-1])
    fps = float(parts[0][1].fps if parts[0][1].fps > 0 else 30.0)
    layer = Sdf.Layer.CreateAnonymous("pano4d" + (".usdc" if p.suffix.lower() == ".usd" else p.suffix.lower()))
    stage = Usd.Stage.Open(layer)
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.z if up == "z" else UsdGeom.Tokens.y)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    stage.SetTimeCodesPerSecond(fps)
    stage.SetFramesPerSecond(fps)
    stage.SetStartTimeCode(0)
    stage.SetEndTimeCode(max(N - 1, 0))
    root = UsdGeom.Xform.Define(stage, "/pano4d")
    stage.SetDefaultPrim(root.GetPrim())
    mesh = UsdGeom.Mesh.Define(stage, f"/pano4d/{name}")
    counts, indices = mesh.CreateFaceVertexCountsAttr(), mesh.CreateFaceVertexIndicesAttr()
    for start, a in parts:
        faces = np.ascontiguousarray(a.faces, np.int32)
        fc, fi = Vt.IntArray.FromNumpy(np.full(len(faces), 3, np.int32)), Vt.IntArray.FromNumpy(faces.ravel())
        if len(parts) == 1:
            counts.Set(fc)
            indices.Set(fi)
        else:
            counts.Set(fc, Usd.TimeCode(float(start)))
            indices.Set(fi, Usd.TimeCode(float(start)))
    mesh.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)
    mesh.CreateOrientationAttr(UsdGeom.Tokens.rightHanded)
    points, extent = mesh.CreatePointsAttr(), mesh.CreateExtentAttr()
    for (start, _), Vk in zip(parts, V, strict=True):
        for j in range(len(Vk)):
            t = Usd.TimeCode(float(start + j))
            points.Set(Vt.Vec3fArray.FromNumpy(Vk[j]), t)
            extent.Set(Vt.Vec3fArray.FromNumpy(np.stack([Vk[j].min(0), Vk[j].max(0)])), t)
    with atomic_path(p) as tmp:
        if not layer.Export(str(tmp)):
            raise OSError(f"{p}: USD could not write the file")
    return p


def load_usd(path: str | os.PathLike[str]) -> tuple[Animation, str]:
    """Read back what :func:`save_usd` writes: ``(Animation, up axis)`` from the first
    ``UsdGeom.Mesh`` of the stage, one frame per time code from start to end."""
    from pxr import Usd, UsdGeom

    p = Path(path)
    stage = Usd.Stage.Open(str(p))
    if stage is None:
        raise InputError("not a USD stage", p)
    mesh = next((UsdGeom.Mesh(q) for q in stage.Traverse() if q.IsA(UsdGeom.Mesh)), None)
    if mesh is None:
        raise InputError("no UsdGeom.Mesh in the stage", p)
    counts = np.asarray(mesh.GetFaceVertexCountsAttr().Get())
    if not (counts == 3).all():
        raise InputError("the mesh has faces other than triangles", p)
    faces = np.asarray(mesh.GetFaceVertexIndicesAttr().Get(), np.int64).reshape(-1, 3)
    start, end = int(stage.GetStartTimeCode()), int(stage.GetEndTimeCode())
    attr = mesh.GetPointsAttr()
    V = np.stack([np.asarray(attr.Get(Usd.TimeCode(float(n))), np.float32) for n in range(start, end + 1)])
    up = "z" if UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.z else "y"
    return Animation(faces, V, float(stage.GetTimeCodesPerSecond())), up


def export_animation(anim: Animation, to: str, out: str | os.PathLike[str], base: int = 0,
                     names: list[str] | None = None, up: str = "z", colors: np.ndarray | None = None) -> Path:
    """Write ``anim`` (up axis ``up``) as ``to`` (one of :data:`EXPORT_FORMATS`) to ``out``;
    ``colors (N, V, 3)`` (sRGB in [0, 1]) go into ``ply-seq`` and ``obj-seq`` per frame and into
    ``glb`` as frame ``base``'s vertex colour."""
    if colors is not None and np.asarray(colors).shape != anim.vertices.shape:
        raise InputError(f"colours of shape {np.asarray(colors).shape} for an animation of shape {anim.vertices.shape}")
    if to == "glb":
        return save_glb(out, anim, base, names, up, None if colors is None else colors[base])
    if to == "ply-seq":
        return save_ply_sequence(out, anim, up=up, colors=colors)
    if to == "meshopt-glb":
        return save_meshopt_glb(out, anim, base, names, up)
    if to == "pc2":
        return save_pc2(out, anim, mesh_frame=base, up=up)
    if to == "obj-seq":
        return save_obj_sequence(out, anim, up=up, colors=colors)
    if to == "usd":
        return save_usd(out, anim, up)
    raise InputError(f"unknown export format {to!r} (one of {', '.join(EXPORT_FORMATS)})")


#: One segment for :func:`export_segments`: ``(first frame, Animation, base frame in it,
#: frame names or None, (N_k, V_k, 3) sRGB colours or None)``.
SegmentPart = tuple[int, Animation, int, "list[str] | None", "np.ndarray | None"]


def export_segments(parts: list[SegmentPart], to: str, out: str | os.PathLike[str], up: str = "z") -> Path:
    """Write a sequence in segments (each its own mesh, in frame order) as ``to``: ``glb``
    one node per segment shown in its frames (:func:`glb_segments_bytes`); ``obj-seq`` /
    ``ply-seq`` one file per frame, numbered through the sequence; ``pc2`` one cache and
    mesh per segment (``OUT.seg{k}.pc2`` + ``.obj``, each cache's start frame the segment's
    first); ``usd`` one mesh with time-sampled topology. ``meshopt-glb`` holds one mesh and
    is refused. One segment is :func:`export_animation`."""
    if len(parts) == 1:
        start, anim, base, names, colors = parts[0]
        return export_animation(anim, to, out, base=base, names=names, up=up, colors=colors)
    p = Path(out)
    if to == "glb":
        return save_glb_segments(p, [(a, an, b, nm, None if c is None else c[b]) for a, an, b, nm, c in parts], up)
    if to in ("obj-seq", "ply-seq"):
        ext = "obj" if to == "obj-seq" else "ply"
        for a, an, _, _, c in parts:
            save_obj_sequence(p, an, pattern="frame_{:04d}." + ext, up=up, colors=c, first=a)
        return p
    if to == "pc2":
        for k, (a, an, b, _, _) in enumerate(parts):
            save_pc2(p.with_name(f"{p.stem}.seg{k}.pc2"), an, start_frame=float(a), mesh_frame=b, up=up)
        return p.with_name(f"{p.stem}.seg0.pc2")
    if to == "usd":
        return save_usd(p, [(a, an) for a, an, *_ in parts], up=up)
    if to == "meshopt-glb":
        raise InputError(f"meshopt-glb holds one mesh and this sequence has {len(parts)} segments (different meshes): "
                         "export glb instead", p)
    raise InputError(f"unknown export format {to!r} (one of {', '.join(EXPORT_FORMATS)})")
