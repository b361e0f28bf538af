#!/usr/bin/env bash
# What accuracy costs in time (issue 8): runs the three sweeps of cgcm-accuracy-cost and
# plots them with gnuplot (pngcairo).
#   reproduce/accuracy/run.sh OUT_DIR [--quick]
# The build directory is $CGCM_BUILD (default: build at the repository root).
set -euo pipefail
if [ $# -lt 1 ]; then
  echo "usage: $0 OUT_DIR [--quick]" >&2
  exit 2
fi
out=$1
quick=${2:-}
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${CGCM_BUILD:-$root/build}
bin="$build/reproduce/accuracy/cgcm-accuracy-cost"
if [ ! -x "$bin" ]; then
  echo "$bin not found: build the target cgcm-accuracy-cost (or set CGCM_BUILD)" >&2
  exit 1
fi
mkdir -p "$out"
for sweep in timestep skin softening clusters; do
  echo "== accuracy sweep: $sweep"
  "$bin" --sweep "$sweep" --out "$out" $quick
done
if command -v gnuplot >/dev/null 2>&1; then
  "$root/reproduce/accuracy/plot.sh" "$out"
else
  echo "gnuplot not found: CSV only (scripts/install-deps.sh installs gnuplot-nox)"
fi
echo "accuracy: tables and plots in $out"
