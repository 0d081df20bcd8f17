# Sourced by the render tests of this folder (resume, crop): the checks they
# share. They expect $phosphor to name the executable.

# spp N: N samples divided by PHOSPHOR_TEST_SPP_DIVISOR (at least 2; the
# sanitizer build sets 5 in tests/CMakeLists.txt). ASan renders about
# eight times slower; these tests check that renders resume and merge
# exactly, which does not depend on how many samples a pixel has.
spp() {
  local d=${PHOSPHOR_TEST_SPP_DIVISOR:-1}
  echo $(( $1 / d > 2 ? $1 / d : 2 ))
}

# same A.exr B.exr: every channel equal to float rounding (relative MSE < 1e-12).
same() {
  "$phosphor" compare "$1" "$2" --json | python3 -c '
import json, sys
m = json.load(sys.stdin)
worst = max(c["relMSE"] for c in m["channels"].values())
assert worst < 1e-12, f"relative MSE {worst}"
print(f"'"$1"': worst channel relMSE {worst:.3g}")'
}

# interrupt DELAY OUT RENDER_ARGS...: renders to OUT and sends SIGINT after
# DELAY seconds, three times longer each try until the render has written
# an image: one cut before its first pass writes nothing (by design), which
# on a slow machine (the sanitizer build) takes a while. Sets rc to the
# render's exit code.
interrupt() {
  local delay=$1 out=$2; shift 2
  for _ in 1 2 3 4 5; do
    rm -f "$out"
    "$phosphor" render "$@" -o "$out" &
    local pid=$!
    sleep "$delay"
    kill -INT "$pid" 2> /dev/null || true
    set +e; wait "$pid"; rc=$?; set -e
    [[ -f $out ]] && return 0
    delay=$(python3 -c "print($delay * 3)")
  done
  echo "FAIL: no image after five interrupts"; exit 1
}
