#!/usr/bin/env bash
# Runs every benchmark executable and keeps the JSON results under BUILD/bench-results/.
# Numbers are for comparison within one run (the machines are shared and noisy).
set -euo pipefail
build=${1:-build}
out="$build/bench-results"
mkdir -p "$out"
for exe in "$build"/bench/bin/*; do
  [ -x "$exe" ] || continue
  name=$(basename "$exe")
  echo "== $name"
  "$exe" --benchmark_out="$out/$name.json" --benchmark_out_format=json --benchmark_min_time=0.2
done
# The coupled CFD-DEM step through `cgcm run` (issue 14; ~10 min, set SKIP_COUPLED_STEP=1 to skip;
# CGCM_BEFORE=<old cgcm binary> compares two binaries, see bench/coupled_step.sh).
if [ -z "${SKIP_COUPLED_STEP:-}" ]; then
  echo "== coupled_step"
  OUT="$out/coupled_step" "$(dirname "$0")/coupled_step.sh" "$build"
fi
echo "results: $out"
