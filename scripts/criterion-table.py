#!/usr/bin/env python3
"""Criterion's medians as Markdown tables (scripts/bench.sh calls it).

Reads target/criterion/<group>/<case>/<N>/new/estimates.json (criterion's
own output; only the standard library is used) and prints, per benchmark
group, one row per case: the median and its 95 % interval at each N, and
for the layout groups the ratio of mode believable to mode seed.
"""
import json
import pathlib
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "target/criterion")


def show(ns):
    s = ns / 1e9
    if s < 1e-3:
        return f"{s * 1e6:.1f} µs"
    if s < 1.0:
        return f"{s * 1e3:.2f} ms"
    return f"{s:.2f} s"


est = {}
for f in sorted(root.glob("*/*/*/new/estimates.json")):
    group, case, n = f.parts[-5], f.parts[-4], f.parts[-3]
    if not n.isdigit():
        continue
    m = json.loads(f.read_text())["median"]
    ci = m["confidence_interval"]
    est[(group, case, int(n))] = (m["point_estimate"], ci["lower_bound"], ci["upper_bound"])

groups = sorted({g for g, _, _ in est})
for group in groups:
    cases = sorted({c for g, c, _ in est if g == group})
    counts = sorted({n for g, _, n in est if g == group})
    print(f"\n`{group.replace('_', '/')}` (criterion median [95 % interval])\n")
    print("| case | " + " | ".join(f"N = {n}" for n in counts) + " |")
    print("|---|" + "---:|" * len(counts))
    for case in cases:
        cells = []
        for n in counts:
            e = est.get((group, case, n))
            cells.append(f"{show(e[0])} [{show(e[1])}–{show(e[2])}]" if e else "—")
        print(f"| {case.replace('_', '/')} | " + " | ".join(cells) + " |")

seed, bel = "layout_seed", "layout_believable"
if any(g == bel for g, _, _ in est):
    counts = sorted({n for g, _, n in est if g == bel})
    print("\nmode believable / mode seed (criterion medians)\n")
    print("| family | " + " | ".join(f"N = {n}" for n in counts) + " |")
    print("|---|" + "---:|" * len(counts))
    for case in sorted({c for g, c, _ in est if g == bel}):
        cells = []
        for n in counts:
            b, s = est.get((bel, case, n)), est.get((seed, case, n))
            cells.append(f"{b[0] / s[0]:.1f} ×" if b and s else "—")
        print(f"| {case} | " + " | ".join(cells) + " |")
