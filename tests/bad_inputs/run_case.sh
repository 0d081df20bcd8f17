#!/usr/bin/env bash
# One bad-input case: runs the real CLI in an empty folder and asserts that
# it fails cleanly: exit code 1 (not 0, not a crash or signal), exactly one
# line on stderr, "phosphor: error: " and the expected text (naming the
# file, line or key), no file left behind (no image written half-way, no
# temporary file, hidden or not) and no file there before changed.
#   run_case.sh PHOSPHOR IN_DIR DATA_DIR REGEX ARGS...
# In ARGS, {in} and {data} are the two folders, and these set the folder up
# before the run (each becomes the NAME it made, or nothing):
#   {copy:PATH}         copies the file PATH in, as its own name
#   {put:PATH}          the same, but adds no argument
#   {dir:NAME}          makes the folder NAME
#   {link:NAME:TARGET}  makes NAME a symbolic link to TARGET
#   {hardlink:NAME:TARGET}  makes NAME a hard link of the file TARGET
#   {mkdir:NAME}, {putlink:NAME:TARGET}  as {dir:} and {link:}, adding no argument
set -uo pipefail
phosphor=$1 in=$2 data=$3 regex=$4
shift 4
work=$(mktemp -d)
trap 'rm -rf "$work" "$work.before"' EXIT
cd "$work"
args=()
for a in "$@"; do
  a=${a//\{in\}/$in}
  a=${a//\{data\}/$data}
  case "$a" in
    \{copy:*\}) a=${a#\{copy:}; a=${a%\}}; cp "$a" .; args+=("$(basename "$a")") ;;
    \{put:*\})  a=${a#\{put:}; a=${a%\}}; cp "$a" . ;;
    \{dir:*\})  a=${a#\{dir:}; a=${a%\}}; mkdir -p "$a"; args+=("$a") ;;
    \{link:*\}) a=${a#\{link:}; a=${a%\}}; ln -s "${a#*:}" "${a%%:*}"; args+=("${a%%:*}") ;;
    \{hardlink:*\}) a=${a#\{hardlink:}; a=${a%\}}; ln "${a#*:}" "${a%%:*}"; args+=("${a%%:*}") ;;
    \{mkdir:*\}) a=${a#\{mkdir:}; a=${a%\}}; mkdir -p "$a" ;;
    \{putlink:*\}) a=${a#\{putlink:}; a=${a%\}}; ln -s "${a#*:}" "${a%%:*}" ;;
    *) args+=("$a") ;;
  esac
done
snapshot() { find . -type f ! -name stdout.txt ! -name stderr.txt -print0 | sort -z | xargs -0r md5sum; }
snapshot > "$work.before"
"$phosphor" "${args[@]}" > stdout.txt 2> stderr.txt
rc=$?
fail() { echo "FAIL: $*"; echo "--- stderr:"; cat stderr.txt; exit 1; }
[[ $rc -eq 1 ]] || fail "exit code $rc (expected 1)"
[[ $(wc -l < stderr.txt) -eq 1 ]] || fail "expected one line on stderr"
grep -q "^phosphor: error: " stderr.txt || fail "not a 'phosphor: error:' line"
grep -Eq -- "$regex" stderr.txt || fail "the message does not match: $regex"
changes=$(snapshot | diff "$work.before" - | grep '^[<>]' | head -5)
[[ -z $changes ]] || fail "files left behind or changed: $changes"
cat stderr.txt
