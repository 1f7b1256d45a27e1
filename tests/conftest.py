"""Shared fixtures: small real meshes and the (cached) anny body model."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh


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
