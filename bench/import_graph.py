"""The package's import graph between its stages, from the source (AST, every import inside
functions included), drawn into docs/img/import_graph.png and printed as a Mermaid block for
docs/architecture.md. Fails (exit 1) on an import cycle between stages.

    python bench/import_graph.py
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "src" / "pano4d"

#: stages in pipeline order (x position), helpers below
LAYERS = [["errors", "_atomic", "surface"], ["io", "ops"], ["synth", "pdm"], ["net"], ["match"], ["track"],
          ["codec"], ["eval"], ["viz", "parallel"], ["pipeline"], ["cli"]]


def unit(path: Path) -> str:
    rel = path.relative_to(PKG)
    return rel.parts[0].removesuffix(".py") if len(rel.parts) > 1 or rel.name != "__init__.py" else "pano4d"


def graph() -> dict[str, set[str]]:
    edges: dict[str, set[str]] = {}
    for f in PKG.rglob("*.py"):
        if "node_modules" in f.parts:
            continue
        u = unit(f)
        if u in ("pano4d", "__main__"):
            continue
        for node in ast.walk(ast.parse(f.read_text())):
            names = []
            if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("pano4d"):
                names = [node.module]
            elif isinstance(node, ast.Import):
                names = [a.name for a in node.names if a.name.startswith("pano4d")]
            for n in names:
                parts = n.split(".")
                if len(parts) > 1 and parts[1] != u:
                    edges.setdefault(u, set()).add(parts[1])
        edges.setdefault(u, set())
    return edges


def cycles(edges: dict[str, set[str]]) -> list[list[str]]:
    out, state = [], {}

    def visit(n: str, stack: list[str]) -> None:
        state[n] = 1
        for m in sorted(edges.get(n, ())):
            if state.get(m) == 1:
                out.append(stack[stack.index(m):] + [m] if m in stack else [n, m])
            elif m not in state:
                visit(m, stack + [m])
        state[n] = 2

    for n in sorted(edges):
        if n not in state:
            visit(n, [n])
    return out


def draw(edges: dict[str, set[str]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    pos = {}
    for x, layer in enumerate(LAYERS):
        for y, n in enumerate(layer):
            pos[n] = (x, -y * 1.2 + (len(layer) - 1) * 0.6)
    for n in edges:
        pos.setdefault(n, (len(LAYERS), 0))
    fig, ax = plt.subplots(figsize=(13, 3.8))
    for a, bs in edges.items():
        for b in bs:
            if b in ("errors", "_atomic"):  # imported nearly everywhere: left out of the picture
                continue
            (x0, y0), (x1, y1) = pos[a], pos[b]
            ax.annotate("", xy=(x1, y1), xytext=(x0, y0),
                        arrowprops={"arrowstyle": "->", "color": "#7f8c8d", "alpha": 0.55, "lw": 0.9,
                                    "connectionstyle": "arc3,rad=0.18", "shrinkA": 14, "shrinkB": 14})
    for n, (x, y) in pos.items():
        ax.text(x, y, n, ha="center", va="center", fontsize=9,
                bbox={"boxstyle": "round,pad=0.35", "fc": "#d6eaf8" if n not in ("errors", "_atomic") else "#eeeeee",
                      "ec": "#2471a3"})
    ax.set_xlim(-0.6, len(LAYERS) - 0.4)
    ax.set_ylim(-2.0, 2.0)
    ax.axis("off")
    ax.set_title("pano4d: which stage imports which (arrow: importer -> imported; "
                 "the arrows into errors and _atomic, from nearly every stage, are left out)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def main() -> int:
    edges = graph()
    out = ROOT / "docs" / "img" / "import_graph.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    draw(edges, out)
    print("```mermaid\nflowchart LR")
    for a in sorted(edges):
        for b in sorted(edges[a]):
            print(f"  {a} --> {b}")
    print("```")
    c = cycles(edges)
    if c:
        print(f"import cycles between stages: {c}", file=sys.stderr)
        return 1
    print(f"wrote {out}; no cycle between stages", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
