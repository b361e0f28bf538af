#!/usr/bin/env bash
# Dense, enduring contacts (issue 14) through `cgcm run`, side by side with LIGGGHTS 3.8 from the
# same start state (bench/liggghts/side_by_side.py): a random dense packing at phi = 0.6
# (bench/scenes/dense_phi0.6.toml, 30 940 particles, friction and rotation), stepped by cgcm
# with the non-cohesive law, by cgcm with the modified cohesion model at Bo* = 960
# (A^R = 1e-18 J, as the workstation case d75_A1e-18; LIGGGHTS has no equivalent, so its cost is
# given relative to the non-cohesive run) and by LIGGGHTS when one is at hand (`liggghts` on
# PATH, or LIGGGHTS_CHROOT=ROOT for bench/liggghts/chroot.sh).
#   bench/dense_packing.sh [BUILD=build] [reps=3] [duration_s=1e-3]
set -euo pipefail
build=${1:-build}
here=$(cd "$(dirname "$0")" && pwd)
exec python3 "$here/liggghts/side_by_side.py" "$build" "$here/scenes/dense_phi0.6.toml" --reps "${2:-3}" \
  --duration "${3:-1e-3}" --variant "Bo*=960" 'effects.cohesion="modified"' material.A_real=1e-18 \
  ${LIGGGHTS_CHROOT:+--liggghts-chroot "$LIGGGHTS_CHROOT"} --label "dense packing, phi = 0.6"
