#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Soak test of `ponyx batch`: LINES mixed lines (two-robot and n-robot
instances, malformed JSON, invalid UTF-8, NUL bytes, blank lines, long
numbers, 200-robot fleets), solved on 2 threads and on 1 thread. The two
outputs must be byte for byte the same, one line per input line, each with
its line number; the peak resident memory of each run is printed (it must
stay bounded: batch keeps three chunks in flight, whatever the input size).

Usage: soak.py PONYX [LINES] [WORK_DIR]   (default 1000000 lines)
"""
import json
import os
import random
import subprocess
import sys
import time


def lines(n, rng):
    fleet = json.dumps({"source": [0, 0], "destination": [1, 0], "robots": [
        {"position": [rng.randint(-9, 9), rng.randint(-9, 9)], "speed": rng.randint(1, 9)} for _ in range(200)]})
    for i in range(n):
        k = rng.random()
        if k < 0.70:
            yield json.dumps({"source": [0, 0], "destination": [rng.randint(1, 20), rng.randint(-5, 5)], "robots": [
                {"position": [rng.randint(-9, 9), rng.randint(-9, 9)], "speed": rng.randint(1, 3)},
                {"position": [rng.randint(-9, 9), rng.randint(-9, 9)], "speed": "%d/%d" % (rng.randint(2, 40), rng.randint(1, 5))}]}).encode()
        elif k < 0.80:
            yield json.dumps({"source": [0, 0], "destination": [rng.randint(1, 9), 0], "robots": [
                {"position": [rng.randint(-9, 9), rng.randint(-9, 9)], "speed": rng.randint(1, 9)}
                for _ in range(rng.randint(3, 5))]}).encode()
        elif k < 0.84:
            yield b'{"source":[0,0],"destination":[1,0],"robots":[{"position":[0,' + b"\xff\xfe" + b'],"speed":1}]}'
        elif k < 0.88:
            yield rng.choice([b"{broken", b"", b"   ", b"null", b"[1,2]", b'{"source":[0,0]}'])
        elif k < 0.90:
            yield b'{"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0],"speed":1}]}\x00tail'
        elif k < 0.92:
            yield ('{"source":[0,0],"destination":["%s",0],"robots":[{"position":[0,1],"speed":1}]}'
                   % ("1" + "7" * 900)).encode()
        elif k < 0.92002:
            yield fleet.encode()
        else:
            yield ('{"id":"\u00e9\\u0000%d","source":[0,0],"destination":[3,4],"robots":[{"id":"a\\"b","position":[0,1],"speed":"1/3"},'
                   '{"position":[1,1],"speed":"5/2"}]}' % i).encode()


def run(ponyx, threads, src, dst):
    start = time.monotonic()
    with open(src, "rb") as i, open(dst, "wb") as o:
        p = subprocess.Popen([ponyx, "batch", "--threads", str(threads)], stdin=i, stdout=o)
        _, status, usage = os.wait4(p.pid, 0)  # this child's own peak RSS
        p.returncode = os.waitstatus_to_exitcode(status)
    return p.returncode, time.monotonic() - start, usage.ru_maxrss


def main():
    ponyx = os.path.abspath(sys.argv[1])
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 1000000
    work = sys.argv[3] if len(sys.argv) > 3 else "."
    os.makedirs(work, exist_ok=True)
    src = os.path.join(work, "soak-input.jsonl")
    rng = random.Random(1)
    with open(src, "wb") as f:
        for line in lines(n, rng):
            f.write(line + b"\n")
    results = {}
    for threads in (2, 1):
        dst = os.path.join(work, "soak-%d.jsonl" % threads)
        rc, seconds, peak = run(ponyx, threads, src, dst)
        results[threads] = dst
        print("batch --threads %d: exit %d, %.1f s, %.0f lines/s, peak RSS %.1f MiB"
              % (threads, rc, seconds, n / seconds, peak / 1024))
        if rc != 0:
            return 1
    with open(results[1], "rb") as a, open(results[2], "rb") as b:
        same = a.read() == b.read()
    count = 0
    with open(results[1], "rb") as f:
        for k, line in enumerate(f, 1):
            j = json.loads(line)
            if j["line"] != k:
                print("line %d carries line number %s" % (k, j["line"]))
                return 1
            count = k
    print("outputs %s; %d result lines for %d input lines" % ("identical" if same else "DIFFER", count, n))
    return 0 if same and count == n else 1


if __name__ == "__main__":
    sys.exit(main())
