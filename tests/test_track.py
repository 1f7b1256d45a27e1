"""Tracking: topology and reference choice, the sequence refinement's parts, and whole small sequences."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation

from pano4d.ops.closest import barycentric_to_points
from pano4d.surface import Surface, Topology, mesh_topology
from pano4d.track import (
    TrackSettings,
    choose_reference,
    smoothing_matrix,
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


def test_smoother_keeps_constant_velocity_and_the_reference():
    N = 9
    S = smoothing_matrix(N, 5.0, reference=3)
    t = np.arange(N, dtype=float)
    lin = np.stack([0.1 * t + 1, -0.05 * t, np.zeros(N)], 1)
    np.testing.assert_allclose(S @ lin, lin, atol=1e-9)
    noisy = lin + np.random.default_rng(0).normal(0, 0.01, lin.shape)
    out = S @ noisy
    assert np.allclose(out[3], noisy[3], atol=1e-6)  # the reference frame does not move

    def d2(x: np.ndarray) -> float:
        return float(np.abs(x[2:] - 2 * x[1:-1] + x[:-2]).mean())

    assert d2(out) < 0.5 * d2(noisy)


def test_temporal_outlier_finds_a_spike():
    rng = np.random.default_rng(1)
    N, V = 12, 50
    P = np.cumsum(rng.normal(0, 0.002, (N, V, 3)), axis=0)
    P[7, 13] += 0.1
    out = temporal_outliers(P, 0, TrackSettings())
    assert out[7, 13] and out.sum() <= 3  # the spike (its neighbours in time may follow it)


# ----------------------------------------------------------------------------- whole sequences

def _rigid(v: np.ndarray, k: int) -> np.ndarray:
    R = Rotation.from_euler("z", 4.0 * k, degrees=True).as_matrix()
    c = v.mean(0)
    return (v - c) @ R.T + c + np.array([0.01 * k, 0.005 * k, 0.0])


@pytest.mark.slow
def test_rigid_motion_is_tracked_to_the_surface(small_body):
    from pano4d.match import Matcher
    from pano4d.track import track

    v, f = small_body
    frames = [(_rigid(v, k), f) for k in range(5)]
    tr = track(frames, Matcher(None, device="cpu"), reference=0)
    assert tr.vertices.shape == (5, len(v), 3) and tr.vertices.dtype == np.float32
    np.testing.assert_array_equal(tr.vertices[0], frames[0][0].astype(np.float32))  # the reference scan itself
    truth = np.stack([_rigid(v, k) for k in range(5)])
    err = np.linalg.norm(tr.vertices - truth, axis=2)
    assert err.mean() < 0.002 and np.median(err) < 0.001, (err.mean(), np.median(err))
    for n in range(5):  # the points lie on each frame, and face + barycentrics name them
        p = barycentric_to_points(frames[n][0], f, tr.frame_face[n], tr.frame_bary[n])
        np.testing.assert_allclose(p, tr.vertices[n], atol=1e-5)


@pytest.mark.slow
def test_permuted_remesh_with_a_hole_is_tracked(small_body):
    from pano4d.match import Matcher
    from pano4d.track import track

    v, f = small_body
    rng = np.random.default_rng(0)
    frames, truths = [(v, f)], [v]
    for k in (1, 2, 3):
        perm = rng.permutation(len(v))
        inv = np.argsort(perm)
        vv = _rigid(v, k)[perm]
        ff = inv[f][rng.permutation(len(f))]
        if k == 2:  # a hole: the faces around one hand region go missing
            centre = vv[np.argmax(vv[:, 0])]
            ff = ff[np.linalg.norm(vv[ff].mean(1) - centre, axis=1) > 0.06]
        frames.append((vv, ff))
        truths.append(_rigid(v, k))
    tr = track(frames, Matcher(None, device="cpu"))
    assert tr.reference == 0  # the holed frame is never the reference
    err = np.linalg.norm(tr.vertices - np.stack(truths), axis=2)
    assert np.median(err) < 0.003, np.median(err)
    hole = np.linalg.norm(truths[2] - truths[2][np.argmax(truths[2][:, 0])], axis=1) < 0.04
    assert hole.any()
    # no counterpart on frame 2: a surface point all the same, with a lower confidence
    assert tr.confidence[2, hole].mean() < tr.confidence[2, ~hole].mean()
    assert np.isfinite(tr.vertices).all()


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

    def counting(ctx, surface, index=-1):
        calls.append(index)
        return real(ctx, surface, index)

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
