#!/usr/bin/env bash
# `make reproduce`: regenerates everything that can be regenerated today into
# reproduce/output/ (CSV tables with commented headers, PNG plots where gnuplot exists).
#   closures/  Table 1 (computed vs printed) and the Table 2 model curves of Figs. 3-17
#   ode/       SUNDIALS checks of the closed PTE and two-fluid ODEs (reproduce/ode/README.md)
#   accuracy/  what accuracy costs in time: DEM time step, softening, skin (reproduce/accuracy/README.md)
#   runs/, snapshots/  the gas-free scenes of reproduce/scenes/dem, run and rendered
# PROFILE=quick (default: minutes) or PROFILE=full (the complete sweeps; much longer).
set -euo pipefail
build=${1:-build}
profile=${PROFILE:-quick}
case "$profile" in quick|full) ;; *) echo "PROFILE must be quick or full, not '$profile'" >&2; exit 2;; esac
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

echo "== SUNDIALS ODE checks"
"$build/reproduce/ode/cgcm-ode-checks" --out "$out/ode" $([ "$profile" = quick ] && echo --quick)

echo "== What accuracy costs in time (profile $profile)"
CGCM_BUILD="$build" "$root/reproduce/accuracy/run.sh" "$out/accuracy" $([ "$profile" = quick ] && echo --quick)

echo "== DEM runs of the gas-free scenes (reproduce/scenes/dem) and their renderings"
mkdir -p "$out/runs" "$out/snapshots"
for scene in "$root"/reproduce/scenes/dem/*.toml; do
  name=$(basename "$scene" .toml)
  "$build/cgcm" run "$scene" --out "$out/runs/$name" --force --quiet
  if command -v xvfb-run >/dev/null 2>&1; then
    xvfb-run -a "$root/figures/render_snapshot.py" "$out/runs/$name" "$out/snapshots/$name.png" \
      || echo "rendering $name failed (needs python3-vtk9 and xvfb)"
  fi
done

echo "reproduce: outputs in $out"
echo "  open a run in ParaView: paraview $out/runs/granular_gas_phi0.3/particles.pvd"
