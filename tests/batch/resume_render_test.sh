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
full=$(spp 300) part=$(spp 70) reused=$(spp 200)
"$phosphor" render "$scene" -o whole.exr --spp "$full" "${common[@]}"
"$phosphor" render "$scene" -o short.exr --spp "$part" "${common[@]}"
"$phosphor" render "$scene" -o short.exr --spp "$full" --resume "${common[@]}"
same short.exr whole.exr

interrupt 0.6 cut.exr "$scene" --spp "$full" "${common[@]}"
if [[ $rc -eq 130 ]]; then
  oiiotool --info -v cut.exr 2>/dev/null | grep -q 'phosphor:interrupted: "yes"' || { echo "not marked interrupted"; exit 1; }
else
  echo "note: the render finished before the interrupt (rc $rc)"
fi
"$phosphor" render "$scene" -o cut.exr --spp "$full" --resume "${common[@]}"
same cut.exr whole.exr

# Path reuse resumes whole blocks (a block lies in one work item).
reuse=(--resolution 64 64 -q --seed 4 --integrator reuse)
"$phosphor" render "$scene" -o reuse-whole.exr --spp "$reused" "${reuse[@]}"
interrupt 0.3 reuse-cut.exr "$scene" --spp "$reused" "${reuse[@]}"
"$phosphor" render "$scene" -o reuse-cut.exr --spp "$reused" --resume "${reuse[@]}"
same reuse-cut.exr reuse-whole.exr

if "$phosphor" render "$scene" -o cut.exr --spp 400 --resume --resolution 96 96 -q --seed 5 2> other.log; then
  echo "a resume with another seed was accepted"; exit 1
fi
grep -q "cannot resume: phosphor:seed is '4' there and '5' here" other.log
echo "resume_render_test: interrupted and short renders resumed equal the uninterrupted one"
