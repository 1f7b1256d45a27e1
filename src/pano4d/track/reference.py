"""The reference frame: the frame of lowest genus (the paper), with tie-breaks."""

from __future__ import annotations

from collections.abc import Sequence

from pano4d.surface import Topology


def choose_reference(topologies: Sequence[Topology], exclude: Sequence[int] = (), avoid: Sequence[int] = ()) -> int:
    """Index of the reference frame.

    Lowest genus of the largest component first (the paper: fewest handles, so no
    merged contacts), then fewest boundary loops (holes), then fewest components, then
    most vertices (the finest sampling); the earliest frame among equals.

    Parameters
    ----------
    topologies
        One :class:`~pano4d.surface.Topology` per frame.
    exclude
        Frames not to choose (content that does not belong: :data:`pano4d.track.checks.FOREIGN`),
        unless every frame is excluded.
    avoid
        Frames chosen only when every other candidate is excluded or avoided too (mesh
        defects, :data:`pano4d.track.checks.DEFECTS`: the reference's connectivity becomes
        every frame's, and faces added or doubled also corrupt the genus the choice rests on).
    """
    if not topologies:
        raise ValueError("no frames")
    skip = set(int(n) for n in exclude)
    candidates = [n for n in range(len(topologies)) if n not in skip] or list(range(len(topologies)))
    shun = set(int(n) for n in avoid)
    candidates = [n for n in candidates if n not in shun] or candidates
    return min(candidates,
               key=lambda n: (topologies[n].genus, topologies[n].boundaries, topologies[n].components,
                              -topologies[n].vertices, n))


def pick_reference(topologies: Sequence[Topology], checks: Sequence, candidates: Sequence[int] | None = None) -> int:
    """The reference :func:`pano4d.track.track` takes: :func:`choose_reference` over the
    ``candidates`` (default: every frame), leaving out the frames its checks
    (:class:`pano4d.track.checks.FrameCheck`, one per frame) find unfit (foreign content,
    decimated) and avoiding those with mesh defects; when every candidate is unfit, the
    lowest genus among them all the same.
    """
    allowed = set(range(len(topologies))) if candidates is None else {int(n) for n in candidates}
    ref = choose_reference(topologies, exclude=[n for n, c in enumerate(checks) if c.unfit_reference or n not in allowed],
                           avoid=[n for n, c in enumerate(checks) if c.defective])
    if ref not in allowed:  # every candidate is foreign: the lowest genus among them all the same
        ref = choose_reference(topologies, exclude=[n for n in range(len(topologies)) if n not in allowed])
    return ref
