#!/usr/bin/env bash
# Light groups through the real CLI, read back with OpenImageIO's oiiotool
# and OpenEXR's exrheader rather than with Phosphor:
#   - the group layers add up to the beauty (R, G, B, XYZ) to float rounding;
#   - relight with weight 0 leaves exactly the other group, 0.5 halves a
#     group, and the header records the weights and keeps the groups;
#   - merge of parts and resume restore the group layers (equal to the
#     unsplit render to float rounding);
#   - measure's per-group values add up to the combined ones;
#   - a batch report's lighting states are the groups' values weighed
#     (averages and points), each with a relit preview.
#   light_groups_cli_test.sh PHOSPHOR SCENE WORK_DIR
set -euo pipefail
phosphor=$1 scene=$2 work=$3
for tool in oiiotool exrheader; do
  command -v $tool > /dev/null || { echo "SKIPPED: no $tool"; exit 77; }
done
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "FAILED: $*"; exit 1; }
beauty="R,G,B,XYZ.X,XYZ.Y,XYZ.Z"
layers() { echo "group.$1.R,group.$1.G,group.$1.B,group.$1.XYZ.X,group.$1.XYZ.Y,group.$1.XYZ.Z"; }
# The largest of the per-channel maxima oiiotool prints for the image on top.
largest() { oiiotool "$@" --printstats | awk '/Stats Max:/ { m = 0; for (i = 3; i <= NF - 1; ++i) if ($i > m) m = $i; print m }'; }
# within WHAT TOL A... = B...: the oiiotool images A and B (six channels)
# differ by at most TOL × the largest value of B.
within() {
  local what=$1 tol=$2; shift 2
  local a=() b=() diff ref
  while [ "$1" != "=" ]; do a+=("$1"); shift; done
  shift
  b=("$@")
  diff=$(largest "${a[@]}" "${b[@]}" --absdiff)
  ref=$(largest "${b[@]}")
  awk -v d="$diff" -v r="$ref" -v t="$tol" 'BEGIN { exit !(d <= t * r && r > 0) }' ||
    fail "$what: largest difference $diff against a largest value $ref (tolerance $tol)"
  echo "$what: largest difference $diff, largest value $ref"
}

common=(--resolution 48 36 -q --seed 5)
"$phosphor" render "$scene" -o whole.exr --spp 6 "${common[@]}"
exrheader whole.exr | grep -q 'phosphor:lightGroups (type string): "window, downlights"' || fail "no group names in the header"
for layer in $(layers window | tr , ' ') $(layers downlights | tr , ' '); do
  exrheader whole.exr | grep -q "^ *$layer, 32-bit floating-point" || fail "no float layer $layer"
done

# 1. The groups add up to the beauty, to float rounding.
within "window + downlights = beauty" 1e-5 \
  whole.exr --ch "$(layers window)" --chnames $beauty whole.exr --ch "$(layers downlights)" --chnames $beauty --add \
  = whole.exr --ch $beauty

# 2. relight: downlights=0 is the window's layers exactly; downlights=0.5 halves the downlights.
"$phosphor" relight whole.exr --group downlights=0 -o off.exr --preview off.png -q
oiiotool off.exr --ch $beauty whole.exr --ch "$(layers window)" --chnames $beauty --fail 0 --failpercent 0 --diff \
  > off.diff || { cat off.diff; fail "downlights=0 differs from the window's layers"; }
"$phosphor" relight whole.exr --group downlights=0.5 --group window=1 -o dim.exr -q
exrheader dim.exr | grep -q 'phosphor:relightWeights (type string): "window=1, downlights=0.5"' || fail "weights not recorded"
exrheader dim.exr | grep -q 'phosphor:lightGroups (type string): "window, downlights"' || fail "group names not kept"
within "relit downlights layer = 0.5 downlights" 1e-6 \
  dim.exr --ch "$(layers downlights)" --chnames $beauty = whole.exr --ch "$(layers downlights)" --chnames $beauty --mulc 0.5
within "relit beauty = window + 0.5 downlights" 1e-5 \
  dim.exr --ch $beauty \
  = whole.exr --ch "$(layers window)" --chnames $beauty whole.exr --ch "$(layers downlights)" --chnames $beauty --mulc 0.5 --add
oiiotool --info off.png | grep -q '48 x *36' || fail "relight preview size"

# 3. Merge and resume keep the group layers.
"$phosphor" render "$scene" -o part1.exr --spp 2 "${common[@]}"
"$phosphor" render "$scene" -o part2.exr --spp 4 --first-sample 2 "${common[@]}"
"$phosphor" merge part1.exr part2.exr -o merged.exr -q
cp part1.exr resumed.exr
"$phosphor" render "$scene" -o resumed.exr --spp 6 --resume "${common[@]}"
for image in merged resumed; do
  for group in window downlights; do
    within "$image: group $group" 1e-5 $image.exr --ch "$(layers $group)" --chnames $beauty \
      = whole.exr --ch "$(layers $group)" --chnames $beauty
  done
done

# 4. measure: each group's value per reading, summed, is the combined one.
"$phosphor" measure "$scene" -o sensors.json --spp 32 -q 2> /dev/null
python3 - sensors.json <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["groups"] == ["window", "downlights"], r["groups"]
worst = 0.0
for reading in r["readings"]:
    v = reading["values"]
    for name in ("illuminance", "melanopic", "melanopic_edi"):
        parts = sum(v[f"group.{g}.{name}"]["mean"] for g in r["groups"])
        worst = max(worst, abs(parts - v[name]["mean"]) / max(abs(v[name]["mean"]), 1e-300))
        assert v[f"group.downlights.{name}"]["standardError"] > 0
assert worst < 1e-7, worst  # the EDIs are written to 9 digits
for grid in r["grids"]:
    parts = sum(grid["groups"][g]["illuminance_lx"]["average"] for g in r["groups"])
    assert abs(parts - grid["illuminance_lx"]["average"]) < 1e-6 * grid["illuminance_lx"]["average"], grid
print(f"sensors: groups add up to the combined values, worst relative difference {worst:.3g}")
PY
# 5. A batch's lighting states: report rows that weigh the groups' rows.
cat > manifest.json <<JSON
{"scene": "$scene", "render": {"spp": 2, "resolution": [32, 24]}, "sensors": {"spp": 32},
 "vary": [{"name": "sky", "key": "shapes[7].emission.luminance", "values": [1500, 4000]}],
 "lighting": [{"name": "dimmed", "weights": {"downlights": 0.25}}, {"name": "dark", "weights": {"window": 0, "downlights": 0}}]}
JSON
"$phosphor" batch manifest.json --output study -q 2> /dev/null
for job in study/000_sky-1500 study/001_sky-4000; do
  for f in lighting-1.png lighting-2.png; do oiiotool --info "$job/$f" | grep -q '32 x *24' || fail "$job/$f"; done
done
python3 - study/report.csv <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
jobs = sorted({r["job"] for r in rows})
assert len(jobs) == 2 and len(rows) == 10, [(r["job"], r["lighting"]) for r in rows]
for job in jobs:
    by = {r["lighting"]: r for r in rows if r["job"] == job}
    assert set(by) == {"all on", "only window", "only downlights", "dimmed", "dark"}, set(by)
    for column in ("desk E avg (lx)", "desk mEDI avg (lx)", "eye E (lx)", "eye mEDI (lx)"):
        v = {k: float(r[column]) for k, r in by.items()}
        for state, want in (("all on", v["only window"] + v["only downlights"]),
                            ("dimmed", v["only window"] + 0.25 * v["only downlights"]), ("dark", 0.0)):
            assert abs(v[state] - want) <= 2e-5 * v["all on"], (job, column, state, v[state], want)
print("batch report: the lighting states weigh the groups")
PY
echo "light groups: all checks passed"
