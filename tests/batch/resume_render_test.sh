#!/usr/bin/env bash
# --resume: a render interrupted by SIGINT mid-way (pixels with n or n + 1
# samples, kept per pixel in the EXR), and a finished shorter render, both
# continued to the budget, equal the uninterrupted render with the same
# seed to float rounding; a resume with other settings is refused.
#   resume_render_test.sh PHOSPHOR SCENE WORK_DIR
set -euo pipefail
phosphor=$1 scene=$2 work=$3
source "$(cd "$(dirname "$0")" && pwd)/render_checks.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work"
common=(--resolution 96 96 -q --seed 4)
"$phosphor" render "$scene" -o whole.exr --spp 300 "${common[@]}"
"$phosphor" render "$scene" -o short.exr --spp 70 "${common[@]}"
"$phosphor" render "$scene" -o short.exr --spp 300 --resume "${common[@]}"
same short.exr whole.exr

interrupt 0.6 cut.exr "$scene" --spp 300 "${common[@]}"
if [[ $rc -eq 130 ]]; then
  oiiotool --info -v cut.exr 2>/dev/null | grep -q 'phosphor:interrupted: "yes"' || { echo "not marked interrupted"; exit 1; }
else
  echo "note: the render finished before the interrupt (rc $rc)"
fi
"$phosphor" render "$scene" -o cut.exr --spp 300 --resume "${common[@]}"
same cut.exr whole.exr

# Path reuse resumes whole blocks (a block lies in one work item).
reuse=(--resolution 64 64 -q --seed 4 --integrator reuse)
"$phosphor" render "$scene" -o reuse-whole.exr --spp 200 "${reuse[@]}"
interrupt 0.3 reuse-cut.exr "$scene" --spp 200 "${reuse[@]}"
"$phosphor" render "$scene" -o reuse-cut.exr --spp 200 --resume "${reuse[@]}"
same reuse-cut.exr reuse-whole.exr

if "$phosphor" render "$scene" -o cut.exr --spp 400 --resume --resolution 96 96 -q --seed 5 2> other.log; then
  echo "a resume with another seed was accepted"; exit 1
fi
grep -q "cannot resume: phosphor:seed is '4' there and '5' here" other.log
echo "resume_render_test: interrupted and short renders resumed equal the uninterrupted one"
