#!/usr/bin/env bash
# Crops through --resume and merge (a crop is the EXR's data window): a
# cropped render continued from a shorter one, or from one cut by SIGINT
# (per-pixel counts in the crop's window), equals the uninterrupted cropped
# render with the same seed to float rounding; parts of a cropped render
# merge to the unsplit one; the results keep the crop's windows (read by
# oiiotool), and so does a batch's merge and its preview; a resume with
# another crop is refused naming the file.
#   crop_resume_merge_test.sh PHOSPHOR DATA_DIR WORK_DIR
set -euo pipefail
phosphor=$(realpath "$1") data=$(realpath "$2") work=$3
here=$(cd "$(dirname "$0")" && pwd)
source "$here/render_checks.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
# 160x120 pixels, the crop [37, 21, 141, 99]: 104x78, off the tile grid.
python3 "$here/../render/crop_scenes.py" "$data" . 160 120 37 21 141 99
common=(-q --seed 4)
full=$(spp 120) part=$(spp 30) first=$(spp 50)
rest=$((full - first))
windows() {  # the crop's windows, as OpenImageIO reads them
  oiiotool --info -v "$1" > "$1.info"
  grep -q "$1 *: *104 x *78," "$1.info" && grep -q 'pixel data origin: x=37, y=21' "$1.info" &&
    grep -q 'full/display size: 160 x 120' "$1.info" || { cat "$1.info"; fail "$1: not the crop's windows"; }
}
"$phosphor" render crop.json -o whole.exr --spp "$full" "${common[@]}"
windows whole.exr

# A shorter render continued.
"$phosphor" render crop.json -o short.exr --spp "$part" "${common[@]}"
"$phosphor" render crop.json -o short.exr --spp "$full" --resume "${common[@]}"
windows short.exr
same short.exr whole.exr

interrupt 0.4 cut.exr crop.json --spp "$full" "${common[@]}"
[[ $rc -eq 130 ]] || echo "note: the render finished before the interrupt (rc $rc)"
windows cut.exr
"$phosphor" render crop.json -o cut.exr --spp "$full" --resume "${common[@]}"
same cut.exr whole.exr

# Parts of the cropped render merged.
"$phosphor" render crop.json -o part1.exr --spp "$first" "${common[@]}"
"$phosphor" render crop.json -o part2.exr --spp "$rest" --first-sample "$first" "${common[@]}"
"$phosphor" merge part2.exr part1.exr -o merged.exr -q
windows merged.exr
same merged.exr whole.exr

# Another crop (here none) refused, naming the file.
if "$phosphor" render whole.json -o short.exr --spp 200 --resume "${common[@]}" 2> other.log; then
  fail "a resume without the crop was accepted"
fi
grep -q "short.exr: cannot resume: it holds the crop \[37, 21, 141, 99\] of a 160x120 image and this render the whole 160x120 image" other.log ||
  { cat other.log; fail "the message"; }
# A batch of parts: merged, then previewed from the merged EXR
# (tools/preview_from_exr.cpp), which shows the crop's pixels.
cat > split.json <<JSON
{"scene": "$PWD/crop.json", "render": {"spp": 4}, "parts": 2,
 "vary": [{"name": "seed", "key": "render.seed", "values": [4]}]}
JSON
"$phosphor" batch split.json --output batch -q 2> batch.log || { cat batch.log; fail "batch"; }
cp batch/000_seed-4/image.exr batch.exr
windows batch.exr
oiiotool --info batch/000_seed-4/preview.png | grep -q '104 x *78' || fail "the batch's preview is not the crop's size"
echo "crop_resume_merge_test: cropped renders resume and merge to the uninterrupted one"
