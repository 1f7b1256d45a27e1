"""A matcher holding a loaded descriptor model: mesh pair -> dense correspondence."""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field

import numpy as np

from pano4d.match.voting import Correspondence, match_by_vertex_features, match_by_voting
from pano4d.match.zoomout import SamplingPlan, ZoomOutSettings, sampling_plan, zoomout_refine
from pano4d.net.model import Descriptor, load_descriptor
from pano4d.surface import Surface

METHODS: tuple[str, ...] = ("voting", "vertex")


@dataclass
class Matcher:
    """Dense matching with a descriptor network.

    Parameters
    ----------
    model
        A :class:`~pano4d.net.model.Descriptor`, a model path, ``"pdm"`` / ``"perspective"``
        (shipped models) or ``None`` (the shipped PDM model).
    device
        ``"auto"``, ``"cpu"`` or ``"cuda"``.
    up
        The meshes' up axis, ``"z"`` or ``"y"``.
    zoomout
        :class:`~pano4d.match.zoomout.ZoomOutSettings` of the ZoomOut refinement (the
        defaults: 160 functions, bases from 4,000-vertex decimated copies; faster and
        less accurate: ``ZoomOutSettings(local_from=40)``).
    """

    model: Descriptor | str | os.PathLike[str] | None = None
    device: str = "auto"
    up: str = "z"
    zoomout: ZoomOutSettings = field(default_factory=ZoomOutSettings)
    timings: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not isinstance(self.model, Descriptor):
            self.model = load_descriptor(self.model, self.device)

    @property
    def descriptor(self) -> Descriptor:
        assert isinstance(self.model, Descriptor)
        return self.model

    def describe(self, vertices: np.ndarray | Surface, faces: np.ndarray | None = None) -> Surface:
        """Render the views the model expects and compute their descriptors, once per surface.

        Parameters
        ----------
        vertices
            ``(V, 3)`` positions (any unit), or a :class:`~pano4d.surface.Surface`.
        faces
            ``(F, 3)`` triangles (not with a ``Surface``).

        Returns
        -------
        The :class:`~pano4d.surface.Surface`, holding ``(stack, features (P, H, W, d))``
        for this matcher's model and view axis; describing it again costs nothing.
        """
        s = vertices if isinstance(vertices, Surface) else Surface(vertices, faces)
        key = self._key
        if s.described(key) is None:
            t = time.perf_counter()
            stack = self.descriptor.render(s.vertices, s.faces, up=self.up)
            t1 = time.perf_counter()
            feats = self.descriptor(stack)
            t2 = time.perf_counter()
            self.timings["render"] = self.timings.get("render", 0.0) + t1 - t
            self.timings["network"] = self.timings.get("network", 0.0) + t2 - t1
            s.keep_described(key, stack, feats)
        return s

    @property
    def _key(self) -> tuple:
        return (self.descriptor.token, self.up)

    def match(self, source: Surface | tuple[np.ndarray, np.ndarray], target: Surface | tuple[np.ndarray, np.ndarray],
              method: str = "voting", keep_votes: bool = False, refine: bool = False,
              zoomout: bool | ZoomOutSettings | None = None) -> Correspondence:
        """Correspondence from ``source`` to ``target`` (meshes as ``(V, F)`` or :class:`~pano4d.surface.Surface`;
        a surface keeps its descriptors and bases, so matching it again is cheaper).

        ``method``: ``"voting"`` (Algorithm 1) or ``"vertex"`` (the averaged-feature ablation).
        ``refine``: follow with geodesic-consistency refinement (:mod:`pano4d.match.refine`).
        ``zoomout``: instead, ZoomOut seeded by that map (:mod:`pano4d.match.zoomout`;
        seeded by the geodesic refinement it collapsed, so the two are exclusive); ``True``
        uses the matcher's settings, a :class:`~pano4d.match.zoomout.ZoomOutSettings`
        these, ``False`` none (the paper's voting alone). ``None`` (default): the most
        accurate configuration ``bench/correspondence.py`` measured, voting seeding ZoomOut,
        unless ``refine`` asks for the geodesic refinement. ZoomOut reads its seed on a sample of the source only, so voting then runs
        for those rows alone unless ``keep_votes`` (a fraction of the voting time; ``voted``
        marks only sample vertices). Their votes are those of full voting; a sample vertex
        without votes takes the target of the nearest voted *sample* vertex (full voting:
        of the nearest voted vertex), so the map is not always the one ZoomOut gives from a
        full seed (``bench/zoomout_settings.py`` compares the two).
        """
        if method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {method!r}")
        if zoomout is None:
            zoomout = not refine
        if refine and zoomout:
            raise ValueError("refine and zoomout are alternatives; choose one")
        s = self.describe(source) if isinstance(source, Surface) else self.describe(*source)
        g = self.describe(target) if isinstance(target, Surface) else self.describe(*target)
        s_stack, s_feats = s.described(self._key)
        g_stack, g_feats = g.described(self._key)
        dev = self.descriptor.device
        st = zoomout if isinstance(zoomout, ZoomOutSettings) else self.zoomout
        plan: SamplingPlan | None = None
        if zoomout:
            # ZoomOut reads the seed on its sample only: one plan for both stages, and
            # voting votes for those rows alone (the same rows as full voting, about 8x
            # fewer source pixels at 25k vertices) unless all votes are asked for.
            t = time.perf_counter()
            plan = sampling_plan(s.basis(st.k, st.resolution), s.vertices, st)
            self.timings["zoomout"] = self.timings.get("zoomout", 0.0) + time.perf_counter() - t
        rows = plan.rows if plan is not None and method == "voting" and not keep_votes else None
        t = time.perf_counter()
        if method == "voting":
            c = match_by_voting(s_stack, s_feats, s.vertices, s.faces, g_stack, g_feats, g.vertices,
                                keep_votes=keep_votes, device=dev, rows=rows)
        else:
            c = match_by_vertex_features(s_stack, s_feats, s.vertices, s.faces, g_stack, g_feats, g.vertices,
                                         g.faces, device=dev)
        self.timings["match"] = self.timings.get("match", 0.0) + time.perf_counter() - t
        if refine:
            from pano4d.match.refine import geodesic_refine

            t = time.perf_counter()
            c, _ = geodesic_refine(s, None, g, None, c, device=dev)
            self.timings["refine"] = self.timings.get("refine", 0.0) + time.perf_counter() - t
        if zoomout:
            t = time.perf_counter()
            c = zoomout_refine(s.vertices, s.faces, g.vertices, g.faces, c, st, device=dev,
                               src_basis=s.basis(st.k, st.resolution),
                               tgt_basis=g.basis(st.k, st.resolution), plan=plan)
            self.timings["zoomout"] = self.timings.get("zoomout", 0.0) + time.perf_counter() - t
        return c
