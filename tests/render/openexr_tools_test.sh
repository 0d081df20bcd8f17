#!/usr/bin/env bash
# Phosphor's EXR read by OpenEXR's own utilities (Debian `openexr`), the
# way pipelines read it: exr2aces goes through RgbaInputFile, which took a
# lone Y channel beside R, G, B for a luminance image (round 1: the red
# wall read grey, and exr2aces wrote a file with Y alone). The colour must
# survive: the converted file has R, G, B, and the red wall stays red.
# Usage: openexr_tools_test.sh PHOSPHOR DATA_DIR WORK_DIR. Exit 77 (skipped)
# without the utilities.
set -euo pipefail
phosphor=$1 data=$2 work=$3
for tool in exr2aces exrheader; do
  command -v "$tool" >/dev/null || { echo "no $tool (apt-get install openexr); skipped"; exit 77; }
done
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$phosphor" render "$data/scenes/cornell-fl11.json" -o render.exr --spp 4 --resolution 48 48 -q
exrheader render.exr > header.txt
if grep -qE '^ +Y,' header.txt; then echo "FAIL: a lone Y channel beside R, G, B"; cat header.txt; exit 1; fi
exr2aces render.exr aces.exr
exrheader aces.exr > aces.txt
for c in R G B; do
  grep -qE "^ +$c, " aces.txt || { echo "FAIL: exr2aces wrote no $c channel"; cat aces.txt; exit 1; }
done
if grep -qE '^ +Y, ' aces.txt; then echo "FAIL: exr2aces read the file as luminance"; cat aces.txt; exit 1; fi
# The red wall (left, x = 10 % of the width, mid height) after the
# conversion: red well above green and blue, read back by OpenImageIO.
oiiotool aces.exr --cut 1x1+4+24 --printstats > stats.txt
read -r r g b < <(sed -n 's/.*Stats Avg: *\([-0-9.e]*\) \([-0-9.e]*\) \([-0-9.e]*\).*/\1 \2 \3/p' stats.txt)
python3 - "$r" "$g" "$b" <<'PY'
import sys
r, g, b = map(float, sys.argv[1:])
ok = r > 2 * g and r > 2 * b and r > 0
print(f"red wall after exr2aces: R {r:.4g}, G {g:.4g}, B {b:.4g}: {'red' if ok else 'NOT red'}")
sys.exit(0 if ok else 1)
PY
echo "exr2aces and exrheader read the render's colour"
