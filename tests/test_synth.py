"""Synthetic humans: conventions, subjects, poses, motions, scans and ground truth."""

from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh

from pano4d.ops.closest import ClosestPoint
from pano4d.synth import (
    DOFS,
    MOTIONS,
    POSE_LIBRARY,
    GroundTruth,
    ScanOptions,
    correspondence_error,
    ground_truth_map,
    make_motion,
    make_training_set,
    motion_poses,
    poses_in_split,
    random_poses,
    sample_subjects,
    simulate_scan,
)
from pano4d.synth.poses import LIMITS, within_limits


def test_body_conventions(body_model, posed):
    v = posed[0]
    assert body_model.faces.shape[1] == 3 and body_model.n_vertices > 10_000
    tm = trimesh.Trimesh(v, body_model.faces, process=False)
    assert tm.is_watertight and tm.volume > 0.03  # closed body surface, no eyeballs/tongue
    j = dict(zip(body_model.bone_labels, body_model.forward({}).joints[0]))
    assert j["upperarm01.L"][0] > 0.1 and j["upperarm01.R"][0] < -0.1  # left is +X
    assert j["head"][2] > j["foot.L"][2] + 1.0  # Z up
    nose_side = v[np.argmax(v[:, 2] > v[:, 2].max() - 0.15)]  # any head vertex
    head = v[v[:, 2] > v[:, 2].max() - 0.2]
    assert head[:, 1].min() < j["head"][1] - 0.05  # the face sticks out toward -Y
    del nose_side


def test_subjects_are_seeded_realistic_and_different(body_model):
    a = sample_subjects(6, seed=3, namespace="eval", model=body_model)
    b = sample_subjects(6, seed=3, namespace="eval", model=body_model)
    c = sample_subjects(6, seed=3, namespace="train", model=body_model)
    assert [s.to_json() for s in a] == [s.to_json() for s in b]
    assert {s.name for s in a}.isdisjoint({s.name for s in c})
    assert {s.sex for s in a} == {"male", "female"}
    for s in a:
        assert 1.45 <= s.height_m <= 2.00 and 18 <= s.age_years <= 70
    w = [s.phenotypes["weight"] for s in a]
    assert max(w) - min(w) > 0.5  # thin to heavy
    v = np.stack([body_model.forward(s.phenotypes).vertices[0] for s in a])
    d = np.linalg.norm(v[:, None] - v[None], axis=-1).mean(-1)
    assert d[~np.eye(len(a), dtype=bool)].min() > 0.01  # clearly different shapes


def test_pose_library_and_limits():
    assert len(POSE_LIBRARY) >= 30
    assert len({p.name for p in POSE_LIBRARY}) == len(POSE_LIBRARY)
    assert len(poses_in_split("eval")) >= 10
    for p in POSE_LIBRARY:
        assert within_limits(p.vector), p.name
    r = random_poses(200, np.random.default_rng(0))
    assert r.shape == (200, len(DOFS)) and within_limits(r).all()
    assert np.array_equal(r, random_poses(200, np.random.default_rng(0)))
    assert (LIMITS[:, 0] < LIMITS[:, 1]).all()


def test_library_poses_have_no_big_self_intersections(body_model, subjects):
    from pano4d.ops.raycast import RayCaster
    from pano4d.synth import pose_bodies
    from pano4d.synth.scan import _winding_along_rays

    P = np.stack([p.vector for p in POSE_LIBRARY])
    V = pose_bodies(subjects[0], P, model=body_model)
    idx = np.arange(0, body_model.n_vertices, 7)
    for name, v in zip([p.name for p in POSE_LIBRARY], V):
        tm = trimesh.Trimesh(v, body_model.faces, process=False)
        q = v[idx] - tm.vertex_normals[idx] * 2e-3  # just inside the own surface
        w = _winding_along_rays(RayCaster(v, body_model.faces), tm.face_normals, q, np.array([0.0, 0, 1]))
        buried = np.mean(w >= 2)  # inside the own body AND inside another part
        assert buried < 0.03, f"{name}: {buried:.1%} of the surface is buried in another body part"


@pytest.mark.parametrize("name", sorted(MOTIONS))
def test_motions_are_smooth_and_plausible(name):
    fps = 60.0
    p, h = motion_poses(name, 240, fps)
    assert within_limits(p).all()
    vel = np.diff(p, axis=0) * fps  # deg/s
    yaw = DOFS.index("root.yaw")
    vel[:, yaw] = (vel[:, yaw] / fps + 180) % 360 - 180
    vel[:, yaw] *= fps
    assert np.abs(vel).max() < 1500  # fast but humanly possible joint speeds
    acc = np.diff(vel, axis=0) * fps
    assert np.percentile(np.abs(acc), 99) < 60000
    assert (h >= 0).all() and h.max() < 0.3
    assert np.ptp(p, axis=0).max() > 20  # it moves


def test_required_motion_names():
    for n in ("jumping_jacks", "march", "squat", "boxing", "yoga", "dance", "kick", "wave", "bend"):
        assert n in MOTIONS
    p, _ = motion_poses("dance", 120, 30)
    assert np.ptp(p[:, DOFS.index("spine.twist")]) > 40  # dance has twists


@pytest.mark.parametrize("method", ["mc", "fast"])
def test_scans_are_uncorrelated_and_close(body_model, posed, method):
    a = simulate_scan(posed[0], body_model.faces, ScanOptions(method=method), rng=1, n_vertices=12_000)
    b = simulate_scan(posed[0], body_model.faces, ScanOptions(method=method), rng=2, n_vertices=16_000)
    c = simulate_scan(posed[0], body_model.faces, ScanOptions(method=method), rng=1, n_vertices=12_000)
    assert np.array_equal(a.vertices, c.vertices)  # deterministic given the seed
    for s, n in ((a, 12_000), (b, 16_000)):
        assert abs(len(s.vertices) - n) < 0.12 * n
        # true resampling: no scan vertex coincides with a template vertex
        d_t = ClosestPoint(body_model.faces.shape and posed[0], body_model.faces).query(s.vertices)[3]
        assert d_t.max() < 0.01  # scan -> body Hausdorff within a few mm
        from scipy.spatial import cKDTree

        dv, _ = cKDTree(posed[0]).query(s.vertices)
        assert np.mean(dv < 1e-6) < 0.01
        tm = trimesh.Trimesh(s.vertices, s.faces, process=False)
        assert tm.volume > 0.03  # outward orientation, closed
    assert len(a.vertices) != len(b.vertices)
    # body -> scan: most of the body is within a few mm (pockets like eye sockets, and
    # fingers closer than a voxel, are bridged: at 12k vertices mc voxels are ~16 mm)
    d_b = ClosestPoint(a.vertices, a.faces).query(posed[0])[3]
    assert np.median(d_b) < 0.003 and np.percentile(d_b, 95) < 0.01


def test_scan_noise_and_holes(body_model, posed):
    s = simulate_scan(posed[0], body_model.faces, ScanOptions(method="fast", noise_mm=2.0, holes=3), rng=0,
                      n_vertices=10_000)
    tm = trimesh.Trimesh(s.vertices, s.faces, process=False)
    assert not tm.is_watertight
    d = ClosestPoint(posed[0], body_model.faces).query(s.vertices)[3]
    assert 1.0e-3 < d.mean() < 3.0e-3


def test_merging_changes_genus_where_limbs_touch(body_model, subjects):
    from pano4d.synth import get_pose, pose_bodies

    v = pose_bodies(subjects[0], get_pose("deep_squat").vector, model=body_model)[0]
    s = simulate_scan(v, body_model.faces, ScanOptions(method="mc"), rng=0, n_vertices=12_000)
    tm = trimesh.Trimesh(s.vertices, s.faces, process=False)
    assert tm.euler_number != 2  # the template is a sphere; contacts merged into handles


def test_ground_truth_self_and_pose_swap(body_model, posed):
    opts = ScanOptions(method="fast")
    scans = [simulate_scan(v, body_model.faces, opts, rng=k, n_vertices=12_000) for k, v in enumerate(posed)]
    gt, dists = GroundTruth.from_scans(body_model.faces, list(posed), [s.vertices for s in scans],
                                       ["a", "b", "c"])
    assert max(d.max() for d in dists) < 0.01
    # a scan onto itself: the identity map has ~zero error
    e = correspondence_error(np.arange(len(scans[0].vertices)), gt.true_targets(0, 0), scans[0].vertices)
    assert e.max() < 1.0 and e.mean() < 0.05
    # onto the same subject in another pose: the ground-truth map errs only by target sampling
    gm = ground_truth_map(gt, 0, 1, scans[1].vertices)
    e_gt = correspondence_error(gm, gt.true_targets(0, 1), scans[1].vertices)
    assert e_gt.mean() < 0.6
    # while matching by spatial proximity (no correspondence knowledge) errs by the motion
    from scipy.spatial import cKDTree

    near = cKDTree(scans[1].vertices).query(scans[0].vertices)[1]
    e_near = correspondence_error(near, gt.true_targets(0, 1), scans[1].vertices)
    motion = 100 * np.linalg.norm(gt.vertices[1] - gt.vertices[0], axis=1).mean()
    assert e_near.mean() > 5 * e_gt.mean() and motion > 5
    # across subjects, same template point means same anatomy: true targets sit on the target body
    tt = gt.true_targets(0, 2)
    assert ClosestPoint(posed[2], body_model.faces).query(tt)[3].max() < 1e-4  # float32 storage


def test_ground_truth_file_round_trip(tmp_path, body_model, posed):
    s = simulate_scan(posed[0], body_model.faces, ScanOptions(method="fast"), rng=0, n_vertices=8_000)
    gt, _ = GroundTruth.from_scans(body_model.faces, [posed[0]], [s.vertices], ["x.ply"], {"k": 1})
    gt.save(tmp_path / "gt.npz")
    g2 = GroundTruth.load(tmp_path / "gt.npz")
    assert g2.names == ["x.ply"] and g2.meta == {"k": 1}
    f, b = g2.scan(0)
    assert np.array_equal(f, gt.scan(0)[0]) and np.allclose(b, gt.scan(0)[1], atol=1e-6)


def test_make_motion_on_disk(tmp_path):
    from pano4d.io import load_sequence

    gt = make_motion(tmp_path / "m", "kick", frames=3, fps=10, options=ScanOptions(method="mc", vertices=(8000, 14000)),
                     seed=0, progress=False)
    seq = load_sequence(tmp_path / "m")
    assert len(seq) == 3 and gt.vertices.shape == (3, gt.vertices.shape[1], 3)
    counts = [m.n_vertices for m in seq]
    assert len(set(counts)) == 3
    for m in seq:
        h = np.ptp(m.vertices[:, 2])
        assert 1.3 < h < 2.2
    meta = json.loads((tmp_path / "m" / "meta.json").read_text())
    assert meta["motion"] == "kick" and meta["frames"] == 3


def test_training_set_resumes(tmp_path):
    paths = make_training_set(tmp_path / "t", subjects=2, poses_per_subject=2, seed=5, progress=False,
                              options=ScanOptions(method="fast", vertices=(5000, 6000)))
    assert all(p.exists() for p in paths)
    keep = np.load(paths[3])["vertices"].copy()
    paths[3].unlink()
    mtime0 = paths[0].stat().st_mtime_ns
    make_training_set(tmp_path / "t", subjects=2, poses_per_subject=2, seed=5, progress=False,
                      options=ScanOptions(method="fast", vertices=(5000, 6000)))
    assert paths[0].stat().st_mtime_ns == mtime0  # untouched
    assert np.array_equal(np.load(paths[3])["vertices"], keep)  # regenerated identically
