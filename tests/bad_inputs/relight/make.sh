#!/usr/bin/env bash
# Makes the relight cases' images (tests/bad_inputs/cases.txt): a 4x4, 1 spp
# render of ../scene/two-groups.json, the same scene without its "group"
# keys, and the first relit with lamp=0.5.
#   make.sh PHOSPHOR
set -euo pipefail
phosphor=$1
cd "$(dirname "$0")"
sed 's/, "group": "panel"//; s/, "group": "lamp"//' ../scene/two-groups.json > one-group.json
"$phosphor" render ../scene/two-groups.json -o two-groups.exr --spp 1 -q
"$phosphor" render one-group.json -o one-group.exr --spp 1 -q
"$phosphor" relight two-groups.exr --group lamp=0.5 -o relit.exr -q
rm one-group.json
