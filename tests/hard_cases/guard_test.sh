#!/usr/bin/env bash
# Numerical guards on one scene: with every integrator (path, reuse) and
# every wavelength sampler (hero, visible, cmis), a small render has no
# non-finite sample (the renderer counts and discards them, and says so on
# stderr) and no non-finite pixel in any channel of the EXR.
#   guard_test.sh PHOSPHOR SCENE.json WORK_DIR
set -euo pipefail
phosphor=$1 scene=$2 work=$3
mkdir -p "$work"
for integrator in path reuse; do
  for w in hero visible cmis; do
    out="$work/$(basename "$scene" .json)-$integrator-$w.exr"
    log=$("$phosphor" render "$scene" -o "$out" --resolution 24 18 --spp 3 -q --seed 5 \
            --integrator "$integrator" --wavelengths "$w" 2>&1)
    if grep -q "non-finite" <<< "$log"; then echo "$integrator/$w: $log"; exit 1; fi
    "$phosphor" compare "$out" "$out" --json | python3 -c '
import json, sys
m = json.load(sys.stdin)
bad = {c: v["nonFinite"] for c, v in m["channels"].items() if v["nonFinite"]}
sys.exit(f"non-finite pixels: {bad}" if bad else 0)' || { echo "$integrator/$w"; exit 1; }
  done
done
echo "guard_test: $(basename "$scene"): 6 renders, all finite"
