#!/usr/bin/env bash
# Phosphor's files in an ACES pipeline, checked with the pipeline's tools
# (OpenImageIO's oiiotool, OpenEXR's exrheader) rather than with Phosphor:
#  1. With the OpenColorIO project's CG and studio configs (data/ocio/aces)
#     and no colour flags, a render finds its spaces by role and its preview
#     by the config's default display and view. oiiotool, given the same
#     config and the file's XYZ layers, makes the same ACEScg R, G, B and the
#     same 8-bit preview.
#  2. --colorspace ACES2065-1 writes a SMPTE ST 2065-4 container: R, G, B
#     only, half floats, no compression, the AP0 primaries and the ACES
#     white, acesImageContainerFlag = 1, no long attribute names; oiiotool's
#     ACES2065-1 -> ACEScg of it equals the ACEScg render to half precision.
#  3. Non-linear and data spaces are refused before rendering.
# Usage: aces_interop_test.sh PHOSPHOR DATA_DIR WORK_DIR. Exit 77 (skipped)
# without the tools.
set -euo pipefail
phosphor=$1 data=$2 work=$3
for tool in oiiotool exrheader; do
  command -v "$tool" >/dev/null || { echo "no $tool (apt-get install openimageio-tools openexr); skipped"; exit 77; }
done
rm -rf "$work" && mkdir -p "$work" && cd "$work"
scene=$data/scenes/cornell-fl11.json
render() { "$phosphor" render "$scene" --spp 4 --resolution 48 48 -q "$@"; }
fail() { echo "FAIL: $*"; exit 1; }

for which in cg studio; do
  config=$data/ocio/aces/$which-config-v1.0.0_aces-v1.3_ocio-v2.1.ocio
  render --ocio-config "$config" -o "$which.exr" --preview "$which.png" --exposure 0
  grep -q 'phosphor:colorspace (type string): "ACEScg"' <(exrheader "$which.exr") || fail "$which: R, G, B not in ACEScg"
  oiiotool --colorconfig "$config" "$which.exr" --ch XYZ.X,XYZ.Y,XYZ.Z --chnames R,G,B --iscolorspace CIE-XYZ-D65 \
    --colorconvert CIE-XYZ-D65 ACEScg "$which.exr" --ch R,G,B --fail 1e-4 --diff > "$which-rgb.txt" ||
    { cat "$which-rgb.txt"; fail "$which: oiiotool's ACEScg differs from the EXR's R, G, B"; }
  oiiotool --colorconfig "$config" "$which.exr" --ch XYZ.X,XYZ.Y,XYZ.Z --chnames R,G,B --iscolorspace CIE-XYZ-D65 \
    --ociodisplay "sRGB - Display" "ACES 1.0 - SDR Video" -d uint8 -o "$which-oiio.png"
  oiiotool "$which.png" "$which-oiio.png" --fail 0.0040 --diff > "$which-png.txt" ||
    { cat "$which-png.txt"; fail "$which: the preview differs from oiiotool's display transform"; }
  echo "$which config: R, G, B and the preview match oiiotool's"
done

render -o cg.exr
render -o aces.exr --colorspace ACES2065-1
exrheader aces.exr > aces.txt
expect() { grep -qE "$1" aces.txt || { cat aces.txt; fail "ACES container: no '$1'"; }; }
expect '^file format version: 2, flags 0x0$'
expect '^acesImageContainerFlag \(type int\): 1$'
expect '^compression \(type compression\): none$'
expect '^ +red +\(0\.7347 0\.2653\)$'
expect '^ +green \(0 1\)$'
expect '^ +blue +\(0\.0001 -0\.077\)$'
expect '^ +white \(0\.32168 0\.33767\)$'
channels=$(sed -n '/^channels/,/^[a-z]/p' aces.txt | grep -E '^ +[^ ]+,' | tr -d ' ' | tr '\n' ';')
[[ $channels == "B,16-bitfloating-point,sampling11;G,16-bitfloating-point,sampling11;R,16-bitfloating-point,sampling11;" ]] ||
  fail "ACES container channels are $channels"
# ACES2065-1 -> ACEScg by oiiotool equals the ACEScg render (same seed) to
# half precision: every difference under 1e-3 of the brightest value.
config=$data/ocio/aces/studio-config-v1.0.0_aces-v1.3_ocio-v2.1.ocio
peak=$(oiiotool cg.exr --ch R,G,B --printstats | sed -n 's/.*Stats Max: *\([-0-9.e]*\) \([-0-9.e]*\) \([-0-9.e]*\).*/\1 \2 \3/p' |
  tr ' ' '\n' | sort -g | tail -1)
oiiotool --colorconfig "$config" aces.exr --colorconvert ACES2065-1 ACEScg cg.exr --ch R,G,B \
  --fail "$(python3 -c "print(1e-3 * $peak)")" --diff > aces-diff.txt || { cat aces-diff.txt; fail "ACES2065-1 -> ACEScg differs"; }
echo "ACES container: ST 2065-4 header, and oiiotool converts it to the ACEScg render"

for space in "sRGB - Texture" Raw; do
  if render -o refused.exr --colorspace "$space" 2> refused.txt; then fail "--colorspace '$space' was accepted"; fi
  grep -q "colour space '$space' is" refused.txt || { cat refused.txt; fail "no reason given for '$space'"; }
  [[ ! -e refused.exr ]] || fail "--colorspace '$space' left a file"
done
echo "non-linear and data spaces refused"
