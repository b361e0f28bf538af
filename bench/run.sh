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
# What the default DEM step saves (issue 14; ~2 min): the quick profile's states continued at
# safety 0.5 with 50 DEM steps per gas step and at 1 with 25 (the same gas step), alternated,
# CPU time (bench/knob_cost.py; its accuracy: reproduce/accuracy/README.md section 1c). Needs a
# finished quick profile (make reproduce); SKIP_KNOB_COST=1 skips.
quick="$(dirname "$0")/../reproduce/output/quick/index.json"
if [ -z "${SKIP_KNOB_COST:-}" ] && [ -f "$quick" ]; then
  echo "== knob_cost (time step)"
  python3 "$(dirname "$0")/knob_cost.py" "$quick" --cgcm "$build/cgcm" --a time_step.safety=0.5,gas.coupling_interval=50 \
    --b time_step.safety=1.0,gas.coupling_interval=25 --out "$out/knob_cost" | tee "$out/knob_cost.txt"
  # and what a coupling interval of 50 would save at the default step (not adopted: section 1d)
  echo "== knob_cost (coupling interval)"
  python3 "$(dirname "$0")/knob_cost.py" "$quick" --cgcm "$build/cgcm" --a gas.coupling_interval=25 \
    --b gas.coupling_interval=50 --out "$out/knob_cost_interval" | tee "$out/knob_cost_interval.txt"
fi
echo "results: $out"
