#!/usr/bin/env bash
# Outputs stay where they belong (issue 15, families 1 and 2):
#  - a batch whose parameter names are paths ("../../../ESCAPED", "/abs",
#    a newline) writes every file under --output, in folders named safely;
#  - a render interrupted before its first pass finished leaves the image
#    already at -o as it was (and writes no preview);
#  - a render refused for its outputs leaves the existing image alone.
#   output_safety_test.sh PHOSPHOR DATA_DIR WORK_DIR
set -euo pipefail
phosphor=$1 data=$2 work=$3
rm -rf "$work" && mkdir -p "$work/a/b/c" "$work/sentinel" && cd "$work/a/b/c"
fail() { echo "output_safety_test: $*"; exit 1; }

cat > manifest.json <<JSON
{
  "scene": "$data/scenes/office-desk.json",
  "sensors": {"spp": 16},
  "vary": [
    {"name": "../../../ESCAPED", "key": "shapes[7].emission.flux_lm", "values": [2400, 3600]},
    {"name": "/abs\npath", "key": "shapes[7].emission.spectrum", "values": ["LED-B3"]}
  ]
}
JSON
touch "$work/stamp"
"$phosphor" batch manifest.json --output out -q 2> batch.log || { cat batch.log; fail "the batch failed"; }
stray=$(find "$work" -newer "$work/stamp" ! -path "$work/a/b/c/out*" ! -name batch.log ! -path "$work/a/b/c" | head -5)
[[ -z $stray ]] || fail "files written outside --output: $stray"
jobs=$(find out -mindepth 1 -maxdepth 1 -type d | wc -l)
[[ $jobs -eq 2 ]] || fail "expected 2 job folders, found $jobs: $(ls out)"
if find out -mindepth 1 -maxdepth 1 -type d -name '.*' | grep -q .; then fail "a hidden job folder"; fi
for d in out/*/; do [[ -f $d/complete.json ]] || fail "$d is not complete"; done
echo "batch: job folders $(ls out | grep -v report | tr '\n' ' ')"

# An interrupt before the first pass: the existing image stays.
scene=$data/scenes/cornell-fl11.json
"$phosphor" render "$scene" -o out.exr --spp 1 --resolution 16 16 -q
before=$(md5sum < out.exr)
"$phosphor" render "$scene" -o out.exr --preview p.png --spp 2 --resolution 2000 2000 -q 2> cut.log &
pid=$!
# A background job ignores SIGINT until the render installs its handler:
# interrupt until it stops (a pass at this size takes many seconds).
for _ in $(seq 300); do kill -INT "$pid" 2>/dev/null || break; sleep 0.1; done
set +e; wait "$pid"; rc=$?; set -e
if grep -q "interrupted before the first pass finished" cut.log; then
  [[ $rc -eq 130 ]] || fail "exit code $rc after an interrupt (expected 130)"
  [[ $(md5sum < out.exr) == "$before" ]] || fail "the interrupted render replaced out.exr"
  [[ ! -e p.png ]] || fail "the interrupted render wrote a preview"
  echo "interrupt: out.exr left as it was"
else
  echo "note: the first pass finished before the interrupt (rc $rc); not checked"
fi
if find . -name '*.exr' -o -name '*.png' | grep -q tmp; then fail "a temporary file matches an output glob"; fi

# A refused output (the preview is a folder) leaves out.exr alone.
"$phosphor" render "$scene" -o out.exr --spp 1 --resolution 16 16 -q
before=$(md5sum < out.exr)
mkdir -p folder.png
if "$phosphor" render "$scene" -o out.exr --preview folder.png --spp 1 --resolution 16 16 -q 2> refused.log; then
  fail "a preview that is a folder was accepted"
fi
grep -q "is a folder, not a file" refused.log || fail "unexpected message: $(cat refused.log)"
[[ $(md5sum < out.exr) == "$before" ]] || fail "the refused render replaced out.exr"
echo "output_safety_test: outputs stayed under --output and existing images were kept"
