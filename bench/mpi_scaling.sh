#!/usr/bin/env bash
# Strong scaling of the DEM over the domain decomposition (issue 15), through
# bench/programs/dem_gas_scene (the LIGGGHTS comparison scene, bench/liggghts/gas.in):
# serial, the MpiHalo at 1 rank (the price of the halo itself) and 2 ranks, alternated run
# by run (the machine is shared and noisy); prints the median particle-steps/s of each and
# the ratios to the serial run of the same repetitions.
#   bench/mpi_scaling.sh [BUILD] [n_side=46] [phi=0.3] [reps=3] [blocks=4]
set -euo pipefail
build=${1:-build}
ns=${2:-46}
phi=${3:-0.3}
reps=${4:-3}
blocks=${5:-4}
exe="$build/bench/programs/dem_gas_scene"
d=75e-6
dt=7.52e-7                                   # cgcm's recommended step at 1 m/s (compare.py)
skin=$(python3 -c "print(0.3 * $d)")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
declare -A rates
for r in $(seq "$reps"); do
  for mode in serial halo1 mpi2; do
    case $mode in
      serial) out=$("$exe" "$ns" "$phi" "$dt" "$skin" "$blocks") ;;
      halo1) out=$("$exe" "$ns" "$phi" "$dt" "$skin" "$blocks" halo) ;;
      mpi2) out=$(mpiexec -n 2 --bind-to core "$exe" "$ns" "$phi" "$dt" "$skin" "$blocks") ;;
    esac
    rate=$(sed -n 's/^particle-steps\/s \([0-9.e+-]*\).*/\1/p' <<<"$out")
    rates[$mode]+="$rate "
    echo "rep $r $mode: $(grep -E '^particle-steps' <<<"$out")"
  done
done
python3 - "${rates[serial]}" "${rates[halo1]}" "${rates[mpi2]}" <<'PY'
import statistics, sys
s, h, m = ([float(x) for x in a.split()] for a in sys.argv[1:4])
med = statistics.median
print(f"median particle-steps/s: serial {med(s):.3e}, MpiHalo 1 rank {med(h):.3e} ({med(h)/med(s):.3f} x serial), "
      f"2 ranks {med(m):.3e} ({med(m)/med(s):.2f} x serial)")
print("per repetition, 2 ranks / serial:", " ".join(f"{b/a:.2f}" for a, b in zip(s, m)),
      "; 1-rank halo / serial:", " ".join(f"{b/a:.3f}" for a, b in zip(s, h)))
PY
