#!/usr/bin/env bash
# A batch interrupted part-way and resumed writes the same report as one
# run straight through, and a finished batch run again renders nothing.
#   resume_test.sh PHOSPHOR MANIFEST WORK_DIR
set -euo pipefail
phosphor=$1 manifest=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
"$phosphor" batch "$manifest" --output "$work/straight" -q 2>/dev/null

# Interrupt after the first job has finished, then resume.
"$phosphor" batch "$manifest" --output "$work/resumed" --job 0 -q 2>/dev/null
"$phosphor" batch "$manifest" --output "$work/resumed" -q > "$work/log" 2>&1 &
pid=$!
sleep 0.3
kill -INT "$pid" 2>/dev/null || true
wait "$pid" || true
"$phosphor" batch "$manifest" --output "$work/resumed" 2> "$work/resume.log"
grep -q "complete, skipped" "$work/resume.log" || { echo "resume skipped nothing"; cat "$work/resume.log"; exit 1; }
cmp "$work/straight/report.csv" "$work/resumed/report.csv" || { echo "reports differ"; exit 1; }
for f in "$work"/straight/*/image.exr; do
  job=$(basename "$(dirname "$f")")
  "$phosphor" compare "$f" "$work/resumed/$job/image.exr" --json | grep -q '"luminance": {"channel": "XYZ.Y", "relMSE": 0,' ||
    { echo "$job: images differ"; exit 1; }
done
"$phosphor" batch "$manifest" --output "$work/straight" 2> "$work/again.log"
grep -q "0 jobs rendered, 4 already complete" "$work/again.log" || { cat "$work/again.log"; exit 1; }
echo "resume_test: the resumed batch equals the straight one"
