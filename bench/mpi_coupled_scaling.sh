#!/usr/bin/env bash
# Strong scaling of the coupled CFD-DEM step over the domain decomposition (issue 15), through
# bench/programs/coupled_scene (a scene through simulation::Simulation, the interface `cgcm
# run` steps): serial (FFT-PCG, no halo), distributed on 1 rank (MpiHalo, gas blocks, hypre)
# and on 2 ranks, alternated run by run (the machine is shared and noisy); prints the median
# particle-steps/s of each, the ratios to serial, and the cost split of the last run of each.
#   bench/mpi_coupled_scaling.sh [BUILD] [SCENE=workstation Fr_p 65, phi 0.3] [ADVANCES=30] [REPS=3]
set -euo pipefail
build=${1:-build}
scene=${2:-reproduce/scenes/workstation/d75_g2.45_phi0.3.toml}
adv=${3:-30}
reps=${4:-3}
exe="$build/bench/programs/coupled_scene"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
declare -A rates split
for r in $(seq "$reps"); do
  for mode in serial mpi1 mpi2; do
    case $mode in
      serial) out=$("$exe" "$scene" "$adv") ;;
      mpi1) out=$(mpiexec -n 1 "$exe" "$scene" "$adv") ;;
      mpi2) out=$(mpiexec -n 2 --bind-to core "$exe" "$scene" "$adv") ;;
    esac
    rate=$(sed -n 's/^particle-steps\/s \([0-9.e+-]*\).*/\1/p' <<<"$out")
    rates[$mode]+="$rate "
    split[$mode]=$(grep '^split' <<<"$out")
    echo "rep $r $mode: $(grep -E '^particle-steps' <<<"$out")"
  done
done
for mode in serial mpi1 mpi2; do echo "$mode ${split[$mode]}"; done
python3 - "${rates[serial]}" "${rates[mpi1]}" "${rates[mpi2]}" <<'PY'
import statistics, sys
s, o, t = ([float(x) for x in a.split()] for a in sys.argv[1:4])
med = statistics.median
print(f"median particle-steps/s: serial {med(s):.3e}, 1 rank {med(o):.3e} ({med(o)/med(s):.3f} x serial), "
      f"2 ranks {med(t):.3e} ({med(t)/med(s):.2f} x serial, {med(t)/med(o):.2f} x 1 rank)")
print("per repetition, 2 ranks / serial:", " ".join(f"{b/a:.2f}" for a, b in zip(s, t)))
PY
