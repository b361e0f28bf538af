#!/usr/bin/env bash
# `make reproduce`: regenerates everything that can be regenerated today into
# reproduce/output/ (CSV tables with commented headers, PNG plots where gnuplot exists).
#   closures/  Table 1 (computed vs printed) and the Table 2 model curves of Figs. 3-17
#   ode/       SUNDIALS checks of the closed PTE and two-fluid ODEs (reproduce/ode/README.md)
set -euo pipefail
build=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
out="$root/reproduce/output"
mkdir -p "$out"

echo "== Table 1 and the Table 2 model curves"
"$build/reproduce/cgcm-closure-curves" --out "$out/closures"
"$build/cgcm" info --json > "$out/closures/table1.json"
"$build/cgcm" info > "$out/closures/table1.txt"

if command -v gnuplot >/dev/null 2>&1; then
  "$root/reproduce/plot_closure_curves.sh" "$out/closures"
else
  echo "gnuplot not found: CSV only (scripts/install-deps.sh installs gnuplot-nox)"
fi

if [ -x "$build/reproduce/ode/cgcm-ode-checks" ]; then
  echo "== SUNDIALS ODE checks"
  "$build/reproduce/ode/cgcm-ode-checks" --out "$out/ode"
fi

echo "reproduce: outputs in $out"
