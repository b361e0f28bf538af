#!/usr/bin/env bash
# `make reproduce`: regenerates everything that can be regenerated today into
# reproduce/output/ (CSV tables with commented headers, PNG plots where gnuplot exists).
#   closures/  Table 1 (computed vs printed) and the Table 2 model curves of Figs. 3-17
#   ode/       SUNDIALS checks of the closed PTE and two-fluid ODEs (reproduce/ode/README.md)
#   accuracy/  what accuracy costs in time: DEM time step, softening, skin (reproduce/accuracy/README.md)
#   runs/, snapshots/  the gas-free scenes of reproduce/scenes/dem, run and rendered
#   shear/      (workstation and paper) sheared boxes against Table 2 (reproduce/shear/run_shear.py)
#   <profile>/  the fluidization runs of the profile, their analysis tables, index.json,
#               the accuracy-cost table, cgcm fit and cgcm figures (reproduce/profiles/README.md)
# PROFILE=quick (default: ~10 minutes on 2 cores, measured: 9 min 11 s), workstation (hours; the complete accuracy
# sweeps too) or paper (Table 1 sizes: prints its cost, writes one Slurm batch script per case and
# stops unless CGCM_PAPER_PROFILE=run).
# `full` is the old name of workstation. Resumable: finished runs and analyses are kept.
set -euo pipefail
build=${1:-build}
profile=${PROFILE:-quick}
case "$profile" in
  quick|workstation|paper) ;;
  full) profile=workstation ;;
  *) echo "PROFILE must be quick, workstation or paper, not '$profile'" >&2; exit 2;;
esac
sweeps=$([ "$profile" = quick ] && echo --quick || true)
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
"$build/reproduce/ode/cgcm-ode-checks" --out "$out/ode" $sweeps

echo "== What accuracy costs in time (profile $profile)"
CGCM_BUILD="$build" "$root/reproduce/accuracy/run.sh" "$out/accuracy" $sweeps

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

echo "== Analysis pipeline on a DEM run: snapshots -> per-cell fields -> (phi, T, div u_s) bins -> p"
# A cooling granular gas (phi = 0.3, no gas phase) with 20 snapshots, analysed on a 3 d
# mapping mesh; p/(rho_s T) per bin beside eq. (3.5) (the Fig. 3(b) comparison, here for a
# granular gas rather than a fluidized suspension).
gg="$out/runs/granular_gas_phi0.3_pipeline"
"$build/cgcm" run "$root/reproduce/scenes/dem/granular_gas_phi0.3.toml" --out "$gg" --force --quiet \
  --set run.duration=2e-2 --set run.snapshot_interval=1e-3
"$build/cgcm-analyze" "$gg" --mesh 3 --out "$out/analysis/granular_gas_phi0.3" --overwrite
if command -v gnuplot >/dev/null 2>&1; then
  gnuplot <<GP
set datafile separator ','
set terminal pngcairo size 800,600 noenhanced
set output '$out/analysis/granular_gas_phi0.3/pressure_vs_phi.png'
set title 'p/(rho_s T) per (phi, T) bin of a cooling granular gas vs eq. (3.5)'
set xlabel 'phi'
set ylabel 'p / (rho_s T)'
set logscale y
set xrange [0:0.6]
set key top left
set grid
plot '$out/analysis/granular_gas_phi0.3/pressure.csv' using 3:12:13 with yerrorbars pt 7 title 'cgcm-analyze bins', \
     '$out/closures/fig03b_pressure.csv' using 1:2 with lines lw 2 title 'eq. (3.5)'
GP
fi

echo "== Fluidization runs of the $profile profile -> analysis -> index.json -> fit, figures"
profile_rc=0
python3 "$root/reproduce/profile.py" "$profile" --build "$build" --out "$out/$profile" || profile_rc=$?

shear_rc=0
if [ "$profile" != quick ]; then  # ~15 core-minutes; the quick profile leaves it out for time
  echo "== Beyond the paper: homogeneous simple shear (Lees-Edwards) against Table 2"
  python3 "$root/reproduce/shear/run_shear.py" "$build" "$out/shear" || shear_rc=$?
fi

echo "reproduce: outputs in $out"
echo "  open a run in ParaView: paraview $out/runs/granular_gas_phi0.3/particles.pvd"
[ $profile_rc -ne 0 ] && exit $profile_rc
exit $shear_rc
