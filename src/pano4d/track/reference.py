"""The reference frame: low genus (the paper), then the pose in the middle of the take.

The paper tracks from "a reference frame of lowest genus": no merged contacts, so every
part of the body is there to be tracked. The tracker's error grows with how far a frame's
pose is from the reference's (the maps' errors do: ``docs/track.md``), so among frames of
about the lowest genus the reference is one whose pose is nearest, on average, to all
the others: the medoid of the frames' D2 shape distributions
(:func:`pano4d.ops.shape.d2_distribution`, compared by :func:`pano4d.ops.shape.d2_distance`).
Preferring the lower genus among frames about as near (within 5 mm, the distributions'
sampling noise) was tried and dropped: on the held-out dance it chose the take's last frame,
and the mean error went from 0.65 to 1.05 cm (``docs/track.md``).

"About the lowest": on marching-cubes scans the genus also counts sub-centimetre handles
between fingers and skin, and varies by up to 15 from frame to frame of one take, so a
frame's lowest genus is partly chance. Where the frames' median genus is above
:data:`GENUS_SLACK`, frames up to that many handles above the lowest are candidates. On
clean captures (median genus at most that), the genus counts contacts, and only the
frames of the lowest genus are.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from pano4d.surface import Topology

#: Handles above the lowest genus that still make a frame a candidate, where the take's
#: median genus is above this (small handles of marching-cubes scans); 0 otherwise.
GENUS_SLACK = 2


def genus_slack(topologies: Sequence[Topology], candidates: Sequence[int]) -> int:
    """How many handles above the lowest genus a candidate may have (module docstring)."""
    med = float(np.median([topologies[n].genus for n in candidates])) if len(candidates) else 0.0
    return GENUS_SLACK if med > GENUS_SLACK else 0


def choose_reference(topologies: Sequence[Topology], exclude: Sequence[int] = (), avoid: Sequence[int] = (),
                     distributions: Sequence[np.ndarray] | None = None) -> int:
    """Index of the reference frame.

    Without ``distributions``: lowest genus of the largest component first (the paper:
    fewest handles, so no merged contacts), then fewest boundary loops (holes), then fewest
    components, then most vertices (the finest sampling); the earliest frame among equals.

    With them: the frames within :func:`genus_slack` handles of the lowest genus, of those
    the ones with the fewest boundary loops and components, and of those the one whose D2
    distribution is nearest on average to every frame's (the pose in the middle of the
    take); equals by the same order as without distributions.

    Parameters
    ----------
    topologies
        One :class:`~pano4d.surface.Topology` per frame.
    exclude
        Frames not to choose (content that does not belong: :data:`pano4d.track.checks.FOREIGN`),
        unless every frame is excluded. They are left out of the average too.
    avoid
        Frames chosen only when every other candidate is excluded or avoided too (mesh
        defects, :data:`pano4d.track.checks.DEFECTS`: the reference's connectivity becomes
        every frame's, and faces added or doubled also corrupt the genus the choice rests on).
    distributions
        One ``(B,)`` D2 distribution per frame (:attr:`pano4d.surface.Surface.shape_distribution`),
        or ``None``.
    """
    if not topologies:
        raise ValueError("no frames")
    skip = set(int(n) for n in exclude)
    allowed = [n for n in range(len(topologies)) if n not in skip] or list(range(len(topologies)))
    shun = set(int(n) for n in avoid)
    candidates = [n for n in allowed if n not in shun] or allowed

    def key(n: int) -> tuple:
        t = topologies[n]
        return (t.genus, t.boundaries, t.components, -t.vertices, n)

    if distributions is None:
        return min(candidates, key=key)
    if len(distributions) != len(topologies):
        raise ValueError(f"{len(distributions)} distributions for {len(topologies)} frames")
    g0 = min(topologies[n].genus for n in candidates)
    pool = [n for n in candidates if topologies[n].genus <= g0 + genus_slack(topologies, candidates)]
    holes = min((topologies[n].boundaries, topologies[n].components) for n in pool)
    pool = [n for n in pool if (topologies[n].boundaries, topologies[n].components) == holes]
    from pano4d.ops.shape import d2_distance

    H = np.stack([np.asarray(distributions[n], np.float64) for n in allowed])  # the take, exclusions left out
    spread = {n: float(d2_distance(H, np.asarray(distributions[n], np.float64)).mean()) for n in pool}
    return min(pool, key=lambda n: (spread[n],) + key(n))


def pick_reference(topologies: Sequence[Topology], checks: Sequence, candidates: Sequence[int] | None = None,
                   distributions: Sequence[np.ndarray] | None = None) -> int:
    """The reference :func:`pano4d.track.track` takes: :func:`choose_reference` over the
    ``candidates`` (default: every frame), leaving out the frames its checks
    (:class:`pano4d.track.checks.FrameCheck`, one per frame) find unfit (foreign content,
    decimated) and avoiding those with mesh defects; when every candidate is unfit, the
    lowest genus among them all the same. ``distributions``: as :func:`choose_reference`'s
    (``None``: the lowest genus alone).
    """
    allowed = set(range(len(topologies))) if candidates is None else {int(n) for n in candidates}
    unfit = [n for n, c in enumerate(checks) if c.unfit_reference or n not in allowed]
    ref = choose_reference(topologies, exclude=unfit, avoid=[n for n, c in enumerate(checks) if c.defective],
                           distributions=distributions)
    if ref not in allowed:  # every candidate is foreign: the lowest genus among them all the same
        ref = choose_reference(topologies, exclude=[n for n in range(len(topologies)) if n not in allowed])
    return ref
