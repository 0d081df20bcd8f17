#!/usr/bin/env bash
# `phosphor info FORM --write-csv` writes the very table the renderer uses
# for a spectrum form: a scene whose RGB reflectance and RGB emission are
# replaced by the written CSVs renders bit-identically (MSE 0 on every
# channel). The Mitsuba translation relies on it for RGB colours.
#   info_write_csv_test.sh PHOSPHOR
set -euo pipefail
phosphor=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$phosphor" info '{"rgb": [0.35, 0.3, 0.25]}' --write-csv floor.csv > /dev/null
"$phosphor" info '{"rgb": [1.0, 0.6, 0.2]}' --role emission --write-csv lamp.csv > /dev/null
scene() {  # scene FLOOR LAMP
  cat <<JSON
{
  "camera": {"position": [0, 1, 2.5], "look_at": [0, 0.8, 0], "fov": 45, "resolution": [24, 16]},
  "render": {"spp": 4, "max_depth": 3},
  "materials": {"floor": {"type": "diffuse", "reflectance": $1, "two_sided": true}},
  "shapes": [
    {"type": "box", "size": [4, 3, 6], "material": "floor", "flip_normals": true, "transform": {"translate": [0, 1.5, 0]}},
    {"type": "sphere", "radius": 0.2, "emission": {"spectrum": $2, "luminance": 800},
     "transform": {"translate": [0, 2.2, 0]}}
  ]
}
JSON
}
scene '{"rgb": [0.35, 0.3, 0.25]}' '{"rgb": [1.0, 0.6, 0.2]}' > rgb.json
scene '"floor.csv"' '"lamp.csv"' > csv.json
"$phosphor" render rgb.json -o rgb.exr -q
"$phosphor" render csv.json -o csv.exr -q
"$phosphor" compare csv.exr rgb.exr --json > metrics.json
cat metrics.json
# Every MSE of the comparison is exactly zero.
if grep -Eo '"MSE": *[-0-9.eE+]+' metrics.json | grep -Evq '"MSE": *0(\.0+)?$'; then
  echo "FAIL: the CSV tables do not render as the RGB colours do"
  exit 1
fi
grep -q '"MSE"' metrics.json || { echo "FAIL: no MSE in the comparison"; exit 1; }
