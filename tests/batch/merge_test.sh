#!/usr/bin/env bash
# A render and a sensor measurement split by sample range into parts and
# merged equal the unsplit ones with the same seed, to floating-point
# tolerance; overlapping parts are refused.
#   merge_test.sh PHOSPHOR SCENE_WITH_SENSORS WORK_DIR
set -euo pipefail
phosphor=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
common=(--resolution 40 30 -q --seed 11)
"$phosphor" render "$scene" -o whole.exr --spp 8 "${common[@]}"
"$phosphor" render "$scene" -o part1.exr --spp 3 "${common[@]}"
"$phosphor" render "$scene" -o part2.exr --spp 5 --first-sample 3 "${common[@]}"
"$phosphor" merge part2.exr part1.exr -o merged.exr -q
"$phosphor" compare merged.exr whole.exr --json > images.json
python3 - images.json <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
worst = max(c["MSE"] for c in m["channels"].values())
assert worst < 1e-9, f"merged image differs from the unsplit one: MSE {worst}"
print(f"images: worst channel MSE {worst:.3g}")
PY
if "$phosphor" merge part1.exr part1.exr -o bad.exr -q 2> overlap.log; then echo "overlap accepted"; exit 1; fi
grep -q "overlap" overlap.log

# Sensors: parts of whole rounds of the 16 batches (a sample's batch is its
# index mod 16), merged to the unsplit batch means and standard errors.
"$phosphor" measure "$scene" -o whole.json --spp 48 --seed 11 -q
"$phosphor" measure "$scene" -o s1.json --spp 16 --seed 11 -q
"$phosphor" measure "$scene" -o s2.json --spp 32 --first-sample 16 --seed 11 -q
"$phosphor" merge s1.json s2.json -o merged.json -q
python3 - whole.json merged.json <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["spp"] == b["spp"] == 48, (a["spp"], b["spp"])
assert a["batches"] == b["batches"] == 16, (a["batches"], b["batches"])
worst = 0.0
for ra, rb in zip(a["readings"], b["readings"]):
    for k, va in ra["values"].items():
        vb = rb["values"][k]
        pairs = [(va[f], vb[f]) for f in ("mean", "standardError")]
        pairs += list(zip(va.get("batchMeans", []), vb.get("batchMeans", [])))
        for x, y in pairs:
            worst = max(worst, abs(x - y) / max(abs(x), 1e-300))
assert worst < 1e-9, f"merged sensors differ: relative {worst}"
print(f"sensors: worst relative difference {worst:.3g}")
PY
"$phosphor" measure "$scene" -o b8.json --spp 16 --first-sample 48 --batches 8 --seed 11 -q
if "$phosphor" merge s1.json b8.json -o bad.json -q 2> batches.log; then echo "other batches accepted"; exit 1; fi
grep -q "8 batches, but s1.json has 16" batches.log
echo "merge_test: split and merged equals unsplit"
