# SPDX-License-Identifier: LGPL-3.0-or-later
"""ponyx.plot: a result drawn onto Matplotlib axes (drawing only, in double
precision; the certified numbers are in the result)."""
from __future__ import annotations

from typing import Any, Dict, List, Tuple

_STYLES = ["-", "--", "-.", ":"]


def _xy(p) -> Tuple[float, float]:
    return (float(p[0]), float(p[1]))


def plot(result, ax: Any = None, *, labels: bool = True, legend: bool = True):
    import matplotlib.pyplot as plt

    inst = result.instance
    if inst is None:
        raise ValueError("plot: the result carries no instance (solve it with ponyx.solve)")
    if ax is None:
        _, ax = plt.subplots(figsize=(5, 4))
    cmap = plt.get_cmap("tab10")
    index: Dict[str, int] = {r.id: i for i, r in enumerate(inst.robots)}
    colour = lambda rid: cmap(index[rid] % 10)
    style = lambda rid: _STYLES[(index[rid] // 10) % len(_STYLES)]

    S, D = _xy(inst.source), _xy(inst.destination)
    # Each carrier's way: start -> where it takes the message -> where it gives it.
    ways: List[Tuple[str, List[Tuple[float, float]]]] = []
    if result.trajectories:
        for t in result.trajectories:
            ways.append((t.robot, [(float(w.x), float(w.y)) for w in t.waypoints]))
    elif result.chain:
        points = [S] + [(h.x.value, h.y.value) for h in result.handovers] + [D]
        for k, rid in enumerate(result.chain):
            start = _xy(inst.robots[index[rid]].position)
            ways.append((rid, [start, points[k], points[k + 1]]))
    for rid, pts in ways:
        xs, ys = zip(*pts)
        ax.plot(xs, ys, style(rid), color=colour(rid), lw=1.6, label=f"{rid} carries")
    for r in inst.robots:
        x, y = _xy(r.position)
        ax.plot([x], [y], "o", color=colour(r.id), ms=6, zorder=3)
        if labels:
            ax.annotate(f"{r.id} (v={float(r.speed):.3g})", (x, y), textcoords="offset points",
                        xytext=(4, 4), fontsize=8)
    for h in result.handovers:
        ax.plot([h.x.value], [h.y.value], "kx", ms=8, mew=2, zorder=4)
        if labels:
            ax.annotate(f"t={h.time.value:.4g}", (h.x.value, h.y.value), textcoords="offset points",
                        xytext=(4, -10), fontsize=8)
    ax.plot([S[0]], [S[1]], "ks", ms=7, zorder=4)
    ax.plot([D[0]], [D[1]], "k*", ms=11, zorder=4)
    if labels:
        ax.annotate("S", S, textcoords="offset points", xytext=(-10, -12), fontsize=9)
        ax.annotate("D", D, textcoords="offset points", xytext=(4, -12), fontsize=9)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(f"{result.method.value}, {result.case.value}: T = {float(result.delivery_time):.6g}",
                 fontsize=9)
    if legend and ways:
        ax.legend(fontsize=7, loc="best")
    return ax
