"""Solve the benchmark's Wall with two methods and plot both plans, notebook style.

    pip install ./python matplotlib
    python examples/wall_methods.py [path/to/p6-wall.g] [out.png]

The scene comes from the benchmark folder ($SUBGOAL_BENCHMARKS or ../shared/benchmarks).
"""

import os
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as patches
import matplotlib.pyplot as plt
import numpy as np

import subgoal

root = pathlib.Path(__file__).resolve().parents[1]
bench = pathlib.Path(os.environ.get("SUBGOAL_BENCHMARKS", root.parent / "shared" / "benchmarks"))
scene = sys.argv[1] if len(sys.argv) > 1 else str(bench / "puzzles" / "p6-wall.g")
out = sys.argv[2] if len(sys.argv) > 2 else "wall-methods.png"

puzzle = subgoal.load(scene)
results = {
    "Rnd+FPR": subgoal.solve(puzzle, method="rnd", seed=1, timeout=60),
    "MBTS baseline": subgoal.solve(puzzle, method="mbts", seed=1, timeout=60),
}


def rounded_box(ax, shape, **style):
    """A rounded box (center, size, corner radius, angle) as a matplotlib patch."""
    (cx, cy), (w, h), r = shape["center"], shape["size"], shape["radius"]
    box = patches.FancyBboxPatch(
        (cx - w / 2 + r, cy - h / 2 + r),
        w - 2 * r,
        h - 2 * r,
        boxstyle=f"round,pad={r}",
        **style,
    )
    rot = matplotlib.transforms.Affine2D().rotate_around(cx, cy, shape["angle"])
    box.set_transform(rot + ax.transData)
    ax.add_patch(box)


fig, axes = plt.subplots(1, len(results), figsize=(6 * len(results), 6))
for ax, (label, r) in zip(axes, results.items()):
    g = puzzle.goal
    rounded_box(ax, {**g, "radius": 0.0}, color="#ff8080", alpha=0.6)
    for w in puzzle.walls:
        rounded_box(ax, w["shape"], color="#b0846f")
    for o in puzzle.objects:
        rounded_box(ax, o["shape"], color="#3050ff" if o["goal"] else "#c040c0", alpha=0.5)
    if r.solved:
        for seg in r.plan.segments:
            a = seg.path
            ax.plot(a[:, 0], a[:, 1], "-", lw=2 if seg.kind == "carry" else 1,
                    color="#2060c0" if seg.kind == "carry" else "#808080")
        title = f"{label}: {r.plan.carries} pick-places, {r.plan.length:.1f} m, {r.time:.2f} s"
    else:
        title = f"{label}: {r.status} after {r.time:.1f} s"
    ax.plot(*puzzle.agent["start"], "o", color="#f0b040", ms=10)
    ax.set_title(title)
    ax.set_aspect("equal")
    lo_x, hi_x, lo_y, hi_y = puzzle.agent["limits"]
    ax.set_xlim(max(lo_x, -2.2), min(hi_x, 2.2))
    ax.set_ylim(max(lo_y, -2.2), min(hi_y, 2.2))
fig.tight_layout()
fig.savefig(out, dpi=80)
print(f"wrote {out}")
for label, r in results.items():
    print(f"{label}: {r}")
