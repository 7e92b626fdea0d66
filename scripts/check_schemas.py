#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Check the ponyx CLI's JSON output against the JSON Schemas in docs/schema.

Usage:
  check_schemas.py --cli PATH_TO_PONYX --data DATA_DIR --schemas SCHEMA_DIR [--tmp DIR]

Runs the CLI on the bundled instances (solve with the methods that apply and
a few option variants, batch, ratio, worst-case, bad input), validates every
output against the matching schema, validates the bundled instances and
expected results themselves, and checks that deliberately broken documents
are rejected. Besides the schemas it checks what JSON Schema cannot say:
lower <= upper for every enclosure, handovers that follow the chain, batch
lines in input order, exit codes 0 / 2.

Prints one line per failed check and ends with the line "N passed, M failed";
exits 0 iff M == 0. Needs Python 3 and the `jsonschema` module (4.10 or
later; Debian package python3-jsonschema).
"""

import argparse
import copy
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.parse
from fractions import Fraction

try:
    import jsonschema
    from jsonschema import Draft202012Validator
except ImportError:  # pragma: no cover
    sys.stderr.write("check_schemas.py: needs the Python module jsonschema "
                     "(Debian: apt-get install python3-jsonschema)\n")
    sys.exit(2)

TIMEOUT = 120  # seconds per CLI run
LEGACY_BASE = "file:///ponyx-schemas/"


# ---------------------------------------------------------------- schemas ---

class Schemas:
    """The schema files of SCHEMA_DIR, with cross-file references resolved
    through their relative $id (ponyx/NAME.schema.json)."""

    def __init__(self, directory):
        self.by_name = {}
        self.by_id = {}
        for path in sorted(glob.glob(os.path.join(directory, "*.schema.json"))):
            with open(path, encoding="utf-8") as f:
                schema = json.load(f)
            name = os.path.basename(path)[: -len(".schema.json")]
            self.by_name[name] = schema
            self.by_id[schema.get("$id", name)] = schema
        self._validators = {}
        try:  # jsonschema >= 4.18 resolves references through `referencing`
            from referencing import Registry, Resource
            from referencing.jsonschema import DRAFT202012
            resources = [(sid, Resource.from_contents(s, default_specification=DRAFT202012))
                         for sid, s in self.by_id.items()]
            self._registry = Registry().with_resources(resources)
        except ImportError:
            self._registry = None
        # Older jsonschema (RefResolver) joins a relative $id with the scope
        # it is already in at every $ref, so the relative ids are resolved
        # once against an absolute base URI here (a base any validator may
        # choose for documents without a retrieval URI).
        self._legacy = {}
        for sid, s in self.by_id.items():
            absolute = urllib.parse.urljoin(LEGACY_BASE, sid)
            self._legacy[absolute] = dict(s, **{"$id": absolute})

    def validator(self, name, pointer=None):
        """A validator for schema `name`, or for its subschema at JSON pointer
        `pointer` (e.g. "/$defs/engineResult")."""
        key = (name, pointer)
        if key in self._validators:
            return self._validators[key]
        root = self.by_name[name]
        schema = root
        if pointer:
            schema = {"$ref": root["$id"] + "#" + pointer}
        if self._registry is not None:
            v = Draft202012Validator(schema, registry=self._registry)
        else:
            absolute = urllib.parse.urljoin(LEGACY_BASE, root.get("$id", name))
            root = self._legacy[absolute]
            schema = root if not pointer else {"$ref": absolute + "#" + pointer}
            resolver = jsonschema.RefResolver(base_uri=absolute, referrer=root,
                                              store=dict(self._legacy))
            v = Draft202012Validator(schema, resolver=resolver)
        self._validators[key] = v
        return v

    @staticmethod
    def _branch(name, document):
        """The alternative of a oneOf schema that `document` is meant to be."""
        if not isinstance(document, dict):
            return None
        if name == "result":
            float_method = str(document.get("method", "")).startswith("float-")
            return "/$defs/floatResult" if float_method else "/$defs/engineResult"
        if name == "batch-line":
            return "/$defs/errorLine" if "error" in document else "/$defs/resultLine"
        return None

    def errors(self, name, document, pointer=None):
        """Messages of the schema violations of `document` (empty: valid)."""
        v = self.validator(name, pointer)
        errs = list(v.iter_errors(document))
        if not errs:
            return []
        branch = None if pointer else self._branch(name, document)
        if branch:  # explain the failure by the alternative the document meant
            errs = list(self.validator(name, branch).iter_errors(document)) or errs
        best = jsonschema.exceptions.best_match(errs)
        while best.context:  # oneOf / anyOf: the deepest error of the branches
            best = max(best.context, key=lambda e: len(e.absolute_path))
        where = "/".join(str(p) for p in best.absolute_path)
        return ["%s%s" % ("at /%s: " % where if where else "", best.message[:300])]


# ------------------------------------------------------- semantic checks ---

def exact(text):
    return Fraction(text)


def enclosures(obj, path=""):
    """(path, object) for every certified number (an object with lower, upper)."""
    if isinstance(obj, dict):
        if "lower" in obj and "upper" in obj and isinstance(obj.get("lower"), str):
            yield path, obj
        for k, v in obj.items():
            yield from enclosures(v, path + "/" + k)
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from enclosures(v, "%s/%d" % (path, i))


def semantic_problems(result):
    """What JSON Schema cannot express about an engine result (or a ratio /
    worst-case object, whose nested results are checked too)."""
    problems = []
    if not isinstance(result, dict):
        return problems
    for path, c in enclosures(result):
        try:
            lo, hi = exact(c["lower"]), exact(c["upper"])
        except (ValueError, ZeroDivisionError, TypeError):
            continue  # the schema reports malformed numbers
        if lo > hi:
            problems.append("at %s: lower %s > upper %s" % (path or "/", c["lower"], c["upper"]))
        alg = c.get("algebraic")
        if isinstance(alg, dict) and isinstance(alg.get("isolating_interval"), list) \
                and len(alg["isolating_interval"]) == 2:
            try:
                a, b = (exact(x) for x in alg["isolating_interval"])
                if a > b:
                    problems.append("at %s: isolating interval reversed" % path)
            except (ValueError, ZeroDivisionError, TypeError):
                pass
    for key in ("online", "optimum"):
        if isinstance(result.get(key), dict):
            problems += ["%s: %s" % (key, p) for p in semantic_problems(result[key])]
    chain, handovers = result.get("chain"), result.get("handovers")
    if isinstance(chain, list) and isinstance(handovers, list) and "ok" not in result:
        if len(handovers) != max(len(chain) - 1, 0):
            problems.append("%d handovers for a chain of %d robots" % (len(handovers), len(chain)))
        else:
            for i, h in enumerate(handovers):
                if isinstance(h, dict) and (h.get("from") != chain[i] or h.get("to") != chain[i + 1]):
                    problems.append("handover %d is not %s -> %s" % (i, chain[i], chain[i + 1]))
    return problems


def instance_problems(instance):
    """Robot ids (explicit or the default r0, r1, ...) must be unique."""
    robots = instance.get("robots") if isinstance(instance, dict) else None
    if not isinstance(robots, list):
        return []
    ids = [r.get("id", "r%d" % i) if isinstance(r, dict) else None for i, r in enumerate(robots)]
    repeated = sorted({i for i in ids if i is not None and ids.count(i) > 1})
    return ["repeated robot id %r" % i for i in repeated]


# -------------------------------------------------------------- the run ---

class Checker:
    def __init__(self, args):
        self.cli = os.path.abspath(args.cli)
        self.data = os.path.abspath(args.data)
        self.schemas = Schemas(args.schemas)
        self.tmp = os.path.abspath(args.tmp)
        self.passed = 0
        self.failed = 0
        env = dict(os.environ)
        libdir = os.path.dirname(self.cli)  # a binary next to its libponyx.so
        env["LD_LIBRARY_PATH"] = libdir + (":" + env["LD_LIBRARY_PATH"]
                                           if env.get("LD_LIBRARY_PATH") else "")
        self.env = env

    # -- bookkeeping
    def record(self, name, problems):
        if problems:
            self.failed += 1
            extra = " (+%d more)" % (len(problems) - 1) if len(problems) > 1 else ""
            print("FAIL %s: %s%s" % (name, problems[0], extra), flush=True)
        else:
            self.passed += 1

    def run(self, argv, stdin=None):
        try:
            redirect = {"input": stdin} if stdin is not None else {"stdin": subprocess.DEVNULL}
            p = subprocess.run([self.cli] + argv, capture_output=True, text=True,
                               timeout=TIMEOUT, env=self.env, cwd=self.tmp, **redirect)
            return p.returncode, p.stdout, p.stderr
        except subprocess.TimeoutExpired:
            return None, "", "timed out after %d s" % TIMEOUT
        except OSError as e:
            return None, "", str(e)

    def check_document(self, name, schema, doc, semantic=True, pointer=None):
        problems = self.schemas.errors(schema, doc, pointer)
        if semantic and not problems:
            problems = instance_problems(doc) if schema == "instance" else semantic_problems(doc)
        self.record(name, problems)

    def check_output(self, name, argv, schema, stdin=None):
        """Runs the CLI, expects exit 0 and one JSON document on stdout."""
        rc, out, err = self.run(argv, stdin)
        if rc != 0:
            self.record(name, ["exit status %s, stderr: %s" % (rc, err.strip()[:300])])
            return None
        try:
            doc = json.loads(out)
        except ValueError as e:
            self.record(name, ["stdout is not one JSON document: %s" % e])
            return None
        self.check_document(name, schema, doc)
        return doc

    def expect_rejected(self, name, schema, doc, pointer=None):
        ok = not self.schemas.errors(schema, doc, pointer)
        self.record("reject " + name, ["the schema accepts it"] if ok else [])

    def expect_usage_error(self, name, argv, stdin=None):
        rc, out, err = self.run(argv, stdin)
        problems = []
        if rc != 2:
            problems.append("exit status %s, expected 2" % rc)
        if out.strip():
            problems.append("stdout not empty")
        if not err.strip():
            problems.append("no message on stderr")
        self.record("exit 2: " + name, problems)

    # -- the parts
    def check_schemas_wellformed(self):
        for name, schema in self.schemas.by_name.items():
            try:
                Draft202012Validator.check_schema(schema)
                problems = []
                if schema.get("$id") != "ponyx/%s.schema.json" % name:
                    problems.append("$id is %r" % schema.get("$id"))
            except jsonschema.exceptions.SchemaError as e:
                problems = ["not a valid draft 2020-12 schema: %s" % e.message]
            self.record("schema %s.schema.json" % name, problems)
        for required in ("instance", "result", "batch-line", "ratio"):
            if required not in self.schemas.by_name:
                self.record("schema %s.schema.json" % required, ["missing"])

    def instance_files(self):
        files = sorted(glob.glob(os.path.join(self.data, "instances", "*.json")))
        files += sorted(glob.glob(os.path.join(self.data, "paper", "*.json")))
        files += sorted(glob.glob(os.path.join(self.data, "point-sets", "*.json")))
        files += sorted(glob.glob(os.path.join(self.data, "regions", "*.json")))
        files += sorted(glob.glob(os.path.join(self.data, "obstacles", "*.json")))
        return files

    def load(self, name, path):
        """A JSON file's content, or None (a failure recorded under `name`)."""
        try:
            with open(path, encoding="utf-8") as f:
                return json.load(f)
        except (OSError, ValueError) as e:
            self.record(name, ["cannot read %s: %s" % (rel(path, self.data), e)])
            return None

    def check_bundled_data(self):
        for path in self.instance_files():
            name = "instance " + rel(path, self.data)
            doc = self.load(name, path)
            if doc is not None:
                self.check_document(name, "instance", doc)
        for path in sorted(glob.glob(os.path.join(self.data, "expected", "*.json"))):
            name = "expected " + rel(path, self.data)
            doc = self.load(name, path)
            if doc is not None:
                self.check_document(name, "result", doc)
        for path in sorted(glob.glob(os.path.join(self.data, "validation", "*.jsonl"))):
            schema = "batch-line" if path.endswith(".certified.jsonl") else "instance"
            problems = []
            with open(path, encoding="utf-8") as f:
                for n, line in enumerate(f, 1):
                    if not line.strip():
                        continue
                    try:
                        doc = json.loads(line)
                    except ValueError as e:
                        problems.append("line %d is not JSON: %s" % (n, e))
                        continue
                    p = self.schemas.errors(schema, doc)
                    if not p:
                        p = semantic_problems(doc) if schema == "batch-line" else instance_problems(doc)
                    problems += ["line %d: %s" % (n, x) for x in p]
            self.record("%s lines of %s" % (schema, rel(path, self.data)), problems)

    def check_solve(self):
        for path in self.instance_files():
            b = rel(path, self.data)
            instance = self.load("solve " + b, path)
            if not isinstance(instance, dict) or not isinstance(instance.get("robots"), list):
                continue
            n = len(instance["robots"])
            # point sets: online (Algorithm 4) and the float baselines take single points
            single = not any(isinstance(instance.get(k), dict) for k in ("source", "destination"))
            # regions: the exact chain method only (grid and online refuse them)
            region = any(isinstance(instance.get(k), dict) and "polygon" in instance[k]
                         for k in ("source", "destination"))
            # obstacles: methods auto and exact only
            obstacles = "obstacles" in instance
            single = single and not obstacles
            runs = [["--method", "auto"], ["--method", "auto", "--stats", "--algebraic", "none"]]
            if single:
                runs.append(["--method", "online"])
            if n <= 8:
                runs.append(["--method", "exact"])
            if n <= 3 and not region and not obstacles:
                runs.append(["--method", "grid"])
            if n == 2 and single:
                runs += [["--method", m] for m in
                         ("float-closed-form", "float-sampling", "float-nlopt", "float-newton")]
            for extra in runs:
                doc = self.check_output("solve %s %s" % (b, " ".join(extra)),
                                        ["solve", path] + extra, "result")
                if doc is not None and extra[1] == "auto" and len(extra) == 2:
                    self.check_schema_version(b, "result", doc)
        # option variants on a few instances
        variants = [
            ("instances/math-6-oval.json", ["--algebraic", "parameter", "--stats"]),
            ("instances/math-6-oval.json", ["--bits", "8"]),
            ("instances/example-4-2.json", ["--bits", "200", "--algebraic", "none"]),
            ("instances/example-4-2.json", ["--method", "two-robot", "--stats"]),
            ("instances/straight-tangency.json", ["--algebraic", "parameter"]),
            ("paper/circle3.json", ["--algebraic", "all"]),
            ("paper/rect1.json", ["--method", "exact", "--stats", "--gap", "1e-12"]),
            ("paper/rect1.json", ["--method", "grid", "--neighbours", "8", "--epsilon", "1/2"]),
            ("instances/fast-solo.json", ["--method", "grid", "--epsilon", "0.05"]),
            ("instances/single-robot.json", ["--method", "exact"]),
            ("instances/source-is-destination.json", ["--method", "grid"]),
            ("paper/online/relay-family-n12.json", ["--anytime", "--max-nodes", "3", "--algebraic", "none"]),
        ]
        for b, extra in variants:
            path = os.path.join(self.data, b)
            if os.path.exists(path):
                self.check_output("solve %s %s" % (b, " ".join(extra)), ["solve", path] + extra,
                                  "result")
        path = os.path.join(self.data, "instances", "fast-solo.json")
        if os.path.exists(path):
            with open(path, encoding="utf-8") as f:
                self.check_output("solve - (stdin)", ["solve", "-"], "result", stdin=f.read())

    def check_schema_version(self, name, schema, doc):
        """The schema accepts the document with schema_version 1, and rejects
        other versions and (results) none."""
        if not isinstance(doc, dict):
            return
        d = dict(doc)
        d.pop("schema_version", None)
        d["schema_version"] = 1
        self.record("schema_version 1 accepted: " + name,
                    self.schemas.errors(schema, d))
        d["schema_version"] = 2
        self.expect_rejected("schema_version 2: " + name, schema, d)
        if "error" not in d:  # error lines carry none; every result must
            del d["schema_version"]
            self.expect_rejected("schema_version missing: " + name, schema, d)

    def check_batch(self):
        lines = []
        for path in sorted(glob.glob(os.path.join(self.data, "validation", "*.jsonl"))):
            if path.endswith(".certified.jsonl"):
                continue
            with open(path, encoding="utf-8") as f:
                lines += [l.rstrip("\n") for l in f.readlines()[:3]]
        bad = {len(lines) + 1: "{\"source\": [0, 0], \"destination\": [1",  # malformed
               len(lines) + 2: "",                                           # empty
               len(lines) + 3: json.dumps({"source": [0, 0], "destination": [1, 0],
                                           "robots": [{"position": [0, 0], "speed": -1}]})}
        lines += [bad[k] for k in sorted(bad)]
        three = json.dumps({"source": [0, 0], "destination": [4, 0], "robots": [
            {"id": "a", "position": [-1, 1], "speed": 1}, {"id": "b", "position": [1, -2], "speed": 2},
            {"id": "c", "position": [3, 3], "speed": "7/2"}]})
        lines.append(three)
        text = "\n".join(lines) + "\n"
        for extra in ([], ["--method", "exact"], ["--method", "grid"], ["--method", "online"],
                      ["--algebraic", "all", "--stats"], ["--threads", "2", "--algebraic", "parameter"]):
            name = "batch %s" % " ".join(extra) if extra else "batch"
            threads = [] if "--threads" in extra else ["--threads", "1"]
            rc, out, err = self.run(["batch"] + threads + extra, stdin=text)
            if rc != 0:
                self.record(name, ["exit status %s, stderr: %s" % (rc, err.strip()[:300])])
                continue
            out_lines = out.splitlines()
            problems = []
            if len(out_lines) != len(lines):
                problems.append("%d output lines for %d input lines" % (len(out_lines), len(lines)))
            for i, l in enumerate(out_lines, 1):
                try:
                    doc = json.loads(l)
                except ValueError as e:
                    problems.append("output line %d is not JSON: %s" % (i, e))
                    continue
                p = self.schemas.errors("batch-line", doc) or semantic_problems(doc)
                problems += ["output line %d: %s" % (i, x) for x in p]
                if isinstance(doc, dict):
                    if doc.get("line") != i:
                        problems.append("output line %d has line %r" % (i, doc.get("line")))
                    is_error = "error" in doc
                    if is_error != (i in bad):
                        problems.append("output line %d: %s" % (
                            i, "unexpected error: " + str(doc.get("error")) if is_error
                            else "expected an error line"))
                    if i == 2 and not extra:
                        self.check_schema_version("batch line", "batch-line", doc)
                    if i in bad and not extra:  # error lines carry no schema_version
                        with_version = dict(doc, schema_version=1)
                        self.expect_rejected("schema_version on a batch error line", "batch-line",
                                             with_version)
            self.record(name, problems)
        # shards: the union of the shards is the whole run
        rc, whole, _ = self.run(["batch", "--threads", "1"], stdin=text)
        parts = []
        for i in range(2):
            rc_i, out_i, err_i = self.run(["batch", "--threads", "1", "--shard", "%d/2" % i],
                                          stdin=text)
            parts += out_i.splitlines() if rc_i == 0 else []
        key = lambda l: json.loads(l).get("line", 0)
        self.record("batch --shard 0/2 + 1/2 = batch",
                    [] if rc == 0 and sorted(parts, key=key) == whole.splitlines()
                    else ["the shards differ from the whole run"])

    def check_ratio(self):
        for b in ("instances/example-4-2.json", "instances/single-robot.json", "paper/rect1.json",
                  "paper/circle3.json"):
            path = os.path.join(self.data, b)
            if os.path.exists(path):
                doc = self.check_output("ratio " + b, ["ratio", path], "ratio")
                if doc is not None and b.endswith("example-4-2.json"):
                    self.check_schema_version("ratio", "ratio", doc)
                    broken = copy.deepcopy(doc)
                    del broken["optimum"]
                    self.expect_rejected("ratio without optimum", "ratio", broken)
                    broken = copy.deepcopy(doc)
                    broken["online"], broken["optimum"] = broken["optimum"], broken["online"]
                    self.expect_rejected("ratio with online and optimum swapped", "ratio", broken)
        path = os.path.join(self.data, "instances", "source-is-destination.json")
        if os.path.exists(path):
            self.expect_usage_error("ratio with S = D", ["ratio", path])

    def check_other_commands(self):
        if "worst-case" in self.schemas.by_name:
            self.check_output("worst-case --robots 3", ["worst-case", "--robots", "3", "--trials", "1",
                                                        "--evaluations", "5"], "worst-case")
            self.check_output("worst-case --robots 3 --algorithm crs2 --start relay-family",
                              ["worst-case", "--robots", "3", "--trials", "2", "--evaluations", "5",
                               "--algorithm", "crs2", "--start", "relay-family"], "worst-case")
            self.expect_usage_error("worst-case --algorithm simplex",
                                    ["worst-case", "--algorithm", "simplex"])
        if "instance" in self.schemas.by_name:
            rc, out, err = self.run(["relay-family", "--robots", "6"])
            problems = [] if rc == 0 else ["exit status %s" % rc]
            try:
                doc = json.loads(out)
                problems += self.schemas.errors("instance", doc) or instance_problems(doc)
            except ValueError as e:
                problems.append("not JSON: %s" % e)
            self.record("relay-family --robots 6", problems)
            self.expect_usage_error("relay-family --robots 0", ["relay-family", "--robots", "0"])
        for family in ("uniform", "near-line", "large-offset"):
            rc, out, err = self.run(["generate", "--family", family, "--random", "3", "--seed", "7"])
            problems = [] if rc == 0 else ["exit status %s" % rc]
            for l in out.splitlines():
                try:
                    doc = json.loads(l)
                except ValueError as e:
                    problems.append("not JSON: %s" % e)
                    continue
                problems += self.schemas.errors("instance", doc) or instance_problems(doc)
            self.record("generate --family " + family, problems)

    def check_bad_input(self):
        def write(name, text):
            p = os.path.join(self.tmp, name)
            with open(p, "w", encoding="utf-8") as f:
                f.write(text)
            return p
        ok = '{"source": [0, 0], "destination": [1, 0], "robots": [%s]}'
        robot = '{"position": [0, 0], "speed": %s}'
        cases = {
            "malformed JSON": "{\"source\": [0, 0",
            "trailing garbage": ok % (robot % 1) + " x",
            "negative speed": ok % (robot % -2),
            "zero speed": ok % (robot % "\"0\""),
            "NaN speed": ok % (robot % "\"NaN\""),
            "unknown field": ok % '{"position": [0, 0], "speed": 1, "colour": "red"}',
            "three coordinates": ok % '{"position": [0, 0, 0], "speed": 1}',
            "no robots": ok % "",
            "exponent beyond 1000": ok % (robot % "\"1e1001\""),
            "zero denominator": ok % (robot % "\"1/0\""),
        }
        for k, (name, text) in enumerate(cases.items()):
            self.expect_usage_error("solve with " + name,
                                    ["solve", write("bad-%d.json" % k, text)])
            try:
                doc = json.loads(text)
            except ValueError:
                continue
            self.expect_rejected("instance with " + name, "instance", doc)
        good = write("good.json", ok % (robot % 1))
        self.expect_usage_error("solve with a repeated id", ["solve", write("dup.json", ok % (
            '{"id": "a", "position": [0, 0], "speed": 1}, {"id": "a", "position": [1, 0], "speed": 2}'))])
        self.expect_usage_error("--bits 0", ["solve", good, "--bits", "0"])
        self.expect_usage_error("unknown method", ["solve", good, "--method", "magic"])
        self.expect_usage_error("two-robot on one robot", ["solve", good, "--method", "two-robot"])
        self.expect_usage_error("missing file", ["solve", os.path.join(self.tmp, "none.json")])
        self.expect_usage_error("unknown command", ["frobnicate"])
        self.expect_usage_error("batch --shard 2/2", ["batch", "--shard", "2/2"], stdin="")
        dup = json.loads(ok % (robot % 1 + ", " + '{"id": "r0", "position": [1, 1], "speed": 2}'))
        self.record("reject repeated default id (semantic check)",
                    [] if instance_problems(dup) else ["not detected"])
        self.record("instance good.json accepted",
                    self.schemas.errors("instance", json.loads(ok % (robot % 1))))
        for text in ['"1/3"', '"+2.5e-3"', '"007.50"', '"1E+1000"', '0.5', '"3/004"']:
            self.record("speed %s accepted" % text,
                        self.schemas.errors("instance", json.loads(ok % (robot % text))))
        for text in ['"-1/3"', '"0.0"', '"0/5"', '".5"', '"5."', '"1e"', '" 1"', '"0x10"',
                     '"Infinity"', '0', 'true']:
            self.expect_rejected("instance with speed %s" % text, "instance",
                                 json.loads(ok % (robot % text)))

    def check_rejections(self):
        """Deliberately broken results must fail validation."""
        path = os.path.join(self.data, "instances", "example-4-2.json")
        rc, out, _ = self.run(["solve", path])
        if rc != 0:
            self.record("reject: a base result", ["cannot run solve on %s" % path])
            return
        base = json.loads(out)
        rc, out, _ = self.run(["solve", os.path.join(self.data, "paper", "rect1.json"),
                               "--method", "grid"])
        grid = json.loads(out) if rc == 0 and out.strip() else None

        def broken(label, mutate, doc=None, schema="result"):
            d = copy.deepcopy(base if doc is None else doc)
            try:
                mutate(d)
            except (KeyError, IndexError, TypeError):
                self.record("reject " + label, ["the base result lacks the field to break"])
                return
            self.expect_rejected(label, schema, d)

        def set_(path, value):
            def f(d):
                o = d
                for k in path[:-1]:
                    o = o[k]
                o[path[-1]] = value
            return f

        def del_(path):
            def f(d):
                o = d
                for k in path[:-1]:
                    o = o[k]
                del o[path[-1]]
            return f
        broken("result without delivery_time", del_(["delivery_time"]))
        broken("result without chain", del_(["chain"]))
        broken("lower as a JSON number", set_(["delivery_time", "lower"], 1.5))
        broken("lower '1.5.3'", set_(["delivery_time", "lower"], "1.5.3"))
        broken("upper 'NaN'", set_(["delivery_time", "upper"], "NaN"))
        broken("value as a string", set_(["delivery_time", "value"], "1.58"))
        broken("unknown case", set_(["case"], "diagonal"))
        broken("unknown method", set_(["method"], "magic"))
        broken("certified as a string", set_(["certified"], "yes"))
        broken("an unknown top-level field", set_(["speedup"], 2))
        broken("an unknown field in an enclosure", set_(["delivery_time", "approx"], 1))
        broken("handover without to", del_(["handovers", 0, "to"]))
        broken("polynomial coefficient '1.5'",
               set_(["delivery_time", "algebraic", "polynomial", 0], "1.5"))
        broken("isolating interval of one end",
               set_(["delivery_time", "algebraic", "isolating_interval"], ["1"]))
        broken("tangent case without parameter", del_(["parameter"]))
        broken("parameter named t", set_(["parameter", "name"], "t"))
        broken("two-robot result with a relative_gap", set_(["relative_gap"], 0.0))
        broken("tangent case with one carrier", set_(["chain"], ["slow"]))
        broken("result line with line 0", set_(["line"], 0), schema="batch-line")
        broken("error line without its error", lambda d: d.clear() or d.update({"line": 3}),
               schema="batch-line")
        broken("error line with a stray field",
               lambda d: d.clear() or d.update({"line": 3, "error": "x", "case": "tangent"}),
               schema="batch-line")
        broken("float result with a failure and ok true",
               lambda d: d.clear() or d.update({"method": "float-newton", "certified": False,
                                                "ok": True, "failure": "x"}))
        broken("float result claiming certified",
               lambda d: d.clear() or d.update({"method": "float-newton", "certified": True,
                                                "ok": False, "failure": "x"}))
        if grid is not None:
            broken("grid result claiming certified", set_(["certified"], True), doc=grid)
            broken("grid result without guarantee", del_(["guarantee"]), doc=grid)
            broken("grid waypoint x as an enclosure",
                   set_(["trajectories", 0, "waypoints", 0, "x"], {"value": 0, "lower": "0", "upper": "0"}),
                   doc=grid)
        # semantic checks catch what the schema cannot
        d = copy.deepcopy(base)
        d["delivery_time"]["lower"], d["delivery_time"]["upper"] = "2", "1"
        self.record("reject lower > upper (semantic check)",
                    [] if semantic_problems(d) else ["not detected"])
        d = copy.deepcopy(base)
        d["handovers"][0]["from"] = "fast"
        self.record("reject handover not following the chain (semantic check)",
                    [] if semantic_problems(d) else ["not detected"])


def rel(path, base):
    return os.path.relpath(path, base)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cli", required=True, help="the ponyx executable")
    ap.add_argument("--data", required=True, help="the data directory (instances/, paper/, ...)")
    ap.add_argument("--schemas", required=True, help="the directory of *.schema.json")
    ap.add_argument("--tmp", help="scratch directory (default: a new temporary one, removed)")
    args = ap.parse_args()
    own_tmp = args.tmp is None
    if own_tmp:
        args.tmp = tempfile.mkdtemp(prefix="ponyx-schemas-")
    else:
        os.makedirs(args.tmp, exist_ok=True)
    start = time.monotonic()
    try:
        c = Checker(args)
        c.check_schemas_wellformed()
        c.check_bundled_data()
        c.check_solve()
        c.check_batch()
        c.check_ratio()
        c.check_other_commands()
        c.check_bad_input()
        c.check_rejections()
    finally:
        if own_tmp:
            shutil.rmtree(args.tmp, ignore_errors=True)
    print("check_schemas.py: %.1f s" % (time.monotonic() - start))
    print("%d passed, %d failed" % (c.passed, c.failed))
    return 0 if c.failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
