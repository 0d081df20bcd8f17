#!/usr/bin/env bash
# Phosphor's EXR read by OpenEXR's own utilities (Debian `openexr`), the
# way pipelines read it: exr2aces goes through RgbaInputFile, which took a
# lone Y channel beside R, G, B for a luminance image (round 1: the red
# wall read grey, and exr2aces wrote a file with Y alone). The colour must
# survive: the converted file has R, G, B, and the red wall stays red.
# The header, as exrheader prints it: numbers are typed attributes (an int
# spp, a float time), the camera matrices are there as m44f, the OCIO
# config path is absolute even when given relative. The PNG preview (its
# chunks parsed here, not by OpenImageIO) is tagged sRGB and records the
# display, view and exposure; a preview for a Rec.1886 display is not
# tagged sRGB.
# Usage: openexr_tools_test.sh PHOSPHOR DATA_DIR WORK_DIR. Exit 77 (skipped)
# without the utilities.
set -euo pipefail
phosphor=$1 data=$2 work=$3
for tool in exr2aces exrheader; do
  command -v "$tool" >/dev/null || { echo "no $tool (apt-get install openexr); skipped"; exit 77; }
done
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cp "$data/ocio/config.ocio" relative.ocio
"$phosphor" render "$data/scenes/cornell-fl11.json" -o render.exr --spp 4 --resolution 48 48 -q \
  --ocio-config relative.ocio --preview render.png --exposure 1.5
exrheader render.exr > header.txt
for line in 'phosphor:spp \(type int\): 4$' 'phosphor:maxDepth \(type int\): ' 'phosphor:seed \(type int\): 0$' \
            'phosphor:seconds \(type float\): ' 'phosphor:cmisEpsilon \(type float\): 0.05$' \
            'phosphor:previewStops \(type float\): 1.5$' '^worldToCamera \(type m44f\):' '^worldToNDC \(type m44f\):' \
            "phosphor:ocioConfig \\(type string\\): \"$PWD/relative.ocio\"$"; do
  grep -qE "$line" header.txt || { echo "FAIL: no '$line' in the header"; cat header.txt; exit 1; }
done
png_chunks() {
  python3 - "$1" <<'PY'
import struct, sys
data = open(sys.argv[1], "rb").read()
i = 8
while i < len(data):
    n, = struct.unpack(">I", data[i:i + 4])
    kind = data[i + 4:i + 8].decode()
    body = data[i + 8:i + 8 + n]
    print(kind, body.replace(b"\0", b"=").decode("latin-1") if kind == "tEXt" else "")
    i += 12 + n
PY
}
png_chunks render.png > png.txt
for line in '^sRGB' '^tEXt phosphor_display=sRGB$' '^tEXt phosphor_view=ACES 1.0 - SDR Video$' \
            '^tEXt phosphor_exposure_stops=1.5000$' '^tEXt phosphor_exposure=chosen$'; do
  grep -qE "$line" png.txt || { echo "FAIL: no '$line' among the PNG's chunks"; cat png.txt; exit 1; }
done
"$phosphor" render "$data/scenes/cornell-fl11.json" -o rec1886.png --spp 1 --resolution 16 16 -q \
  --ocio-config "$data/ocio/aces/studio-config-v1.0.0_aces-v1.3_ocio-v2.1.ocio" --display "Rec.1886 Rec.709 - Display"
png_chunks rec1886.png > rec1886.txt
if grep -qE '^sRGB' rec1886.txt; then echo "FAIL: a Rec.1886 preview tagged sRGB"; exit 1; fi
grep -qE '^tEXt phosphor_display=Rec.1886 Rec.709 - Display$' rec1886.txt || { cat rec1886.txt; exit 1; }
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
echo "exr2aces and exrheader read the render's colour; typed header, camera matrices, PNG tags"
