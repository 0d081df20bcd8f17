#!/usr/bin/env bash
# Renders the crop cases' parts (tests/bad_inputs/cases.txt, "Crops"):
# 16x16 images of one floor, with the crop [4, 4, 12, 12], another crop
# and none, each one sample.   make.sh PHOSPHOR
set -euo pipefail
cd "$(dirname "$0")"
"$1" render cropped.json -o cropped.exr --spp 1 -q
"$1" render other-crop.json -o other-crop.exr --spp 1 --first-sample 1 -q
"$1" render whole.json -o whole.exr --spp 1 --first-sample 2 -q
