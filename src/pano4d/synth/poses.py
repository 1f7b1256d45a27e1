"""Anatomical joint angles, joint limits, a library of named static poses, random poses.

A pose is a vector of joint angles in degrees (``DOFS`` order), or equivalently a dict
``"joint.dof" -> degrees`` with missing entries at rest (anny's A-pose). Angles are
anatomical: positive ``flex`` bends a joint the way it naturally bends (elbow, knee:
flexion; shoulder and hip: forward), ``abduct`` moves a limb away from the midline, and
``twist``/``side`` turn or bend the trunk to the body's *left*. ``shoulder.abduct = 45``
lifts an arm from the rest A-pose to horizontal (T-pose), ``135`` above the head.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pano4d.errors import UnknownNameError

#: Degrees of freedom, their limits (degrees), in vector order.
_DOF_TABLE: list[tuple[str, float, float]] = [
    ("root.yaw", -180.0, 180.0),     # whole-body turn to the left about +Z
    ("root.pitch", -30.0, 90.0),     # whole-body lean forward
    ("root.roll", -30.0, 30.0),      # whole-body lean to the left
    ("spine.bend", -30.0, 90.0),     # trunk flexion (forward)
    ("spine.side", -40.0, 40.0),     # lateral bend to the left
    ("spine.twist", -50.0, 50.0),    # axial rotation to the left
    ("neck.flex", -40.0, 60.0),
    ("neck.side", -40.0, 40.0),
    ("neck.twist", -70.0, 70.0),
]
for _s in ("l", "r"):
    _DOF_TABLE += [
        (f"shoulder_{_s}.abduct", -45.0, 150.0),  # 0 = rest A-pose, -45 = arm at the side
        (f"shoulder_{_s}.flex", -50.0, 160.0),
        (f"shoulder_{_s}.swing", -40.0, 90.0),   # horizontal swing toward the front
        (f"elbow_{_s}.flex", 0.0, 145.0),
        (f"hip_{_s}.flex", -40.0, 125.0),
        (f"hip_{_s}.abduct", -20.0, 60.0),
        (f"hip_{_s}.twist", -40.0, 45.0),        # external rotation
        (f"knee_{_s}.flex", 0.0, 145.0),
        (f"ankle_{_s}.flex", -45.0, 30.0),       # dorsiflexion (toes up) positive
    ]

DOFS: tuple[str, ...] = tuple(n for n, _, _ in _DOF_TABLE)
DOF_INDEX: dict[str, int] = {n: i for i, n in enumerate(DOFS)}
#: ``(D, 2)`` lower and upper joint limits, degrees.
LIMITS: np.ndarray = np.array([(lo, hi) for _, lo, hi in _DOF_TABLE], dtype=np.float64)


def pose_vector(pose: dict[str, float] | np.ndarray | None) -> np.ndarray:
    """A pose as a ``(D,) float64`` vector of degrees (dicts are filled with rest values)."""
    if pose is None:
        return np.zeros(len(DOFS))
    if isinstance(pose, dict):
        v = np.zeros(len(DOFS))
        for k, a in pose.items():
            if k not in DOF_INDEX:
                raise UnknownNameError(f"unknown degree of freedom {k!r}; known: {', '.join(DOFS)}")
            v[DOF_INDEX[k]] = a
        return v
    v = np.asarray(pose, dtype=np.float64)
    if v.shape[-1] != len(DOFS):
        raise ValueError(f"pose vectors have {len(DOFS)} entries, got {v.shape}")
    return v


def within_limits(poses: np.ndarray, tol: float = 1e-9) -> np.ndarray:
    """``(...,) bool``: which poses ``(..., D)`` respect every joint limit."""
    p = np.asarray(poses)
    return np.all((p >= LIMITS[:, 0] - tol) & (p <= LIMITS[:, 1] + tol), axis=-1)


def clip_to_limits(poses: np.ndarray) -> np.ndarray:
    """Clamp poses ``(..., D)`` into the joint limits."""
    return np.clip(poses, LIMITS[:, 0], LIMITS[:, 1])


@dataclass(frozen=True)
class NamedPose:
    """A library pose: ``name``, ``split`` (``"train"`` or ``"eval"``) and the angles."""

    name: str
    split: str
    angles: dict[str, float]

    @property
    def vector(self) -> np.ndarray:
        return pose_vector(self.angles)


def _sym(**kw: float) -> dict[str, float]:
    """Expand ``shoulder_abduct=45`` style keys into both sides (``shoulder_l.abduct``...)."""
    out: dict[str, float] = {}
    for k, v in kw.items():
        joint, dof = k.rsplit("_", 1)
        if joint.endswith(("_l", "_r")) or joint in ("root", "spine", "neck"):
            out[f"{joint}.{dof}"] = v
        else:
            out[f"{joint}_l.{dof}"] = v
            out[f"{joint}_r.{dof}"] = v
    return out


def _p(base: dict[str, float] | None = None, **kw: float) -> dict[str, float]:
    d = dict(base or {})
    d.update(_sym(**kw))
    return d


#: The library of named static poses; the ``eval`` ones are what FAUST-like data uses.
POSE_LIBRARY: tuple[NamedPose, ...] = (
    # --- evaluation poses (never used for training) ---
    NamedPose("a_pose", "eval", _p(elbow_flex=15)),
    NamedPose("t_pose", "eval", _p(shoulder_abduct=45)),
    NamedPose("arms_up", "eval", _p(shoulder_abduct=130, spine_bend=-5)),
    NamedPose("squat", "eval", _p(hip_flex=95, knee_flex=115, ankle_flex=25, spine_bend=25,
                                  shoulder_flex=85, shoulder_abduct=-35, elbow_flex=10)),
    NamedPose("lunge_left", "eval", _p({"hip_l.flex": 60, "knee_l.flex": 70, "hip_r.flex": -35,
                                        "knee_r.flex": 15, "ankle_r.flex": -15}, shoulder_abduct=20,
                                       spine_twist=10)),
    NamedPose("kick_front_right", "eval", _p({"hip_r.flex": 85, "knee_r.flex": 20, "ankle_r.flex": -20,
                                              "shoulder_l.flex": 40, "shoulder_r.flex": -20},
                                             elbow_flex=60, spine_bend=-5)),
    NamedPose("bend_forward", "eval", _p(spine_bend=70, root_pitch=25, knee_flex=10, shoulder_flex=70)),
    NamedPose("twist_left", "eval", _p(spine_twist=45, neck_twist=30, shoulder_abduct=40, elbow_flex=80)),
    NamedPose("boxing_guard", "eval", _p({"hip_l.flex": 20, "hip_r.flex": -5}, shoulder_flex=55,
                                         shoulder_abduct=10, shoulder_swing=10, elbow_flex=130,
                                         knee_flex=20, spine_twist=15, neck_flex=10)),
    NamedPose("tree_yoga", "eval", _p({"hip_r.flex": 45, "hip_r.abduct": 50, "hip_r.twist": 40,
                                       "knee_r.flex": 130, "ankle_r.flex": -30}, shoulder_abduct=140,
                                      elbow_flex=20)),
    # --- training poses ---
    NamedPose("stand_relaxed", "train", _p(shoulder_abduct=-8, elbow_flex=10, neck_flex=5)),
    NamedPose("arms_forward", "train", _p(shoulder_flex=90, shoulder_abduct=-40)),
    NamedPose("hands_on_hips", "train", _p(shoulder_abduct=25, shoulder_flex=-20, elbow_flex=100,
                                           shoulder_swing=-20)),
    NamedPose("hands_on_head", "train", _p(shoulder_abduct=120, shoulder_swing=20, elbow_flex=140)),
    NamedPose("wave_right", "train", _p({"shoulder_r.abduct": 120, "elbow_r.flex": 60, "neck.side": -10})),
    NamedPose("wave_left", "train", _p({"shoulder_l.abduct": 120, "elbow_l.flex": 60, "neck.side": 10})),
    NamedPose("deep_squat", "train", _p(hip_flex=110, knee_flex=128, ankle_flex=28, spine_bend=35,
                                        shoulder_flex=70, hip_abduct=15, hip_twist=20)),
    NamedPose("lunge_right", "train", _p({"hip_r.flex": 60, "knee_r.flex": 70, "hip_l.flex": -35,
                                         "knee_l.flex": 15, "ankle_l.flex": -15}, shoulder_abduct=20,
                                        spine_twist=-10)),
    NamedPose("kick_side_left", "train", _p({"hip_l.abduct": 55, "knee_l.flex": 15, "spine.side": -25,
                                            "shoulder_r.abduct": 60}, shoulder_flex=30, elbow_flex=90)),
    NamedPose("knee_raise_left", "train", _p({"hip_l.flex": 95, "knee_l.flex": 100, "shoulder_r.flex": 40,
                                             "shoulder_l.flex": -25}, elbow_flex=80)),
    NamedPose("knee_raise_right", "train", _p({"hip_r.flex": 95, "knee_r.flex": 100, "shoulder_l.flex": 40,
                                              "shoulder_r.flex": -25}, elbow_flex=80)),
    NamedPose("side_bend_left", "train", _p({"shoulder_r.abduct": 135}, spine_side=30, neck_side=10)),
    NamedPose("side_bend_right", "train", _p({"shoulder_l.abduct": 135}, spine_side=-30, neck_side=-10)),
    NamedPose("twist_right", "train", _p(spine_twist=-45, neck_twist=-30, shoulder_abduct=40, elbow_flex=80)),
    NamedPose("punch_right", "train", _p({"shoulder_r.flex": 90, "elbow_r.flex": 5, "shoulder_l.flex": 55,
                                         "elbow_l.flex": 130, "hip_l.flex": 20}, spine_twist=-25,
                                        knee_flex=15)),
    NamedPose("star_jump", "train", _p(shoulder_abduct=140, hip_abduct=30)),
    NamedPose("warrior_two", "train", _p({"hip_l.abduct": 40, "knee_l.flex": 60, "hip_l.twist": 35,
                                         "hip_r.abduct": 35, "neck.twist": 60}, shoulder_abduct=45)),
    NamedPose("march_left", "train", _p({"hip_l.flex": 60, "knee_l.flex": 70, "shoulder_r.flex": 35,
                                        "shoulder_l.flex": -30}, elbow_flex=30)),
    NamedPose("run_stride", "train", _p({"hip_l.flex": 55, "knee_l.flex": 95, "hip_r.flex": -20,
                                        "knee_r.flex": 40, "shoulder_r.flex": 45, "shoulder_l.flex": -40,
                                        "root.pitch": 10}, elbow_flex=90)),
    NamedPose("look_up", "train", _p(neck_flex=-35, spine_bend=-15, shoulder_abduct=10)),
    NamedPose("look_down_left", "train", _p(neck_flex=40, neck_twist=40)),
    NamedPose("stretch_up", "train", _p(shoulder_flex=160, ankle_flex=-30, spine_bend=-10)),
    NamedPose("crouch", "train", _p(hip_flex=85, knee_flex=130, ankle_flex=25, spine_bend=50,
                                    shoulder_flex=30, elbow_flex=40, root_pitch=10)),
    NamedPose("archer", "train", _p({"shoulder_l.abduct": 45, "shoulder_l.swing": 10, "shoulder_r.abduct": 48,
                                    "shoulder_r.swing": 35, "elbow_r.flex": 120, "neck.twist": 70,
                                    "hip_l.abduct": 15, "hip_r.abduct": 15})),
    NamedPose("arabesque", "train", _p({"hip_r.flex": -25, "knee_r.flex": 5, "root.pitch": 45,
                                       "shoulder_l.flex": 150, "shoulder_r.abduct": 50, "spine.bend": -20})),
    NamedPose("dance_disco", "train", _p({"shoulder_r.abduct": 140, "shoulder_r.swing": 30, "shoulder_l.abduct": -10,
                                         "shoulder_l.swing": 30, "elbow_l.flex": 30, "hip_r.flex": 20,
                                         "knee_r.flex": 30, "spine.side": -15})),
    NamedPose("sit_air", "train", _p(hip_flex=90, knee_flex=90, shoulder_flex=20, elbow_flex=60)),
)

POSES: dict[str, NamedPose] = {p.name: p for p in POSE_LIBRARY}


def poses_in_split(split: str) -> list[NamedPose]:
    """Library poses of a split (``"train"`` or ``"eval"``)."""
    if split not in ("train", "eval"):
        raise ValueError(f"split must be 'train' or 'eval', got {split!r}")
    return [p for p in POSE_LIBRARY if p.split == split]


def get_pose(name: str) -> NamedPose:
    """A library pose by name (``KeyError`` lists the names)."""
    try:
        return POSES[name]
    except KeyError:
        raise UnknownNameError(f"unknown pose {name!r}; known: {', '.join(POSES)}") from None


def random_poses(n: int, rng: np.random.Generator, split: str = "train", noise: float = 0.12,
                 yaw: bool = True) -> np.ndarray:
    """Random plausible poses for training volume.

    Each pose blends two random library poses of ``split`` with a random weight, adds
    Gaussian noise of ``noise`` times each joint's range, clamps to the joint limits and,
    when ``yaw``, turns the body to a uniform random heading.

    Returns
    -------
    ``(n, D) float64`` pose vectors, degrees.
    """
    lib = np.stack([p.vector for p in poses_in_split(split)])
    a = lib[rng.integers(0, len(lib), n)]
    b = lib[rng.integers(0, len(lib), n)]
    w = rng.uniform(0.0, 1.0, (n, 1))
    span = LIMITS[:, 1] - LIMITS[:, 0]
    span[DOF_INDEX["root.yaw"]] = 0.0
    p = w * a + (1 - w) * b + rng.normal(0.0, 1.0, a.shape) * noise * span
    if yaw:
        p[:, DOF_INDEX["root.yaw"]] = rng.uniform(-180.0, 180.0, n)
    return clip_to_limits(p)


# --------------------------------------------------------------------------- rig mapping

def _rot(axis: np.ndarray, deg: np.ndarray) -> np.ndarray:
    """Rotation matrices ``(B, 3, 3)`` about a unit ``axis (3,)`` by ``deg (B,)`` degrees."""
    a = np.asarray(axis, np.float64) / np.linalg.norm(axis)
    t = np.deg2rad(np.asarray(deg, np.float64))[:, None, None]
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(t) * k + (1 - np.cos(t)) * (k @ k)


_X, _Y, _Z = np.eye(3)


def pose_to_rotations(poses: np.ndarray, hinge_axes: dict[str, np.ndarray] | None = None
                      ) -> dict[str, np.ndarray]:
    """Map pose vectors to anny bone rotations.

    Parameters
    ----------
    poses
        ``(B, D)`` joint angles in degrees.
    hinge_axes
        Optional ``bone -> (3,)`` rest-pose hinge axes of elbows and knees (measured on the
        model, see :func:`pano4d.synth.humans.hinge_axes`); the world X axis otherwise.

    Returns
    -------
    dict
        ``bone -> (B, 3, 3)`` rotations about world-aligned axes (anny "local-ref").
    """
    p = np.atleast_2d(pose_vector(poses))
    g = {n: p[:, i] for n, i in DOF_INDEX.items()}
    hinge_axes = hinge_axes or {}
    out: dict[str, np.ndarray] = {}

    def put(bone: str, r: np.ndarray) -> None:
        out[bone] = out[bone] @ r if bone in out else r

    # Whole body: roll, then pitch, then yaw.
    put("root", _rot(_Z, g["root.yaw"]) @ _rot(_X, g["root.pitch"]) @ _rot(_Y, g["root.roll"]))
    # Trunk and neck: spread over the chain so it bends smoothly.
    for bones, pre in ((("spine04", "spine03", "spine02", "spine01"), "spine"),
                       (("neck01", "neck02", "neck03", "head"), "neck")):
        flex = g[f"{pre}.bend" if pre == "spine" else f"{pre}.flex"] / len(bones)
        for b in bones:
            put(b, _rot(_Z, g[f"{pre}.twist"] / len(bones)) @ _rot(_Y, g[f"{pre}.side"] / len(bones))
                @ _rot(_X, flex))
    for s, side in (("l", "L"), ("r", "R")):
        m = 1.0 if s == "l" else -1.0  # mirror: the left side is +X
        abd, flex, swing = g[f"shoulder_{s}.abduct"], g[f"shoulder_{s}.flex"], g[f"shoulder_{s}.swing"]
        # Shoulder girdle follows arm elevation above the horizontal (scapulohumeral rhythm).
        elev = np.clip(abd - 45.0, 0.0, None) * 0.25 + np.clip(flex - 90.0, 0.0, None) * 0.2
        put(f"clavicle.{side}", _rot(-m * _Y, elev))
        # Abduct first (in the coronal plane), then flex forward, then swing horizontally.
        put(f"upperarm01.{side}", _rot(-m * _Z, swing) @ _rot(-_X, flex) @ _rot(-m * _Y, abd - elev))
        # Elbow angles are anatomical (0 = straight arm); anny's rest pose is already flexed.
        rest = float(hinge_axes.get(f"rest_elbow.{side}", np.zeros(1))[0])
        put(f"lowerarm01.{side}", _rot(hinge_axes.get(f"lowerarm01.{side}", -_X), g[f"elbow_{s}.flex"] - rest))
        put(f"upperleg01.{side}", _rot(m * _Z, g[f"hip_{s}.twist"]) @ _rot(-m * _Y, g[f"hip_{s}.abduct"])
            @ _rot(-_X, g[f"hip_{s}.flex"]))
        put(f"lowerleg01.{side}", _rot(hinge_axes.get(f"lowerleg01.{side}", _X), g[f"knee_{s}.flex"]))
        put(f"foot.{side}", _rot(-_X, g[f"ankle_{s}.flex"]))
    return out
