"""Exact ground truth of simulated scans, and the FAUST correspondence error.

Every scan vertex is tied to the closest point of the posed template it was scanned
from, as ``(template face, barycentric coordinates)``. Because every synthetic body
shares the template's connectivity, the same ``(face, bary)`` names the *same
anatomical point* on any other subject in any other pose: that is the ground-truth
correspondence between two scans.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from pano4d._atomic import load_npz, save_npz
from pano4d.errors import InputError
from pano4d.ops.closest import ClosestPoint, barycentric_to_points


def scan_ground_truth(scan_vertices: np.ndarray, template_vertices: np.ndarray, template_faces: np.ndarray
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Closest template point of every scan vertex.

    Parameters
    ----------
    scan_vertices
        ``(S, 3)`` scan vertices, metres.
    template_vertices
        ``(V, 3)`` the posed template the scan was made from.
    template_faces
        ``(F, 3)`` template triangles.

    Returns
    -------
    face : ``(S,) int64``
    bary : ``(S, 3) float64``
    distance : ``(S,) float64``
        Scan-to-template distance, metres.
    """
    face, bary, _, dist = ClosestPoint(template_vertices, template_faces).query(scan_vertices)
    return face, bary, dist


@dataclass
class GroundTruth:
    """Ground truth of a set of scans (a motion sequence or a FAUST-like collection).

    Attributes
    ----------
    faces
        ``(F, 3) int64`` template triangles (shared by all bodies).
    vertices
        ``(N, V, 3) float32`` posed template of each scan: for a motion, the
        consistent-topology ground-truth animation.
    scan_offsets
        ``(N + 1,) int64``: scan ``n``'s vertices are rows ``offsets[n]:offsets[n+1]``.
    scan_face
        ``(sum S_n,) int32`` template face of each scan vertex.
    scan_bary
        ``(sum S_n, 3) float32`` barycentric coordinates in that face.
    names
        ``N`` scan file names.
    meta
        JSON-able metadata (subjects, poses, motion, fps, seeds, scan options, timings).
    """

    faces: np.ndarray
    vertices: np.ndarray
    scan_offsets: np.ndarray
    scan_face: np.ndarray
    scan_bary: np.ndarray
    names: list[str]
    meta: dict = field(default_factory=dict)

    def __len__(self) -> int:
        return int(self.vertices.shape[0])

    def scan(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """``(face (S,), bary (S, 3))`` of scan ``n``."""
        a, b = int(self.scan_offsets[n]), int(self.scan_offsets[n + 1])
        return self.scan_face[a:b].astype(np.int64), self.scan_bary[a:b].astype(np.float64)

    def points_on(self, m: int, face: np.ndarray, bary: np.ndarray) -> np.ndarray:
        """``(K, 3)``: template points ``(face, bary)`` placed on body ``m``'s posed template."""
        return barycentric_to_points(self.vertices[m], self.faces, face, bary)

    def true_targets(self, src: int, tgt: int) -> np.ndarray:
        """``(S_src, 3)``: where every vertex of scan ``src`` truly lands on body ``tgt``."""
        return self.points_on(tgt, *self.scan(src))

    def save(self, path: str | os.PathLike[str]) -> None:
        save_npz(path, faces=self.faces.astype(np.int64), vertices=self.vertices.astype(np.float32),
                 scan_offsets=self.scan_offsets.astype(np.int64), scan_face=self.scan_face.astype(np.int32),
                 scan_bary=self.scan_bary.astype(np.float32), names=np.array(self.names, dtype=str),
                 meta=np.array(json.dumps(self.meta)))

    @staticmethod
    def load(path: str | os.PathLike[str]) -> GroundTruth:
        z = load_npz(path)
        need = ("faces", "vertices", "scan_offsets", "scan_face", "scan_bary", "names")
        missing = [k for k in need if k not in z]
        if missing:
            raise InputError(f"not a pano4d ground-truth file (missing {', '.join(missing)})", path)
        return GroundTruth(z["faces"].astype(np.int64), z["vertices"], z["scan_offsets"].astype(np.int64),
                           z["scan_face"], z["scan_bary"], [str(s) for s in z["names"]],
                           json.loads(str(z["meta"])) if "meta" in z else {})

    @staticmethod
    def from_scans(faces: np.ndarray, posed: list[np.ndarray], scan_vertices: list[np.ndarray],
                   names: list[str], meta: dict | None = None) -> tuple[GroundTruth, list[np.ndarray]]:
        """Build from posed templates and scans; also returns each scan's distance to its body."""
        fs, bs, ds = [], [], []
        for pv, sv in zip(posed, scan_vertices, strict=True):
            f, b, d = scan_ground_truth(sv, pv, faces)
            fs.append(f)
            bs.append(b)
            ds.append(d)
        off = np.concatenate([[0], np.cumsum([len(f) for f in fs])])
        gt = GroundTruth(np.asarray(faces, np.int64), np.stack(posed).astype(np.float32), off,
                         np.concatenate(fs).astype(np.int32), np.concatenate(bs).astype(np.float32),
                         list(names), meta or {})
        return gt, ds


def correspondence_error(predicted: np.ndarray, true_points: np.ndarray, target_vertices: np.ndarray
                         ) -> np.ndarray:
    """FAUST protocol: Euclidean distance between predicted and true target points, in **cm**.

    Parameters
    ----------
    predicted
        ``(S,) int`` target-scan vertex index chosen for every source vertex (or ``(S, 3)``
        predicted points).
    true_points
        ``(S, 3)`` true target points (:meth:`GroundTruth.true_targets`), metres.
    target_vertices
        ``(T, 3)`` target scan vertices, metres.

    Returns
    -------
    ``(S,) float64`` errors, centimetres.
    """
    pred = np.asarray(predicted)
    p = pred if pred.ndim == 2 else np.asarray(target_vertices, np.float64)[pred.astype(np.int64)]
    return 100.0 * np.linalg.norm(p - np.asarray(true_points, np.float64), axis=1)


def ground_truth_map(gt: GroundTruth, src: int, tgt: int, target_vertices: np.ndarray) -> np.ndarray:
    """``(S_src,) int64``: the target-scan vertex nearest to each source vertex's true point.

    The best any vertex-to-vertex map can do; its error is the target's sampling limit.
    """
    from scipy.spatial import cKDTree

    return cKDTree(np.asarray(target_vertices)).query(gt.true_targets(src, tgt))[1].astype(np.int64)


def load_ground_truth(folder_or_file: str | os.PathLike[str]) -> GroundTruth:
    """Read ``groundtruth.npz`` from a data folder (or the file itself)."""
    p = Path(folder_or_file)
    return GroundTruth.load(p / "groundtruth.npz" if p.is_dir() else p)
