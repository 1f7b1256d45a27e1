"""Before/after figures of a new descriptor: the same pairs matched by voting alone with the
old and the new model (issue 17).

Reads the pairs of a ``bench/correspondence.py --candidate`` run, takes the inter-subject
pair on which the old model's voting map did worst and the one nearest its median, and
renders each with both models (source coloured by position, target through the map,
front and back: :func:`pano4d.viz.match.save_match_figure`).

    python bench/descriptor_figures.py --old pdm_v1 --new pdm
        # -> docs/img/descriptor_<old|new>_<worst|median>.png
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from pano4d.io import load_mesh
from pano4d.match import Matcher
from pano4d.synth import correspondence_error, load_ground_truth
from pano4d.viz.match import save_match_figure

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bench", type=Path, default=ROOT / "docs/benchmarks/correspondence_descriptor_v2.json")
    ap.add_argument("--old", default="pdm_v1")
    ap.add_argument("--new", default="pdm")
    ap.add_argument("--out", type=Path, default=ROOT / "docs/img")
    args = ap.parse_args()
    res = json.loads(args.bench.read_text())
    data = Path(res["data"]["folder"])
    gt = load_ground_truth(data)
    pairs = res["data"]["pairs"]["inter"]
    per = np.array(res["methods"]["pano4d"]["inter"]["per_pair_mean_cm"])
    picks = {"worst": int(np.argmax(per)), "median": int(np.argsort(per)[len(per) // 2])}
    matchers = {"old": Matcher(args.old), "new": Matcher(args.new)}
    for tag, i in picks.items():
        a, b = pairs[i]
        s, t = load_mesh(data / gt.names[a]), load_mesh(data / gt.names[b])
        for who, m in matchers.items():
            c = m.match((s.vertices, s.faces), (t.vertices, t.faces), zoomout=False)
            err = correspondence_error(c.target_vertex, gt.true_targets(a, b), t.vertices)
            path = args.out / f"descriptor_{who}_{tag}.png"
            save_match_figure(path, s.vertices, s.faces, t.vertices, t.faces, c.target_vertex,
                              title=f"{who} model, voting alone, inter pair {gt.names[a]} -> {gt.names[b]}: "
                                    f"mean {err.mean():.1f} cm")
            print(path, f"{err.mean():.2f} cm")


if __name__ == "__main__":
    main()
