#!/usr/bin/env bash
# Equal-sample and equal-time relative MSE of the wavelength samplers against
# a converged reference, and the cost per sample of each, on the shipped
# scenes. Not a test; its output is the table in the README.
#
#   tools/compare_samplers.sh [WIDTH HEIGHT SPP SECONDS REFERENCE_SPP]
set -euo pipefail
w=${1:-64} h=${2:-48} spp=${3:-16} seconds=${4:-1} refspp=${5:-1024}
here=$(cd "$(dirname "$0")/.." && pwd)
phosphor=${PHOSPHOR:-$here/build/bin/phosphor}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
relmse() { "$phosphor" compare "$1" "$2" --json | sed -n 's/.*"luminance".*"relMSE": \([^,]*\),.*/\1/p'; }
seconds_of() { oiiotool --info -v "$1" | sed -n 's/.*phosphor:seconds: "\(.*\)"/\1/p'; }
spp_of() { oiiotool --info -v "$1" | sed -n 's/.*phosphor:spp: "\(.*\)"/\1/p'; }

echo "| scene | relMSE at $spp spp: hero | visible | cmis | cmis/hero | relMSE at ${seconds} s: hero | visible | cmis | cmis/hero | µs per sample: hero | visible | cmis |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for scene in cornell-fl11 cornell-d65 cornell-led line-lamps laser-plane prism-fl11 lamp-beyond-sensor \
             hard-narrow-line hard-dim-sensor hard-closed-box hard-bright-line-dim-lamp; do
  file=$here/data/scenes/$scene.json
  "$phosphor" render "$file" --resolution "$w" "$h" --spp "$refspp" --wavelengths cmis --seed 999 \
    -o "$work/ref.exr" -q 2>/dev/null
  declare -A spp_err time_err cost
  for s in hero visible cmis; do
    sum=0 t=0
    for seed in 1 2 3 4; do
      "$phosphor" render "$file" --resolution "$w" "$h" --spp "$spp" --wavelengths "$s" --seed "$seed" \
        -o "$work/$s.exr" -q 2>/dev/null
      sum=$(awk -v a="$sum" -v b="$(relmse "$work/$s.exr" "$work/ref.exr")" 'BEGIN { print a + b }')
      t=$(awk -v a="$t" -v b="$(seconds_of "$work/$s.exr")" 'BEGIN { print a + b }')
    done
    spp_err[$s]=$(awk -v s="$sum" 'BEGIN { printf "%.4g", s / 4 }')
    cost[$s]=$(awk -v t="$t" -v n="$((4 * spp * w * h))" 'BEGIN { printf "%.3g", 1e6 * t / n * 2 }')
    "$phosphor" render "$file" --resolution "$w" "$h" --time "$seconds" --wavelengths "$s" --seed 5 \
      -o "$work/$s-time.exr" -q 2>/dev/null
    time_err[$s]=$(awk -v v="$(relmse "$work/$s-time.exr" "$work/ref.exr")" 'BEGIN { printf "%.4g", v }')
  done
  r1=$(awk -v a="${spp_err[cmis]}" -v b="${spp_err[hero]}" 'BEGIN { printf "%.3g", a / b }')
  r2=$(awk -v a="${time_err[cmis]}" -v b="${time_err[hero]}" 'BEGIN { printf "%.3g", a / b }')
  echo "| $scene | ${spp_err[hero]} | ${spp_err[visible]} | ${spp_err[cmis]} | $r1 | ${time_err[hero]} | ${time_err[visible]} | ${time_err[cmis]} | $r2 | ${cost[hero]} | ${cost[visible]} | ${cost[cmis]} |"
done
