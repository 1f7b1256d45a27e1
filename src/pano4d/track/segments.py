"""Segments: the paper's remedy where one reference cannot serve the whole sequence.

The paper's conclusion: "topology changes and occlusions may cause the correspondence
tracking failure. A potential solution is to partition the sequence into shorter,
topologically coherent segments." A tracked surface cannot grow a part its reference lacks
(a prop picked up, a garment opening, a second person entering): those frames are left
partly uncovered, whatever the tracker does. The split rule (``docs/track.md``):

1. Track the whole sequence from one reference (lowest genus), as :func:`~pano4d.track.track`.
2. Mark the frames that *fail* (:func:`failing_frames`, by the visible-failure measures of
   :mod:`pano4d.eval.visible`): the scan sticks out of the tracked surface (its farthest
   point over 10 mm *and* over 2 % of its vertices beyond 1 cm), or over 1 % of the
   triangles are crumpled.
3. Join failing runs separated by fewer than the minimum length of good frames, and drop
   runs shorter than it (:func:`failing_runs`): a few short failures do not split.
4. The run nearest the reference on each side starts a new segment, reaching from the run
   to that end of the sequence (the frames beyond a run were chained through it); its
   reference is chosen among the frames *of the run* (a frame that has the new part), by the same rule. The
   frames between keep the reference and its tracking.
5. Track each new segment and go back to 2 on it. A new segment is kept only when it
   covers its run's frames better than its parent did (fewer failing frames); otherwise the
   parent's tracking of those frames stays and they are not split again.

A sequence without failing runs is one segment, tracked exactly as by
:func:`~pano4d.track.track` (the same code path, the same result).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from pano4d._atomic import load_npz, save_npz
from pano4d.errors import InputError
from pano4d.io.mesh import Mesh
from pano4d.surface import Surface
from pano4d.track.settings import SegmentSettings, TrackSettings
from pano4d.track.tracker import Tracked, _as_surfaces, check_units, track, tracked_from


@dataclass
class Segment:
    """One segment of a sequence: frames ``start .. start + tracked.n_frames - 1`` of the
    sequence, tracked from their own reference (``start + tracked.reference``)."""

    start: int
    tracked: Tracked

    @property
    def stop(self) -> int:
        """One past the segment's last frame (sequence index)."""
        return self.start + self.tracked.n_frames

    @property
    def reference(self) -> int:
        """The segment's reference frame, sequence index."""
        return self.start + self.tracked.reference


def failing_frames(tracked: Tracked, settings: SegmentSettings | None = None) -> np.ndarray:
    """``(N,) bool`` frames the reference does not serve (module docstring, step 2), from
    ``tracked.stats["visible"]`` (no figures for a frame: not failing)."""
    st = settings if settings is not None else SegmentSettings()
    vis = tracked.stats.get("visible") or [{} for _ in range(tracked.n_frames)]
    out = np.zeros(tracked.n_frames, bool)
    for n, r in enumerate(vis):
        if not r:
            continue
        uncovered = r.get("scan_farthest_mm", 0.0) > st.farthest_mm and r.get("uncovered_10mm", 0.0) > st.uncovered
        out[n] = uncovered or r.get("crumpled", 0.0) > st.crumpled
    return out


def failing_runs(fail: np.ndarray, min_length: int) -> list[tuple[int, int]]:
    """Runs ``[a, b)`` of failing frames, joined across gaps shorter than ``min_length`` and
    kept when at least ``min_length`` long."""
    idx = np.flatnonzero(np.asarray(fail, bool))
    runs: list[list[int]] = []
    for n in idx:
        if runs and n - runs[-1][1] < min_length:
            runs[-1][1] = int(n) + 1
        else:
            runs.append([int(n), int(n) + 1])
    return [(a, b) for a, b in runs if b - a >= min_length]


def track_segments(frames: Sequence[Surface | Mesh | tuple[np.ndarray, np.ndarray]], matcher=None,
                   reference: int | None = None, settings: TrackSettings | None = None,
                   names: Sequence[str] | None = None, work: str | os.PathLike[str] | None = None,
                   progress: bool = False, fps: float = 30.0, client=None) -> list[Segment]:
    """Track a sequence, split into segments where one reference cannot cover the frames.

    Parameters are those of :func:`~pano4d.track.track` (``reference`` fixes the first
    segment's reference; the split rule is ``settings.segments``, module docstring).

    Returns
    -------
    The segments in frame order, covering every frame once: ``[Segment(0, tracked)]`` when
    no split was needed (``tracked`` as :func:`~pano4d.track.track` gives it). Each
    segment's ``tracked.stats["segment"]`` records why it exists (``"first"``, or the
    failing run it was split for, with the frames that failed before and after).
    """
    from pano4d.match import Matcher

    st = settings if settings is not None else TrackSettings()
    if len(frames) == 0:
        raise InputError("no frames to track")
    surfaces, nm = _as_surfaces(frames, names)
    check_units(surfaces, nm)
    matcher = matcher if matcher is not None else Matcher(None)
    seg = st.segments
    L = seg.min_length(fps)
    budget = [seg.max_segments - 1]  # new segments still allowed

    def run(a: int, b: int, cand: Sequence[int] | None, ref: int | None) -> Tracked:
        return track(surfaces[a:b], matcher, reference=ref, settings=st, names=nm[a:b], work=work, progress=progress,
                     fps=fps, client=client, candidates=None if cand is None else [c - a for c in cand], first=a)

    def split(a: int, tr: Tracked) -> list[Segment]:
        """``tr`` (frames ``a ..``) with its failing runs nearest the reference split off."""
        fail = failing_frames(tr, seg)
        r, N = tr.reference, tr.n_frames
        runs = failing_runs(fail, L) if seg.enabled else []
        left = [x for x in runs if x[1] <= r]
        right = [x for x in runs if x[0] > r]
        lo, hi = 0, N
        before: list[Segment] = []
        after: list[Segment] = []
        if left:
            got = child(a, a + left[-1][1], (a + left[-1][0], a + left[-1][1]), fail[: left[-1][1]])
            if got is not None:
                before, lo = got, left[-1][1]
        if right:
            got = child(a + right[0][0], a + N, (a + right[0][0], a + right[0][1]), fail[right[0][0] :])
            if got is not None:
                after, hi = got, right[0][0]
        mid = tr if (lo, hi) == (0, N) else tr.slice(lo, hi)
        return [*before, Segment(a + lo, mid), *after]

    def child(a: int, b: int, run_: tuple[int, int], parent_fail: np.ndarray) -> list[Segment] | None:
        """Frames ``a:b`` tracked from a reference in ``run_`` and split further; ``None``
        when that does not cover the run's frames better than the parent (or no segment is
        left in the budget)."""
        if budget[0] <= 0:
            return None
        budget[0] -= 1
        tr = run(a, b, range(*run_), None)
        k0, k1 = run_[0] - a, run_[1] - a
        was, now = int(parent_fail[k0:k1].sum()), int(failing_frames(tr, seg)[k0:k1].sum())
        if now >= was:
            budget[0] += 1
            return None
        tr.stats["segment"] = {"run": [run_[0], run_[1]], "failing_before": was, "failing_after": now}
        return split(a, tr)

    first = run(0, len(surfaces), None, reference)
    first.stats["segment"] = "first"
    return split(0, first)


def save_segments(path: str | os.PathLike[str], segments: Sequence[Segment]) -> None:
    """Write the segments to one ``.npz``, atomically: one segment is exactly
    :meth:`Tracked.save`'s file; several hold ``segment_starts (S,) int64`` and each
    segment's :data:`~pano4d.track.TRACKED_KEYS` (and ``fps``, ``stats``) prefixed ``s{k}.``."""
    if len(segments) == 1:
        segments[0].tracked.save(path)
        return
    arrays: dict[str, np.ndarray] = {"segment_starts": np.array([s.start for s in segments], np.int64)}
    for k, s in enumerate(segments):
        arrays.update(s.tracked.arrays(f"s{k}."))
    save_npz(path, **arrays)


def load_segments(path: str | os.PathLike[str]) -> list[Segment]:
    """Read what :func:`save_segments` (or :meth:`Tracked.save`) wrote."""
    z = load_npz(path)
    if "segment_starts" not in z:
        return [Segment(0, tracked_from(z, path=path))]
    starts = [int(x) for x in z["segment_starts"]]
    out = [Segment(a, tracked_from(z, f"s{k}.", path)) for k, a in enumerate(starts)]
    if [s.start for s in out] != [0] + [s.stop for s in out[:-1]]:
        raise InputError("segments are not contiguous from frame 0", path)
    return out
