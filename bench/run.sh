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
echo "results: $out"
