#!/usr/bin/env python3
"""Road-like test graphs for `ponyx graph`: a perturbed grid in DIMACS form.

    scripts/road_graph.py --side 1000 --agents 100 --seed 1 OUT

writes OUT.gr (side^2 nodes; each grid edge kept with probability 0.95, a
diagonal added to each cell with probability 0.6: about 2.5 edges a node;
integer lengths 80-120 for grid edges, 113-170 for diagonals), OUT.co
(coordinates) and OUT.agents.json (agents at random nodes with speeds
1-10 in tenths, released at 0; source and target at opposite corners).
"""
import argparse
import json
import random


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--side", type=int, required=True)
    ap.add_argument("--agents", type=int, required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("out")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    n = a.side * a.side
    node = lambda i, j: i * a.side + j + 1
    arcs = []
    for i in range(a.side):
        for j in range(a.side):
            if j + 1 < a.side and rng.random() < 0.95:
                arcs.append((node(i, j), node(i, j + 1), rng.randint(80, 120)))
            if i + 1 < a.side and rng.random() < 0.95:
                arcs.append((node(i, j), node(i + 1, j), rng.randint(80, 120)))
            if i + 1 < a.side and j + 1 < a.side and rng.random() < 0.6:
                if rng.random() < 0.5:
                    arcs.append((node(i, j), node(i + 1, j + 1), rng.randint(113, 170)))
                else:
                    arcs.append((node(i, j + 1), node(i + 1, j), rng.randint(113, 170)))
    with open(a.out + ".gr", "w") as f:
        f.write(f"c perturbed {a.side}x{a.side} grid, seed {a.seed}\n")
        f.write(f"p sp {n} {len(arcs)}\n")
        f.write("".join(f"a {u} {v} {w}\n" for u, v, w in arcs))
    with open(a.out + ".co", "w") as f:
        f.write(f"p aux sp co {n}\n")
        f.write("".join(f"v {node(i, j)} {100 * j} {100 * i}\n" for i in range(a.side) for j in range(a.side)))
    agents = [{"id": f"a{k}", "start": rng.randint(1, n), "speed": f"{rng.randint(10, 100) / 10:g}"}
              for k in range(a.agents)]
    with open(a.out + ".agents.json", "w") as f:
        json.dump({"source": 1, "target": n, "agents": agents}, f)


if __name__ == "__main__":
    main()
