#!/usr/bin/env bash
# Throughput and memory against N (issue 14) through `cgcm run`, side by side with LIGGGHTS 3.8
# from the same start state (bench/liggghts/side_by_side.py): the cooling granular gas of
# reproduce/scenes/dem/granular_gas_phi0.3.toml (friction, rotation, random start at phi = 0.3,
# 0.2 m/s rms) in boxes of 26, 40 and 56 d (10.1 k, 36.7 k and 100.6 k particles). LIGGGHTS when
# one is at hand (`liggghts` on PATH, or LIGGGHTS_CHROOT=ROOT for bench/liggghts/chroot.sh).
#   bench/n_scaling.sh [BUILD=build] [reps=3] [duration_s=5e-4]
set -euo pipefail
build=${1:-build}
here=$(cd "$(dirname "$0")" && pwd)
for side in 26 40 56; do
  python3 "$here/liggghts/side_by_side.py" "$build" "$here/../reproduce/scenes/dem/granular_gas_phi0.3.toml" \
    --set "domain.size=[$side, $side, $side]" --set run.vtk=false --set run.hdf5=false --reps "${2:-3}" --duration "${3:-5e-4}" \
    ${LIGGGHTS_CHROOT:+--liggghts-chroot "$LIGGGHTS_CHROOT"} --label "granular gas, phi = 0.3, ${side}^3 d"
done
