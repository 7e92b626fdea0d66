# SPDX-License-Identifier: LGPL-3.0-or-later
"""The Python module against the command line (the reference: the same
library seen through its other front end) and its own contracts.

Run by ctest (python_module): PYTHONPATH=<build>/python, PONYX_CLI=<ponyx>,
PONYX_DATA=<source>/data.
"""
import glob
import json
import os
import random
import signal
import subprocess
import threading
import time
from decimal import Decimal
from fractions import Fraction

import pytest

import ponyx

CLI = os.environ["PONYX_CLI"]
DATA = os.environ["PONYX_DATA"]
BUNDLED = sorted(glob.glob(os.path.join(DATA, "instances", "*.json")) +
                 glob.glob(os.path.join(DATA, "paper", "*.json")))


def cli(*args, stdin=None):
    return subprocess.run([CLI, *args], input=stdin, capture_output=True, text=True)


def cli_methods(path):
    n = len(json.load(open(path))["robots"])
    return ["auto", "online", "exact", "grid"] + (["two-robot"] if n == 2 else [])


# ------------------------------------------------------------ equality ---

@pytest.mark.parametrize("path", BUNDLED, ids=os.path.basename)
def test_bundled_instances_equal_the_cli_byte_for_byte(path):
    for method in cli_methods(path):
        for algebraic in (["none", "all"] if method in ("auto", "two-robot") else ["none"]):
            p = cli("solve", path, "--method", method, "--algebraic", algebraic)
            assert p.returncode == 0, p.stderr
            r = ponyx.solve(path, method, algebraic=algebraic)
            assert r.to_json() + "\n" == p.stdout, (method, algebraic)
            # the Fractions are the CLI's exact strings, value for value
            d = json.loads(p.stdout)
            assert r.delivery_time.lower == Fraction(d["delivery_time"]["lower"])
            assert r.delivery_time.upper == Fraction(d["delivery_time"]["upper"])
            for h, hd in zip(r.handovers, d["handovers"]):
                assert h.time.lower == Fraction(hd["time"]["lower"])
                assert h.x.upper == Fraction(hd["point"]["x"]["upper"])
            if r.delivery_time.algebraic:
                a = d["delivery_time"]["algebraic"]
                assert r.delivery_time.algebraic.polynomial == tuple(int(c) for c in a["polynomial"])


def random_instance(g, n):
    num = lambda: f"{g.randint(-2000, 2000)}/{g.choice([1, 10, 100, 7])}"
    return {"source": [num(), num()], "destination": [num(), num()],
            "robots": [{"id": f"r{i}", "position": [num(), num()], "speed": f"{g.randint(1, 400)}/{g.randint(1, 40)}"}
                       for i in range(n)]}


@pytest.mark.parametrize("method,sizes,count", [
    ("two-robot", [2], 400), ("online", [1, 2, 5], 200), ("auto", [1, 2, 3, 4], 300),
    ("exact", [3, 6], 120), ("grid", [2, 3], 40)])
def test_random_instances_equal_cli_batch(method, sizes, count, tmp_path):
    g = random.Random(hash(method) % 1000)
    instances = [random_instance(g, g.choice(sizes)) for _ in range(count)]
    lines = "".join(json.dumps(i) + "\n" for i in instances)
    extra = ["--epsilon", "1"] if method == "grid" else []
    p = cli("batch", "--method", method, "--threads", "2", *extra, stdin=lines)
    assert p.returncode == 0, p.stderr
    expected = p.stdout.splitlines()
    got = ponyx.batch(instances, method, threads=2, epsilon=1 if method == "grid" else "1/10")
    assert len(got) == len(expected) == count
    for k, (r, e) in enumerate(zip(got, expected), start=1):
        if isinstance(r, ponyx.Failure):
            assert e == json.dumps({"line": k, "error": r.message}, separators=(",", ":"), ensure_ascii=False)
        else:
            assert e == '{"line":%d,' % k + r.to_json(indent=None)[1:]
    # one solve at a time gives the same as the batch
    for inst, r in list(zip(instances, got))[:20]:
        if not isinstance(r, ponyx.Failure):
            assert ponyx.solve(inst, method, epsilon=1 if method == "grid" else "1/10").to_json() == r.to_json()


def test_batch_values_enclose_the_certified_bounds():
    g = random.Random(5)
    instances = [random_instance(g, 2) for _ in range(200)] + ["{"]
    a = ponyx.batch_values(instances, threads=2)
    rs = ponyx.batch(instances, threads=2)
    assert list(a["status"][:-1]) == [0] * 200 and a["status"][-1] == 1
    for row, r in zip(a[:-1], rs):
        assert Fraction(row["lower"]) <= r.delivery_time.lower
        assert r.delivery_time.upper <= Fraction(row["upper"])
        assert row["lower"] <= row["value"] <= row["upper"]


# ------------------------------------------------------ exact input -------

def test_inputs_are_exact():
    base = {"source": [0, 0], "destination": [1, 0]}
    a = ponyx.solve({**base, "robots": [{"id": "a", "position": [Fraction(1, 3), 0], "speed": Decimal("0.1")}]})
    b = ponyx.solve({**base, "robots": [{"id": "a", "position": ["1/3", 0], "speed": "1/10"}]})
    assert a.to_json() == b.to_json()
    # the exact solo time (|pS| + |SD|) / v = (1/3 + 1) * 10
    assert a.delivery_time.lower == a.delivery_time.upper == Fraction(40, 3)
    # a float is its binary value, not its shortest decimal
    c = ponyx.solve({**base, "robots": [{"id": "a", "position": [0, 0], "speed": 0.1}]})
    assert c.instance.robots[0].speed == Fraction(0.1) != Fraction(1, 10)
    assert c.delivery_time.lower == 1 / Fraction(0.1)
    inst = ponyx.Instance((0, 0), (1, 0), [ponyx.Robot("a", (0, 0), 0.1)])
    assert inst.robots[0].speed == Fraction(0.1)
    assert ponyx.solve(inst).to_json() == c.to_json()


def test_printed_bounds_are_the_cli_strings():
    ex = os.path.join(DATA, "instances", "example-4-2.json")
    d = json.loads(cli("solve", ex).stdout)["delivery_time"]
    assert str(ponyx.solve(ex).delivery_time) == f"[{d['lower']}, {d['upper']}]"


def test_instance_objects_round_trip():
    i = ponyx.Instance.load(os.path.join(DATA, "instances", "example-4-2.json"))
    assert ponyx.solve(i).to_json() == ponyx.solve(os.path.join(DATA, "instances", "example-4-2.json")).to_json()
    r = ponyx.solve(i)
    assert r.instance == i


# ------------------------------------------------------------ errors ------

BAD = [
    ("{", None),
    ('{"source": [0, 0], "destination": [1, 0]}', None),
    ('{"source": [0, 0], "destination": [1, 0], "robots": []}', None),
    ('{"source": [0, 0], "destination": [1, 0], "robots": [{"id": "a", "position": [0, 0], "speed": 0}]}', None),
    ('{"source": [0, 0], "destination": [1, 0], "robots": [{"id": "a", "position": [0, 0], "speed": -2}]}', None),
    ('{"source": [0, "x"], "destination": [1, 0], "robots": [{"id": "a", "position": [0, 0], "speed": 1}]}', None),
    ('{"source": [0, 0], "destination": [1, 0], "robots": [{"id": "a", "position": [0, 0], "speed": 1},'
     ' {"id": "a", "position": [1, 0], "speed": 2}]}', None),
    ('{"source": [0, 0], "destination": [1, 0], "robots": [{"id": "a", "position": [0, 0], "speed": 1e999999999}]}',
     None),
    ('[1, 2]', None),
]


@pytest.mark.parametrize("text,_", BAD)
def test_bad_input_raises_the_cli_message(text, _, tmp_path):
    f = tmp_path / "bad.json"
    f.write_text(text)
    p = cli("solve", str(f))
    assert p.returncode == 2
    message = p.stderr.strip().removeprefix("ponyx: error: ")
    with pytest.raises(ponyx.InputError) as e:
        ponyx.solve(text)
    assert str(e.value) == message
    assert isinstance(e.value, ValueError)
    with pytest.raises(ponyx.InputError):
        ponyx.solve(str(f))


def test_bad_options_and_kinds_of_error():
    ex = os.path.join(DATA, "instances", "example-4-2.json")
    with pytest.raises(ponyx.InputError, match="--bits"):
        ponyx.solve(ex, bits=0)
    with pytest.raises(ponyx.InputError, match="--method: unknown method 'fast'"):
        ponyx.solve(ex, "fast")
    with pytest.raises(ponyx.InputError, match="--epsilon"):
        ponyx.solve(ex, "grid", epsilon=-1)
    with pytest.raises(ponyx.InputError, match="--gap"):
        ponyx.solve(ex, "exact", gap=0.9)
    with pytest.raises(ponyx.UnsupportedError):
        ponyx.solve({"source": [0, 0], "destination": [1, 0], "robots": [
            {"id": c, "position": [i, 1], "speed": i + 1} for i, c in enumerate("abc")]}, "two-robot")
    with pytest.raises(ponyx.BudgetError):
        ponyx.solve(ex, "grid", max_nodes=10, epsilon="1/1000")
    with pytest.raises(ponyx.InputError, match="FILE: cannot open"):
        ponyx.solve("/nonexistent/instance.json")
    with pytest.raises(ponyx.InputError, match="speed: must be finite"):
        ponyx.Robot("a", (0, 0), float("inf"))
    with pytest.raises(ponyx.InputError, match="nan"):
        ponyx.solve({"source": [0, 0], "destination": [1, 0],
                     "robots": [{"id": "a", "position": [float("nan"), 0], "speed": 1}]})
    with pytest.raises(TypeError):
        ponyx.solve(42)
    with pytest.raises(ponyx.InputError, match="--threads"):
        ponyx.batch([ex], threads=5000)


def test_batch_errors_raise_on_request():
    ex = os.path.join(DATA, "instances", "example-4-2.json")
    with pytest.raises(ponyx.InputError, match="instance 2: "):
        ponyx.batch([ex, "{"], errors="raise")


# ------------------------------------------ timeouts, Ctrl-C, threads -----

# the 32-robot relay family: the exact search takes minutes
with open(os.path.join(DATA, "paper", "online", "relay-family-n32.json")) as f:
    LONG = f.read()


def test_timeout_stops_a_long_exact_solve():
    t = time.monotonic()
    with pytest.raises(ponyx.DeadlineError):
        ponyx.solve(LONG, "exact", gap=1e-30, timeout=0.3)
    assert time.monotonic() - t < 1.5


def test_anytime_returns_the_interval_reached():
    # the 8-robot relay family: 36 nodes in full (ponyx solve --stats)
    relay = os.path.join(DATA, "paper", "online", "relay-family-n8.json")
    full = ponyx.solve(relay, "exact")
    part = ponyx.solve(relay, "exact", max_nodes=5, anytime=True)
    assert part.status == "budget"
    assert part.delivery_time.lower <= full.delivery_time.lower <= part.delivery_time.upper
    assert part.relative_gap > 1e-9
    with pytest.raises(ponyx.BudgetError):
        ponyx.solve(relay, "exact", max_nodes=5)
    with pytest.raises(TypeError, match="anytime"):
        ponyx.solve(relay, "exact", anytime=1)


def test_ctrl_c_cancels_a_long_exact_solve_within_100_ms():
    sent = []

    def interrupt():
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(0.4, interrupt)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            ponyx.solve(LONG, "exact", gap=1e-30)
        latency = time.monotonic() - sent[0]
    finally:
        timer.cancel()
    assert latency < 0.1, latency
    # the library is usable afterwards
    assert ponyx.solve(os.path.join(DATA, "instances", "example-4-2.json")).certified


def test_the_gil_is_released_while_solving():
    # Python code runs in another thread during a long solve: with the GIL
    # held, the counter could not move until the solve returned.
    ticks, done = [0], threading.Event()

    def count():
        while not done.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    try:
        start = time.monotonic()
        ponyx.solve(LONG, "exact", gap=1e-30, timeout=0.5)
    except ponyx.DeadlineError:
        pass
    finally:
        done.set()
        t.join()
    elapsed = time.monotonic() - start
    assert ticks[0] > 0.2 * elapsed / 0.001, (ticks[0], elapsed)


# ------------------------------------------------ the other functions ----

def test_ratio_and_online_equal_the_cli():
    ex = os.path.join(DATA, "instances", "example-4-2.json")
    p = cli("ratio", ex)
    r = ponyx.ratio(ex)
    assert r.to_json() + "\n" == p.stdout
    # Example 4.2: the paper's ratio (5 + 4 sqrt 2) / 7, checked by squaring
    q = Fraction(7) * r.ratio.lower - 5, Fraction(7) * r.ratio.upper - 5
    assert q[0] ** 2 <= 32 <= q[1] ** 2
    assert ponyx.online(ex).to_json() == ponyx.solve(ex, "online").to_json()


def test_worst_case_equals_the_cli():
    p = cli("worst-case", "--robots", "2", "--trials", "2", "--evaluations", "30", "--seed", "3")
    w = ponyx.worst_case(2, trials=2, evaluations=30, seed=3)
    assert w.to_json() + "\n" == p.stdout
    assert w.ratio.lower > 1


def test_worst_case_algorithms_and_the_relay_family_equal_the_cli():
    for alg, start in (("crs2", "random"), ("multistart", "relay-family")):
        p = cli("worst-case", "--robots", "3", "--trials", "2", "--evaluations", "12", "--seed", "5",
                "--algorithm", alg, "--start", start)
        w = ponyx.worst_case(3, trials=2, evaluations=12, seed=5, algorithm=alg, start=start)
        assert w.to_json() + "\n" == p.stdout
        assert w.convergence and w.convergence[-1][1] >= w.convergence[0][1]
    with pytest.raises(ponyx.InputError, match="--algorithm"):
        ponyx.worst_case(3, algorithm="simplex")
    with pytest.raises(TypeError, match="--robots"):
        ponyx.worst_case(2.9)
    with pytest.raises(ponyx.InputError, match="--seed"):
        ponyx.worst_case(2, seed=-1)
    with pytest.raises(ponyx.InputError, match="--trials"):
        ponyx.worst_case(2, trials=2 ** 64)
    assert ponyx.worst_case(2, trials=1, evaluations=3, algorithm="CRS2").to_json() == \
        ponyx.worst_case(2, trials=1, evaluations=3, algorithm="crs2").to_json()
    f = ponyx.relay_family(4)
    p = cli("relay-family", "--robots", "4")
    assert f.instance == ponyx.Instance.from_dict(json.loads(p.stdout))
    assert f.speeds[0] == 1 and list(f.speeds) == sorted(f.speeds)
    # every robot alone needs 1; the relay's exact time is the ratio's bound
    assert ponyx.online(f.instance).delivery_time.lower == 1
    assert f.ratio_lower == 1 / f.time and 1.76 < f.ratio_lower < 2
    r = ponyx.ratio(f.instance)
    assert r.ratio.lower <= f.ratio_lower <= r.ratio.upper
    assert len(f.handovers) == 3
    with pytest.raises(ponyx.InputError, match="--robots"):
        ponyx.relay_family(0)


def test_fast_delivery_on_a_path():
    # path 0 - 1 - 2 of lengths 1, 1; a slow agent at 0 (speed 1), a fast one
    # at 2 (speed 3): they meet where 1 * t = 2 - 3 t, t = 1/2, at distance 1/2
    # from node 0; the fast one is back at 2 at 1/2 + (3/2)/3 = 1.
    d = ponyx.fast_delivery(3, [(0, 1, 1), (1, 2, 1)], [("slow", 0, 1), ("fast", 2, 3)], 0, 2)
    assert d.reachable and d.time == 1 and d.chain == (0, 1)
    assert d.handovers[0]["time"] == Fraction(1, 2)
    nodes_only = ponyx.fast_delivery(3, [(0, 1, 1), (1, 2, 1)], [("slow", 0, 1), ("fast", 2, 3)], 0, 2,
                                     inside_edges=False)
    # at node 1: slow arrives at 1, fast at 1/3; then 1/3 more: 4/3
    assert nodes_only.time == Fraction(4, 3)
    with pytest.raises(ponyx.InputError):
        ponyx.fast_delivery(2, [(0, 1, -1)], [("a", 0, 1)], 0, 1)


def test_graph_files_equal_the_cli(tmp_path):
    grid = os.path.join(DATA, "graphs", "street-grid.json")
    for extra in ([], ["--nodes-only"]):
        p = cli("graph", grid, *extra)
        g = ponyx.graph(grid, nodes_only=bool(extra))
        assert g.to_json() + "\n" == p.stdout
        assert g.delivery_time.exact and g.delivery_time.lower == Fraction(json.loads(p.stdout)["delivery_time"]["lower"])
    gr, agents = tmp_path / "p.gr", tmp_path / "a.json"
    gr.write_text("p sp 3 2\na 1 2 1\na 2 3 1\n")
    agents.write_text('{"source": 1, "target": 3, "agents": [{"id": "slow", "start": 1, "speed": 1},'
                      ' {"id": "fast", "start": 3, "speed": 3}]}')
    g = ponyx.graph(gr, agents=agents)
    assert g.delivery_time.lower == 1 and g.chain == ("slow", "fast")
    assert g.handovers[0]["edge"]["offset"] == Fraction(1, 2)
    assert g.to_json() + "\n" == cli("graph", str(gr), "--agents", str(agents)).stdout
    with pytest.raises(ponyx.InputError, match="--agents: required"):
        ponyx.graph(gr)
    dot, dot_agents = tmp_path / "p.dot", tmp_path / "d.json"
    dot.write_text("graph { s -- m [length=1]; m -- y [length=1] }")
    dot_agents.write_text('{"source": "s", "target": "y", "agents": [{"id": "slow", "start": "s", "speed": 1},'
                          ' {"id": "fast", "start": "y", "speed": 3}]}')
    g = ponyx.graph(dot, agents=dot_agents)
    assert g.delivery_time.lower == 1 and g.to_json() + "\n" == cli("graph", str(dot), "--agents", str(dot_agents)).stdout
    gml = tmp_path / "p.graphml"
    gml.write_text('<graphml><key id="d" for="edge" attr.name="length"/><graph><node id="s"/><node id="m"/>'
                   '<node id="y"/><edge source="s" target="m"><data key="d">1</data></edge>'
                   '<edge source="m" target="y"><data key="d">1</data></edge></graph></graphml>')
    g = ponyx.graph(gml, agents=dot_agents)
    assert g.delivery_time.lower == 1 and g.to_json() + "\n" == cli("graph", str(gml), "--agents", str(dot_agents)).stdout
    bad = tmp_path / "bad.gr"
    bad.write_text("p sp 3 2\na 1 2 1\na 2 9 1\n")
    with pytest.raises(ponyx.InputError, match="line 3: node 9 out of range"):
        ponyx.graph(bad, agents=agents)


# ------------------------------------------------------------ pictures ----

def test_svg_and_matplotlib():
    ex = os.path.join(DATA, "instances", "example-4-2.json")
    r = ponyx.solve(ex)
    p = cli("plot", ex, "-o", "-")
    assert r.svg() == p.stdout
    assert r._repr_svg_() == cli("plot", ex, "--style", "screen", "-o", "-").stdout
    assert r.tikz().startswith("% ponyx") and "\\begin{tikzpicture}" in r.tikz()
    with pytest.raises(ponyx.InputError, match="style: expected paper or screen"):
        r.svg(style="print")
    import matplotlib
    matplotlib.use("Agg")
    ax = ponyx.plot(r)
    # two carriers' ways, three robots-and-points markers at least
    assert len([l for l in ax.get_lines() if l.get_label().endswith("carries")]) == 2
    g = ponyx.solve(ex, "grid", epsilon=1)
    assert ponyx.plot(g).get_lines()


# ------------------------------------ defects found by an adversarial review

THREE = {"source": [0, 0], "destination": [4, 1], "robots": [
    {"id": "a", "position": [0, 0], "speed": 1}, {"id": "b", "position": [1, 1], "speed": 2},
    {"id": "c", "position": [3, -1], "speed": 3}]}


def test_ratio_checks_bits():
    for bits in (0, -1, 9999, 2 ** 27, 2 ** 31 - 1):
        with pytest.raises(ponyx.InputError, match="--bits"):
            ponyx.ratio(THREE, bits=bits)
    assert ponyx.ratio(THREE, bits=9998).ratio.lower > 1
    p = cli("ratio", "-", "--bits", "9999", stdin=json.dumps(THREE))
    assert p.returncode == 2 and "9998" in p.stderr


def test_messages_with_bytes_that_are_no_utf8():
    for text in ['{"id": \u00e9}', b"\xff\xfe"]:
        with pytest.raises(ponyx.InputError) as e:
            ponyx.solve(text)
        assert str(e.value).startswith("input: malformed JSON")
    r = ponyx.batch(['{"id": \u00e9}', os.path.join(DATA, "instances", "example-4-2.json")])
    assert isinstance(r[0], ponyx.Failure) and "\\x" in r[0].message and isinstance(r[1], ponyx.Result)
    p = cli("batch", stdin='{"id": \u00e9}\n')
    assert json.loads(p.stdout)["error"] == r[0].message


def test_one_bad_entry_does_not_stop_a_batch():
    ex = os.path.join(DATA, "instances", "example-4-2.json")
    r = ponyx.batch([ex, "missing.json", 42, ex])
    assert [type(x).__name__ for x in r] == ["Result", "Failure", "Failure", "Result"]
    assert "cannot open 'missing.json'" in r[1].message and r[1].line == 2
    a = ponyx.batch_values([ex, 42])
    assert list(a["status"]) == [0, 1]
    with pytest.raises(TypeError, match="instances"):
        ponyx.batch(ex)
    with pytest.raises(ponyx.UnsupportedError, match="instance 1: "):
        ponyx.batch([THREE], "two-robot", errors="raise")


def test_big_numbers_both_ways():
    # outputs beyond Python's 4300-digit int(str) limit are read exactly
    from ponyx import _exact
    big = "7" * 9000
    pieces = int(big[:3000]) * 10 ** 6000 + int(big[3000:6000]) * 10 ** 3000 + int(big[6000:])
    assert _exact(big + "/3") == Fraction(pieces, 3)
    assert _exact("-1.25e-400") == Fraction(-125, 10 ** 402)
    assert _exact("3.5e399") == Fraction(35 * 10 ** 398)
    # inputs beyond the parser's limits are refused fast, naming the field
    t = time.monotonic()
    for bad in ("1e-100000000", "9" * 1001):
        with pytest.raises(ponyx.InputError, match="robot 'a': position"):
            ponyx.Robot("a", (bad, 0), 1)
    with pytest.raises(ponyx.InputError, match="--epsilon"):
        ponyx.solve(THREE, "grid", epsilon="1e-100000000")
    with pytest.raises(ponyx.InputError, match=r"robots\[0\]\.speed: more than"):
        ponyx.solve({"source": [0, 0], "destination": [1, 0], "robots": [{"id": "a", "position": [0, 0], "speed": 10 ** 5000}]})
    assert time.monotonic() - t < 1


def test_batch_values_stay_enclosures_beyond_the_double_range():
    a = ponyx.batch_values([{"source": [0, 0], "destination": ["1e400", 0],
                             "robots": [{"id": "a", "position": [0, 0], "speed": 1}]}])
    assert a["status"][0] == 0 and a["lower"][0] <= 1.7976931348623157e308 and a["upper"][0] == float("inf")


def test_option_types_and_ranges():
    ex = os.path.join(DATA, "instances", "example-4-2.json")
    for kw in ({"bits": 2 ** 31}, {"max_nodes": -1}, {"max_nodes": 2 ** 70}, {"max_nodes": 0}, {"neighbours": 5},
               {"gap": 1e30}, {"timeout": 1e30}, {"gap": float("nan")}):
        with pytest.raises(ponyx.InputError):
            ponyx.solve(ex, **kw)
    for kw in ({"max_nodes": 1.5}, {"max_nodes": True}, {"neighbours": "4"}, {"gap": "abc"}, {"timeout": True},
               {"statistics": "no"}, {"bits": 1.5}):
        with pytest.raises(TypeError):
            ponyx.solve(ex, **kw)
    with pytest.raises(TypeError):
        ponyx.batch([ex], threads=1.5)
    with pytest.raises(ponyx.InputError, match="single-robot"):
        ponyx.solve(ex, ponyx.Method.SINGLE_ROBOT)


def test_ids_are_never_made_strings():
    for bad in (1.5, Fraction(3, 2), float("nan")):
        with pytest.raises(ponyx.InputError, match=r"robots\[0\]\.id: expected a string"):
            ponyx.solve({"source": [0, 0], "destination": [1, 0], "robots": [{"id": bad, "position": [0, 0], "speed": 1}]})


def test_numpy_numbers_are_exact_inputs():
    import numpy as np
    r = ponyx.solve({"source": np.array([0, 0]), "destination": [np.int64(1), np.float64(0)],
                     "robots": [{"id": "a", "position": np.array([0.5, 0.0]), "speed": np.float32(0.5)}]})
    assert r.delivery_time.lower == (Fraction(1, 2) + 1) / Fraction(0.5)
    assert ponyx.Robot("a", np.array([1, 2]), np.int32(3)).position == (1, 2)


def test_fast_delivery_checks_its_arguments():
    with pytest.raises(TypeError):
        ponyx.fast_delivery(3, [(0, 1, 1), (1, 2, 1)], [("a", 0.7, 1)], 0, 2)
    with pytest.raises(ponyx.InputError, match=r"agents\[0\]\.id"):
        ponyx.fast_delivery(3, [(0, 1, 1), (1, 2, 1)], [(None, 0, 1)], 0, 2)
    with pytest.raises(ponyx.InputError):
        ponyx.fast_delivery(3, [(0, 1, 1)], [("a", -1, 1)], 0, 2)
    d = ponyx.fast_delivery(3, [(0, 1, 1)], [("a", 0, 1)], 0, 2)  # 2 cannot be reached
    assert not d.reachable and d.time is None


def test_type_stub_enums_have_values():
    stub = open(os.path.join(os.path.dirname(ponyx.__file__), "__init__.pyi")).read()
    for m in ponyx.Method:
        assert f'{m.name} = "{m.value}"' in stub
    for c in ponyx.Case:
        assert f'{c.name} = "{c.value}"' in stub


def test_regions_and_point_sets_equal_the_cli():
    for name in ("regions/destination-square.json", "regions/two-regions.json", "point-sets/two-sources.json",
                 "obstacles/around-a-square.json", "obstacles/city-block.json"):
        path = os.path.join(DATA, name)
        p = cli("solve", path)
        assert p.returncode == 0, p.stderr
        r = ponyx.solve(path)
        assert r.to_json() + "\n" == p.stdout, name
        d = json.loads(p.stdout)
        assert r.source_choice == d.get("source_choice")
        assert r.status == d.get("status")
        assert r.instance is None  # Instance models plain points only
        for side in ("source_point", "destination_point"):
            if side in d:
                assert getattr(r, side) == (Fraction(d[side]["x"]["lower"]), Fraction(d[side]["y"]["lower"]))
            else:
                assert getattr(r, side) is None
    r = ponyx.solve({"source": [0, 0], "destination": {"polygon": [[9, -1], [11, -1], [11, 1], [9, 1]]},
                     "robots": [{"id": "r", "position": [0, 0], "speed": 1}]})
    assert r.destination_point == (9, 0)  # the nearest point of the square, by hand
    assert r.delivery_time.lower <= 9 <= r.delivery_time.upper
    with pytest.raises(ponyx.InputError, match="source.polygon: the polygon is not simple"):
        ponyx.solve({"source": {"polygon": [[0, 0], [2, 2], [2, 0], [0, 2]]}, "destination": [5, 5],
                     "robots": [{"id": "r", "position": [0, 0], "speed": 1}]})
