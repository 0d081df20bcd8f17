#!/usr/bin/env bash
# Install Mitsuba 3 (the independent reference of the validation.mitsuba
# test) into a venv of its own: BUILD_DIR/mitsuba-venv (default build/).
# Idempotent. As root it also installs Debian's libllvm19, which Mitsuba's
# fast llvm_ad_spectral variant needs (with LLVM 15 renders abort); without
# it the comparison falls back to the slower scalar_spectral variant.
#
#   tools/setup_mitsuba.sh            venv in build/mitsuba-venv
#   BUILD_DIR=... tools/setup_mitsuba.sh
#
# The venv's python runs tools/mitsuba_compare.py; the validation ctests look
# for it there when they run (no re-configure needed).
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=${BUILD_DIR:-build}
venv="$build_dir/mitsuba-venv"
python=/usr/bin/python3

if [[ $(id -u) -eq 0 ]]; then
  missing=()
  for p in libllvm19 python3-venv python3-numpy; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "setup_mitsuba.sh: installing ${missing[*]}" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
fi

mkdir -p "$build_dir"
if [[ ! -x "$venv/bin/python" ]]; then
  # System site packages: Debian's numpy (and python3-openimageio, if present).
  "$python" -m venv --system-site-packages "$venv"
fi
if ! "$venv/bin/python" -c 'import mitsuba, sys; sys.exit(mitsuba.__version__ != "3.9.1")' 2>/dev/null; then
  "$venv/bin/pip" install --quiet --disable-pip-version-check mitsuba==3.9.1
fi

# Where drjit finds LLVM ≥ 17 (the ctest and the tool set it too).
llvm=$(ls /usr/lib/x86_64-linux-gnu/libLLVM-19.so* /usr/lib/llvm-19/lib/libLLVM-19.so 2>/dev/null | head -n 1 || true)
if [[ -n "$llvm" ]]; then
  echo "$llvm" > "$venv/libllvm-path"
  export DRJIT_LIBLLVM_PATH=$llvm
fi
"$venv/bin/python" - <<'EOF'
import mitsuba as mi
for v in ("llvm_ad_spectral", "scalar_spectral"):
    try:
        mi.set_variant(v)
        scene = mi.load_dict({"type": "scene", "s": {"type": "sphere"},
                              "sensor": {"type": "perspective", "to_world": mi.ScalarTransform4f().translate([0, 0, 4]),
                                         "film": {"type": "specfilm", "width": 4, "height": 4,
                                                  "y": {"type": "irregular", "wavelengths": "400, 700", "values": "1, 1"}}},
                              "e": {"type": "constant"}, "i": {"type": "path"}})
        mi.render(scene, spp=4)
        print(f"setup_mitsuba.sh: Mitsuba {mi.__version__} ready, variant {v}")
        break
    except Exception as e:
        print(f"setup_mitsuba.sh: variant {v} does not render here: {e}")
EOF
echo "setup_mitsuba.sh: python $venv/bin/python"
