#!/usr/bin/env bash
# Runs the libFuzzer targets (tests/fuzz/) under AddressSanitizer + UBSan:
# the spectrum CSV reader, the IES and EULUMDAT readers, the OBJ reader, the scene parser with its scene
# build, and the command line (parsed and checked, never run). Builds them
# first (./setup.sh --fuzz: clang from Debian, into build-asan/ beside the
# sanitizer tests).
#
#   tools/fuzz.sh                       every target for 60 s
#   tools/fuzz.sh --time 30 --jobs 2    half a minute each (what CI runs)
#   tools/fuzz.sh --time 3600 --jobs 2  an hour each, two targets at a time
#   tools/fuzz.sh --time 600 scene_fuzzer
#
# Seeds are the shipped data (data/spectra, data/scenes and their meshes) and
# the bad-input catalogue. The corpus each run grows is kept in
# build-asan/corpus/TARGET, so later runs start where earlier ones stopped.
# A crash, a sanitizer report, a leak, a 10 s timeout or a broken invariant
# (tests/fuzz/fuzz_expect.h) saves the input in build-asan/artifacts/TARGET/
# and makes the script fail; replay one with `build-asan/bin/TARGET FILE`.
# Every run appends a line to build-asan/fuzz-history.csv (the README's
# totals come from it).
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=60
jobs=1
targets=()
while (($#)); do
  case "$1" in
    --time) seconds=${2:?--time needs seconds}; shift 2 ;;
    --jobs) jobs=${2:?--jobs needs a count}; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
all=(spectrum_csv_fuzzer photometry_fuzzer obj_mesh_fuzzer scene_fuzzer command_line_fuzzer batch_manifest_fuzzer)
((${#targets[@]})) || targets=("${all[@]}")
for t in "${targets[@]}"; do
  [[ " ${all[*]} " == *" $t "* ]] || { echo "fuzz.sh: no target '$t' (have: ${all[*]})" >&2; exit 2; }
done
[[ $seconds =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: --time must be a positive number of seconds" >&2; exit 2; }
[[ $jobs =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: --jobs must be a positive count" >&2; exit 2; }

./setup.sh --fuzz
out=build-asan

# Seeds, refreshed every run from what the repository ships.
seed() {  # seed TARGET FILE...
  local dir=$out/seeds/$1; shift
  rm -rf "$dir"; mkdir -p "$dir"
  cp "$@" "$dir"/
}
seed spectrum_csv_fuzzer $(find data/spectra tests/bad_inputs/csv -name '*.csv')
# Command lines: every case of the bad-input catalogue and the README's
# commands, as words separated by NUL bytes.
rm -rf "$out/seeds/command_line_fuzzer"; mkdir -p "$out/seeds/command_line_fuzzer"
n=0
{
  sed -n 's/^[a-z_0-9]* | \(.*\) | .*/\1/p' tests/bad_inputs/cases.txt
  grep -ohE '^ *phosphor (render|measure|merge|batch|compare|info|spectra) [^`#]*' README.md | sed 's/^ *phosphor //'
} | while IFS= read -r line; do
  n=$((n + 1))
  printf '%s' "$line" | tr ' ' '\0' > "$out/seeds/command_line_fuzzer/$n"
done
seed photometry_fuzzer $(find data/photometry tests/bad_inputs/photometry -type f -name '*.ies' -o -type f -name '*.ldt')
seed obj_mesh_fuzzer $(find data tests/bad_inputs -type f -name '*.obj')
seed scene_fuzzer data/scenes/*.json tests/bad_inputs/scene/*.json tests/bad_inputs/mesh/*.json \
  $(find tests/bad_inputs/hostile -type f -name "*.json")  # not its links to /dev/zero
# Manifests name scenes beside them: the shipped ones by their file names.
seed batch_manifest_fuzzer data/batches/*.json tests/bad_inputs/manifest/*.json tests/bad_inputs/hostile/vary-*.json
sed -i 's#"scene": *"[^"]*/\([^"/]*\.json\)"#"scene": "\1"#' "$out"/seeds/batch_manifest_fuzzer/*.json

# Dictionaries: the tokens each format is made of. The scene's keys are
# gathered from the shipped scenes and the format documentation, so new keys
# join without an edit here.
mkdir -p "$out/dict"
{
  printf '"wavelength_nm"\n"# name: "\n"# units: "\n","\n"\\x0d\\x0a"\n"e-"\n"e+"\n"1e308"\n"nan"\n"inf"\n"\\xef\\xbb\\xbf"\n'
} > "$out/dict/spectrum_csv_fuzzer.dict"
printf '"v "\n"vn "\n"vt "\n"f "\n"/"\n"//"\n"o "\n"g "\n"s 1"\n"mtllib x.mtl"\n"usemtl m"\n"-1"\n"1e38"\n' \
  > "$out/dict/obj_mesh_fuzzer.dict"
printf '"IESNA:LM-63-2002"\n"IESNA91"\n"TILT=NONE"\n"TILT=INCLUDE"\n"[TEST]"\n"[MORE]"\n"\\x0d\\x0a"\n"-1"\n"360"\n"180"\n"90"\n"1e308"\n"nan"\n' \
  > "$out/dict/photometry_fuzzer.dict"
{
  grep -ohE '"[a-z_0-9]+"' data/scenes/*.json docs/scene-format.md | sort -u
  printf '"{"\n"}"\n"["\n"]"\n":"\n"null"\n"true"\n"-1e38"\n"1e-300"\n'
} > "$out/dict/scene_fuzzer.dict"
{
  # every command's flags, where each declares them (tools/*_command.cpp, settings_flags.cpp)
  grep -ohE '(add_option|add_flag|addChoiceFlag)\(([a-z]+, )?"-[^"]*"' tools/*.cpp | sed 's/.*"\(-[^"]*\)"$/\1/' |
    tr ',' '\n' |
    sed 's/.*/"&"/' | sort -u
  printf '"render"\n"measure"\n"merge"\n"batch"\n"relight"\n"desk=0.5"\n"compare"\n"info"\n"spectra"\n"\\x00"\n"-1"\n"1.5"\n"4294967296"\n"1e400"\n"nan"\n"out.exr"\n"out.png"\n"x.json"\n'
} > "$out/dict/command_line_fuzzer.dict"
{
  cat "$out/dict/scene_fuzzer.dict"
  printf '"vary"\n"key"\n"values"\n"parts"\n"lighting"\n"weights"\n"base.json"\n"\\x0a---\\x0a"\n"shapes[7].emission"\n"[0]"\n"."\n'
} > "$out/dict/batch_manifest_fuzzer.dict"

run_one() {  # run_one TARGET: fuzz it, then print one summary line
  local t=$1 log=$out/logs/$1.log
  mkdir -p "$out/corpus/$t" "$out/artifacts/$t" "$out/logs"
  local status=0 started=$SECONDS
  # ASan's allocator keeps freed memory in quarantine; 4 GiB leaves room.
  "$out/bin/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
    -print_final_stats=1 -dict="$out/dict/$t.dict" -artifact_prefix="$out/artifacts/$t/" \
    "$out/corpus/$t" "$out/seeds/$t" >"$log" 2>&1 || status=$?
  local elapsed=$((SECONDS - started))
  local execs rate
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  local corpus
  corpus=$(find "$out/corpus/$t" -type f | wc -l)
  local result=ok
  if ((status != 0)); then
    result="FAILED (exit $status): $(grep -m1 -E 'ERROR:|fuzz target:|SUMMARY:' "$log" || echo "see $log")"
    local artifact
    artifact=$(grep -o "Test unit written to .*" "$log" | tail -1 | sed 's/Test unit written to //')
    [[ -n $artifact ]] && result+=$'\n'"    input: $artifact"$'\n'"    replay: $out/bin/$t $artifact"
  fi
  echo "$(date -u +%FT%TZ),$t,$elapsed,${execs:-0},$((status != 0))" >>"$out/fuzz-history.csv"
  printf '%-20s %5d s  %10s executions  %6s/s  corpus %5d  %s\n' \
    "$t" "$elapsed" "${execs:-?}" "${rate:-?}" "$corpus" "$result"
  return "$status"
}

echo "fuzz.sh: ${#targets[@]} target(s), $seconds s each, $jobs at a time; logs in $out/logs/" >&2
[[ -f $out/fuzz-history.csv ]] || echo "finished_utc,target,seconds,executions,failed" >"$out/fuzz-history.csv"
failed=0
pids=()
for t in "${targets[@]}"; do
  run_one "$t" &
  pids+=($!)
  if ((${#pids[@]} >= jobs)); then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || failed=1; done
if ((failed)); then
  echo "fuzz.sh: a target failed; each failing input is also a case for tests/bad_inputs/" >&2
  exit 1
fi
