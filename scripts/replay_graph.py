#!/usr/bin/env python3
"""Replays a `ponyx graph` schedule on a DIMACS graph, independently of ponyx.

    scripts/replay_graph.py GRAPH.gr AGENTS.json RESULT.json

Checks with exact fractions and its own Dijkstra (heapq): every leg runs
along an edge of the file with that length and takes length / speed; the
legs join up from the source to the target; each agent can reach the start
of its first leg from its start by the leg's departure (release + distance
/ speed), and each later leg of the same agent begins where and after its
previous one ended; the package never leaves before it is there; the
delivery time is the last arrival. Prints "replay: ok" or the first
violation (exit 1). For files too big for the test suite (10^6 nodes take
about 80 s and 2 GB of memory here).
"""
import heapq
import json
import sys
from fractions import Fraction


def exact(x):
    return Fraction(x["lower"] if isinstance(x, dict) else x)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    gr, agents_file, result_file = sys.argv[1:]
    adj = None
    lengths = {}
    with open(gr) as f:
        for line in f:
            t = line.split()
            if not t or t[0] == "c":
                continue
            if t[0] == "p":
                adj = [[] for _ in range(int(t[2]) + 1)]
            elif t[0] == "a":
                u, v, w = int(t[1]), int(t[2]), Fraction(t[3])
                adj[u].append((v, w))
                adj[v].append((u, w))
                lengths.setdefault((min(u, v), max(u, v)), set()).add(w)
    spec = json.load(open(agents_file))
    agents = {a.get("id", f"a{i}"): a for i, a in enumerate(spec["agents"])}
    r = json.load(open(result_file))

    def fail(why):
        print("replay: FAILED:", why)
        sys.exit(1)

    def dijkstra(src):
        dist = {src: Fraction(0)}
        heap = [(0, src)]
        while heap:
            d, u = heapq.heappop(heap)
            if d > dist[u]:
                continue
            for v, w in adj[u]:
                nd = d + w
                if v not in dist or nd < dist[v]:
                    dist[v] = nd
                    heapq.heappush(heap, (nd, v))
        return dist

    if not r["reachable"]:
        fail("unreachable (nothing to replay)")
    route = r["route"]
    where = ("node", int(spec["source"]))  # the package's place
    ready = Fraction(0)
    last = {}  # agent -> (place, time)
    for i, leg in enumerate(route):
        a = agents[leg["agent"]]
        speed = Fraction(str(a["speed"]))
        u, v = int(leg["u"]), int(leg["v"])
        L, enter, exit_ = Fraction(leg["length"]), Fraction(leg["enter_offset"]), Fraction(leg["exit_offset"])
        depart, arrive = exact(leg["depart"]), exact(leg["arrive"])
        if L not in lengths.get((min(u, v), max(u, v)), ()):
            fail(f"leg {i}: no edge {u}-{v} of length {L}")
        if not (0 <= enter < exit_ <= L):
            fail(f"leg {i}: offsets {enter}, {exit_} outside the edge")
        start = ("node", u) if enter == 0 else ("edge", u, v, L, enter)
        if start != where:
            fail(f"leg {i}: starts at {start}, the package is at {where}")
        if depart < ready:
            fail(f"leg {i}: leaves at {depart} before the package is there ({ready})")
        if arrive != depart + (exit_ - enter) / speed:
            fail(f"leg {i}: takes {arrive - depart}, not length / speed")
        if leg["agent"] in last:
            place, free = last[leg["agent"]]
            if place != start or free > depart:
                fail(f"leg {i}: agent {leg['agent']} is at {place} at {free}")
        else:
            dist = dijkstra(int(a["start"]))
            reach = min(dist.get(u, float("inf")) + enter, dist.get(v, float("inf")) + L - enter)
            release = Fraction(str(a.get("release", 0)))
            if release + reach / speed > depart:
                fail(f"leg {i}: agent {leg['agent']} cannot be at the start by {depart}")
        where = ("node", v) if exit_ == L else ("edge", u, v, L, exit_)
        last[leg["agent"]] = (where, arrive)
        ready = arrive
    if where != ("node", int(spec["target"])):
        fail(f"the route ends at {where}, not at the target")
    if exact(r["delivery_time"]) != ready:
        fail(f"delivery_time {exact(r['delivery_time'])} is not the last arrival {ready}")
    print(f"replay: ok ({len(route)} legs, {len(set(l['agent'] for l in route))} carriers, T = {ready})")


if __name__ == "__main__":
    main()
