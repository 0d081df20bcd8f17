#!/usr/bin/env bash
# One bad-input case: runs the real CLI in an empty folder and asserts that
# it fails cleanly: exit code 1 (not 0, not a crash or signal), exactly one
# line on stderr, "phosphor: error: " and the expected text (naming the
# file, line or key), and no file left behind (no image written half-way,
# no temporary file).
#   run_case.sh PHOSPHOR IN_DIR DATA_DIR REGEX ARGS...
set -uo pipefail
phosphor=$1 in=$2 data=$3 regex=$4
shift 4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=()
for a in "$@"; do a=${a//\{in\}/$in}; args+=("${a//\{data\}/$data}"); done
cd "$work"
"$phosphor" "${args[@]}" > stdout.txt 2> stderr.txt
rc=$?
fail() { echo "FAIL: $*"; echo "--- stderr:"; cat stderr.txt; exit 1; }
[[ $rc -eq 1 ]] || fail "exit code $rc (expected 1)"
[[ $(wc -l < stderr.txt) -eq 1 ]] || fail "expected one line on stderr"
grep -q "^phosphor: error: " stderr.txt || fail "not a 'phosphor: error:' line"
grep -Eq -- "$regex" stderr.txt || fail "the message does not match: $regex"
left=$(find . -type f ! -name stdout.txt ! -name stderr.txt | head -5)
[[ -z $left ]] || fail "files left behind: $left"
cat stderr.txt
