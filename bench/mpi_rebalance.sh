#!/usr/bin/env bash
# The wall-time gain of moving the cut planes (issue 15, parallel::rebalance) on a slugging
# fluidization: the workstation Fr_p = 65, <phi> = 0.3 scene (31.7 k particles) continued on 2
# processes (--start-from) from a run that has slugged (its particles gathered along gravity:
# 1.59 x the mean on one process with even planes), for 0.3 tau_p^St with a snapshot every
# 0.1; with balancing the planes move at the first snapshot, with --no-balance they stay.
# Alternated run by run (the machine is shared and noisy); prints each run's wall time,
# particle-steps/s and summary.json's per-process load, then the median ratio.
#   bench/mpi_rebalance.sh [BUILD] [SLUGGED_RUN] [reps=2]
# SLUGGED_RUN defaults to the workstation profile's Fr65_phi0.3 run directory
# (python3 reproduce/profile.py workstation --only Fr65_phi0.3 makes it).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
from=${2:-$here/reproduce/output/workstation/runs/Fr65_phi0.3}
reps=${3:-2}
scene=$here/reproduce/scenes/workstation/d75_g9.81_phi0.3.toml
[ -f "$from/checkpoint.h5" ] || { echo "bench/mpi_rebalance.sh: no checkpoint in $from (run the workstation profile's Fr65_phi0.3 first)" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
declare -A walls
for r in $(seq "$reps"); do
  for mode in fixed balanced; do
    flag=()
    [ "$mode" = fixed ] && flag=(--no-balance)
    mpiexec -n 2 --bind-to core "$build/cgcm" run "$scene" --start-from "$from" --set run.duration=0.3 \
      --set run.snapshot_interval=0.1 --set run.vtk=false --out "$out/$mode$r" --quiet "${flag[@]}" >/dev/null
    line=$(python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))
r = s['load'].get('rebalances', [])
print(s['wall_s'], f\"rep $r $mode: wall {s['wall_s']:.1f} s, {s['particle_steps_per_s']:.3e} particle-steps/s, largest/mean particles {s['load']['particles']['max_over_mean']:.2f} over the run\",
      f'(planes moved at step {r[0][\"step\"]}: {r[0][\"before\"]:.2f} -> {r[0][\"after\"]:.2f})' if r else '(planes fixed)')
" "$out/$mode$r/summary.json")
    walls[$mode]+="${line%% *} "
    echo "${line#* }"
  done
done
python3 - "${walls[fixed]}" "${walls[balanced]}" <<'PY'
import statistics, sys
f, b = ([float(x) for x in a.split()] for a in sys.argv[1:3])
print(f"median wall: fixed planes {statistics.median(f):.1f} s, balanced {statistics.median(b):.1f} s: "
      f"{statistics.median(f) / statistics.median(b):.2f} x faster with balancing")
PY
