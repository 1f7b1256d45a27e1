"""Shared fixtures: small real meshes and the (cached) anny body model."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation

# Calls that build (or need) the anny body model; a test using any of them, or a fixture
# that depends on ``body_model``, is marked ``slow`` below, so ``-m "not slow"`` is the
# quick subset. PANO4D_CHECK_QUICK=1 makes the body model raise, to prove that subset
# never builds it.
_BODY_CALLS = ("get_body_model", "pose_bodies", "sample_subjects", "make_motion", "make_faust", "make_training_set",
               "template_segmentations", "run_demo")


def pytest_collection_modifyitems(config, items):
    import inspect

    for item in items:
        fn = getattr(item, "function", None)
        try:
            src = inspect.getsource(fn) if fn is not None else ""
        except (OSError, TypeError):
            src = ""
        if "body_model" in getattr(item, "fixturenames", ()) or any(c in src for c in _BODY_CALLS):
            item.add_marker(pytest.mark.slow)


def pytest_configure(config):
    import os

    if os.environ.get("PANO4D_CHECK_QUICK"):
        import pano4d.synth.body as body

        def forbidden():
            raise RuntimeError("the quick test subset must not build the body model")

        body.BodyModel.__init__ = lambda self: forbidden()


@pytest.fixture(scope="session")
def sphere() -> trimesh.Trimesh:
    return trimesh.creation.icosphere(subdivisions=3, radius=0.5)


@pytest.fixture(scope="session")
def body_model():
    from pano4d.synth import get_body_model

    return get_body_model()


@pytest.fixture(scope="session")
def subjects(body_model):
    from pano4d.synth import sample_subjects

    return sample_subjects(4, seed=0, namespace="eval", model=body_model)


@pytest.fixture(scope="session")
def posed(body_model, subjects):
    """Subject 0 in a-pose and squat, subject 1 in a-pose: (3, V, 3)."""
    from pano4d.synth import get_pose, pose_bodies

    a, s = get_pose("a_pose").vector, get_pose("squat").vector
    return np.concatenate([pose_bodies(subjects[0], np.stack([a, s]), ground=True, model=body_model),
                           pose_bodies(subjects[1], a, ground=True, model=body_model)])


@pytest.fixture(scope="session")
def small_body(posed):
    """A ~3,000-vertex posed body ``(V (n, 3), F (m, 3))``."""
    import fast_simplification

    from pano4d.synth import get_body_model

    faces = get_body_model().faces
    v, f = fast_simplification.simplify(posed[0].astype(np.float32), np.asarray(faces, np.int32),
                                        target_reduction=1 - 3000 / len(posed[0]))
    return np.asarray(v, np.float64), np.asarray(f, np.int64)




def _rigid(v: np.ndarray, k: int) -> np.ndarray:
    R = Rotation.from_euler("z", 3.0 * k, degrees=True).as_matrix()
    c = v.mean(0)
    return (v - c) @ R.T + c + np.array([0.008 * k, 0.004 * k, 0.0])


@pytest.fixture(scope="session")
def scan_folder(small_body, tmp_path_factory):
    """4 remeshed (vertex order permuted) rigidly moving copies of a small body."""
    from pano4d.io import save_mesh

    v, f = small_body
    d = tmp_path_factory.mktemp("run") / "scans"
    rng = np.random.default_rng(0)
    for k in range(4):
        perm = rng.permutation(len(v))
        inv = np.argsort(perm)
        save_mesh(d / f"frame_{k:03d}.ply", _rigid(v, k)[perm], inv[f])
    return d


@pytest.fixture(scope="session")
def finished_run(scan_folder, tmp_path_factory):
    """``(folder, run.json content)`` of one ``run_sequence`` on :func:`scan_folder` (serial)."""
    from pano4d.pipeline import run_sequence

    out = tmp_path_factory.mktemp("finished") / "out"
    info = run_sequence(scan_folder, out, bpvf=40.0, fps=10.0, progress=False, iterations=200)
    return out, info
