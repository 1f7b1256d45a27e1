"""Exports of an animation for the tools a studio opens: glTF 2.0 with morph targets, Blender's
Point Cache 2 and a sequence of OBJ files.

All take an :class:`~pano4d.io.animation.Animation` (one connectivity, ``(N, V, 3)`` metres) and
write atomically.
"""

from __future__ import annotations

import os
import struct
from pathlib import Path

import numpy as np

from pano4d._atomic import atomic_path
from pano4d.errors import InputError
from pano4d.io.animation import Animation
from pano4d.io.mesh import save_mesh

PC2_MAGIC = b"POINTCACHE2\0"
EXPORT_FORMATS: tuple[str, ...] = ("glb", "pc2", "obj-seq")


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


def glb_bytes(anim: Animation, base: int = 0, names: list[str] | None = None, up: str = "z") -> bytes:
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

    Returns
    -------
    The ``.glb`` file's bytes. Key ``n`` of the animation (time ``n / fps`` s) has weight 1 on
    target ``n`` and 0 elsewhere, so linear interpolation blends consecutive frames; the
    mesh's default weights show frame 0. Normals are left out (viewers compute them).
    """
    import pygltflib as g

    if not 0 <= base < anim.n_frames:
        raise InputError(f"base frame {base} out of range (0..{anim.n_frames - 1})")
    V = np.ascontiguousarray(to_y_up(anim.vertices, up), np.float32)
    N, nv, _ = V.shape
    ref = np.ascontiguousarray(V[base])
    faces = np.ascontiguousarray(anim.faces, np.uint32)
    times = (np.arange(N, dtype=np.float32) / np.float32(anim.fps if anim.fps > 0 else 30.0))
    weights = np.eye(N, dtype=np.float32)  # key n -> one-hot on target n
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

    pos = add(ref, g.FLOAT, g.VEC3, g.ARRAY_BUFFER, True)
    idx = add(faces.ravel(), g.UNSIGNED_INT, g.SCALAR, g.ELEMENT_ARRAY_BUFFER, False)
    targets = [{"POSITION": add(V[n] - ref, g.FLOAT, g.VEC3, g.ARRAY_BUFFER, True)} for n in range(N)]
    t_in = add(times, g.FLOAT, g.SCALAR, None, True)
    w_out = add(weights.ravel(), g.FLOAT, g.SCALAR, None, False)
    init = [0.0] * N
    init[0] = 1.0
    target_names = list(names) if names is not None and len(names) == N else [f"frame_{n:04d}" for n in range(N)]
    mesh = g.Mesh(primitives=[g.Primitive(attributes=g.Attributes(POSITION=pos), indices=idx, mode=g.TRIANGLES,
                                          targets=targets)],
                  weights=init, extras={"targetNames": target_names}, name="pano4d")
    anim_g = g.Animation(name="pano4d", samplers=[g.AnimationSampler(input=t_in, output=w_out, interpolation="LINEAR")],
                         channels=[g.AnimationChannel(sampler=0, target=g.AnimationChannelTarget(node=0, path="weights"))])
    blob = b"".join(blobs)
    gltf = g.GLTF2(asset=g.Asset(version="2.0", generator="pano4d"), scene=0, scenes=[g.Scene(nodes=[0])],
                   nodes=[g.Node(mesh=0, name="pano4d")], meshes=[mesh], accessors=accessors, bufferViews=views,
                   buffers=[g.Buffer(byteLength=len(blob))], animations=[anim_g])
    gltf.set_binary_blob(blob)
    return b"".join(gltf.save_to_bytes())


def save_glb(path: str | os.PathLike[str], anim: Animation, base: int = 0, names: list[str] | None = None,
             up: str = "z") -> Path:
    """Write :func:`glb_bytes` to ``path`` atomically."""
    p = Path(path)
    data = glb_bytes(anim, base, names, up)
    with atomic_path(p) as tmp:
        tmp.write_bytes(data)
    return p


def save_pc2(path: str | os.PathLike[str], anim: Animation, start_frame: float = 0.0,
             mesh_suffix: str | None = ".obj", mesh_frame: int = 0) -> Path:
    """Write Blender's Point Cache 2 (``.pc2``, for the Mesh Cache modifier) and, beside it,
    frame ``mesh_frame`` as a mesh with the same vertex order (``mesh_suffix``; ``None``: no mesh).

    Layout (little endian): ``b"POINTCACHE2\\0"``, int32 version 1, int32 points, float32
    start frame, float32 sample rate (1 = every frame), int32 samples, then
    ``samples * points * 3`` float32 positions.
    """
    p = Path(path)
    V = np.ascontiguousarray(anim.vertices, "<f4")
    N, nv, _ = V.shape
    header = PC2_MAGIC + struct.pack("<iiffi", 1, nv, float(start_frame), 1.0, N)
    with atomic_path(p) as tmp:
        with open(tmp, "wb") as fh:
            fh.write(header)
            fh.write(V.tobytes())
    if mesh_suffix is not None:
        save_mesh(p.with_suffix(mesh_suffix), anim.vertices[mesh_frame], anim.faces)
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


def save_obj_sequence(folder: str | os.PathLike[str], anim: Animation, pattern: str = "frame_{:04d}.obj") -> Path:
    """One OBJ per frame (same vertex order and faces in each) into ``folder``."""
    d = Path(folder)
    d.mkdir(parents=True, exist_ok=True)
    for n in range(anim.n_frames):
        save_mesh(d / pattern.format(n), anim.vertices[n], anim.faces)
    return d


def export_animation(anim: Animation, to: str, out: str | os.PathLike[str], base: int = 0,
                     names: list[str] | None = None, up: str = "z") -> Path:
    """Write ``anim`` (up axis ``up``) as ``to`` (one of :data:`EXPORT_FORMATS`) to ``out``."""
    if to == "glb":
        return save_glb(out, anim, base, names, up)
    if to == "pc2":
        return save_pc2(out, anim)
    if to == "obj-seq":
        return save_obj_sequence(out, anim)
    raise InputError(f"unknown export format {to!r} (one of {', '.join(EXPORT_FORMATS)})")
