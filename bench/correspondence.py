"""FAUST-style correspondence benchmark: pano4d against real peers, in one run.

Data: the FAUST-like synthetic set (``pano4d synth faust``: 10 evaluation subjects x
10 evaluation poses, ``mc`` scans of 10k-30k vertices, subjects and poses disjoint from
training). Protocol of FAUST: for every source scan vertex, error = Euclidean distance
on the target between the predicted point (the matched target vertex) and the true
point (ground truth), in cm. Intra-subject pairs (same subject, different pose) and
inter-subject pairs (different subjects, different poses), fixed seeded samples: the
fast methods on ``--pairs`` of each kind, the slow peers on the first ``--slow-pairs``
of the same samples (the "common" rows compare every method on exactly those pairs),
the 144-view perspective input on the first ``--medium-pairs``.

Methods:
1. ``pano4d``: shipped PDM model, Algorithm 1 voting over all 36 view pairs;
   ``pano4d-refine``: the same, then geodesic-consistency refinement
   (:mod:`pano4d.match.refine`);
   ``pano4d-zoomout``: voting, then ZoomOut seeded by the voting map with the shipped
   settings (:class:`pano4d.match.ZoomOutSettings`: 160 functions from 4,000-vertex
   decimated copies of the scans, interpolated, local final step; voting only for
   ZoomOut's sample; Laplacian bases computed once per scan, their time charged in full
   to every pair, like the descriptors');
   ``pano4d-zoomout-local``: the same with local searches from 40 functions on (faster,
   less accurate);
   ``pano4d-zoomout-full``: the session-3 setting, 80 functions of the full scans and an
   exhaustive final step;
   ``pano4d-avg``: the same descriptors averaged per vertex, then matched (ablation).
2. ``perspective``: shipped perspective model on 144 perspective depth maps, voting
   over all 144 x 144 view pairs (Wei et al. 2016's input).
3. ``zoomout``: functional maps (``pyfmaps``, ``import pyFM``): WKS descriptors with the
   orientation term, then ZoomOut.
4. ``nricp``: ``trimesh.registration.nricp_amberg`` from a rigid ICP alignment, no
   landmarks; the map is each deformed source vertex's nearest target vertex.
Also the ground-truth vertex map (``oracle``: the target vertex nearest to the true
point), the floor any vertex-to-vertex map has on these tessellations.

Also the end-to-end time of a 25k x 25k-vertex pair with the shipped model.

Writes ``docs/benchmarks/correspondence.json``, ``correspondence.md`` and
``docs/img/correspondence_curves.png`` (``docs/img/<out>_curves.png`` with ``--out``).

Usage::

    python bench/correspondence.py [--data DIR] [--pairs 30] [--slow-pairs 6] [--methods pano4d,...]
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np
import torch

from pano4d._atomic import atomic_path, write_text
from pano4d.io import load_mesh
from pano4d.match import ZoomOutSettings
from pano4d.synth import (
    correspondence_error,
    ground_truth_map,
    load_ground_truth,
    make_faust,
)

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "benchmarks"
IMG = ROOT / "docs" / "img"
#: the rows of ``--candidate``: the first two methods with the candidate model
CANDIDATE = ("pano4d@new", "pano4d-zoomout@new")
ALL = ("oracle", "pano4d", "pano4d-refine", "pano4d-zoomout", "pano4d-zoomout-local", "pano4d-zoomout-full",
       "pano4d-avg", "perspective", "zoomout", "nricp")
FULL = ZoomOutSettings(k=80, resolution=None, fine_from=None, local_from=None)  # the session-3 setting
LOCAL = ZoomOutSettings(local_from=40)  # local searches from 40 functions on
SLOW = {"zoomout", "nricp"}
MEDIUM = {"perspective"}  # 144 x 144 view pairs: run on --medium-pairs
THRESH = np.linspace(0, 10, 101)


def sample_pairs(meta: dict, kind: str, n: int, seed: int) -> list[tuple[int, int]]:
    who, which = np.array(meta["scan_subject"]), np.array(meta["scan_pose"])
    N = len(who)
    if kind == "intra":
        cand = [(a, b) for a in range(N) for b in range(N) if a != b and who[a] == who[b]]
    else:
        cand = [(a, b) for a in range(N) for b in range(N) if who[a] != who[b] and which[a] != which[b]]
    rng = np.random.default_rng(seed + (0 if kind == "intra" else 1))
    return [cand[i] for i in rng.permutation(len(cand))[:n]]


class Methods:
    """Each method: ``(src_mesh, tgt_mesh) -> target vertex per source vertex``."""

    def __init__(self) -> None:
        self._matchers: dict = {}
        self._described: dict = {}  # (views, scan index) -> (Surface, seconds to describe)
        self._basis_seconds: dict = {}  # (scan index, k, resolution) -> seconds of its Laplacian basis

    def _matcher(self, views: str):
        from pano4d.match import Matcher

        if views not in self._matchers:
            self._matchers[views] = Matcher(views, device="auto")
        return self._matchers[views]

    def describe(self, views: str, mesh, key: int):
        """Descriptors of a scan, computed once per model; returns (Surface, seconds it took)."""
        if (views, key) not in self._described:
            t = time.perf_counter()
            d = self._matcher(views).describe(mesh.vertices, mesh.faces)
            self._described[(views, key)] = (d, time.perf_counter() - t)
        return self._described[(views, key)]

    def pano4d(self, s, t, a: int, b: int, method: str = "voting", views: str = "pdm", refine: bool = False,
               zoomout: ZoomOutSettings | None = None) -> tuple[np.ndarray, float]:
        """Map and the end-to-end seconds (describing both scans + matching)."""
        m = self._matcher(views)
        (ds, ts), (dt, tt) = self.describe(views, s, a), self.describe(views, t, b)
        extra = 0.0
        if zoomout is not None:  # each scan's Laplacian basis is computed once but charged to every pair
            for d, scan in ((ds, a), (dt, b)):
                key = (scan, zoomout.k, zoomout.resolution)
                if key not in self._basis_seconds:
                    t0 = time.perf_counter()
                    d.basis(zoomout.k, zoomout.resolution)
                    self._basis_seconds[key] = time.perf_counter() - t0
                extra += self._basis_seconds[key]
        t0 = time.perf_counter()
        c = m.match(ds, dt, method=method, refine=refine, zoomout=zoomout if zoomout is not None else False)
        return c.target_vertex, ts + tt + extra + time.perf_counter() - t0

    @staticmethod
    def zoomout(s, t) -> np.ndarray:
        from pyFM.functional import FunctionalMapping
        from pyFM.mesh import TriMesh

        m_t = TriMesh(t.vertices, t.faces, area_normalize=True, center=True)
        m_s = TriMesh(s.vertices, s.faces, area_normalize=True, center=True)
        fm = FunctionalMapping(m_t, m_s)  # p2p_21 maps mesh2 (source) vertices to mesh1 (target)
        fm.preprocess(n_descr=100, descr_type="WKS", subsample_step=5, k_process=200)
        fm.fit(K=(35, 35), w_descr=1e0, w_lap=1e-2, w_dcomm=1e-1, w_orient=1e0)
        fm_zo = fm.zoomout_refine(nit=15, step=1, subsample=2000)
        return np.asarray(fm.get_p2p(FM=fm_zo), np.int64)

    @staticmethod
    def nricp(s, t) -> np.ndarray:
        import trimesh
        from scipy.spatial import cKDTree

        src = trimesh.Trimesh(s.vertices, s.faces, process=False)
        tgt = trimesh.Trimesh(t.vertices, t.faces, process=False)
        # Rigid start: centroids aligned, then ICP of a vertex sample onto the target surface.
        init = np.eye(4)
        init[:3, 3] = tgt.vertices.mean(0) - src.vertices.mean(0)
        rng = np.random.default_rng(0)
        sample = src.vertices[rng.choice(len(src.vertices), size=min(3000, len(src.vertices)), replace=False)]
        mat, _, _ = trimesh.registration.icp(sample, tgt, initial=init, max_iterations=30)
        src.apply_transform(mat)
        deformed = trimesh.registration.nricp_amberg(src, tgt)
        return cKDTree(tgt.vertices).query(deformed)[1].astype(np.int64)


def summarise(errors: list[np.ndarray]) -> dict:
    e = np.concatenate(errors) if errors else np.zeros(0)
    if e.size == 0:
        return {}
    return {"mean_cm": float(e.mean()), "median_cm": float(np.median(e)), "under_2cm": float((e < 2).mean()),
            "under_5cm": float((e < 5).mean()), "under_10cm": float((e < 10).mean()),
            "curve": [float((e <= x).mean()) for x in THRESH], "pairs": len(errors)}


def speed_pair(seed: int = 0, model: str = "pdm", keys: tuple[str, ...] | None = None) -> dict:
    """End-to-end time of one 25k x 25k pair with a model (the shipped one by default; model
    load excluded, reported apart)."""
    from pano4d.match import Matcher
    from pano4d.synth import (
        ScanOptions,
        get_body_model,
        get_pose,
        pose_bodies,
        sample_subjects,
        simulate_scan,
    )

    body = get_body_model()
    subs = sample_subjects(2, seed=seed, namespace="eval", model=body)
    bodies = [pose_bodies(subs[0], get_pose("a_pose").vector, ground=True, model=body)[0],
              pose_bodies(subs[1], get_pose("squat").vector, ground=True, model=body)[0]]
    opts = ScanOptions(method="fast", vertices=(25_000, 25_000))
    scans = [simulate_scan(b, body.faces, opts, np.random.default_rng(k)) for k, b in enumerate(bodies)]
    t = time.perf_counter()
    m = Matcher(model, device="auto")
    load = time.perf_counter() - t
    m.match((scans[0].vertices, scans[0].faces), (scans[1].vertices, scans[1].faces), zoomout=False)  # warm-up
    out = {"vertices": [len(scans[0].vertices), len(scans[1].vertices)], "model_load_seconds": load}
    for key, refine, zoomout in (("voting", False, False), ("voting+refine", True, False),
                                 ("voting+zoomout", False, ZoomOutSettings()), ("voting+zoomout-local", False, LOCAL),
                                 ("voting+zoomout-full", False, FULL)):
        if keys is not None and key not in keys:
            continue
        times = []
        for _ in range(3):
            m.timings.clear()
            t = time.perf_counter()
            m.match((scans[0].vertices, scans[0].faces), (scans[1].vertices, scans[1].faces), refine=refine,
                    zoomout=zoomout)
            times.append(time.perf_counter() - t)
        out[key] = {"seconds_median": float(np.median(times)), "seconds_all": times, "breakdown_last": dict(m.timings)}
    return out


def scan_limbs(gt) -> list[np.ndarray]:
    """Limb label of every vertex of every scan (its ground-truth template vertex's)."""
    from pano4d.net.data import scan_template_vertices
    from pano4d.synth import get_body_model

    limbs = get_body_model().limb_labels
    return [limbs[scan_template_vertices(*gt.scan(n), gt.faces)] for n in range(len(gt.names))]


def run(args) -> dict:
    from pano4d.eval.metrics import limb_swaps

    data = args.data
    if not (data / "groundtruth.npz").exists():
        make_faust(data, seed=0, progress=True)
    gt = load_ground_truth(data)
    scans = [load_mesh(data / n) for n in gt.names]
    methods = [m for m in args.methods.split(",") if m]
    cand = args.candidate
    if cand:
        methods += [m for m in CANDIDATE if m not in methods]
    bad = set(methods) - set(ALL) - set(CANDIDATE)
    if bad:
        raise SystemExit(f"unknown methods {bad}; known {ALL}")
    pairs = {k: sample_pairs(gt.meta, k, args.pairs, args.seed) for k in ("intra", "inter")}
    impl = Methods()
    base = args.baseline  # the model of the pano4d rows: the shipped PDM model by default
    fns = {"oracle": lambda s, t, a, b: ground_truth_map(gt, a, b, t.vertices),
           "pano4d": lambda s, t, a, b: impl.pano4d(s, t, a, b, "voting", base),
           "pano4d-refine": lambda s, t, a, b: impl.pano4d(s, t, a, b, "voting", base, refine=True),
           "pano4d-zoomout": lambda s, t, a, b: impl.pano4d(s, t, a, b, "voting", base, zoomout=ZoomOutSettings()),
           "pano4d-zoomout-local": lambda s, t, a, b: impl.pano4d(s, t, a, b, "voting", base, zoomout=LOCAL),
           "pano4d-zoomout-full": lambda s, t, a, b: impl.pano4d(s, t, a, b, "voting", base, zoomout=FULL),
           "pano4d-avg": lambda s, t, a, b: impl.pano4d(s, t, a, b, "vertex", base),
           "pano4d@new": lambda s, t, a, b: impl.pano4d(s, t, a, b, "voting", str(cand)),
           "pano4d-zoomout@new": lambda s, t, a, b: impl.pano4d(s, t, a, b, "voting", str(cand),
                                                                zoomout=ZoomOutSettings()),
           "perspective": lambda s, t, a, b: impl.pano4d(s, t, a, b, "voting", "perspective"),
           "zoomout": lambda s, t, a, b: impl.zoomout(s, t),
           "nricp": lambda s, t, a, b: impl.nricp(s, t)}
    res: dict = {"data": {"folder": str(data), "scans": len(scans), "pairs": pairs, "slow_pairs": args.slow_pairs,
                          "medium_pairs": args.medium_pairs,
                          "vertices": [len(s.vertices) for s in scans]},
                 "platform": {"python": platform.python_version(), "torch": torch.__version__,
                              "threads": torch.get_num_threads()}, "methods": {},
                 "candidate": str(cand) if cand else None, "baseline": base}
    limbs = scan_limbs(gt)
    for name in methods:
        out = {}
        for kind, prs in pairs.items():
            n = args.slow_pairs if name in SLOW else args.medium_pairs if name in MEDIUM else len(prs)
            errs, secs, flips = [], [], []
            for a, b in prs[:n]:
                s, t = scans[a], scans[b]
                t0 = time.perf_counter()
                pred = fns[name](s, t, a, b)
                sec = time.perf_counter() - t0
                if isinstance(pred, tuple):  # pano4d methods report their own end-to-end time
                    pred, sec = pred
                secs.append(sec)
                errs.append(correspondence_error(pred, gt.true_targets(a, b), t.vertices))
                flips.append(limb_swaps(limbs[a], limbs[b][pred]))
            out[kind] = {**summarise(errs), "seconds_per_pair": float(np.mean(secs)),
                         "flipped_pairs": int(sum(f["flipped"] for f in flips)),
                         "max_pair_mean_cm": float(max(e.mean() for e in errs)),
                         "per_pair_swapped": [f["swapped"] for f in flips],
                         "common": summarise(errs[:args.slow_pairs]),
                         "per_pair_mean_cm": [round(float(e.mean()), 3) for e in errs]}
            print(f"{name:12s} {kind}: mean {out[kind]['mean_cm']:.2f} cm over {n} pairs, "
                  f"{out[kind]['seconds_per_pair']:.1f} s/pair", flush=True)
        res["methods"][name] = out
        write_text(args.out, json.dumps(res, indent=1))  # so far (a later failure keeps it)
    if args.speed:
        # with a candidate, both models on the default matcher and voting alone only
        keys = ("voting", "voting+zoomout") if cand else None
        res["speed_25k"] = speed_pair(model=args.baseline, keys=keys)
        print("25k x 25k:", res["speed_25k"])
        if cand:
            res["speed_25k_new"] = speed_pair(model=str(cand), keys=keys)
            print("25k x 25k, candidate:", res["speed_25k_new"])
    return res


def table(res: dict) -> str:
    L = ["# Correspondence benchmark (FAUST-like synthetic set)", "",
         (f"{res['data']['scans']} `mc` scans ({min(res['data']['vertices'])}-{max(res['data']['vertices'])} vertices) of "
          "10 unseen subjects x 10 unseen poses. Error: distance on the target between predicted and true point (cm). "
          "Produced by `python bench/correspondence.py`."), ""]
    for kind in ("inter", "intra"):
        L += [f"## {kind}-subject pairs", "",
              "| method | pairs | mean (cm) | median | < 2 cm | < 5 cm | < 10 cm | common-subset mean (cm) | worst pair (cm) | flipped pairs | s / pair |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
        for name, m in res["methods"].items():
            r = m.get(kind)
            if not r:
                continue
            label = f"{name} (reused †)" if "reused_from" in m else name
            L.append(f"| {label} | {r['pairs']} | {r['mean_cm']:.2f} | {r['median_cm']:.2f} | {100 * r['under_2cm']:.1f} % | "
                     f"{100 * r['under_5cm']:.1f} % | {100 * r['under_10cm']:.1f} % | {r['common']['mean_cm']:.2f} | "
                     f"{r.get('max_pair_mean_cm', float('nan')):.2f} | {r.get('flipped_pairs', '-')} | "
                     f"{r['seconds_per_pair']:.1f} |")
        L.append("")
    L.append(f"Common subset: the first {res['data']['slow_pairs']} pairs of each sample, on which every method ran. "
             "Seconds per pair: pano4d methods end to end (rendering and descriptors of both scans + matching).")
    reused = sorted({m["reused_from"] for m in res["methods"].values() if "reused_from" in m})
    if reused:
        L.append("† copied from an earlier run of this script on the same pairs (`--reuse`; method and model unchanged "
                 "since): " + ", ".join(f"`{Path(r).name}`" for r in reused) + ".")
    L.append("Flipped pair: more than 30 % of a limb's vertices mapped onto the opposite limb (left/right arm or leg; "
             "`pano4d.eval.limb_swaps`, limbs from the body model's skinning).")
    if res.get("candidate"):
        L.append(f"`@new`: the candidate model `{res['candidate']}`, same pairs, same run; the other pano4d rows: "
                 f"`{res.get('baseline', 'pdm')}`.")
    if res.get("note"):
        L += ["", f"Note: {res['note']}"]
    for field, who in (("speed_25k", f"model `{res.get('baseline', 'pdm')}`"), ("speed_25k_new", "candidate model")):
        if field not in res:
            continue
        s = res[field]
        L += ["", f"25k x 25k pair ({s['vertices'][0]} x {s['vertices'][1]} vertices), {who}, end to end "
              f"(median of 3, model load {s['model_load_seconds']:.2f} s apart"
              + (", copied from the earlier run †" if "reused_from" in s else "") + "):", ""]
        for key in ("voting", "voting+refine", "voting+zoomout", "voting+zoomout-local", "voting+zoomout-full"):
            if key not in s:
                continue
            r = s[key]
            L.append(f"- {key}: **{r['seconds_median']:.2f} s** (" +
                     ", ".join(f"{k} {v:.2f} s" for k, v in r["breakdown_last"].items()) + ")")
    return "\n".join(L) + "\n"


def plot(res: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    for i, kind in enumerate(("inter", "intra")):
        for name, m in res["methods"].items():
            if m.get(kind):
                ax[i].plot(THRESH, 100 * np.array(m[kind]["curve"]), label=f"{name} ({m[kind]['mean_cm']:.1f} cm)",
                           ls="--" if name == "oracle" else "-")
        ax[i].set_title(f"{kind}-subject pairs")
        ax[i].set_xlabel("geodesic-free error threshold (cm, Euclidean)")
        ax[i].grid(alpha=0.3)
        ax[i].legend(fontsize=8, loc="lower right")
    ax[0].set_ylabel("% correspondences within threshold")
    fig.tight_layout()
    IMG.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110)
    plt.close(fig)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", type=Path, default=ROOT / "bench" / "work" / "faust")
    ap.add_argument("--pairs", type=int, default=30)
    ap.add_argument("--slow-pairs", type=int, default=4)
    ap.add_argument("--medium-pairs", type=int, default=8)
    ap.add_argument("--methods", default=",".join(ALL))
    ap.add_argument("--candidate", type=Path, default=None,
                    help="a second model (.safetensors or run folder): adds pano4d@new and pano4d-zoomout@new")
    ap.add_argument("--baseline", default="pdm",
                    help="model of the pano4d rows: 'pdm' (shipped, default), 'pdm_v1' (shipped before) or a path")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--no-speed", dest="speed", action="store_false")
    ap.add_argument("--out", type=Path, default=OUT / "correspondence.json")
    ap.add_argument("--note", default="", help="a remark printed with the table (e.g. what else ran)")
    ap.add_argument("--reuse", type=Path, default=None,
                    help="JSON of an earlier run on the same pairs: its methods not run now are copied (marked reused)")
    args = ap.parse_args()
    res = run(args)
    res["note"] = args.note
    if args.reuse is not None:
        old = json.loads(args.reuse.read_text())
        if old["data"]["pairs"] != json.loads(json.dumps(res["data"]["pairs"])):
            raise SystemExit(f"{args.reuse}: different pairs; cannot reuse")
        for name, r in old["methods"].items():
            if name not in res["methods"]:
                res["methods"][name] = {**r, "reused_from": str(args.reuse), "reused_platform": old["platform"]}
        res["methods"] = {k: res["methods"][k] for k in (*ALL, *CANDIDATE) if k in res["methods"]}
        if "speed_25k" not in res and "speed_25k" in old:
            res["speed_25k"] = {**old["speed_25k"], "reused_from": str(args.reuse)}
    write_text(args.out, json.dumps(res, indent=1))
    write_text(args.out.with_suffix(".md"), table(res))
    plot(res, IMG / f"{args.out.stem}_curves.png")  # correspondence_curves.png by default
    print(table(res))


if __name__ == "__main__":
    main()
