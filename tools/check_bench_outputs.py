#!/usr/bin/python3
"""Checks what tools/bench.py wrote to DIR: bench.csv with a row per scene,
technique and budget whose numbers are all finite, a plot per scene, and the
equal-time table. Used by the `bench` ctest; exits 1 naming what is wrong.

    tools/check_bench_outputs.py DIR SCENE ...
"""

import csv
import math
import sys
from pathlib import Path


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out, scenes = Path(sys.argv[1]), sys.argv[2:]
    problems = []
    rows = list(csv.DictReader(open(out / "bench.csv")))
    for scene in scenes:
        mine = [r for r in rows if r["scene"] == scene]
        techniques = {r["technique"] for r in mine}
        if techniques != {"hero", "visible", "cmis", "reuse"}:
            problems.append(f"{scene}: techniques {sorted(techniques)}")
        if {r["budget"] for r in mine} != {"time", "spp"}:
            problems.append(f"{scene}: missing a ladder")
        for r in mine:
            for key in ("spp", "seconds", "relMSE", "MSE", "SMAPE", "MAPE", "CIEDE2000"):
                try:
                    ok = math.isfinite(float(r[key])) and float(r[key]) >= 0
                except ValueError:
                    ok = False
                if not ok:
                    problems.append(f"{scene} {r['technique']} {r['budget']} {r['budget_value']}: {key} = {r[key]}")
            if r["nonFinite"] != "0":
                problems.append(f"{scene} {r['technique']}: {r['nonFinite']} non-finite pixels")
        plot = out / f"{scene}.png"
        if not plot.exists() or plot.stat().st_size < 1000:
            problems.append(f"{plot}: no plot")
    table = (out / "equal_time.md").read_text()
    for scene in scenes:
        if f"| {scene} |" not in table:
            problems.append(f"equal_time.md has no row for {scene}")
    if problems:
        sys.exit("check_bench_outputs: " + "\n  ".join(problems))
    print(f"check_bench_outputs: {len(rows)} runs, all finite; plots and table present")


if __name__ == "__main__":
    main()
