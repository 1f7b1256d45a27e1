"""Frames that read fine but do not belong (pano4d.track.checks): each kind is flagged, a
clean sequence is not, and a whole run tracks through them with the flags in run.json."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation

from pano4d.ops.closest import ClosestPoint
from pano4d.surface import Surface
from pano4d.track.checks import (
    FOREIGN,
    check_frames,
    cluster_vertices,
    frame_number,
    limit_size,
    mesh_defects,
    simplify,
)
from pano4d.track.reference import choose_reference, pick_reference


def _person(k: int, rng) -> tuple[np.ndarray, np.ndarray]:
    """A standing capsule 'body' (1.7 m along z) with two 'arms', swaying: frame ``k``."""
    body = trimesh.creation.capsule(height=1.3, radius=0.18, count=[24, 24])
    body.apply_translation([0, 0, 0.85])
    arms = [trimesh.creation.capsule(height=0.6, radius=0.05, count=[12, 12]) for _ in range(2)]
    for s, a in zip((-1, 1), arms, strict=True):
        a.apply_transform(trimesh.transformations.rotation_matrix(s * (0.3 + 0.05 * k), [1, 0, 0], [0, 0, 0.9]))
        a.apply_translation([0, s * 0.26, 1.05])
    m = trimesh.util.concatenate([body, *arms])
    v = np.asarray(m.vertices) + [0.02 * k, 0.0, 0.0] + rng.normal(0, 1e-4, (len(m.vertices), 3))
    return v, np.asarray(m.faces)


def _sequence(n: int = 8) -> list[Surface]:
    rng = np.random.default_rng(0)
    return [Surface(*_person(k, rng), f"frame_{k:04d}.ply") for k in range(n)]


def _names(n: int) -> list[str]:
    return [f"frame_{k:04d}.ply" for k in range(n)]


def test_a_clean_sequence_is_not_flagged():
    S = _sequence()
    assert all(c.flags == [] for c in check_frames(S, _names(len(S)), fps=30.0))


def test_each_kind_of_wrong_frame_is_flagged():
    S = _sequence(10)
    v, f = S[2].vertices, S[2].faces
    S[2] = Surface(v + [10.0, 0, 0], f)  # teleported 10 m
    c = v.mean(0)
    S[4] = Surface((S[4].vertices - c) @ Rotation.from_euler("x", 90, degrees=True).as_matrix().T + c, S[4].faces)
    S[6] = Surface((S[6].vertices - c) * [1.35, 1.35, 1.1] + c, S[6].faces)  # a bigger person
    two = np.concatenate([S[8].vertices, S[8].vertices + [0, 1.0, 0]])
    S[8] = Surface(two, np.concatenate([S[8].faces, S[8].faces + S[8].n_vertices]))  # two people
    names = _names(10)
    names[9] = "frame_0012.ply"  # frames 10 and 11 missing
    checks = check_frames(S, names, fps=30.0)
    got = {n: c.flags for n, c in enumerate(checks) if c.flags}
    assert "teleported" in got.pop(2)
    assert "rotated" in got.pop(4)
    assert "other_body" in got.pop(6)
    assert "several_bodies" in got.pop(8)
    assert got.pop(9) == ["numbering_gap"]
    assert got == {}, got
    assert checks[2].foreign and not checks[9].foreign
    assert all(len(c.details) == len(c.flags) for c in checks)
    assert "10.00 m" in checks[2].details[0] or "m from its neighbours" in checks[2].details[0]


def test_a_heavier_person_of_similar_area_is_flagged_by_volume():
    """Broader by 10 % across: the area grows ~9 % (inside the 25 % area tolerance), the
    volume 21 %: flagged other_body, with the volume in the details."""
    S = _sequence(8)
    c = S[5].vertices.mean(0)
    S[5] = Surface((S[5].vertices - c) * [1.10, 1.10, 1.0] + c, S[5].faces)
    checks = check_frames(S, _names(8), fps=30.0)
    assert [n for n, ch in enumerate(checks) if ch.flags] == [5]
    assert checks[5].flags == ["other_body"] and "volume" in checks[5].details[0]
    assert "+21 %" in checks[5].details[0]


def test_ordinary_fast_motion_is_not_teleported():
    """A body moving at 3 m/s, at 10 fps (30 cm between frames), stays unflagged."""
    rng = np.random.default_rng(1)
    S = [Surface(*_person(0, rng)) for _ in range(8)]
    S = [Surface(s.vertices + [0.3 * k, 0, 0], s.faces) for k, s in enumerate(S)]
    assert all("teleported" not in c.flags for c in check_frames(S, _names(8), fps=10.0))


def test_mesh_defects_are_counted():
    m = trimesh.creation.icosphere(subdivisions=2)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    assert mesh_defects(v, f) == {"zero_area_faces": 0, "duplicate_vertices": 0, "non_manifold_edges": 0,
                                  "unreferenced_vertices": 0, "inconsistent_winding": 0}
    f2 = f.copy()
    f2[0] = f2[0][::-1]  # one face flipped: its three edges disagree with their neighbours
    v2 = np.concatenate([v, v[:1], [[5.0, 5, 5]]])  # a duplicate of vertex 0 and an unreferenced vertex
    e = f[1]
    f2 = np.concatenate([f2, [[e[0], e[1], len(v)]], [[e[0], e[0], e[2]]]])  # a third face on an edge; a degenerate one
    d = mesh_defects(v2, f2)
    assert d["inconsistent_winding"] >= 3 and d["duplicate_vertices"] == 1 and d["unreferenced_vertices"] == 1
    assert d["non_manifold_edges"] >= 1 and d["zero_area_faces"] == 1


def test_a_frame_with_mesh_defects_is_not_the_reference_while_a_clean_one_can_be():
    """Frame 0 wins every tie-break; 30 degenerate faces added to it (the hardening bench's
    case made such a frame the reference): it is flagged, tracked as it is, and frame 1 is
    taken instead; when every frame has a defect, the choice falls back to the usual rule, and
    a foreign frame is still never preferred to a defective one."""
    S = _sequence(4)
    f0 = S[0].faces
    bad = np.stack([f0[:30, 0], f0[:30, 0], f0[:30, 1]], axis=1)
    S[0] = Surface(S[0].vertices, np.concatenate([f0, bad]), S[0].name)
    checks = check_frames(S, _names(4), fps=30.0)
    topo = [s.topology for s in S]
    assert "zero_area_faces" in checks[0].flags and checks[0].defective and not checks[0].unfit_reference
    assert choose_reference(topo) == 0 and pick_reference(topo, checks) == 1
    assert pick_reference(topo, checks, candidates=[0]) == 0  # the only candidate
    every = [Surface(s.vertices, np.concatenate([s.faces, bad]), s.name) for s in S]
    chk = check_frames(every, _names(4), fps=30.0)
    assert all(c.defective for c in chk) and pick_reference([s.topology for s in every], chk) == 0
    chk[0].add("teleported", "moved")  # foreign beats defective: frame 0 is out, the others are all defective
    assert pick_reference([s.topology for s in every], chk) == 1


def test_frames_over_the_limit_are_simplified():
    S = _sequence(3)
    big = trimesh.Trimesh(S[1].vertices, S[1].faces, process=False).subdivide().subdivide()
    S[1] = Surface(np.asarray(big.vertices), np.asarray(big.faces))
    limit = S[1].n_vertices // 3
    out, done = limit_size(S, max_vertices=limit)
    assert done == [1] and out[1].n_vertices <= limit and out[0] is S[0]
    checks = check_frames(out, _names(3), decimated=done)
    assert "decimated" in checks[1].flags and not checks[0].flags


def test_a_frame_far_finer_than_the_others_is_simplified_to_their_size():
    """Subdivided twice (about 16x the vertices), under the absolute cap: simplified to about
    the other frames' vertex count, flagged; ordinary differences are left alone."""
    S = _sequence(5)
    big = trimesh.Trimesh(S[2].vertices, S[2].faces, process=False).subdivide().subdivide()
    S[2] = Surface(np.asarray(big.vertices), np.asarray(big.faces))
    mid = trimesh.Trimesh(S[3].vertices, S[3].faces, process=False).subdivide()  # about 4x: at the edge
    S[3] = Surface(np.asarray(mid.vertices), np.asarray(mid.faces))
    med = float(np.median([s.n_vertices for s in S]))
    out, done = limit_size(S)
    assert 2 in done and 0.5 * med < out[2].n_vertices <= 1.3 * med  # quadric decimation lands near its target
    assert all(out[n] is S[n] for n in range(5) if n not in done)
    assert S[3].n_vertices > 3 * S[0].n_vertices and (3 in done) == (S[3].n_vertices > 4 * med)


def test_a_mesh_far_over_the_target_is_clustered_then_decimated():
    """Subdivided three times (64x the vertices: the quadric decimator alone stalls far above
    the target on such meshes): about the target, the surface kept within a few mm, the
    winding kept (the enclosed volume within 5 %); the frame is flagged and not taken as
    the reference."""
    S = _sequence(3)
    m = trimesh.Trimesh(S[1].vertices, S[1].faces, process=False)
    big = m.subdivide().subdivide().subdivide()
    target = S[1].n_vertices
    v, f = simplify(np.asarray(big.vertices), np.asarray(big.faces), target)
    assert 0.5 * target < len(v) <= target
    d = ClosestPoint(v, f).query(np.asarray(big.vertices))[3]
    edge = float(m.edges_unique_length.mean())
    assert d.mean() < 0.1 * edge and d.max() < 1.5 * edge, (d.mean(), d.max(), edge)
    assert abs(trimesh.Trimesh(v, f, process=False).volume / m.volume - 1) < 0.05
    vc, fc = cluster_vertices(np.asarray(big.vertices), np.asarray(big.faces), 4 * target)
    assert target < len(vc) < 8 * target and fc.max() < len(vc)  # cells the surface meets: ~ the target
    S[1] = Surface(np.asarray(big.vertices), np.asarray(big.faces), S[1].name)
    out, done = limit_size(S)
    c = check_frames(out, _names(3), decimated=done)
    assert done == [1] and c[1].unfit_reference and not c[1].foreign and not c[0].unfit_reference


def test_frame_numbers_from_names():
    assert frame_number("take3_frame_0012.ply") == 12
    assert frame_number("a/b/scan.obj") is None
    assert FOREIGN == {"teleported", "rotated", "other_body", "several_bodies"}


@pytest.mark.slow
def test_run_tracks_through_wrong_frames_and_flags_them(small_body, tmp_path):
    """``pano4d run`` on 6 frames of a body with frame 2 moved 10 m and frame 4 a bigger
    person: it finishes, flags both (run.json, report), does not take either as the
    reference, and still tracks the teleported frame (no memory blow-up in the exact
    closest-point pass). The fixture's decimated body has non-manifold edges: every frame
    says so."""
    import json

    from pano4d.io import save_mesh
    from pano4d.pipeline import run_sequence

    v, f = small_body
    d = tmp_path / "scans"
    rng = np.random.default_rng(0)
    for k in range(6):
        x = v + [0.01 * k, 0, 0]
        if k == 2:
            x = x + [10.0, 0, 0]
        if k == 4:
            c = x.mean(0)
            x = (x - c) * [1.3, 1.3, 1.1] + c
        perm = rng.permutation(len(v))
        save_mesh(d / f"frame_{k:03d}.ply", x[perm], np.argsort(perm)[f])
    info = run_sequence(d, tmp_path / "out", bpvf=40.0, fps=10.0, progress=False, iterations=100)
    pf = json.loads((tmp_path / "out" / "run.json").read_text())["per_frame"]
    assert "teleported" in pf[2]["flags"] and "other_body" in pf[4]["flags"]
    assert all(not set(pf[n]["flags"]) & FOREIGN for n in (0, 1, 3, 5)), [r["flags"] for r in pf]
    assert all("non_manifold_edges" in r["flags"] for r in pf)
    assert info["figures"]["reference"] not in (2, 4)
    assert pf[2]["tracked_mean_mm"] < 1.0  # measured 0.0: the 10 m jump is tracked
    # and the frames after the flagged ones do not start from them (neighbour_of steps over them)
    assert all(pf[n]["tracked_mean_mm"] < 1.0 for n in (0, 1, 3, 5)), [r["tracked_mean_mm"] for r in pf]
    assert "Flagged frames" in (tmp_path / "out" / "report.html").read_text()
