#!/usr/bin/env bash
# Runs tools/mitsuba_compare.py with the Python of the Mitsuba venv that
# tools/setup_mitsuba.sh makes; exit 77 (a ctest SKIP) when there is none.
#   mitsuba_compare.sh PYTHON ARGS...
py=$1; shift
if [[ ! -x "$py" ]]; then
  echo "SKIP: no Mitsuba venv python at $py (run tools/setup_mitsuba.sh)"
  exit 77
fi
exec "$py" "$(dirname "$0")/../../tools/mitsuba_compare.py" "$@"
