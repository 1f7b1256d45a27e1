"""Face and vertex normals of a triangle mesh given as arrays."""

from __future__ import annotations

import numpy as np


def mesh_normals(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit face normals and area-weighted unit vertex normals (three.js ``computeVertexNormals``).

    Parameters
    ----------
    vertices
        ``(V, 3)`` positions, metres.
    faces
        ``(F, 3)`` triangles.

    Returns
    -------
    face_normals : ``(F, 3)``, zero for a collapsed triangle
    vertex_normals : ``(V, 3)``, zero for a vertex no triangle with area uses
    """
    v = np.asarray(vertices, np.float64)
    f = np.asarray(faces, np.int64)
    tri = v[f]
    c = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    # per-axis bincounts: np.add.at over the corners was most of this function's time
    idx = f.ravel()
    vn = np.stack([np.bincount(idx, weights=np.repeat(c[:, a], 3), minlength=len(v)) for a in range(3)], axis=1)
    fn = c / np.maximum(np.linalg.norm(c, axis=1, keepdims=True), 1e-300)
    return fn, vn / np.maximum(np.linalg.norm(vn, axis=1, keepdims=True), 1e-300)
