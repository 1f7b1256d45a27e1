"""Tracking: topology and reference choice, the sequence refinement's parts, and whole small sequences."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation

from pano4d.ops.closest import barycentric_to_points
from pano4d.surface import Surface, Topology, mesh_topology
from pano4d.track import (
    RefineSettings,
    RegisterSettings,
    build_graph,
    carry_points,
    choose_reference,
    register_frame,
    resolve_outliers,
    temporal_outliers,
)


def _holed_sphere(n_holes: int = 1) -> tuple[np.ndarray, np.ndarray]:
    m = trimesh.creation.icosphere(subdivisions=3)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    drop = np.zeros(len(f), bool)
    for k in range(n_holes):
        c = np.eye(3)[k % 3] * (1 if k < 3 else -1)
        drop |= np.linalg.norm(v[f].mean(1) - c, axis=1) < 0.25
    return v, f[~drop]


def test_topology_of_small_meshes():
    s = trimesh.creation.icosphere(subdivisions=2)
    assert mesh_topology(s.faces, len(s.vertices)) == Topology(0, 0, 1, len(s.vertices))
    t = trimesh.creation.torus(major_radius=1.0, minor_radius=0.3)
    assert mesh_topology(t.faces, len(t.vertices)).genus == 1
    v, f = _holed_sphere(2)
    top = mesh_topology(f, len(v))
    assert (top.genus, top.boundaries, top.components) == (0, 2, 1)
    two = np.concatenate([s.faces, s.faces + len(s.vertices)])
    top = mesh_topology(two, 2 * len(s.vertices))
    assert (top.genus, top.components) == (0, 2)
    # the largest component decides the genus: a big torus beside a small sphere
    both = np.concatenate([t.faces, s.faces + len(t.vertices)])
    assert mesh_topology(both, len(t.vertices) + len(s.vertices)).genus == 1


def test_reference_is_lowest_genus_then_fewest_holes():
    tops = [Topology(1, 0, 1, 900), Topology(0, 2, 1, 1000), Topology(0, 1, 2, 800), Topology(0, 1, 1, 700),
            Topology(0, 1, 1, 750)]
    assert choose_reference(tops) == 4  # genus 0, one hole, one component, more vertices than frame 3
    # hand-made frames: a torus, a holed sphere, a closed sphere
    t = trimesh.creation.torus(major_radius=0.5, minor_radius=0.2)
    hv, hf = _holed_sphere(1)
    s = trimesh.creation.icosphere(subdivisions=3)
    frames = [Surface(t.vertices, t.faces), Surface(hv, hf), Surface(s.vertices, s.faces)]
    assert choose_reference([fr.topology for fr in frames]) == 2
    assert choose_reference([fr.topology for fr in frames[:2]]) == 1


def _arm_body(angle_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """A figure of boxes: a 1.6 m torso-and-legs column with two 0.7 m arms raised
    ``angle_deg`` sideways from hanging down (0) to straight up (180), metres."""
    parts = [trimesh.creation.box(extents=(0.3, 0.2, 1.6))]
    for side in (1.0, -1.0):
        arm = trimesh.creation.box(extents=(0.12, 0.12, 0.7))
        arm.apply_translation((0.0, 0.0, -0.35))  # its top at the origin: the shoulder
        arm.apply_transform(trimesh.transformations.rotation_matrix(side * np.radians(angle_deg), (0, 1, 0)))
        arm.apply_translation((side * 0.22, 0.0, 0.7))
        parts.append(arm)
    m = trimesh.util.concatenate(parts).subdivide().subdivide()
    return np.asarray(m.vertices), np.asarray(m.faces)


def test_d2_distribution_tells_poses_apart_and_ignores_rigid_motion_and_meshing():
    from pano4d.ops.shape import D2_BINS, d2_distance, d2_distribution

    v, f = _arm_body(30.0)
    a = d2_distribution(v, f)
    assert a.shape == (D2_BINS,) and np.all(np.diff(a) >= 0) and 0.99 < a[-1] <= 1.0
    assert np.array_equal(a, d2_distribution(v, f))  # deterministic
    R = Rotation.from_euler("xyz", (0.3, -1.1, 2.0)).as_matrix()
    moved = d2_distance(a, d2_distribution(v @ R.T + (0.5, -2.0, 1.0), f))
    m = trimesh.Trimesh(v, f).subdivide()  # the same surface, meshed four times finer
    remeshed = d2_distance(a, d2_distribution(np.asarray(m.vertices), np.asarray(m.faces)))
    raised = d2_distance(a, d2_distribution(*_arm_body(150.0)))
    assert raised > 10 * max(moved, remeshed), (moved, remeshed, raised)
    # the distance grows with the pose's difference
    d = [float(d2_distance(a, d2_distribution(*_arm_body(x)))) for x in (60.0, 100.0, 150.0)]
    assert d[0] < d[1] < d[2], d
    assert np.all(d2_distribution(np.zeros((3, 3)), np.array([[0, 1, 2]])) == 0)  # no area


def test_reference_is_the_middle_pose_among_frames_of_about_the_lowest_genus():
    from pano4d.track.reference import GENUS_SLACK, genus_slack

    angles = [0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0]
    dist = [d2_distribution_of(a) for a in angles]
    # marching-cubes-like genus: noisy, median above the slack; frame 0 has the lowest
    noisy = [Topology(g, 0, 1, 1000) for g in (3, 5, 4, 6, 6, 7, 6)]
    assert genus_slack(noisy, range(7)) == GENUS_SLACK
    assert choose_reference(noisy) == 0  # lowest genus alone: the pose at one end
    assert choose_reference(noisy, distributions=dist) == 2  # of frames 0-2 (genus 3-5), the nearest the middle
    # frame 3 (90 degrees, the middle pose) is a candidate once its genus is within the slack
    noisy[3] = Topology(4, 0, 1, 1000)
    assert choose_reference(noisy, distributions=dist) == 3
    # excluded frames are neither chosen nor averaged over: the take's middle moves
    assert choose_reference(noisy, exclude=[0, 1, 2, 6], distributions=dist) == 4
    # holes still count before the pose: the middle frame with a hole loses to a closed one
    noisy[3] = Topology(4, 1, 1, 1000)
    assert choose_reference(noisy, distributions=dist) == 2
    # clean captures (median genus at most the slack): the genus counts contacts, only the lowest are candidates
    clean = [Topology(g, 0, 1, 1000) for g in (0, 1, 1, 1, 0, 1, 0)]
    assert genus_slack(clean, range(7)) == 0
    assert choose_reference(clean, distributions=dist) == 4  # the middle of frames 0, 4 and 6
    # the same pose twice: the lower genus, then the earlier frame
    same = [dist[3], dist[0], dist[3], dist[6], dist[3]]
    tied = [Topology(g, 0, 1, 1000) for g in (5, 9, 3, 9, 4)]
    assert choose_reference(tied, distributions=same) == 2
    with pytest.raises(ValueError):
        choose_reference(clean, distributions=dist[:3])


def d2_distribution_of(angle_deg: float) -> np.ndarray:
    from pano4d.ops.shape import d2_distribution

    return d2_distribution(*_arm_body(angle_deg))


def test_surface_caches_derived_structures():
    s = trimesh.creation.icosphere(subdivisions=3)
    surf = Surface(s.vertices, s.faces)
    assert surf.kdtree is surf.kdtree and surf.closest is surf.closest and surf.edge_graph is surf.edge_graph
    b = surf.basis(20)
    assert surf.basis(10).vectors.shape == (len(s.vertices), 10)
    assert surf.basis(20) is b  # the same basis, not recomputed
    np.testing.assert_allclose(np.linalg.norm(surf.vertex_normals, axis=1), 1.0)
    d = surf.geodesics(np.array([0]))
    assert d.shape == (len(s.vertices), 1) and d[0, 0] == 0 and d.max() == pytest.approx(np.pi, rel=0.05)
    with pytest.raises(ValueError, match="read-only"):
        surf.vertices[0, 0] = 1.0  # read-only: the caches stay valid


def test_surface_files_hold_a_few_frames_and_read_the_others_again(tmp_path):
    from pano4d.io import save_mesh
    from pano4d.surface import SurfaceFiles

    m = trimesh.creation.icosphere(subdivisions=2)
    paths = []
    for k in range(6):
        paths.append(tmp_path / f"frame_{k}.ply")
        save_mesh(paths[-1], np.asarray(m.vertices) * (1 + 0.1 * k), np.asarray(m.faces))
    files = SurfaceFiles(paths, keep=2).read_all()
    assert len(files) == 6 and files.names == [p.name for p in paths]
    assert len(files._recent) == 2  # the last two read, not six
    a = files[5]
    assert files[5] is a  # kept: the same object, caches and all
    np.testing.assert_array_equal(a.vertices, Surface.load(paths[5]).vertices)
    first = files[0]  # read again, its summaries remembered from the first read
    assert "topology" in first.__dict__ and first.topology == Surface.load(paths[0]).topology
    pinned = files.pin(1)
    for n in (2, 3, 4):
        files[n]
    assert files[1] is pinned and len(files._recent) == 2
    sub = files[1:4]
    assert isinstance(sub, SurfaceFiles) and len(sub) == 3 and sub[0] is pinned  # pins travel with a slice
    assert sub[2] is files[3] and len(files._recent) == 2  # kept frames are shared, not held twice
    other = Surface(m.vertices, m.faces, "simplified")
    files[3] = other
    assert files[3] is other and list(files)[3] is other
    with pytest.raises(IndexError):
        files[6]
    paths[4].write_text("not a mesh")
    from pano4d.errors import InputError

    with pytest.raises(InputError, match="frame_4.ply"):
        SurfaceFiles(paths).read_all()


def test_stored_rows_stand_in_for_a_float16_array(tmp_path):
    from pano4d.track.tracker import _StoredRows

    rng = np.random.default_rng(3)
    N, V, A = 7, 50, 4
    ref = rng.normal(size=(N, V, A)).astype(np.float16)
    rows = _StoredRows(tmp_path, (N, V, A), keep=2)
    for n in range(N):
        rows.put(n, ref[n].astype(np.float32))
    for _ in range(40):  # reads of one frame and of one frame per row, writes, in any order
        idx = rng.choice(V, 9, replace=False)
        if rng.random() < 0.5:
            n = int(rng.integers(N))
            val = rng.normal(size=(9, A))
            rows[n, idx] = val
            ref[n, idx] = val
        fr = rng.integers(N, size=9)
        np.testing.assert_array_equal(rows[fr, idx], ref[fr, idx])
        np.testing.assert_array_equal(rows[int(fr[0]), idx], ref[int(fr[0]), idx])
    assert len(rows._cache) <= 2
    rows.close()
    assert list(tmp_path.iterdir()) == []  # an unnamed file: nothing left in the work folder


def test_temporal_outliers_in_blocks_equal_one_pass():
    from pano4d.track import temporal
    from pano4d.track.settings import per_frame_scale

    rng = np.random.default_rng(2)
    N, V = 9, 2 * temporal._BLOCK + 37
    P = np.cumsum(rng.normal(0, 0.003, (N, V, 3)), axis=0)
    P[4, ::97] += 0.05
    st = RefineSettings()
    mid = np.empty_like(P)  # the figures of the module docstring, all vertices at once
    mid[1:-1] = 0.5 * (P[:-2] + P[2:])
    mid[0], mid[-1] = 2 * P[1] - P[2], 2 * P[-2] - P[-3]
    jump = np.linalg.norm(P - mid, axis=2)
    want = jump > np.maximum(st.temporal_outlier * np.median(jump, axis=0), st.temporal_floor_cm / 100 * per_frame_scale(30.0))
    want[2] = False
    got = temporal_outliers(P, 2, st)
    np.testing.assert_array_equal(got, want)
    assert got[4, ::97].all()


def test_temporal_outlier_finds_a_spike():
    rng = np.random.default_rng(1)
    N, V = 12, 50
    P = np.cumsum(rng.normal(0, 0.002, (N, V, 3)), axis=0)
    P[7, 13] += 0.1
    out = temporal_outliers(P, 0, RefineSettings())
    assert out[7, 13] and out.sum() <= 3  # the spike (its neighbours in time may follow it)


# ----------------------------------------------------------------------------- the refinement's parts


def _tube(max_edge: float = 0.02, sections: int = 24) -> tuple[np.ndarray, np.ndarray]:
    """A closed 60 cm tube of radius 5 cm along z (an arm), triangles of about ``max_edge``."""
    m = trimesh.creation.cylinder(radius=0.05, height=0.6, sections=sections)
    v, f = trimesh.remesh.subdivide_to_size(m.vertices, m.faces, max_edge=max_edge)
    return np.asarray(v, np.float64), np.asarray(f, np.int64)


def _bend(v: np.ndarray, degrees: float = 90.0) -> np.ndarray:
    """Bend the tube about the x axis at its middle, smoothly over 20 cm (an elbow)."""
    s = np.clip((v[:, 2] + 0.1) / 0.2, 0, 1)
    th = np.deg2rad(degrees) * s * s * (3 - 2 * s)
    out = v.copy()
    c, sn = np.cos(th), np.sin(th)
    out[:, 1] = c * v[:, 1] - sn * v[:, 2]
    out[:, 2] = sn * v[:, 1] + c * v[:, 2]
    return out


def test_graph_nodes_neighbours_and_skinning_follow_the_surface():
    # two tubes 1 cm apart (an arm resting against the torso): no node, edge or vertex weight
    # may couple them, though they are closer in space than the node spacing
    v, f = _tube()
    w = v + [0.11, 0, 0]
    G = build_graph(np.concatenate([v, w]), np.concatenate([f, f + len(v)]), spacing=0.05)
    side = np.concatenate([np.zeros(len(v), bool), np.ones(len(w), bool)])
    node_side = side[G.node_vertex]
    assert node_side.any() and (~node_side).any()
    assert (node_side[G.edges[:, 0]] == node_side[G.edges[:, 1]]).all()
    skin_side = node_side[G.skin]
    assert ((skin_side == side[:, None]) | (G.weights == 0)).all()
    np.testing.assert_allclose(G.weights.sum(1), 1.0)
    R, t = G.identity()
    np.testing.assert_allclose(G.apply(R, t), G.rest, atol=1e-12)


def test_graph_fit_reproduces_a_rigid_motion():
    from pano4d.track.deform import PointTerm, gauss_newton_step

    v, f = _tube(0.03)
    G = build_graph(v, f, spacing=0.06)
    Q = Rotation.from_euler("xyz", [40, -20, 70], degrees=True).as_matrix()
    target = v @ Q.T + [0.2, -0.1, 0.05]
    R, t = G.identity()
    idx = np.arange(len(v))
    for _ in range(8):
        term = PointTerm(idx, target, None, np.full(len(v), 1.0 / len(v)))
        R, t, _ = gauss_newton_step(G, R, t, [term], reg_weight=1.0)
    np.testing.assert_allclose(G.apply(R, t), target, atol=2e-4)
    np.testing.assert_allclose(R, np.broadcast_to(Q, R.shape), atol=1e-3)  # every node turned like the whole


def test_registration_bends_with_outliers_in_the_map_and_does_not_tear():
    from pano4d.eval.visible import CrumpleMeter, coverage
    from pano4d.surface import Surface
    from pano4d.track.register import ScanSide, boundary_faces

    v, f = _tube()
    sv, sf = _tube(0.017, 40)  # the frame: the same arm, tessellated on its own, bent
    scan = Surface(_bend(sv), sf)
    truth = _bend(v)
    rng = np.random.default_rng(0)
    prior = truth + rng.normal(0, 0.003, truth.shape)
    wrong = rng.random(len(v)) < 0.1  # a tenth of the map points somewhere else on the arm
    prior[wrong] = scan.vertices[rng.integers(0, scan.n_vertices, wrong.sum())]
    G = build_graph(v, f, spacing=0.05)
    st = RegisterSettings()
    R, t = G.identity()
    R, t, _ = register_frame(G, f, R, t, ScanSide(scan, 3000, 0), [(prior, np.ones(len(v)), 1.0)],
                             np.arange(len(v)), st, boundary_faces(f, len(v)))
    x = G.apply(R, t)
    err = np.linalg.norm(x - truth, axis=1)
    raw = np.linalg.norm(prior - truth, axis=1)
    assert err.mean() < 0.004 and np.percentile(err, 99) < 0.012, (err.mean(), np.percentile(err, 99))
    assert err.mean() < 0.2 * raw.mean()
    assert CrumpleMeter(v, f)(x).share < 0.005
    cov = coverage(x, f, scan.vertices, scan.faces)
    assert cov.farthest < 0.006 and cov.share_over(0.005) < 0.002
    # the map's points alone, snapped to the surface as the old tracker did, fold the arm
    snapped = scan.closest.query(prior)[2]
    assert CrumpleMeter(v, f)(snapped).share > 10 * max(CrumpleMeter(v, f)(x).share, 1e-3)


def test_temporal_smoothing_steadies_a_registration_the_maps_shake():
    """An elbow bending over 9 frames at 30 fps, each frame's scan tessellated on its own, the
    maps shifted by a few millimetres at random from frame to frame: the registration in one
    pass follows the shake along the tube (where closest points cannot hold it); the smoothed
    second pass (``RegisterSettings.smooth_ms``) keeps the surface on the scans and steady."""
    from pano4d.eval.visible import CrumpleMeter
    from pano4d.surface import Surface
    from pano4d.track.register import register_sequence

    v, f = _tube()
    N = 9
    deg = np.linspace(0.0, 40.0, N)
    truth = np.stack([_bend(v, d) for d in deg])
    scans = []
    for k in range(N):
        sv, sf = (v, f) if k == 0 else _tube(0.016 + 0.002 * (k % 3), 22 + 2 * (k % 4))  # frame 0: the reference
        scans.append(Surface(_bend(sv, deg[k]), sf))
    rng = np.random.default_rng(3)
    maps = truth + rng.normal(0, 0.004, (N, 1, 3)) + rng.normal(0, 0.002, truth.shape)
    conf = np.ones(truth.shape[:2])

    def run(smooth_ms):
        st = RegisterSettings(smooth_ms=smooth_ms)
        got = dict(register_sequence(scans, 0, maps.copy(), conf, lambda n: None, st, fps=30.0))
        assert sorted(got) == list(range(N))
        assert all(("smoothed_ms" in got[n].stats) == (smooth_ms > 0 and n > 0) for n in range(N))
        return np.stack([got[n].vertices for n in range(N)]), [got[n].stats for n in range(N)]

    def jitter(P):
        return np.linalg.norm((P[2:] - 2 * P[1:-1] + P[:-2]) - (truth[2:] - 2 * truth[1:-1] + truth[:-2]), axis=2).mean()

    plain, plain_stats = run(0.0)
    steady, steady_stats = run(33.0)
    err_plain = np.linalg.norm(plain - truth, axis=2).mean()
    err_steady = np.linalg.norm(steady - truth, axis=2).mean()
    assert jitter(steady) < 0.3 * jitter(plain), (jitter(steady), jitter(plain))  # measured 0.54 against 4.2 mm
    assert err_steady < err_plain, (err_steady, err_plain)  # 1.5 against 1.9 mm
    meter = CrumpleMeter(v, f)
    assert max(meter(x).share for x in steady) <= max(meter(x).share for x in plain) + 0.002
    assert max(s["scan_farthest_mm"] for s in steady_stats) < 6.0, [s["scan_farthest_mm"] for s in steady_stats]
    # at 10 fps 33 ms is a third of a frame: one pass, exactly the plain registration
    st = RegisterSettings(smooth_ms=33.0)
    slow = dict(register_sequence(scans, 0, maps.copy(), conf, lambda n: None, st, fps=10.0))
    np.testing.assert_array_equal(np.stack([slow[n].vertices for n in range(N)]), plain)


def _bending_tube(n: int = 5):
    """``n`` frames of the tube bending 0-40 degrees, each frame's scan its own tessellation:
    the reference's ``(v, f)``, the bend per frame ``(n,)`` degrees, the scans' rest meshes
    (frame 0 the reference's) and ``(n, V, 3)`` where the reference's vertices truly are."""
    v, f = _tube()
    deg = np.linspace(0.0, 40.0, n)
    rests = [(v, f)] + [_tube(0.016 + 0.002 * (k % 3), 22 + 2 * (k % 4)) for k in range(1, n)]
    return v, f, deg, rests, np.stack([_bend(v, d) for d in deg])


def _nearest_maps(rests) -> dict[int, np.ndarray]:
    """Neighbour maps ``n -> (V_{n-1},)`` between consecutive rest meshes: nearest vertices."""
    from scipy.spatial import cKDTree

    return {n: cKDTree(rests[n][0]).query(rests[n - 1][0])[1] for n in range(1, len(rests))}


def test_agreement_gate_drops_a_reference_patch_sent_elsewhere():
    """The reference map sends the tube's end 20 cm along the tube on frames 2-4 (a patch on
    another limb); the neighbour maps (nearest vertices between the scans' own tessellations)
    are right. With the reference map weighted like the neighbour's, the patch pulls the end
    by 1-2 mm; the agreement gate (``agree_cm``) drops it."""

    from pano4d.surface import Surface
    from pano4d.track.register import register_sequence

    N = 5
    v, f, deg, rests, truth = _bending_tube(N)
    scans = [Surface(_bend(sv, deg[k]), sf) for k, (sv, sf) in enumerate(rests)]
    maps = truth.copy()
    tip = v[:, 2] > 0.15
    for k in range(2, N):
        maps[k][tip] = _bend(v[tip] - [0, 0, 0.2], deg[k])
    conf = np.ones(truth.shape[:2])
    nb = _nearest_maps(rests)
    err = {}
    for gate in (0.0, 5.0):
        st = RegisterSettings(reference_weight=1.0, smooth_ms=0.0, agree_cm=gate)
        got = dict(register_sequence(scans, 0, maps.copy(), conf, lambda n: nb.get(n), st, fps=30.0))
        err[gate] = np.linalg.norm(np.stack([got[n].vertices for n in range(N)]) - truth, axis=2)
    pulled, gated = err[0.0][2:, tip].mean(1), err[5.0][2:, tip].mean(1)
    assert (pulled > 0.001).all(), pulled  # measured 1.2-2.4 mm
    assert (gated < 0.2 * pulled).all(), (gated, pulled)  # 0.08-0.12 mm
    assert err[5.0][:, ~tip].mean() <= err[0.0][:, ~tip].mean() + 1e-4


def test_reanchoring_replaces_a_reference_map_that_lost_the_body():
    """Frames 3-4's reference map sends 60 % of the tube elsewhere (a pose the descriptor did
    not recognise), frame 2's only its end (15 %); the neighbour maps are right. With
    ``reanchor_share`` 0.3 the map is solved again from the carried points on frames 3-4
    alone (the callback is asked for those frames, the share recorded in the fit's stats),
    and those frames land closer to the truth; with 0 it is never asked."""

    from pano4d.surface import Surface
    from pano4d.track.register import register_sequence

    N = 5
    v, f, deg, rests, truth = _bending_tube(N)
    scans = [Surface(_bend(sv, deg[k]), sf) for k, (sv, sf) in enumerate(rests)]
    maps = truth.copy()
    rng = np.random.default_rng(0)
    lost = {2: v[:, 2] > 0.21, 3: rng.random(len(v)) < 0.6, 4: rng.random(len(v)) < 0.6}
    for k, m in lost.items():
        maps[k][m] = truth[k][rng.permutation(np.flatnonzero(m))]  # sent to other parts of the tube
    conf = np.ones(truth.shape[:2])
    nb = _nearest_maps(rests)
    asked: list[int] = []

    def reanchor(n, pts, c):
        asked.append(n)
        return truth[n], np.ones(len(pts))

    err, stats = {}, {}
    for share in (0.0, 0.3):
        asked.clear()
        st = RegisterSettings(smooth_ms=0.0, reanchor_share=share)
        got = dict(register_sequence(scans, 0, maps.copy(), conf, lambda n: nb.get(n), st, fps=30.0,
                                     reanchor=reanchor))
        err[share] = np.linalg.norm(np.stack([got[n].vertices for n in range(N)]) - truth, axis=2).mean(1)
        stats[share] = {n: got[n].stats.get("reanchored", 0.0) for n in range(1, N)}
        if share == 0.0:
            assert asked == []
    assert sorted(asked) == [3, 4], asked
    assert stats[0.3][1] == stats[0.3][2] == 0.0 and stats[0.3][3] > 0.3 and stats[0.3][4] > 0.3, stats
    assert (err[0.3][3:] < err[0.0][3:]).all(), err
    np.testing.assert_allclose(err[0.3][:3], err[0.0][:3], atol=1e-9)  # the other frames untouched


def test_reanchored_points_far_from_the_chain_are_not_trusted():
    """Frames 3-4's reference map lost 60 % of the tube; the re-solve is right except the
    tube's last 4 cm, which it sends to the base, over 15 cm away (ZoomOut inside a merged
    contact). Those points are over 5 cm from the carried ones, so the frame keeps its own
    map there: the fit equals that of a re-solve that left the end as the first map had it,
    and the other frames are untouched."""
    from pano4d.surface import Surface
    from pano4d.track.register import register_sequence

    N = 5
    v, f, deg, rests, truth = _bending_tube(N)
    scans = [Surface(_bend(sv, deg[k]), sf) for k, (sv, sf) in enumerate(rests)]
    maps = truth.copy()
    rng = np.random.default_rng(0)
    for k in (3, 4):
        m = rng.random(len(v)) < 0.6
        maps[k][m] = truth[k][rng.permutation(np.flatnonzero(m))]
    conf = np.ones(truth.shape[:2])
    nb = _nearest_maps(rests)
    tip = v[:, 2] > v[:, 2].max() - 0.04
    base = np.argsort(v[:, 2])[: tip.sum()]

    def wrong_end(n, pts, c):
        out = truth[n].copy()
        out[tip] = truth[n][base]
        assert (np.linalg.norm(out[tip] - pts[tip], axis=1) > 0.05).all()
        return out, np.ones(len(pts))

    def first_map_end(n, pts, c):
        out = truth[n].copy()
        out[tip] = maps[n][tip]
        return out, np.ones(len(pts))

    st = RegisterSettings(smooth_ms=0.0, reanchor_share=0.3)
    got = {}
    for name, fn in (("wrong", wrong_end), ("first", first_map_end)):
        fits = dict(register_sequence(scans, 0, maps.copy(), conf, lambda n: nb.get(n), st, fps=30.0, reanchor=fn))
        got[name] = np.stack([fits[n].vertices for n in range(N)])
        assert fits[3].stats["reanchored"] > 0.3 and fits[4].stats["reanchored"] > 0.3
    np.testing.assert_allclose(got["wrong"], got["first"], atol=1e-9)


def test_release_frees_a_part_the_chain_glued_elsewhere():
    """Frames 1-2's scans lack the tube's last 10 cm and both maps put it on the tube's middle
    (a hand merged into the thigh it touches); from frame 3 the end is scanned again and the
    reference maps are right, but the chain carries the end along the middle. Without
    releasing, the closest points bring it back over two frames (measured: 2.0 cm off on
    frame 3, 0.45 on frame 4); with ``release_cm`` the lost part follows the reference's map
    at once (0.17 and 0.12 cm), the released share is in frame 3's stats, and the frames
    before are untouched."""
    from scipy.spatial import cKDTree

    from pano4d.surface import Surface
    from pano4d.track.register import register_sequence

    N = 5
    v, f, deg, rests, truth = _bending_tube(N)
    for k in (1, 2):  # the end not scanned
        rv, rf = rests[k]
        keep = ~(rv[rf][:, :, 2] > 0.2).any(1)
        m = trimesh.Trimesh(rv, rf[keep], process=False)
        m.remove_unreferenced_vertices()
        rests[k] = (np.asarray(m.vertices), np.asarray(m.faces, np.int64))
    scans = [Surface(_bend(sv, deg[k]), sf) for k, (sv, sf) in enumerate(rests)]
    tip = v[:, 2] > 0.2
    maps = truth.copy()
    for k in (1, 2):
        maps[k][tip] = scans[k].closest.query(_bend(v[tip] - [0, 0, 0.25], deg[k]))[2]
    conf = np.ones(truth.shape[:2])
    nb = _nearest_maps(rests)
    gone = rests[0][0][:, 2] > 0.2
    nb[1][gone] = cKDTree(rests[1][0]).query(rests[0][0][gone] - [0, 0, 0.25])[1]
    err, released = {}, {}
    for cm in (0.0, 5.0):
        st = RegisterSettings(smooth_ms=0.0, release_cm=cm)
        got = dict(register_sequence(scans, 0, maps.copy(), conf, lambda n: nb.get(n), st, fps=30.0))
        err[cm] = np.linalg.norm(np.stack([got[n].vertices for n in range(N)]) - truth, axis=2)
        released[cm] = [got[n].stats["released"] for n in range(1, N)]
    glued, freed = err[0.0][3:, tip].mean(1), err[5.0][3:, tip].mean(1)
    assert glued[0] > 0.01, glued  # the end left on the middle
    assert (freed < 0.4 * glued).all() and freed.max() < 0.003, (freed, glued)
    assert released[0.0] == [0.0] * (N - 1) and released[5.0][:2] == [0.0, 0.0] and released[5.0][2] > 0.05, released
    np.testing.assert_allclose(err[5.0][:3], err[0.0][:3], atol=1e-9)


def test_lost_parts_are_whole_graph_cells_off_the_carried_surface():
    """``lost_parts``: reference-map points more than ``far`` from the carried surface mark
    their graph cells lost when most of a cell's vertices do; a few stray points do not,
    points with no confidence do not count, and a map that scatters the part (shuffled over
    it: the right place, not the part's shape) releases nothing."""
    from pano4d.track.deform import build_graph
    from pano4d.track.register import lost_parts

    v, f = _tube()
    g = build_graph(v, f, 0.05, 4)
    carried = v.copy()
    tip = v[:, 2] > 0.2
    carried[tip] -= [0, 0, 0.25]  # the chain put the end on the middle
    ref = v.copy()
    assert not lost_parts(ref, np.ones(len(v)), v, f, g.cell, 0.05, v).any()
    lost = lost_parts(ref, np.ones(len(v)), carried, f, g.cell, 0.05, v)
    assert lost[v[:, 2] > 0.27].all() and not lost[v[:, 2] < 0.2].any()  # the end, 5-10 cm off
    stray = ref.copy()
    rng = np.random.default_rng(0)
    few = rng.choice(np.flatnonzero(~tip), 20, replace=False)
    stray[few] += [0.2, 0, 0]  # 20 scattered map points sent 20 cm away
    assert not lost_parts(stray, np.ones(len(v)), v, f, g.cell, 0.05, v).any()
    assert not lost_parts(ref, np.zeros(len(v)), carried, f, g.cell, 0.05, v).any()
    scattered = ref.copy()
    scattered[tip] = ref[tip][rng.permutation(int(tip.sum()))]  # the end's points shuffled over the end
    assert not lost_parts(scattered, np.ones(len(v)), carried, f, g.cell, 0.05, v)[v[:, 2] > 0.27].any()


def test_reanchor_map_recovers_a_body_map_from_a_damaged_seed(posed, body_model):
    """``reanchor_map``: ZoomOut seeded by a map of which 30 % points at random vertices, from
    one pose of a body to another (the same connectivity: the identity is the truth), lands
    far nearer the truth than its seed."""
    from pano4d.match import ZoomOutSettings
    from pano4d.surface import Surface
    from pano4d.track.tracker import reanchor_map

    f = np.asarray(body_model.faces)
    a, b = Surface(posed[0], f), Surface(posed[1], f)
    rng = np.random.default_rng(0)
    seed = b.vertices.copy()
    bad = rng.random(len(seed)) < 0.3
    seed[bad] = b.vertices[rng.integers(0, len(seed), bad.sum())]
    pts, conf = reanchor_map(a, b, seed, np.ones(len(seed)), ZoomOutSettings())
    before = np.linalg.norm(seed - b.vertices, axis=1).mean()
    after = np.linalg.norm(pts - b.vertices, axis=1).mean()
    assert pts.shape == seed.shape and conf.shape == (len(seed),)
    assert after < 0.2 * before, (before, after)


def test_detail_step_bends_a_finger_the_graph_left_straight():
    """A finger-sized capsule (2 cm thick, 10 cm long) whose scan bends 35 degrees at the
    middle, below the graph's node spacing: the detail step brings the tip from 23 mm to
    within 6 mm of the scan, moving only the bent half and crumpling almost nothing; a frame
    the tracked surface already covers is left exactly as it is."""
    from pano4d.eval.visible import CrumpleMeter, coverage
    from pano4d.track.register import RegisterSettings, cover_detail, mesh_edges

    m = trimesh.creation.capsule(height=0.08, radius=0.01, count=[24, 24])
    v, f = np.asarray(m.vertices), np.asarray(m.faces, np.int64)
    bent = v.copy()
    up = v[:, 2] > 0
    a = np.radians(35)
    bent[up, 0] = np.cos(a) * v[up, 0] + np.sin(a) * v[up, 2]
    bent[up, 2] = -np.sin(a) * v[up, 0] + np.cos(a) * v[up, 2]
    perm = np.random.default_rng(0).permutation(len(v))
    scan = Surface(bent[perm], np.argsort(perm)[f])
    st, rim, edges = RegisterSettings(), np.zeros(len(v), bool), mesh_edges(f)
    before = coverage(v, f, scan.vertices, scan.faces).farthest
    x, pulled = cover_detail(v, f, edges, scan, rim, st)
    after = coverage(x, f, scan.vertices, scan.faces).farthest
    assert pulled > 0 and before > 0.02 and after < 0.006, (before, after)
    assert CrumpleMeter(v, f)(x).share < 0.03
    assert np.abs(x[v[:, 2] < -0.02] - v[v[:, 2] < -0.02]).max() < 1e-3  # the straight base stays put
    same = Surface(v[perm], np.argsort(perm)[f])
    y, n = cover_detail(v, f, edges, same, rim, st)
    assert n == 0 and np.array_equal(y, v)
    # no detail where the tracked surface is on a hole's rim
    y, _ = cover_detail(v, f, edges, scan, np.ones(len(v), bool), st)
    assert np.array_equal(y, v)


def test_carry_points_moves_points_with_a_vertex_map():
    from pano4d.surface import Surface

    v, f = _tube(0.03)
    a = Surface(v, f)
    shift = np.array([0.01, -0.02, 0.03])
    perm = np.random.default_rng(1).permutation(len(v))
    inv = np.argsort(perm)
    b = Surface((v + shift)[perm], inv[f])  # the same mesh moved, vertices renumbered
    pts = a.closest.query(v[::7] + [0.001, 0, 0])[2]  # points on (near) the first scan
    carried, conf = carry_points(pts, a, inv, b)  # map: vertex j of a is vertex inv[j] of b
    np.testing.assert_allclose(carried, pts + shift, atol=1e-9)
    assert (conf > 0.9).all()


def _moving_strip_frames(N: int = 7):
    """A U-shaped strip (two 30 cm arms 4 cm apart, joined at the bottom) sliding along x:
    trajectories as exact surface points, every frame re-meshed the same way."""
    u = np.linspace(0, 1, 61)
    w = np.linspace(0, 0.03, 4)
    # the U's centre line: up one arm, round the bottom, up the other (length ~0.66 m)
    s = u * (0.3 + np.pi * 0.02 + 0.3)
    x = np.where(s < 0.3, -0.02, np.where(s < 0.3 + np.pi * 0.02, -0.02 * np.cos((s - 0.3) / 0.02), 0.02))
    z = np.where(s < 0.3, 0.3 - s, np.where(s < 0.3 + np.pi * 0.02, -0.02 * np.sin((s - 0.3) / 0.02),
                                          s - 0.3 - np.pi * 0.02))
    V = np.stack([np.repeat(x, len(w)), np.tile(w, len(u)), np.repeat(z, len(w))], 1)
    F = []
    for i in range(len(u) - 1):
        for j in range(len(w) - 1):
            a, b = i * len(w) + j, (i + 1) * len(w) + j
            F += [(a, b, a + 1), (a + 1, b, b + 1)]
    F = np.asarray(F, np.int64)
    frames = [V + [0.01 * n, 0, 0] for n in range(N)]
    return V, F, frames


def test_resolve_outliers_restores_spikes_and_rejects_the_limb_swap_by_geodesics():
    from pano4d.surface import Surface

    V, F, frames = _moving_strip_frames()
    N = len(frames)
    surfaces = [Surface(v, F) for v in frames]
    anchors = np.array([0, 120, 240])  # down the first arm, the bottom, up the second
    fg = [s.geodesics(anchors) for s in surfaces]  # (V, A) per frame
    truth = np.stack(frames)
    P = truth.copy()
    face = np.zeros((N, len(V)), np.int64)
    bary = np.zeros((N, len(V), 3))
    for n in range(N):
        face[n], bary[n] = surfaces[n].closest.query(P[n])[:2]
    geo = np.stack(fg).astype(np.float64)
    ref_geo = fg[0].copy()
    # spikes: frame 3 of vertex 30 (first arm, 15 cm up) is put on the other arm, facing it 4 cm away
    i = 30
    mirror = int(np.argmin(np.linalg.norm(V - (V[i] * [-1, 1, 1]), axis=1)))
    P[3, i] = truth[3, mirror]
    out = np.zeros((N, len(V)), bool)
    out[3, i] = True
    moved = resolve_outliers(surfaces, P, face, bary, out, geo, fg, ref_geo, RefineSettings())
    assert moved == 1
    # geodesics from the anchors tell the arms apart where positions alone (4 cm) barely do
    assert np.linalg.norm(P[3, i] - truth[3, i]) < 0.01
    # the same without the geodesic term may take either arm: the term is what decides
    P2 = truth.copy()
    P2[3, i] = truth[3, mirror] + [0.019, 0, 0]  # nearly half-way: the prediction is not used
    moved = resolve_outliers(surfaces, P2, face.copy(), bary.copy(), out, geo.copy(), fg, ref_geo, RefineSettings())
    assert moved == 1 and np.linalg.norm(P2[3, i] - truth[3, i]) < 0.01
    # temporal spikes (11 cm, one frame each) are found and restored on a moving surface
    V, F, frames = _moving_strip_frames(15)
    surfaces = [Surface(v, F) for v in frames]
    fg = [s.geodesics(anchors) for s in surfaces]
    truth = np.stack(frames)
    P3 = truth.copy()
    spikes = [(4, 50), (7, 200), (10, 120)]
    for n, k in spikes:
        P3[n, k] = truth[n, (k + 40) % len(V)]
    tout = temporal_outliers(P3, 0, RefineSettings())
    assert all(tout[n, k] for n, k in spikes) and tout.sum() <= 3 * len(spikes)
    face3 = np.stack([s.closest.query(p)[0] for s, p in zip(surfaces, P3)])
    bary3 = np.stack([s.closest.query(p)[1] for s, p in zip(surfaces, P3)])
    resolve_outliers(surfaces, P3, face3, bary3, tout, np.stack(fg), fg, ref_geo, RefineSettings())
    for n, k in spikes:
        assert np.linalg.norm(P3[n, k] - truth[n, k]) < 0.01, (n, k)
    assert np.abs(P3 - truth).max() < 0.01  # nothing else was moved far


def test_fit_displacement_outvotes_map_outliers_and_geodesic_check_flags_a_swap():
    from types import SimpleNamespace

    from pano4d.surface import Surface
    from pano4d.track import FrameSettings, fit_displacement, geodesic_check
    v, f = _tube(0.025)
    ref = Surface(v, f)
    basis = ref.basis(40)
    ctx = SimpleNamespace(surface=ref, settings=FrameSettings(fit_k=40), phi=basis.vectors,
                          eigenvalues=np.asarray(basis.values))
    truth = _bend(v, 40.0)
    rng = np.random.default_rng(2)
    targets = truth.copy()
    bad = rng.random(len(v)) < 0.08
    targets[bad] += rng.normal(0, 0.15, (bad.sum(), 3))
    fitted, w = fit_displacement(ctx, targets)
    err = np.linalg.norm(fitted - truth, axis=1)
    assert np.median(err) < 0.005 and np.median(w[bad]) < 0.1 * np.median(w[~bad])
    # geodesic consistency: the top end's points put on the bottom end (a limb swap) break their
    # distances to the anchors, the rest keep theirs
    frame = Surface(truth, f)
    ctx.anchors = np.linspace(0, len(v) - 1, 12).astype(np.int64)
    ctx.geodesic = ref.geodesics(ctx.anchors).astype(np.float32)
    top, bottom = v[:, 2] > 0.25, v[:, 2] < -0.25
    swap = np.flatnonzero(top)
    partner = np.flatnonzero(bottom)[np.argmin(np.linalg.norm(v[swap, None, :2] - v[None, bottom, :2], axis=2), 1)]
    pts = truth.copy()
    pts[swap] = truth[partner]
    fc, bc, pc, _ = frame.closest.query(pts)
    _, flagged, kept, _ = geodesic_check(ctx, frame, fc, bc, pc)
    assert flagged[swap].mean() > 0.9 and flagged[~top & ~bottom].mean() < 0.05 and kept >= 3


# ----------------------------------------------------------------------------- whole sequences

def _rigid(v: np.ndarray, k: int) -> np.ndarray:
    R = Rotation.from_euler("z", 4.0 * k, degrees=True).as_matrix()
    c = v.mean(0)
    return (v - c) @ R.T + c + np.array([0.01 * k, 0.005 * k, 0.0])


def _with_needles(v: np.ndarray, f: np.ndarray, count: int = 6) -> tuple[np.ndarray, np.ndarray]:
    """``v`` with ``count`` vertices moved next to a neighbour (1 % of their edge from it, the
    needle triangles of a marching-cubes scan), far from each other; and ``(count, 2)`` the
    needles' short edges."""
    v = v.copy()
    edges = trimesh.Trimesh(v, f, process=False).edges_unique
    moved: list[int] = []
    pairs: list[tuple[int, int]] = []
    for a, b in edges[np.random.default_rng(1).permutation(len(edges))]:
        if len(moved) == count:
            break
        if all(np.linalg.norm(v[b] - v[m]) > 0.1 for m in moved):
            v[b] = v[a] + 0.01 * (v[b] - v[a])
            moved.append(int(b))
            pairs.append((int(a), int(b)))
    return v, np.array(pairs)


@pytest.mark.slow
def test_rigid_motion_is_tracked_to_the_surface(small_body, tmp_path):
    from pano4d.match import Matcher
    from pano4d.track import load_tracked, track

    v, f = small_body
    v, needles = _with_needles(v, f)
    frames = [(_rigid(v, k), f) for k in range(5)]
    tr = track(frames, Matcher(None, device="cpu"), reference=0)
    # the reference's needle edges are collapsed: one end of each goes, the rest are the scan's vertices
    kept = tr.scan_vertices()
    assert np.all(np.diff(kept) > 0) and len(kept) <= len(v) - len(needles)
    assert (np.isin(needles, kept).sum(axis=1) == 1).all()  # each needle lost one end
    assert tr.vertices.shape == (5, len(kept), 3) and tr.vertices.dtype == np.float32 and tr.faces.max() < len(kept)
    np.testing.assert_array_equal(tr.vertices[0], frames[0][0][kept].astype(np.float32))  # the reference scan itself
    np.testing.assert_array_equal(tr.matched[0], kept)  # the vertex maps name each frame's scan vertices
    truth = np.stack([_rigid(v, k)[kept] for k in range(5)])
    err = np.linalg.norm(tr.vertices - truth, axis=2)
    assert err.mean() < 0.002 and np.median(err) < 0.001, (err.mean(), np.median(err))
    for n in range(5):  # face + barycentrics name each vertex's closest point on the frame's own faces
        p = barycentric_to_points(frames[n][0], f, tr.frame_face[n], tr.frame_bary[n])
        d = np.linalg.norm(p - tr.vertices[n], axis=1)
        assert np.median(d) < 5e-4 and d.max() < 3e-3, (np.median(d), d.max())
        if n == 0:
            assert d.max() < 1e-6  # the reference's own vertices, on the scan's faces
    vis = tr.stats["visible"]
    assert len(vis) == 5 and max(r["crumpled"] for r in vis) < 0.002
    assert max(r["scan_farthest_mm"] for r in vis) < 5.0
    tr.save(tmp_path / "t.npz")
    assert np.array_equal(load_tracked(tmp_path / "t.npz").scan_vertices(), kept)


@pytest.mark.slow
def test_permuted_remesh_with_a_hole_is_tracked(small_body):
    from pano4d.match import Matcher
    from pano4d.track import track

    v, f = small_body
    rng = np.random.default_rng(0)
    frames, perms = [(v, f)], [np.arange(len(v))]
    for k in (1, 2, 3):
        perm = rng.permutation(len(v))
        inv = np.argsort(perm)
        vv = _rigid(v, k)[perm]
        ff = inv[f][rng.permutation(len(f))]
        if k == 2:  # a hole: the faces around one hand region go missing
            centre = vv[np.argmax(vv[:, 0])]
            ff = ff[np.linalg.norm(vv[ff].mean(1) - centre, axis=1) > 0.06]
        frames.append((vv, ff))
        perms.append(perm)
    tr = track(frames, Matcher(None, device="cpu"))
    # the holed frame is never the reference (the others are one pose: any of them)
    assert tr.reference != 2
    truths = [_rigid(v, k)[perms[tr.reference]][tr.scan_vertices()] for k in range(4)]  # the reference's vertices
    err = np.linalg.norm(tr.vertices - np.stack(truths), axis=2)
    assert np.median(err) < 0.003, np.median(err)
    hole = np.linalg.norm(truths[2] - truths[2][np.argmax(truths[2][:, 0])], axis=1) < 0.04
    assert hole.any()
    # no counterpart on frame 2: a surface point all the same, with a lower confidence
    assert tr.confidence[2, hole].mean() < tr.confidence[2, ~hole].mean()
    assert np.isfinite(tr.vertices).all()


@pytest.mark.slow
def test_nonrigid_motion_registration_beats_the_maps_it_starts_from(body_model, subjects):
    """Jumping jacks at 10 fps (arms from overhead to the sides in three frames), each frame
    re-meshed on its own: the tracked mesh is closer to the truth than the per-frame maps,
    does not crumple and covers the scans."""
    from pano4d.eval.visible import CrumpleMeter
    from pano4d.match import Matcher
    from pano4d.synth import motion_poses, pose_bodies
    from pano4d.synth.groundtruth import scan_ground_truth
    from pano4d.synth.scan import ScanOptions, simulate_scan
    from pano4d.track import track

    poses, heights = motion_poses("jumping_jacks", 5, fps=10.0, seed=4)
    trans = np.zeros((5, 3))
    trans[:, 2] = heights
    bodies = pose_bodies(subjects[2], poses, translation=trans, ground=True, model=body_model)
    scans = [simulate_scan(b, body_model.faces, ScanOptions(method="mc", vertices=(4000, 6000)), rng=k)
             for k, b in enumerate(bodies)]
    tr = track([(s.vertices, s.faces) for s in scans], Matcher(None, device="cpu"), fps=10.0)
    ref = tr.reference
    f, b, _ = scan_ground_truth(scans[ref].vertices[tr.scan_vertices()], bodies[ref], body_model.faces)
    tri = body_model.faces[f]
    truth = np.stack([np.einsum("vc,vca->va", b, body[tri]) for body in bodies])
    err = np.linalg.norm(tr.vertices - truth, axis=2)
    raw = np.linalg.norm(tr.raw - truth, axis=2)
    others = [n for n in range(5) if n != ref]
    assert err[others].mean() < 0.9 * raw[others].mean(), (err[others].mean(), raw[others].mean())
    assert np.percentile(err[others], 95) < np.percentile(raw[others], 95)
    vis = tr.stats["visible"]
    meter = CrumpleMeter(tr.vertices[ref], tr.faces)
    raw_crumpled = max(meter(tr.raw[n]).share for n in others)
    assert max(vis[n]["crumpled"] for n in others) < min(0.01, 0.2 * raw_crumpled), raw_crumpled
    assert max(vis[n]["uncovered_10mm"] for n in others) < 0.02


@pytest.mark.slow
def test_frames_read_from_files_track_as_in_memory_and_only_a_few_are_held(small_body, tmp_path, monkeypatch):
    """``SurfaceFiles`` (what ``pano4d track`` and ``pano4d run`` give the tracker) gives the
    same tracking as frames in memory, while the registration holds a few frames, not all."""
    import gc
    import weakref

    from pano4d.io import save_mesh
    from pano4d.match import Matcher
    from pano4d.surface import SurfaceFiles
    from pano4d.track import track, tracker

    v, f = small_body
    paths = []
    for k in range(4):
        paths.append(tmp_path / f"scan_{k:02d}.ply")
        x = _rigid(v, k)
        # frames of different sizes (k unreferenced vertices), as scans are: a neighbour map is
        # over the previous scan's vertices, not the reference's
        save_mesh(paths[-1], np.concatenate([x, np.repeat(x[:1], k, axis=0)]), f)
    m = Matcher(None, device="cpu")
    in_memory = track([Surface.load(p) for p in paths], m, reference=0, names=[p.name for p in paths])
    alive: weakref.WeakSet = weakref.WeakSet()
    real_init = Surface.__init__

    def init(self, *a, **k):
        real_init(self, *a, **k)
        alive.add(self)

    monkeypatch.setattr(Surface, "__init__", init)
    held = []
    real_register = tracker.register_sequence

    def register(*a, **k):
        # every frame but the reference reaches the registration with its neighbour map, over the
        # neighbour's vertices (the reference's: its needles collapsed)
        got = [a[4](n) for n in range(1, 4)]
        sizes = [in_memory.n_vertices, len(v) + 1, len(v) + 2]
        assert all(m is not None and len(m) == size for m, size in zip(got, sizes, strict=True))
        for item in real_register(*a, **k):
            gc.collect()
            held.append(sum(1 for s in alive if s.name.startswith("scan_")))
            yield item

    monkeypatch.setattr(tracker, "register_sequence", register)
    from_files = track(SurfaceFiles(paths, keep=2), m, reference=0)
    np.testing.assert_array_equal(from_files.vertices, in_memory.vertices)
    np.testing.assert_array_equal(from_files.frame_face, in_memory.frame_face)
    assert from_files.frames == in_memory.frames
    assert len(held) == 4 and max(held) <= 3, held  # the reference and the two kept, not all four


@pytest.mark.slow
def test_tracking_resumes_from_its_work_folder(small_body, tmp_path, monkeypatch):
    from pano4d.match import Matcher
    from pano4d.track import track, tracker

    v, f = small_body
    frames = [(_rigid(v, k), f) for k in range(3)]
    m = Matcher(None, device="cpu")
    work = tmp_path / "work"
    first = track(frames, m, reference=0, work=work)
    files = sorted(work.glob("*.npz"))
    assert len(files) == 3
    calls = []
    real = tracker.match_frame

    def counting(ctx, surface, index=-1, *args):
        calls.append(index)
        return real(ctx, surface, index, *args)

    monkeypatch.setattr(tracker, "match_frame", counting)
    again = track(frames, m, reference=0, work=work)
    assert calls == []  # every frame came from the work folder
    np.testing.assert_array_equal(first.vertices, again.vertices)
    files[2].unlink()  # as if interrupted before the last frame
    resumed = track(frames, m, reference=0, work=work)
    assert calls == [2]
    np.testing.assert_allclose(resumed.vertices, first.vertices, atol=1e-6)


@pytest.mark.slow
def test_cli_track_writes_the_documented_keys_and_compress_reads_them(small_body, tmp_path):
    from typer.testing import CliRunner

    from pano4d._atomic import load_npz
    from pano4d.cli import app
    from pano4d.io import save_mesh
    from pano4d.track import TRACKED_KEYS

    v, f = small_body
    d = tmp_path / "scans"
    for k in range(3):
        save_mesh(d / f"scan_{k + 1}.ply", _rigid(v, k), f)
    out = tmp_path / "anim.npz"
    r = CliRunner().invoke(app, ["track", str(d), "--out", str(out), "--reference", "1", "--png",
                                 str(tmp_path / "strip.png")])
    assert r.exit_code == 0, r.output
    z = load_npz(out)
    assert set(TRACKED_KEYS) <= set(z)
    assert z["vertices"].dtype == np.float32 and int(z["reference"]) == 1
    assert list(z["frames"]) == ["scan_1.ply", "scan_2.ply", "scan_3.ply"]
    assert (tmp_path / "strip.png").stat().st_size > 1000
    r = CliRunner().invoke(app, ["compress", str(out), "--out", str(tmp_path / "a.p4d"), "--iterations", "30"])
    assert r.exit_code == 0, r.output


def _run_main(args: list[str], capsys) -> tuple[int, str]:
    import sys

    from pano4d import cli

    old = sys.argv
    sys.argv = ["pano4d", *args]
    try:
        with pytest.raises(SystemExit) as e:
            cli.main()
    finally:
        sys.argv = old
    return int(e.value.code), capsys.readouterr().err


def test_cli_track_bad_inputs_are_one_line_errors(tmp_path, capsys):
    from pano4d.io import save_mesh

    s = trimesh.creation.icosphere(subdivisions=2, radius=0.5)
    empty = tmp_path / "empty"
    empty.mkdir()
    code, err = _run_main(["track", str(empty), "--out", str(tmp_path / "a.npz")], capsys)
    assert code == 2 and "empty" in err and "no mesh files" in err and err.count("\n") == 1

    bad = tmp_path / "bad"
    save_mesh(bad / "f0.ply", s.vertices, s.faces)
    (bad / "f1.ply").write_text("ply\nformat nonsense\n")
    code, err = _run_main(["track", str(bad), "--out", str(tmp_path / "a.npz")], capsys)
    assert code == 2 and "f1.ply" in err and err.count("\n") == 1

    pts = tmp_path / "points"
    save_mesh(pts / "f0.ply", s.vertices, s.faces)
    trimesh.PointCloud(s.vertices).export(pts / "f1.ply")
    code, err = _run_main(["track", str(pts), "--out", str(tmp_path / "a.npz")], capsys)
    assert code == 2 and "f1.ply" in err and "triangles" in err

    units = tmp_path / "units"
    save_mesh(units / "f0.ply", s.vertices, s.faces)
    save_mesh(units / "f1.ply", s.vertices, s.faces)
    save_mesh(units / "f2.ply", s.vertices * 1000.0, s.faces)
    code, err = _run_main(["track", str(units), "--out", str(tmp_path / "a.npz")], capsys)
    assert code == 2 and "f2.ply" in err and "units" in err and err.count("\n") == 1

    code, err = _run_main(["track", str(units), "--out", str(tmp_path / "a.npz"), "--reference", "7"], capsys)
    assert code == 2 and "--reference 7 out of range" in err
    assert not (tmp_path / "a.npz").exists()
