#!/usr/bin/env bash
# Set up Phosphor on Debian 12: install the Debian packages it needs (when
# missing), configure with CMake + Ninja in Release, and build. Idempotent:
# re-running it rebuilds only what changed.
#
#   ./setup.sh              build into build/
#   ./setup.sh --sanitize   build with AddressSanitizer + UBSan (clang) into
#                           build-asan/ (the binaries of the unit, render and
#                           slurm labels)
#   ./setup.sh --fuzz       build the libFuzzer targets into the same build-asan/,
#                           from the same objects; tools/fuzz.sh runs them
#                           (both options together build both)
#   ./setup.sh --with-mitsuba  also install Mitsuba 3 into BUILD_DIR/mitsuba-venv
#                           (tools/setup_mitsuba.sh), the independent renderer
#                           the validation.mitsuba tests compare with
#   BUILD_DIR=... ./setup.sh  choose the build folder
set -euo pipefail
cd "$(dirname "$0")"

build_dir=${BUILD_DIR:-build}
cmake_args=(-DCMAKE_BUILD_TYPE=Release)
build_targets=()
extra_packages=()
with_mitsuba=0
for arg in "$@"; do
  case "$arg" in
    --sanitize) build_targets+=(phosphor_sanitizer_suite) ;;
    --fuzz)     build_targets+=(phosphor_fuzzers) ;;
    --with-mitsuba) with_mitsuba=1 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option '$arg' (see --help)" >&2; exit 2 ;;
  esac
done
sanitized=0
if ((${#build_targets[@]})); then
  # One clang build for the sanitizer tests and the fuzz targets: every
  # object under ASan + UBSan with libFuzzer's coverage (PHOSPHOR_FUZZ).
  # -O1 and line tables only (-g1): what ASan needs for its reports, and a
  # third less to compile than RelWithDebInfo's -O2 -g.
  sanitized=1
  build_dir=${BUILD_DIR:-build-asan}
  cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
              -DCMAKE_CXX_COMPILER=clang++ -DPHOSPHOR_FUZZ=ON)
  extra_packages=(clang libclang-rt-14-dev)
else
  build_targets=(all)
fi

# fonts-dejavu-core: the false-colour legend's labels (OpenImageIO render_text);
# python3-matplotlib: tools/bench.py's plots.
# openexr: the OpenEXR utilities (exr2aces, exrheader) that test the files read right.
packages=(
  cmake ninja-build g++ pkg-config
  libembree-dev libopenexr-dev libimath-dev libopencolorio-dev libopenimageio-dev
  libglm-dev libtbb-dev libfmt-dev nlohmann-json3-dev libcli11-dev libtinyobjloader-dev libpng-dev
  libgtest-dev libgmock-dev opencolorio-tools openimageio-tools openexr
  fonts-dejavu-core python3 python3-matplotlib
  ${extra_packages[@]+"${extra_packages[@]}"}
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup.sh: missing Debian packages: ${missing[*]}" >&2
    echo "setup.sh: install them as root:  sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
  echo "setup.sh: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs=$(nproc 2>/dev/null || echo 2)
if [[ ! -f "$build_dir/build.ninja" ]]; then
  cmake -S . -B "$build_dir" -G Ninja "${cmake_args[@]}" >/dev/null
elif ((sanitized)) && ! grep -q '^PHOSPHOR_FUZZ:BOOL=ON$' "$build_dir/CMakeCache.txt"; then
  # A sanitizer folder from before the two builds were one (GCC, no fuzz targets).
  echo "setup.sh: $build_dir is an older sanitizer build (not clang with PHOSPHOR_FUZZ); remove it and rerun" >&2
  exit 1
fi
cmake --build "$build_dir" --parallel "$jobs" --target "${build_targets[@]}"
if ((with_mitsuba)); then BUILD_DIR=$build_dir tools/setup_mitsuba.sh; fi
