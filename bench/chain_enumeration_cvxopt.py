#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The exact method against an uncertified baseline, in one run.

The baseline enumerates every relay chain with strictly increasing speeds
and solves each chain's second-order cone program (docs/math.md §4.1: min t
s.t. t >= f_i(M), the norms as cones) with cvxopt's interior-point SOCP
solver, in double, without pruning or proof; the optimum is the least chain
value. ponyx solves the same instances with `ponyx batch --method exact
--algebraic none` (certified intervals; one process for all of them, so its
start-up is shared). Prints the time per instance of each and their ratio,
and the largest relative difference between the two optima.

    python3 bench/chain_enumeration_cvxopt.py [--ponyx build/ponyx] [--count 40]

Families: `peer` (five robots, integer coordinates 0..100, speeds 5..14: the
law of a public grid-DP peer's test cases) and `wide` (six robots, speeds
5..100000 log-uniform, coordinates up to 157500).
"""
import argparse
import itertools
import json
import math
import random
import subprocess
import sys
import time
from fractions import Fraction

import cvxopt
from cvxopt import matrix, solvers

solvers.options["show_progress"] = False


def instance(g, family):
    if family == "peer":
        n, lim = 5, 100
        speed = lambda: g.randint(5, 14)
    else:
        n, lim = 6, 157500
        speed = lambda: int(5 * 10 ** (g.random() * math.log10(100000 / 5)))
    p = lambda: [g.randint(0, lim), g.randint(0, lim)]
    return {"source": p(), "destination": p(),
            "robots": [{"id": f"r{i}", "position": p(), "speed": speed()} for i in range(n)]}


def chain_socp(S, D, q, v):
    """min t over handover points M_1..M_{k-1}: t >= f_i for every piece."""
    k = len(v)
    if k == 1:
        return math.dist(q[0], S) / v[0] + math.dist(S, D) / v[0]
    # variables: M (2(k-1)), leg lengths d_1..d_k, pendant lengths e_1..e_{k-1}, t
    nM, nv = 2 * (k - 1), 2 * (k - 1) + k + (k - 1) + 1
    d0, e0, ti = nM, nM + k, nv - 1
    c = [0.0] * nv
    c[ti] = 1.0
    G_l, h_l = [], []
    for i in range(k):  # f_i - t <= 0, f_i = pendant_i/v_i + sum_{j>i} d_j/v_{j-1}
        row = [0.0] * nv
        const = 0.0
        if i == 0:
            const = math.dist(q[0], S) / v[0]
        else:
            row[e0 + i - 1] = 1 / v[i]
        for j in range(i + 1, k + 1):
            row[d0 + j - 1] = 1 / v[j - 1]
        row[ti] = -1.0
        G_l.append(row)
        h_l.append(-const)
    Gq, hq = [], []

    def point(j):  # (coefficient rows for x, y; constants) of M_j
        if j == 0:
            return None, S
        if j == k:
            return None, D
        return 2 * (j - 1), None

    def cone(dvar, a, b):  # dvar >= |M_a - M_b| (b may be a fixed point)
        G = [[0.0] * nv for _ in range(3)]
        h = [0.0, 0.0, 0.0]
        G[0][dvar] = -1.0
        for idx, sign in ((a, 1.0), (b, -1.0)):
            off, fixed = idx
            for r in (0, 1):
                if off is None:
                    h[1 + r] += sign * fixed[r]
                else:
                    G[1 + r][off + r] = -sign
        Gq.append(matrix(G).T)
        hq.append(matrix(h))

    for j in range(1, k + 1):
        cone(d0 + j - 1, point(j), point(j - 1))
    for i in range(1, k):
        cone(e0 + i - 1, point(i), (None, q[i]))
    sol = solvers.socp(matrix(c), Gl=matrix(G_l).T, hl=matrix(h_l), Gq=Gq, hq=hq)
    return sol["primal objective"] if sol["status"] in ("optimal", "unknown") else math.inf


def baseline(inst):
    S, D = inst["source"], inst["destination"]
    robots = sorted(inst["robots"], key=lambda r: r["speed"])
    best = math.inf
    for size in range(1, len(robots) + 1):
        for sub in itertools.combinations(robots, size):
            v = [r["speed"] for r in sub]
            if any(a >= b for a, b in zip(v, v[1:])):
                continue
            best = min(best, chain_socp(S, D, [r["position"] for r in sub], v))
    return best


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ponyx", default="build/ponyx")
    ap.add_argument("--count", type=int, default=40)
    ap.add_argument("--seed", type=int, default=17)
    a = ap.parse_args()
    g = random.Random(a.seed)
    for family in ("peer", "wide"):
        insts = [instance(g, family) for _ in range(a.count)]
        t0 = time.perf_counter()
        base = [baseline(i) for i in insts]
        t_base = (time.perf_counter() - t0) / len(insts)
        text = "".join(json.dumps(i) + "\n" for i in insts)
        t0 = time.perf_counter()
        out = subprocess.run([a.ponyx, "batch", "--method", "exact", "--algebraic", "none", "--threads", "1"],
                             input=text, capture_output=True, text=True, check=True).stdout
        t_ponyx = (time.perf_counter() - t0) / len(insts)
        worst = 0.0
        for line, b in zip(out.splitlines(), base):
            r = json.loads(line)
            lo, hi = Fraction(r["delivery_time"]["lower"]), Fraction(r["delivery_time"]["upper"])
            worst = max(worst, abs(float(hi) - b) / b)
        print(f"{family}: {len(insts)} instances; cvxopt enumeration {t_base * 1e3:.1f} ms, "
              f"ponyx exact {t_ponyx * 1e3:.2f} ms per instance: {t_base / t_ponyx:.0f}x; "
              f"largest relative difference of the optima {worst:.1e}")


if __name__ == "__main__":
    sys.exit(main())
