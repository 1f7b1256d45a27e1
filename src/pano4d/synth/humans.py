"""Subjects (seeded realistic adults) and posing them with anatomical joint angles."""

from __future__ import annotations

import zlib
from dataclasses import asdict, dataclass, field

import numpy as np

from pano4d.synth.body import BodyModel, get_body_model
from pano4d.synth.poses import DOF_INDEX, pose_to_rotations, pose_vector

#: Height range of sampled adults, metres.
HEIGHT_RANGE_M: tuple[float, float] = (1.45, 2.00)
#: Age range of sampled adults, years.
AGE_RANGE_Y: tuple[float, float] = (18.0, 70.0)


@dataclass(frozen=True)
class Subject:
    """A body shape.

    Attributes
    ----------
    name
        Unique label, ``"<namespace>-<index>"`` (e.g. ``"eval-003"``, ``"train-00042"``).
    sex
        ``"male"`` or ``"female"``.
    age_years, height_m
        Age and standing height (rest pose, top of head to sole).
    phenotypes
        anny phenotype values in [0, 1].
    """

    name: str
    sex: str
    age_years: float
    height_m: float
    phenotypes: dict[str, float] = field(default_factory=dict)

    def to_json(self) -> dict:
        return asdict(self)

    @staticmethod
    def from_json(d: dict) -> Subject:
        return Subject(str(d["name"]), str(d["sex"]), float(d["age_years"]), float(d["height_m"]),
                       {str(k): float(v) for k, v in d["phenotypes"].items()})


def _years_to_anny_age(years: float) -> float:
    """MakeHuman's age parameter: 0.1875 at 11 years, 0.5 at 25, 1.0 at 90 (piecewise linear)."""
    if years < 25.0:
        return 0.1875 + (years - 11.0) / 14.0 * 0.3125
    return min(1.0, 0.5 + (years - 25.0) / 65.0 * 0.5)


def _namespace_key(namespace: str) -> int:
    return zlib.crc32(namespace.encode())


def subject_rng(seed: int, namespace: str, index: int) -> np.random.Generator:
    """The random stream of one subject: independent of how many subjects are drawn."""
    return np.random.default_rng(np.random.SeedSequence(entropy=seed, spawn_key=(_namespace_key(namespace), index)))


def _stature(model: BodyModel, phenotypes: list[dict[str, float]]) -> np.ndarray:
    v = model.forward(phenotypes).vertices
    return v[:, :, 2].max(axis=1) - v[:, :, 2].min(axis=1)


def sample_subjects(n: int, seed: int = 0, namespace: str = "eval", model: BodyModel | None = None
                    ) -> list[Subject]:
    """Seeded, clearly different adults.

    Sexes alternate (even index male, odd female), ages are uniform in 18-70 years,
    standing heights follow sex-specific normal laws (1.76 +- 0.08 m, 1.63 +- 0.07 m)
    clipped to 1.45-2.00 m and are hit exactly by solving for anny's height parameter;
    weight and muscle are stratified over the batch so that thin, heavy, muscular and
    soft builds all appear; proportions, breast size and ancestry mix vary at random.

    Parameters
    ----------
    n
        Number of subjects.
    seed
        Base seed; subject ``i`` depends only on ``(seed, namespace, i)``.
    namespace
        Keeps evaluation (``"eval"``) and training (``"train"``) subjects disjoint.
    """
    model = model or get_body_model()
    subjects: list[Subject] = []
    strata = np.random.default_rng(np.random.SeedSequence(entropy=seed, spawn_key=(_namespace_key(namespace),)))
    # Latin-hypercube strata of (weight, muscle) over the batch: every build appears.
    w_order = strata.permutation(n)
    m_order = strata.permutation(n)
    drafts = []
    for i in range(n):
        rng = subject_rng(seed, namespace, i)
        sex = "male" if i % 2 == 0 else "female"
        years = float(rng.uniform(*AGE_RANGE_Y))
        mu, sd = (1.76, 0.08) if sex == "male" else (1.63, 0.07)
        target_h = float(np.clip(rng.normal(mu, sd), HEIGHT_RANGE_M[0] + 0.02, HEIGHT_RANGE_M[1] - 0.02))
        weight = (w_order[i] + rng.uniform(0.1, 0.9)) / n if n > 1 else rng.uniform(0.05, 0.95)
        muscle = (m_order[i] + rng.uniform(0.1, 0.9)) / n if n > 1 else rng.uniform(0.05, 0.95)
        race = rng.dirichlet([1.0, 1.0, 1.0])
        ph = {
            "gender": float(rng.uniform(0.0, 0.08)) if sex == "male" else float(rng.uniform(0.92, 1.0)),
            "age": _years_to_anny_age(years),
            "muscle": float(0.05 + 0.9 * muscle),
            "weight": float(0.05 + 0.9 * weight),
            "proportions": float(rng.uniform(0.2, 0.8)),
            "cupsize": float(rng.uniform(0.2, 0.9)) if sex == "female" else 0.5,
            "firmness": float(rng.uniform(0.3, 0.8)),
            "african": float(race[0]),
            "asian": float(race[1]),
            "caucasian": float(race[2]),
        }
        drafts.append((sex, years, target_h, ph))
    # Solve height parameter -> stature per subject (stature is monotonic in it).
    grid = np.linspace(0.0, 1.0, 9)
    for i, (sex, years, target_h, ph) in enumerate(drafts):
        trial = [dict(ph, height=float(h)) for h in grid]
        st = _stature(model, trial)
        lo = max(0, int(np.searchsorted(st, target_h)) - 1)
        # refine once around the bracket
        fine = np.linspace(grid[lo], grid[min(lo + 1, len(grid) - 1)], 5)
        st2 = _stature(model, [dict(ph, height=float(h)) for h in fine])
        hp = float(np.interp(target_h, st2, fine))
        ph["height"] = hp
        h_real = float(_stature(model, [ph])[0])
        subjects.append(Subject(f"{namespace}-{i:03d}" if n < 1000 else f"{namespace}-{i:05d}", sex,
                                round(years, 1), round(h_real, 4), ph))
    return subjects


def _hinge_axes(model: BodyModel) -> dict[str, np.ndarray]:
    j = model.forward({}).joints[0]
    bi = model.bone_index
    out: dict[str, np.ndarray] = {}
    back = np.array([0.0, 1.0, 0.0])
    for side in ("L", "R"):
        # Elbow: the rest A-pose is already flexed; the hinge is normal to the arm's plane,
        # oriented so that a positive rotation increases flexion.
        u = j[bi[f"lowerarm01.{side}"]] - j[bi[f"upperarm01.{side}"]]
        d = j[bi[f"wrist.{side}"]] - j[bi[f"lowerarm01.{side}"]]
        k = np.cross(u, d)
        out[f"lowerarm01.{side}"] = k / np.linalg.norm(k)
        out[f"rest_elbow.{side}"] = np.array([np.degrees(np.arccos(
            np.clip(u @ d / np.linalg.norm(u) / np.linalg.norm(d), -1, 1)))])
        # Knee: nearly straight at rest; flexion moves the foot backward.
        d = j[bi[f"foot.{side}"]] - j[bi[f"lowerleg01.{side}"]]
        d /= np.linalg.norm(d)
        b = back - d * (back @ d)
        k = np.cross(d, b)  # rotating d about k moves it toward b
        out[f"lowerleg01.{side}"] = k / np.linalg.norm(k)
    return out


def hinge_axes(model: BodyModel | None = None) -> dict[str, np.ndarray]:
    """Rest-pose hinge axes of elbows (flexion brings the hand forward) and knees (foot backward)."""
    model = model or get_body_model()
    cached = getattr(model, "_pano4d_hinges", None)
    if cached is None:
        cached = _hinge_axes(model)
        model._pano4d_hinges = cached  # type: ignore[attr-defined]
    return cached


def pose_bodies(subjects: Subject | list[Subject], poses: np.ndarray | dict[str, float],
                translation: np.ndarray | None = None, ground: bool = False,
                model: BodyModel | None = None, batch: int = 32) -> np.ndarray:
    """Vertices of subjects in poses.

    Parameters
    ----------
    subjects
        One subject (broadcast) or one per pose.
    poses
        ``(B, D)`` pose vectors in degrees, or one pose dict.
    translation
        ``(B, 3)`` extra root translation, metres (e.g. the height of a jump).
    ground
        Shift every body vertically so that its lowest point is where the rest pose's is
        (feet on the floor), before ``translation`` is added.
    batch
        Bodies per anny call.

    Returns
    -------
    ``(B, V, 3) float64`` template vertices, metres.
    """
    model = model or get_body_model()
    p = np.atleast_2d(pose_vector(poses))
    b = p.shape[0]
    subs = [subjects] * b if isinstance(subjects, Subject) else list(subjects)
    if len(subs) == 1 and b > 1:
        subs = subs * b
    if len(subs) != b:
        raise ValueError(f"{len(subs)} subjects for {b} poses")
    hinges = hinge_axes(model)
    out = np.empty((b, model.n_vertices, 3))
    rest_floor: dict[str, float] = {}
    for s in range(0, b, batch):
        e = min(b, s + batch)
        rots = pose_to_rotations(p[s:e], hinges)
        v = model.forward([x.phenotypes for x in subs[s:e]], rots).vertices
        if ground:
            for k in range(e - s):
                sub = subs[s + k]
                if sub.name not in rest_floor:
                    rest_floor[sub.name] = float(model.forward(sub.phenotypes).vertices[0, :, 2].min())
                v[k, :, 2] += rest_floor[sub.name] - v[k, :, 2].min()
        out[s:e] = v
    if translation is not None:
        out += np.asarray(translation, np.float64).reshape(b, 1, 3)
    return out


__all__ = ["AGE_RANGE_Y", "DOF_INDEX", "HEIGHT_RANGE_M", "Subject", "hinge_axes", "pose_bodies",
           "sample_subjects", "subject_rng"]
