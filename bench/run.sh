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
# cgcm beside LIGGGHTS 3.8 from one start state through `cgcm run` (issue 14): the dense
# packing and the granular gas at 10 k-100 k particles (~6 min with LIGGGHTS, which runs when
# `liggghts` is on PATH or LIGGGHTS_CHROOT names a chroot with it; SKIP_SIDE_BY_SIDE=1 skips).
if [ -z "${SKIP_SIDE_BY_SIDE:-}" ]; then
  echo "== dense_packing"
  "$(dirname "$0")/dense_packing.sh" "$build" | tee "$out/dense_packing.txt"
  echo "== n_scaling"
  "$(dirname "$0")/n_scaling.sh" "$build" | tee "$out/n_scaling.txt"
fi
echo "results: $out"
