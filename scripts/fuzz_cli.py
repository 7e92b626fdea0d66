#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Black-box fuzzer of the ponyx command line: every command with random
options, values (valid, at and past their ranges, malformed, huge, empty,
non-ASCII) and standard inputs (instances, garbage, invalid UTF-8).

Each run must end by itself (a --timeout is added unless the options set
one) with exit status 0 or 2 (1 for an unwritable output, 3 for validate
--fail-on); otherwise standard error is one line starting with
"ponyx: error: "; on 0, solve and ratio print one JSON object and batch
and generate JSON Lines; no sanitizer report. Failures are written to
OUT_DIR/failures.txt with the command line and the input to replay them.

Usage: fuzz_cli.py PONYX SECONDS [SEED] [OUT_DIR]
"""
import json
import os
import random
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

INTS = ["0", "1", "2", "3", "8", "9", "64", "-1", "-0", "+5", "10000", "10001", "4000000000",
        "4000000001", "4294967296", "18446744073709551616", "99999999999999999999999", "1e3",
        "0x10", "1.5", "abc", "", " 5", "5 ", "nan", "inf", "\u0663", "5\u0000"]
FLOATS = ["0", "0.5", "1", "1e-9", "1e-30", "1e-300", "1e-301", "0.6", "-1", "nan", "inf", "-inf", "1e308",
          "1e309", "1e7", "1e8", "0.001", "5e-324", "abc", "", "1,5", "0x1p-3"]
TEXTS = ["auto", "two-robot", "online", "exact", "grid", "float-closed-form", "float-sampling",
         "float-nlopt", "float-newton", "foo", "", "all", "parameter", "none", "uniform",
         "fast-solo-boundary", "1/10", "1/0", "-1/3", "0", "1e-400", "1/1000000", "0/1", "1/2",
         "3/-4", "2/3/4", "0/2x", "x" * 5000, "\u00e9t\u00e9", "\udcff", "-", "/dev/null",
         "/nonexistent/x.svg", "out.svg", "out.png", "."]
OPTIONS = {
    "--method": TEXTS, "--bits": INTS, "--gap": FLOATS, "--max-nodes": INTS, "--epsilon": TEXTS,
    "--neighbours": INTS, "--algebraic": TEXTS, "--timeout": FLOATS, "--max-memory": INTS,
    "--threads": INTS, "--shard": TEXTS, "--robots": INTS, "--trials": INTS, "--seed": INTS,
    "--evaluations": INTS, "--solver": TEXTS, "--random": INTS, "--random-n": INTS,
    "--family": TEXTS, "--output": TEXTS, "-o": TEXTS, "--svg": TEXTS, "--title": TEXTS,
    "--instances": TEXTS, "--results": TEXTS, "--lines": INTS, "--agents": TEXTS, "--coordinates": TEXTS,
    "--format": TEXTS + ["json", "dimacs", "dot", "auto"], "--wrong-above": FLOATS, "--fail-on": TEXTS + ["wrong", "failure"],
}
FLAGS = ["--stats", "--progress", "--help", "--version", "-h"]
COMMANDS = {
    "solve": ["--method", "--bits", "--gap", "--max-nodes", "--epsilon", "--neighbours", "--algebraic",
              "--svg", "--stats"],
    "plot": ["-o", "--title", "--method", "--bits", "--gap", "--max-nodes", "--epsilon", "--neighbours"],
    "batch": ["--method", "--bits", "--gap", "--max-nodes", "--epsilon", "--neighbours", "--algebraic",
              "--threads", "--shard", "--progress", "--stats", "-o"],
    "ratio": ["--bits"],
    "worst-case": ["--robots", "--trials", "--seed", "--evaluations"],
    "validate": ["--solver", "--instances", "--random", "--seed", "--family", "--output", "--results",
                 "--wrong-above", "--fail-on"],
    "generate": ["--family", "--random", "--seed"],
    "paper-claims": ["--random", "--random-n", "--seed", "--output"],
    "compare": ["--robots", "--random", "--seed", "--epsilon", "--output"],
    "merge": ["--lines", "-o"],
    "graph": ["--format", "--agents", "--coordinates", "--nodes-only", "--svg"],
}
# Options whose large values mean long, legitimate runs: kept small here.
COSTLY = {"--random", "--random-n", "--trials", "--evaluations", "--robots"}


def inputs():
    def read(p):
        with open(os.path.join(ROOT, p), "rb") as f:
            return f.read()
    example = read("data/instances/example-4-2.json")
    one_line = json.dumps(json.loads(example)).encode()
    three = b'{"source":[0,0],"destination":[4,1],"robots":[{"position":[0,1],"speed":1},' \
            b'{"position":[2,2],"speed":2},{"position":[3,-1],"speed":"7/2"}]}'
    return [example, one_line, three, one_line + b"\n" + three + b"\n\xff\n\n{bad\n", b"", b"\xff\xfe",
            b"{", b"null", example + b"\x00GARBAGE", b"[" * 100000, one_line * 3]


def check(rc, out, err, command):
    if b"AddressSanitizer" in err or b"runtime error:" in err or b"LeakSanitizer" in err:
        return "sanitizer report"
    if rc not in (0, 2) and not (rc == 1 and b"cannot write the results" in err) \
            and not (rc == 3 and b"(--fail-on " in err):
        return "exit status %d" % rc
    if rc in (1, 2, 3):
        lines = err.decode("utf-8", "replace").rstrip("\n").split("\n")
        if len(lines) != 1 or not lines[0].startswith("ponyx: error: "):
            return "exit 2 without one 'ponyx: error:' line: %r" % err[:300]
        return None
    if (command in ("solve", "ratio") or (command == "graph" and not out.startswith(b'{"line":'))) and out:
        try:
            json.loads(out)
        except ValueError:
            return "stdout is not one JSON object"
    if command in ("batch", "generate", "merge") or (command == "graph" and b'{"line":' in out[:8]):
        for line in out.splitlines():
            try:
                json.loads(line)
            except ValueError:
                return "a stdout line is not JSON"
    return None


def main():
    ponyx, seconds = os.path.abspath(sys.argv[1]), float(sys.argv[2])
    seed = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    out_dir = os.path.abspath(sys.argv[4]) if len(sys.argv) > 4 else os.getcwd()
    rng = random.Random(seed)
    stdin_choices = inputs()
    runs = failures = 0
    end = time.monotonic() + seconds
    os.makedirs(out_dir, exist_ok=True)
    report = open(os.path.join(out_dir, "failures.txt"), "w")
    with tempfile.TemporaryDirectory() as scratch:
        instance = os.path.join(scratch, "instance.json")
        with open(instance, "wb") as f:
            f.write(stdin_choices[0])
        graph_file = os.path.join(ROOT, "data", "graphs", "street-grid.json")
        dimacs_file, dot_file = os.path.join(scratch, "g.gr"), os.path.join(scratch, "g.dot")
        agents_file, agents_lines = os.path.join(scratch, "agents.json"), os.path.join(scratch, "agents.jsonl")
        with open(dimacs_file, "w") as f:
            f.write("p sp 3 2\na 1 2 1\na 2 3 2\n")
        with open(dot_file, "w") as f:
            f.write('graph { 1 -- 2 [length=1]; 2 -- 3 [length="1/2"] }\n')
        agents = '{"source": 1, "target": 3, "agents": [{"start": 1, "speed": 1}, {"start": 3, "speed": 3}]}'
        with open(agents_file, "w") as f:
            f.write(agents)
        with open(agents_lines, "wb") as f:
            f.write(agents.encode() + b"\n{\n\xff\n\n" + agents.encode() + b"\n")
        shards = [os.path.join(scratch, "shard-%d.jsonl" % i) for i in range(2)]
        for i, shard in enumerate(shards):
            lines = stdin_choices[3] + stdin_choices[1] * 2
            subprocess.run([ponyx, "batch", "--shard", "%d/2" % i, "-o", shard], input=lines, check=True)
        while time.monotonic() < end:
            # paper-claims takes seconds whatever its sizes: drawn rarely.
            command = rng.choice(list(COMMANDS) * 10 + ["nope", "--bits", ""])
            if command == "paper-claims" and rng.random() < 0.9:
                continue
            args = [command]
            names = COMMANDS.get(command, list(OPTIONS))
            for _ in range(rng.randint(0, 4)):
                name = rng.choice(names + FLAGS[:2])
                if name in OPTIONS:
                    values = OPTIONS[name]
                    value = rng.choice(values)
                    if name in COSTLY and value.isdigit() and int(value) > 9:
                        value = str(int(value) % 7)
                    args += [name, value] if rng.random() < 0.8 else [name + "=" + value]
                else:
                    args.append(name)
            if command in ("solve", "plot") and rng.random() < 0.9 or command == "batch" and rng.random() < 0.3:
                args.insert(1, rng.choice(["-", instance, scratch, "/nonexistent"]))
            if command == "graph":
                args.insert(1, rng.choice([graph_file, dimacs_file, dot_file, instance, scratch, "/nonexistent", "-"]))
                if rng.random() < 0.6:
                    args += ["--agents", rng.choice([agents_file, agents_lines, graph_file, instance, "/nonexistent"])]
            if command == "merge":
                args[1:1] = rng.sample([instance, shards[0], shards[1], shards[0], scratch, "/nonexistent", "-"],
                                       rng.randint(0, 3))
            if command == "plot" and "-o" not in args and rng.random() < 0.7:
                args += ["-o", os.path.join(scratch, "p.svg")]
            # Small default sizes for the commands that sample (their defaults take minutes).
            if command in ("validate", "paper-claims", "compare", "worst-case") and rng.random() < 0.8:
                for name, value in (("--random", "3"), ("--random-n", "2"), ("--trials", "2"),
                                    ("--evaluations", "5")):
                    if name in COMMANDS[command] and name not in args:
                        args += [name, value]
            if not any(a.startswith("--timeout") for a in args):
                args += ["--timeout", "10"]
            stdin = rng.choice(stdin_choices)
            try:
                r = subprocess.run([ponyx] + args, input=stdin, capture_output=True, cwd=scratch,
                                   timeout=60)
                why = check(r.returncode, r.stdout, r.stderr, command)
            except subprocess.TimeoutExpired:
                why = "no end within 60 s"
            except ValueError:  # an argument with a NUL byte: not a command line
                continue
            runs += 1
            if why:
                failures += 1
                report.write("%s\n  argv: %r\n  stdin: %r\n" % (why, args, stdin[:200]))
                report.flush()
    print("fuzz_cli: %d runs, %d failures (%s)" % (runs, failures, os.path.join(out_dir, "failures.txt")))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
