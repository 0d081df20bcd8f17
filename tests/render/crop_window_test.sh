#!/usr/bin/env bash
# A crop is the EXR's data window and the image its display window (what
# Nuke, oiiotool and compositors read), checked with OpenEXR's exrheader and
# OpenImageIO's oiiotool rather than with Phosphor: every layer (R, G, B,
# XYZ.*, the alpha-opic channels, spectral bins) holds the crop's pixels
# only, and they equal bit for bit the same pixels of the uncropped render
# with the same seed (a pixel's samples depend only on its coordinates, the
# sample index and the seed: core/render/sampler.h). The previews show the
# crop's pixels; compare takes a crop against a whole reference.
# Usage: crop_window_test.sh PHOSPHOR DATA_DIR WORK_DIR. Exit 77 (skipped)
# without the utilities.
set -euo pipefail
phosphor=$(realpath "$1") data=$(realpath "$2") work=$3
for tool in exrheader oiiotool; do
  command -v "$tool" >/dev/null || { echo "no $tool (apt-get install openexr openimageio-tools); skipped"; exit 77; }
done
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
# 48x40 pixels, the crop [9, 13, 35, 31]: 26x18 pixels, off the 16-pixel tile grid.
python3 "$here/crop_scenes.py" "$data" . 48 40 9 13 35 31
common=(--spp 8 --seed 3 --spectral-bins 4 -q --exposure 0 --falsecolor-range 1:100000)
"$phosphor" render crop.json -o crop.exr --preview crop.png --falsecolor crop-fc.png "${common[@]}"
"$phosphor" render whole.json -o whole.exr --preview whole.png --falsecolor whole-fc.png "${common[@]}"

# OpenEXR: data window (9, 13) - (34, 30), inclusive; display window the image.
exrheader crop.exr > header.txt
grep -q 'dataWindow (type box2i): (9 13) - (34 30)' header.txt || { cat header.txt; fail "data window"; }
grep -q 'displayWindow (type box2i): (0 0) - (47 39)' header.txt || { cat header.txt; fail "display window"; }
exrheader whole.exr | grep -q 'dataWindow (type box2i): (0 0) - (47 39)' || fail "the whole render's data window"

# OpenImageIO: the same windows, and every channel of the crop equal to the
# same region of the whole render (--crop keeps the display window; --fail 0
# fails on any difference).
oiiotool --info -v crop.exr > info.txt
grep -q 'crop.exr *: *26 x *18, 15 channel' info.txt || { cat info.txt; fail "crop size or channels"; }
grep -q 'pixel data origin: x=9, y=13' info.txt || { cat info.txt; fail "data origin"; }
grep -q 'full/display size: 48 x 40' info.txt || { cat info.txt; fail "display size"; }
oiiotool whole.exr --crop 26x18+9+13 -o whole-region.exr
oiiotool --fail 0 --failpercent 0 --diff crop.exr whole-region.exr > diff.txt || { cat diff.txt; fail "crop pixels"; }
# The test can fail: another seed's crop differs.
"$phosphor" render crop.json -o seed4.exr --spp 8 --seed 4 --spectral-bins 4 -q
if oiiotool --fail 0 --diff seed4.exr whole-region.exr > /dev/null; then fail "another seed's crop passed"; fi

# Previews of the crop's pixels (a PNG has no display window): with the same
# exposure and range, the crop's preview is the same region of the whole's.
oiiotool --info crop.png | grep -q '26 x *18' || fail "preview size"
oiiotool whole.png --cut 26x18+9+13 -o whole-region.png
oiiotool --fail 0 --diff crop.png whole-region.png > /dev/null || fail "preview pixels"
oiiotool crop-fc.png --cut 26x18+0+0 -o crop-fc-image.png  # the legend starts right of the image
oiiotool whole-fc.png --cut 26x18+9+13 -o whole-fc-region.png
oiiotool --fail 0 --diff crop-fc-image.png whole-fc-region.png > /dev/null || fail "false colour pixels"

# compare: the crop against the whole render's same pixels; the other way
# round the reference lacks pixels.
"$phosphor" compare crop.exr whole.exr --json > compare.json
python3 - compare.json <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
assert m["window"] == [9, 13, 35, 31] and (m["width"], m["height"]) == (26, 18), m
worst = max(c["MSE"] for c in m["channels"].values())
assert worst == 0.0, f"crop and whole differ: MSE {worst}"
PY
if "$phosphor" compare whole.exr crop.exr 2> compare.log; then fail "a whole image compared with a crop"; fi
grep -q "holds the whole 48x40 image but the reference crop.exr only the crop \[9, 13, 35, 31\]" compare.log ||
  { cat compare.log; fail "compare's message"; }
echo "crop_window_test: the crop is the data window, its pixels those of the whole render"
