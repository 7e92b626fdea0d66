#!/usr/bin/env python3
"""The worst-case campaign's results (validation/worst-case-campaign.sh) as
a table, a convergence figure and the stored worst instances.

Usage: worst-case-report.py CAMPAIGN_DIR [--log CAMPAIGN.log] [--data data/paper/online]
                            [--figure validation/worst-case-convergence] [--ponyx build/ponyx]

Writes FIGURE.png and FIGURE.svg (best ratio against evaluations, one panel
per n), prints the campaign table as Markdown, and writes the instance of
the largest certified ratio per n to DATA/worst-case-n<N>.json."""
import argparse
import glob
import json
import os
import re
import subprocess
from fractions import Fraction

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


COLOURS = {"multistart": "tab:red", "crs2": "tab:blue", "isres": "tab:orange", "mlsl": "tab:green"}


def lower(doc):
    return Fraction(doc["ratio"]["lower"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("campaign")
    ap.add_argument("--log")
    ap.add_argument("--data")
    ap.add_argument("--figure")
    ap.add_argument("--family", help="the relay family's ratios, JSON {n: value} (default: from PONYX relay-family)")
    ap.add_argument("--ponyx", help="the ponyx binary, for the relay family's ratios")
    a = ap.parse_args()
    times = {}
    if a.log:
        for line in open(a.log):
            m = re.match(r"n=(\d+) (\S+) (\S+)( \(deep\))?: ([\d.]+) s", line)
            if m:
                times[(int(m[1]), m[2], m[3], bool(m[4]))] = float(m[5])
    runs = {}
    for path in sorted(glob.glob(os.path.join(a.campaign, "n*-*.json"))):
        doc = json.load(open(path))
        s = doc["search"]
        runs.setdefault(s["robots"], []).append(doc)
    family = {int(k): v for k, v in json.load(open(a.family)).items()} if a.family else {}
    if a.ponyx and not family:  # "T_online / T_opt >= X" on relay-family's standard error
        for n in runs:
            p = subprocess.run([a.ponyx, "relay-family", "--robots", str(n)], capture_output=True, text=True,
                               check=True)
            family[n] = float(p.stderr.rsplit(">= ", 1)[1])
    print("# The worst-case campaign\n")
    print("Made by `validation/worst-case-campaign.sh` (seed 1; the deep run seed 7) and `validation/worst-case-report.py`. "
          "Each row is one run of `ponyx worst-case`; the ratio is the certified lower bound of the "
          "instance it reports (15-digit decimals, recertified at 64 bits); the chain is the optimum's "
          "carriers; times are wall-clock on one core of a shared 2-core machine.\n")
    print("| n | algorithm | start | runs × evaluations | evaluations spent | best ratio (certified lower bound) | chain | time (s) |")
    print("|---|---|---|---|---|---|---|---|")
    for n in sorted(runs):
        for doc in sorted(runs[n], key=lambda d: (d["search"]["start"], d["search"]["algorithm"])):
            s = doc["search"]
            deep = s["trials"] * s["evaluations_per_trial"] > 10000
            t = times.get((n, s["algorithm"], s["start"], deep))
            print("| %d | %s | %s | %d × %d | %d | %.10f | %s | %s |" % (
                n, s["algorithm"], s["start"], s["trials"], s["evaluations_per_trial"], doc["evaluations"], float(lower(doc)),
                " ".join(doc["optimum"].get("chain", [])), "%.0f" % t if t is not None else "—"))
    if a.data:
        os.makedirs(a.data, exist_ok=True)
        for n, docs in runs.items():
            best = max(docs, key=lower)
            with open(os.path.join(a.data, "worst-case-n%d.json" % n), "w") as f:
                json.dump(best["instance"], f, indent=2)
                f.write("\n")
    if a.figure:
        ns = sorted(runs)
        cols = 3
        rows = (len(ns) + cols - 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False)
        sup2 = (5 + 4 * 2 ** 0.5) / 7
        for ax, n in zip(axes.flat, ns):
            for doc in sorted(runs[n], key=lambda d: (d["search"]["start"], d["search"]["algorithm"])):
                s = doc["search"]
                pts = doc["convergence"]
                xs = [p[0] for p in pts] + [doc["evaluations"]]
                ys = [p[1] for p in pts] + [pts[-1][1]]
                label = s["algorithm"] + ("" if s["start"] == "random" else " (relay start)")
                if s["trials"] * s["evaluations_per_trial"] > 10000:
                    label += " (%d × %d)" % (s["trials"], s["evaluations_per_trial"])
                deep = s["trials"] * s["evaluations_per_trial"] > 10000
                ax.step(xs, ys, where="post", label=label,
                        color="tab:purple" if deep else COLOURS[s["algorithm"]],
                        linestyle="--" if s["start"] != "random" else "-")
            ax.axhline(sup2, color="grey", linewidth=0.8, linestyle=":")
            ax.text(1, sup2, " two-robot sup. 1.5224", color="grey", fontsize=7, va="bottom")
            claim = 2 - 2 / (2 ** n - 1)
            ax.axhline(claim, color="tab:red", linewidth=0.8, linestyle=":")
            ax.text(1, claim, " paper's claim %.4f" % claim, color="tab:red", fontsize=7, va="bottom")
            if n in family:
                ax.axhline(family[n], color="black", linewidth=0.8)
                ax.text(1, family[n], " relay family %.4f" % family[n], fontsize=7, va="top")
            ax.set_xscale("log")
            ax.set_ylim(1.0, 2.0)
            ax.set_title("n = %d robots" % n, fontsize=10)
            ax.set_xlabel("objective evaluations", fontsize=8)
            ax.set_ylabel("best ratio found", fontsize=8)
            ax.tick_params(labelsize=7)
            ax.grid(True, linewidth=0.3)
        for ax in list(axes.flat)[len(ns):]:
            ax.axis("off")
        handles, labels = [], []
        for ax in axes.flat:  # one legend for every algorithm shown anywhere
            for h, l in zip(*ax.get_legend_handles_labels()):
                if l not in labels:
                    handles.append(h)
                    labels.append(l)
        axes.flat[0].legend(handles, labels, fontsize=7, loc="lower right")
        fig.suptitle("Worst-case search for Algorithm 4: best certified T_online / T_opt", fontsize=11)
        fig.tight_layout()
        fig.savefig(a.figure + ".png", dpi=110)
        fig.savefig(a.figure + ".svg")


if __name__ == "__main__":
    main()
