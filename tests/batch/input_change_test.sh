#!/usr/bin/env bash
# Issue 15, families 4 and 5, in steps a catalogue line cannot take:
# FIFOs as every kind of input fail at once; a resume after editing a lamp's
# flux_lm (or its CSV) is refused naming the file; merging parts rendered
# before and after an edit is refused; sensor results of two scenes do not
# merge; a batch rerun after editing the base scene renders the job again.
#   input_change_test.sh PHOSPHOR DATA_DIR WORK_DIR
set -uo pipefail
phosphor=$1 data=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; [[ -f err ]] && cat err; exit 1; }
# Exit 1 with one "phosphor: error:" line matching $1, within 20 s.
expect_error() {
  local regex=$1; shift
  timeout 20 "$phosphor" "$@" > /dev/null 2> err
  local rc=$?
  [[ $rc -eq 1 ]] || fail "exit code $rc for: $*"
  [[ $(wc -l < err) -eq 1 ]] && grep -q '^phosphor: error: ' err || fail "not one error line for: $*"
  grep -Eq -- "$regex" err || fail "message does not match '$regex' for: $*"
}

cp -r "$data/scenes/cornell" . && cp "$data/scenes/cornell-fl11.json" s.json
printf 'wavelength_nm,value\n380,1\n780,1\n' > lamp.csv
sed -i 's/"spectrum": "FL11", "luminance": 10000/"spectrum": "lamp.csv", "flux_lm": 2000/' s.json
grep -q '"flux_lm": 2000' s.json || fail "could not edit the scene"
small=(--resolution 16 16 -q)

# FIFOs: scene, CSV, mesh, manifest, sensor results, image.
mkfifo fifo.json fifo.exr
expect_error 'fifo.json: is a FIFO \(named pipe\), not a regular file' render fifo.json -o a.exr --spp 1
expect_error 'fifo.json: is a FIFO' batch fifo.json --output out
expect_error 'fifo.json: is a FIFO' merge fifo.json fifo.json -o m.json
expect_error 'fifo.exr: is a FIFO' merge fifo.exr fifo.exr -o m.exr
expect_error 'fifo.exr: is a FIFO' compare fifo.exr fifo.exr
sed 's/"lamp.csv"/"fifo.csv"/' s.json > fifo-csv.json && mkfifo fifo.csv
expect_error "fifo-csv.json:[0-9]+: key 'spectrum': .*fifo.csv: is a FIFO" render fifo-csv.json -o a.exr --spp 1
sed 's#"cornell/red.obj"#"fifo.obj"#' s.json > fifo-obj.json && mkfifo fifo.obj
expect_error "fifo-obj.json:[0-9]+: key 'file': .*fifo.obj: is a FIFO" render fifo-obj.json -o a.exr --spp 1
[[ -e a.exr ]] && fail "a failed render left a.exr"

# Resume after an edit of the scene, then of the CSV it reads.
"$phosphor" render s.json -o r.exr --spp 1 "${small[@]}" 2> /dev/null || fail "render"
sed -i 's/"flux_lm": 2000/"flux_lm": 4000/' s.json
cp r.exr r-before.exr
expect_error "r.exr: cannot resume: .*/s.json differs \(content hash [0-9a-f]{16} then, [0-9a-f]{16} now\)" \
  render s.json -o r.exr --spp 2 "${small[@]}" --resume
cmp -s r.exr r-before.exr || fail "a refused resume changed r.exr"
sed -i 's/"flux_lm": 4000/"flux_lm": 2000/' s.json
printf 'wavelength_nm,value\n380,1\n780,3\n' > lamp.csv
expect_error "r.exr: cannot resume: .*/lamp.csv differs" render s.json -o r.exr --spp 2 "${small[@]}" --resume
printf 'wavelength_nm,value\n380,1\n780,1\n' > lamp.csv
"$phosphor" render s.json -o r.exr --spp 2 "${small[@]}" --resume 2> /dev/null || fail "the unchanged scene did not resume"

# Merge of parts from before and after an edit.
"$phosphor" render s.json -o p0.exr --spp 1 "${small[@]}" 2> /dev/null || fail "part 0"
sed -i 's/"flux_lm": 2000/"flux_lm": 2001/' s.json
"$phosphor" render s.json -o p1.exr --spp 1 --first-sample 1 "${small[@]}" 2> /dev/null || fail "part 1"
expect_error "p1.exr: cannot merge: .*/s.json differs" merge p0.exr p1.exr -o m.exr
[[ -e m.exr ]] && fail "a refused merge wrote m.exr"

# Sensor results of two different scenes.
cp "$data/scenes/office-desk.json" a.json
sed 's/"flux_lm": 3600/"flux_lm": 2400/' a.json > b.json
"$phosphor" measure a.json -o ma.json --spp 16 -q 2> /dev/null || fail "measure a"
"$phosphor" measure b.json -o mb.json --spp 16 --first-sample 16 -q 2> /dev/null || fail "measure b"
expect_error "mb.json: cannot merge: .*/a.json is read in ma.json but not in mb.json" merge ma.json mb.json -o m.json

# Parts that differ in a setting or in what their channels mean, and a
# merge whose outputs would replace a file the parts were rendered from.
"$phosphor" measure a.json -o mc.json --spp 16 --first-sample 16 --max-depth 3 -q 2> /dev/null || fail "measure c"
expect_error "mc.json: its settings \(maxDepth 3, .*\) differ from ma.json's \(maxDepth 8," merge ma.json mc.json -o m.json
"$phosphor" measure a.json -o md.json --spp 16 --first-sample 16 -q 2> /dev/null || fail "measure d"
expect_error "-o a.json is a file the parts were rendered from" merge ma.json md.json -o a.json
"$phosphor" render s.json -o q0.exr --spp 1 "${small[@]}" 2> /dev/null || fail "part q0"
"$phosphor" render s.json -o q1.exr --spp 1 --first-sample 1 --colorspace 'Linear Rec.709 (sRGB)' "${small[@]}" \
  2> /dev/null || fail "part q1"
expect_error "q1.exr: phosphor:colorspace is 'Linear Rec.709 \(sRGB\)' but q0.exr has 'ACEScg'" merge q0.exr q1.exr -o m.exr
[[ -e m.exr ]] && fail "a refused merge wrote m.exr"

# A batch rerun after the base scene changed renders the job again.
cat > batch.json << 'JSON'
{"scene": "a.json", "render": {"spp": 1, "resolution": [12, 9]}, "sensors": {"spp": 16},
 "vary": [{"name": "flux", "key": "shapes[7].emission.flux_lm", "values": [2400]}]}
JSON
"$phosphor" batch batch.json --output out -q 2> /dev/null || fail "batch"
"$phosphor" batch batch.json --output out 2> again.log || fail "batch again"
grep -q "0 jobs rendered, 1 already complete" again.log || fail "an unchanged batch rendered again"
sed -i 's/"LED-B3"/"FL11"/' a.json
"$phosphor" batch batch.json --output out 2> edited.log || fail "batch after the edit"
grep -q "/a.json differs (content hash" edited.log && grep -q "1 jobs rendered, 0 already complete" edited.log ||
  { cat edited.log; fail "the edited base scene did not render the job again"; }
# ... and so does one whose output was edited since it finished.
echo '{}' > out/000_flux-2400/sensors.json
"$phosphor" batch batch.json --output out 2> output.log || fail "batch after the output edit"
grep -q "its outputs differ" output.log && grep -q "1 jobs rendered, 0 already complete" output.log ||
  { cat output.log; fail "an edited output was trusted as complete"; }
echo "input_change_test: every edited input was noticed"
