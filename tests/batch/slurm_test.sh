#!/usr/bin/env bash
# The split batch through a real single-node Slurm: tools/slurm_local.sh
# starts it (as root; the test is skipped, exit 77, when it cannot), the
# batch is submitted as a four-task array plus a report job that merges the
# parts, and the report equals that of the same batch run locally.
#   slurm_test.sh PHOSPHOR MANIFEST WORK_DIR
set -euo pipefail
phosphor=$1 manifest=$2 work=$3
here=$(cd "$(dirname "$0")/../.." && pwd)
if [[ $(id -u) -eq 0 ]]; then
  "$here/tools/slurm_local.sh" || { echo "slurm_test: could not start Slurm"; exit 1; }
elif ! sinfo -h -o %T 2>/dev/null | grep -q idle; then
  echo "slurm_test: no Slurm here and not root to start one: skipped"; exit 77
fi
rm -rf "$work" && mkdir -p "$work"
# Jobs already queued (another user's, or a stale one of an earlier run)
# are not this test's to wait for.
before=$(squeue -h -o %i 2>/dev/null | sort || true)
ours() { comm -13 <(echo "$before") <(squeue -h -o %i 2>/dev/null | sort); }
id=$("$phosphor" batch "$manifest" --output "$work/slurm" --slurm --submit -q)
echo "slurm_test: array job $id"
for _ in $(seq 1 300); do
  [[ -f "$work/slurm/report.csv" ]] && ! ours | grep -q . && break
  sleep 1
done
[[ -f "$work/slurm/report.csv" ]] || { echo "no report after 300 s"; squeue; cat "$work"/slurm/slurm-*.out; exit 1; }
tasks=$(ls "$work"/slurm/slurm-*_*.out | wc -l)
[[ $tasks -eq 4 ]] || { echo "expected 4 array task logs, found $tasks"; exit 1; }
"$phosphor" batch "$manifest" --output "$work/local" -q 2>/dev/null
cmp "$work/slurm/report.csv" "$work/local/report.csv" || { echo "reports differ"; diff "$work/slurm/report.csv" "$work/local/report.csv"; exit 1; }
echo "slurm_test: 4 array tasks, merged, report equal to the local run"
