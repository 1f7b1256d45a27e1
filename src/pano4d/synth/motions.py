"""Named motions: smooth, periodic joint-angle trajectories with realistic timing.

Each motion is a cycle of key poses with key times in seconds, interpolated with a
periodic Catmull-Rom spline (C1: no velocity jumps), plus an optional vertical root
trajectory for jumps (ballistic parabolas). Frame count and frame rate are free;
``motion_poses(name, frames, fps)`` samples the cycle at ``t = k / fps``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable  # noqa: UP035

import numpy as np

from pano4d.errors import UnknownNameError
from pano4d.synth.poses import DOF_INDEX, _p, clip_to_limits, pose_vector


@dataclass(frozen=True)
class Motion:
    """A named periodic motion.

    Attributes
    ----------
    name
        Command-line name.
    description
        One line.
    key_times
        ``(K,)`` seconds of the key poses within one cycle, increasing from 0.
    key_poses
        ``(K, D)`` key pose vectors, degrees.
    period
        Cycle length, seconds (the last key blends back into the first).
    jump
        Optional ``t -> height (m)`` vertical offset (vectorised), for jumping motions.
    spin
        Whole-body turn per cycle, degrees (added to ``root.yaw``).
    """

    name: str
    description: str
    key_times: np.ndarray
    key_poses: np.ndarray
    period: float
    jump: Callable[[np.ndarray], np.ndarray] | None = None
    spin: float = 0.0

    def poses(self, t: np.ndarray) -> np.ndarray:
        """``(T, D)`` pose vectors at times ``t (T,)`` seconds."""
        t = np.asarray(t, np.float64)
        phase = np.mod(t, self.period)
        kt = np.concatenate([self.key_times, [self.period]])
        kp = np.concatenate([self.key_poses, self.key_poses[:1]])
        k = len(self.key_times)
        seg = np.clip(np.searchsorted(kt, phase, side="right") - 1, 0, k - 1)
        t0, t1 = kt[seg], kt[seg + 1]
        u = ((phase - t0) / (t1 - t0))[:, None]
        p0 = kp[(seg - 1) % k]
        p1, p2 = kp[seg], kp[seg + 1]
        p3 = kp[(seg + 2) % k] if k > 1 else kp[seg]
        # Catmull-Rom, periodic: tangents from the neighbouring keys.
        m1, m2 = 0.5 * (p2 - p0), 0.5 * (p3 - p1)
        h00, h10 = 2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u
        h01, h11 = -2 * u**3 + 3 * u**2, u**3 - u**2
        out = h00 * p1 + h10 * m1 + h01 * p2 + h11 * m2
        if self.spin:
            out[:, DOF_INDEX["root.yaw"]] += self.spin * t / self.period
            out[:, DOF_INDEX["root.yaw"]] = (out[:, DOF_INDEX["root.yaw"]] + 180.0) % 360.0 - 180.0
        return clip_to_limits(out)

    def heights(self, t: np.ndarray) -> np.ndarray:
        """``(T,)`` vertical root offset, metres (0 for grounded motions)."""
        t = np.asarray(t, np.float64)
        return np.zeros_like(t) if self.jump is None else self.jump(np.mod(t, self.period))


def _keys(period: float, *frames: tuple[float, dict[str, float]]) -> tuple[np.ndarray, np.ndarray, float]:
    times = np.array([f[0] for f in frames]) * period
    poses = np.stack([pose_vector(f[1]) for f in frames])
    return times, poses, period


def _jumps(period: float, take_offs: list[tuple[float, float]], height: float):
    """Ballistic hops: ``(start, end)`` phase fractions of each flight, apex ``height`` m."""

    def f(t: np.ndarray) -> np.ndarray:
        z = np.zeros_like(t)
        for a, b in take_offs:
            s = (t / period - a) / (b - a)
            inside = (s > 0) & (s < 1)
            z[inside] = 4 * height * s[inside] * (1 - s[inside])
        return z

    return f


def _make() -> dict[str, Motion]:
    m: dict[str, Motion] = {}

    def add(name: str, desc: str, keys, jump=None, spin: float = 0.0) -> None:
        times, poses, period = keys
        m[name] = Motion(name, desc, times, poses, period, jump, spin)

    closed = _p(shoulder_abduct=-5, elbow_flex=10)
    open_ = _p(shoulder_abduct=140, elbow_flex=15, hip_abduct=22)
    add("jumping_jacks", "star jumps: arms overhead and legs apart, two hops per cycle (1.1 s)",
        _keys(1.1, (0.0, closed), (0.5, open_)),
        jump=_jumps(1.1, [(0.05, 0.40), (0.55, 0.90)], 0.10))
    left = _p({"hip_l.flex": 75, "knee_l.flex": 85, "ankle_l.flex": -10, "shoulder_r.flex": 45,
               "shoulder_l.flex": -35}, shoulder_abduct=-35, elbow_flex=35)
    right = _p({"hip_r.flex": 75, "knee_r.flex": 85, "ankle_r.flex": -10, "shoulder_l.flex": 45,
                "shoulder_r.flex": -35}, shoulder_abduct=-35, elbow_flex=35)
    mid = _p(shoulder_abduct=-35, elbow_flex=25)
    add("march", "high-knee marching in place, 1.2 s per stride pair",
        _keys(1.2, (0.0, mid), (0.25, left), (0.5, mid), (0.75, right)))
    down = _p(hip_flex=100, knee_flex=120, ankle_flex=25, spine_bend=30, shoulder_flex=85,
              shoulder_abduct=-35, elbow_flex=5)
    add("squat", "deep squats with arms forward, 2.4 s per repetition",
        _keys(2.4, (0.0, _p(shoulder_abduct=-10, elbow_flex=10)), (0.5, down)))
    guard = _p({"hip_l.flex": 20, "hip_r.flex": -5}, shoulder_flex=55, shoulder_abduct=-20,
               shoulder_swing=15, elbow_flex=125, knee_flex=20, spine_twist=10, neck_flex=10)
    jab_l = dict(guard, **{"shoulder_l.flex": 90, "elbow_l.flex": 5, "shoulder_l.swing": 25, "spine.twist": 30})
    cross_r = dict(guard, **{"shoulder_r.flex": 90, "elbow_r.flex": 5, "shoulder_r.swing": 30,
                             "spine.twist": -30, "hip_r.twist": 15})
    hook_l = dict(guard, **{"shoulder_l.abduct": 70, "shoulder_l.swing": 70, "elbow_l.flex": 95,
                            "spine.twist": -35})
    add("boxing", "jab, cross and hook from a guard, fast extensions (2.0 s combination)",
        _keys(2.0, (0.0, guard), (0.12, jab_l), (0.30, guard), (0.42, cross_r), (0.60, guard),
              (0.72, hook_l), (0.88, guard)))
    mountain = _p(shoulder_abduct=-5, elbow_flex=5)
    tree = _p({"hip_r.flex": 45, "hip_r.abduct": 50, "hip_r.twist": 40, "knee_r.flex": 130,
               "ankle_r.flex": -30}, shoulder_abduct=140, elbow_flex=15)
    warrior = _p({"hip_l.abduct": 40, "knee_l.flex": 55, "hip_l.twist": 35, "hip_r.abduct": 35,
                  "neck.twist": 60}, shoulder_abduct=45, elbow_flex=5)
    fold = _p(spine_bend=75, root_pitch=30, knee_flex=10, shoulder_flex=80, shoulder_abduct=-40)
    add("yoga", "slow flow: mountain, tree, warrior II, forward fold (4 s per transition)",
        _keys(16.0, (0.0, mountain), (0.25, tree), (0.5, warrior), (0.75, fold)))
    d1 = _p({"shoulder_r.abduct": 140, "shoulder_l.abduct": 20, "hip_r.flex": 25, "knee_r.flex": 35},
            spine_twist=40, spine_side=-15, elbow_flex=40, neck_twist=20, knee_flex=15)
    d2 = _p({"shoulder_l.abduct": 140, "shoulder_r.abduct": 20, "hip_l.flex": 25, "knee_l.flex": 35},
            spine_twist=-40, spine_side=15, elbow_flex=40, neck_twist=-20, knee_flex=15)
    dm = _p(shoulder_abduct=60, elbow_flex=90, knee_flex=30, hip_flex=15, spine_bend=10)
    add("dance", "dance with torso twists, hip sway and a full spin every 4 s",
        _keys(2.0, (0.0, dm), (0.25, d1), (0.5, dm), (0.75, d2)), spin=180.0)
    chamber = _p({"hip_r.flex": 90, "knee_r.flex": 110, "ankle_r.flex": -20}, shoulder_flex=50,
                 shoulder_abduct=-15, elbow_flex=120, spine_bend=-5)
    kick = _p({"hip_r.flex": 95, "knee_r.flex": 5, "ankle_r.flex": -35}, shoulder_flex=40,
              shoulder_abduct=-15, elbow_flex=110, spine_bend=-12)
    stance = _p(shoulder_flex=50, shoulder_abduct=-15, elbow_flex=120, knee_flex=15)
    add("kick", "front kicks with the right leg: chamber, snap, retract (1.6 s)",
        _keys(1.6, (0.0, stance), (0.3, chamber), (0.45, kick), (0.6, chamber)))
    guard = _p(shoulder_flex=50, shoulder_abduct=-15, elbow_flex=110, knee_flex=15)
    chamber_t = dict(guard, **{"hip_r.flex": 90, "knee_r.flex": 110, "ankle_r.flex": -20, "spine.bend": -5})
    kick_t = dict(guard, **{"hip_r.flex": 95, "knee_r.flex": 5, "ankle_r.flex": -35, "spine.bend": -12})
    slap = _p({"hip_r.flex": 35, "knee_r.flex": 40, "shoulder_l.flex": 15, "shoulder_l.swing": 50,
               "shoulder_l.abduct": -30, "elbow_l.flex": 20, "spine.bend": 15, "spine.twist": -15,
               "shoulder_r.flex": 50, "shoulder_r.abduct": -15, "elbow_r.flex": 110}, knee_flex=15)
    add("spin_kick", "a quarter turn with a front kick, then the left hand slaps the right thigh (1.6 s)",
        _keys(1.6, (0.0, guard), (0.24, chamber_t), (0.36, kick_t), (0.48, chamber_t), (0.66, slap), (0.84, slap)),
        spin=90.0)
    w1 = _p({"shoulder_r.abduct": 125, "elbow_r.flex": 25, "neck.side": -8, "shoulder_l.abduct": -5})
    w2 = _p({"shoulder_r.abduct": 120, "shoulder_r.swing": 20, "elbow_r.flex": 75, "neck.side": -8,
             "shoulder_l.abduct": -5})
    add("wave", "waving the right hand above the head, 2.5 waves per second",
        _keys(0.8, (0.0, w1), (0.5, w2)))
    add("bend", "bending forward to touch the toes and back up (3.2 s)",
        _keys(3.2, (0.0, _p(shoulder_abduct=-10, elbow_flex=10)),
              (0.5, _p(spine_bend=80, root_pitch=35, knee_flex=8, shoulder_flex=60, shoulder_abduct=-40,
                       neck_flex=20))))
    r1 = _p({"hip_l.flex": 65, "knee_l.flex": 95, "hip_r.flex": -25, "knee_r.flex": 45, "ankle_r.flex": -25,
             "shoulder_r.flex": 55, "shoulder_l.flex": -45, "root.pitch": 8}, shoulder_abduct=-35, elbow_flex=90)
    r2 = _p({"hip_r.flex": 65, "knee_r.flex": 95, "hip_l.flex": -25, "knee_l.flex": 45, "ankle_l.flex": -25,
             "shoulder_l.flex": 55, "shoulder_r.flex": -45, "root.pitch": 8}, shoulder_abduct=-35, elbow_flex=90)
    add("run", "running in place with flight phases, 0.7 s per stride pair",
        _keys(0.7, (0.0, r1), (0.5, r2)), jump=_jumps(0.7, [(0.1, 0.4), (0.6, 0.9)], 0.06))
    return m


MOTIONS: dict[str, Motion] = _make()


def get_motion(name: str) -> Motion:
    """A motion by name (``KeyError`` lists the names)."""
    try:
        return MOTIONS[name]
    except KeyError:
        raise UnknownNameError(f"unknown motion {name!r}; known: {', '.join(MOTIONS)}") from None


def motion_poses(name: str, frames: int, fps: float = 30.0, start: float = 0.0, variation: float = 1.0,
                 seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Sample a motion.

    People never repeat a movement exactly: with ``variation > 0`` every joint gets a
    smooth random deviation (a few sinusoids of 0.15-1.2 Hz, amplitude 3 degrees plus 10 %
    of that joint's range within the motion, times ``variation``), the cycle timing
    wanders (a smooth time warp, speed within +-20 %), and the body slowly turns and
    sways. ``variation=0`` gives the exact periodic cycle.

    Returns
    -------
    poses : ``(frames, D)`` pose vectors, degrees.
    heights : ``(frames,)`` vertical root offsets, metres.
    """
    if frames < 1:
        raise ValueError("frames must be >= 1")
    if fps <= 0:
        raise ValueError("fps must be > 0")
    if variation < 0:
        raise ValueError("variation must be >= 0")
    mo = get_motion(name)
    t = start + np.arange(frames) / fps
    if variation == 0:
        return mo.poses(t), mo.heights(t)
    rng = np.random.default_rng(np.random.SeedSequence(entropy=seed, spawn_key=(0x6D6F74, len(name))))
    # smooth time warp: tau' = 1 + sum a_i cos(w_i t + phi_i), |tau' - 1| <= 0.2 variation
    w = 2 * np.pi * rng.uniform(0.1, 0.4, 3)
    ph = rng.uniform(0, 2 * np.pi, 3)
    amp = rng.uniform(0.5, 1.0, 3)
    amp *= 0.2 * min(variation, 1.0) / amp.sum()
    tau = t + np.sum(amp[:, None] / w[:, None] * (np.sin(w[:, None] * t + ph[:, None]) - np.sin(ph[:, None])), axis=0)
    base = mo.poses(tau)
    ref = mo.poses(np.linspace(0, mo.period, 64, endpoint=False))
    span = np.ptp(ref, axis=0)
    d = base.shape[1]
    freq = 2 * np.pi * rng.uniform(0.15, 1.2, (d, 3))
    phase = rng.uniform(0, 2 * np.pi, (d, 3))
    weight = rng.normal(0, 1, (d, 3)) / np.sqrt(3)
    noise = np.einsum("dk,tdk->td", weight, np.sin(freq[None] * t[:, None, None] + phase[None]))
    dev = noise * (3.0 + 0.1 * span)[None] * variation
    yaw = DOF_INDEX["root.yaw"]
    dev[:, yaw] = 10.0 * variation * np.sin(2 * np.pi * 0.05 * t + phase[yaw, 0])
    return clip_to_limits(base + dev), mo.heights(tau)
