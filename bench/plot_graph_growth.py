#!/usr/bin/env python3
"""The growth plot of graph delivery: time against nodes and against agents.

    build/bench/bench_graph --benchmark_format=json > graph.json
    bench/plot_graph_growth.py graph.json bench/graph-growth

reads Google Benchmark's JSON output of BM_GraphRoad/SIDE/K and writes
OUT.svg and OUT.png: log-log axes, one panel per sweep, with reference
slopes 1 (linear) through the first point.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    runs = json.load(open(sys.argv[1]))["benchmarks"]
    rows = []
    for r in runs:
        parts = r["name"].split("/")
        if parts[0] != "BM_GraphRoad":
            continue
        ms = r["real_time"] * {"ms": 1, "us": 1e-3, "ns": 1e-6, "s": 1e3}[r["time_unit"]]
        rows.append((int(r["nodes"]), int(parts[2]), ms, int(r["edges"])))
    fig, (by_n, by_k) = plt.subplots(1, 2, figsize=(7.2, 3.2), constrained_layout=True)
    for k, style in ((10, "o-"), (100, "s-")):
        pts = sorted((n, ms) for n, kk, ms, _ in rows if kk == k)
        if pts:
            by_n.loglog([p[0] for p in pts], [p[1] for p in pts], style, label=f"k = {k} agents")
    for k in (10, 100):
        pts = sorted((n, ms) for n, kk, ms, _ in rows if kk == k)
        if pts:
            n0, t0 = pts[0]
            by_n.loglog([n0, pts[-1][0]], [t0, t0 * pts[-1][0] / n0], ":", color="grey",
                        label="slope 1" if k == 10 else None)
    by_n.set_xlabel("nodes n (about 2.5 n edges)")
    by_n.set_ylabel("time (ms)")
    by_n.set_title("growth in n", fontsize=10)
    by_n.legend(fontsize=8)
    n_k = max((n for n, k, _, _ in rows if k == 10000), default=None)
    pts = sorted((k, ms) for n, k, ms, _ in rows if n == n_k)
    if pts:
        by_k.loglog([p[0] for p in pts], [p[1] for p in pts], "d-", color="C2", label=f"n = {n_k} nodes")
        k0, t0 = pts[0]
        by_k.loglog([k0, pts[-1][0]], [t0, t0 * pts[-1][0] / k0], ":", color="grey", label="slope 1")
    by_k.set_xlabel("agents k")
    by_k.set_title("growth in k", fontsize=10)
    by_k.legend(fontsize=8)
    for ax in (by_n, by_k):
        ax.grid(True, which="both", linewidth=0.3)
    for ext in ("svg", "png"):
        fig.savefig(f"{sys.argv[2]}.{ext}", dpi=150)


if __name__ == "__main__":
    main()
