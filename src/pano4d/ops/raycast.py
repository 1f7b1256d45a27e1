"""First-hit ray casting with Intel Embree (through ``embreex``).

Embree's batched query is called directly: trimesh's ``RayMeshIntersector`` wraps the
same call with per-ray Python bookkeeping and is 2-3x slower for our use (first hit of
every ray, no multiple hits).
"""

from __future__ import annotations

import numpy as np
from embreex import rtcore_scene
from embreex.mesh_construction import TriangleMesh


class RayCaster:
    """An Embree scene built once for a mesh, queried many times.

    Parameters
    ----------
    vertices
        ``(V, 3)`` positions (cast to float32, Embree's precision).
    faces
        ``(F, 3) int`` triangles.
    """

    def __init__(self, vertices: np.ndarray, faces: np.ndarray) -> None:
        self.vertices = np.ascontiguousarray(vertices, dtype=np.float32)
        self.faces = np.ascontiguousarray(faces, dtype=np.int32)
        self._scene = rtcore_scene.EmbreeScene()
        # Indexed construction: Embree keeps one copy of the vertices.
        TriangleMesh(scene=self._scene, vertices=self.vertices, indices=self.faces)

    def first_hit(self, origins: np.ndarray, directions: np.ndarray, chunk: int = 1 << 20
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Closest intersection of every ray.

        Parameters
        ----------
        origins
            ``(R, 3)`` ray origins.
        directions
            ``(R, 3)`` ray directions; distances are in units of their length, so pass unit
            vectors to get metres.
        chunk
            Rays per Embree call (bounds the temporary memory).

        Returns
        -------
        face : ``(R,) int32``
            Hit triangle, ``-1`` for a miss.
        t : ``(R,) float32``
            Distance along the ray to the hit, ``inf`` for a miss.
        uv : ``(R, 2) float32``
            Embree's barycentrics ``(u, v)``: the hit is ``(1-u-v) A + u B + v C``.
        """
        o = np.ascontiguousarray(origins, dtype=np.float32).reshape(-1, 3)
        d = np.ascontiguousarray(directions, dtype=np.float32).reshape(-1, 3)
        n = o.shape[0]
        face = np.empty(n, np.int32)
        t = np.empty(n, np.float32)
        uv = np.empty((n, 2), np.float32)
        for s in range(0, n, chunk):
            e = min(n, s + chunk)
            res = self._scene.run(o[s:e], d[s:e], output=1)
            miss = np.asarray(res["geomID"]) == -1
            face[s:e] = res["primID"]
            face[s:e][miss] = -1
            t[s:e] = res["tfar"]
            t[s:e][miss] = np.inf
            uv[s:e, 0] = res["u"]
            uv[s:e, 1] = res["v"]
        return face, t, uv
