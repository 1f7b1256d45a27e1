"""The reference frame: the frame of lowest genus (the paper), with tie-breaks."""

from __future__ import annotations

from collections.abc import Sequence

from pano4d.surface import Topology


def choose_reference(topologies: Sequence[Topology], exclude: Sequence[int] = ()) -> int:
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
    """
    if not topologies:
        raise ValueError("no frames")
    skip = set(int(n) for n in exclude)
    candidates = [n for n in range(len(topologies)) if n not in skip] or list(range(len(topologies)))
    return min(candidates,
               key=lambda n: (topologies[n].genus, topologies[n].boundaries, topologies[n].components,
                              -topologies[n].vertices, n))
