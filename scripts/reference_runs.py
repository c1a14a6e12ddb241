#!/usr/bin/env python3
"""Runs the reference studies with one radreg binary, or compares two sets of their documents.

usage: scripts/reference_runs.py run RADREG OUTDIR
       scripts/reference_runs.py compare BEFORE_DIR AFTER_DIR

`run` writes one `radreg run --json` document per study into OUTDIR: every network scenario,
the flight-level and the paper's 5 km scenario with the pseudo-measurement and the dynamic
estimator (truth association), and network-4 with estimated association and the exact and
naive fusions. A study the binary refuses (an option the scenario does not allow) is listed
with its message and left out. `compare` prints, per document, "identical" or how many numbers
differ and the largest relative difference; it exits 1 if any differ beyond --tolerance
(default 0: the same bits).

A change that should not move any number (a faster kernel) is checked by running both binaries
and comparing (docs/performance.md).
"""
import argparse
import json
import math
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def studies():
    scenarios = sorted((ROOT / "scenarios").glob("network-*.yaml"))
    scenarios += [ROOT / "scenarios" / n for n in ("ssr-3-flight-levels.yaml", "paper-4.2-L5km.yaml",
                                                   "clock-stationary.yaml")]
    for sc in scenarios:
        yield f"{sc.stem}.pseudo", [str(sc), "--runs", "8", "--association", "truth"]
        yield f"{sc.stem}.dynamic", [str(sc), "--runs", "4", "--association", "truth",
                                     "--estimator", "dynamic"]
    net4 = str(ROOT / "scenarios" / "network-4.yaml")
    yield "network-4.estimated", [net4, "--runs", "8"]
    yield "network-4.exact", [net4, "--runs", "8", "--association", "truth", "--fusion", "exact"]
    yield "network-4.naive", [net4, "--runs", "8", "--association", "truth", "--fusion", "naive"]


def run(radreg, out):
    out.mkdir(parents=True, exist_ok=True)
    for name, args in studies():
        p = subprocess.run([radreg, "run", *args, "--threads", "2", "--json"], capture_output=True,
                           text=True, check=False)
        if p.returncode != 0:
            print(f"{name}: refused: {p.stderr.strip().splitlines()[-1] if p.stderr else p.returncode}")
            continue
        tmp = out / f".{name}.json.tmp"
        tmp.write_text(p.stdout)
        tmp.replace(out / f"{name}.json")
        print(f"{name}: written")


def differences(a, b, path, out):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                out.append((f"{path}/{k}", math.inf))
            else:
                differences(a[k], b[k], f"{path}/{k}", out)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out.append((path, math.inf))
        for i, (x, y) in enumerate(zip(a, b)):
            differences(x, y, f"{path}[{i}]", out)
    elif a != b:
        if isinstance(a, (int, float)) and isinstance(b, (int, float)) and math.isfinite(a) and \
                math.isfinite(b):
            out.append((path, abs(a - b) / max(abs(a), abs(b))))
        else:
            out.append((path, math.inf))


def compare(before, after, tolerance):
    worst_all = 0.0
    for f in sorted(before.glob("*.json")):
        g = after / f.name
        if not g.exists():
            print(f"{f.stem:40s} missing in {after}")
            worst_all = math.inf
            continue
        diffs = []
        differences(json.loads(f.read_text()), json.loads(g.read_text()), "", diffs)
        if not diffs:
            print(f"{f.stem:40s} identical")
            continue
        path, worst = max(diffs, key=lambda d: d[1])
        worst_all = max(worst_all, worst)
        print(f"{f.stem:40s} {len(diffs)} differ, largest relative {worst:.3g} at {path}")
    return 0 if worst_all <= tolerance else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("radreg")
    r.add_argument("out", type=pathlib.Path)
    c = sub.add_parser("compare")
    c.add_argument("before", type=pathlib.Path)
    c.add_argument("after", type=pathlib.Path)
    c.add_argument("--tolerance", type=float, default=0.0)
    a = ap.parse_args()
    if a.cmd == "run":
        run(a.radreg, a.out)
        return 0
    return compare(a.before, a.after, a.tolerance)


if __name__ == "__main__":
    sys.exit(main())
