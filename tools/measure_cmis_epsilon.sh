#!/usr/bin/env bash
# Measures the cmis defensive fraction ε: relative MSE of the Y channel at
# equal sample count against a converged reference, for several ε, averaged
# over independent seeds. Not a test (it takes minutes); its output is the
# table in the README.
#
#   tools/measure_cmis_epsilon.sh SCENE.json WIDTH HEIGHT [SPP] [REFERENCE_SPP]
set -euo pipefail
scene=$1 width=$2 height=$3 spp=${4:-32} refspp=${5:-4096}
phosphor=${PHOSPHOR:-$(dirname "$0")/../build/bin/phosphor}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$phosphor" render "$scene" --resolution "$width" "$height" --spp "$refspp" --wavelengths cmis \
  --seed 999 -o "$work/reference.exr" -q 2>/dev/null
printf '%-8s %s\n' epsilon "relMSE(Y) mean over 4 seeds, $spp spp ($(basename "$scene"), ${width}x$height)"
for eps in 0 0.01 0.05 0.1 0.25 0.5 1; do
  sum=0
  for seed in 1 2 3 4; do
    "$phosphor" render "$scene" --resolution "$width" "$height" --spp "$spp" --wavelengths cmis \
      --cmis-epsilon "$eps" --seed "$seed" -o "$work/e.exr" -q 2>/dev/null
    v=$("$phosphor" compare "$work/e.exr" "$work/reference.exr" --json | sed -n 's/.*"luminance".*"relMSE": \([^,]*\),.*/\1/p')
    sum=$(awk -v a="$sum" -v b="$v" 'BEGIN { print a + b }')
  done
  printf '%-8s %s\n' "$eps" "$(awk -v s="$sum" 'BEGIN { printf "%.5g", s / 4 }')"
done
