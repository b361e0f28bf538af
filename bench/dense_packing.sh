#!/usr/bin/env bash
# Dense, enduring contacts (issue 14) through `cgcm run`, the way a user runs it: a random
# dense packing at phi = 0.6 (bench/scenes/dense_phi0.6.toml, 30 940 particles, friction and
# rotation), built once, then stepped from that same state with the non-cohesive law and
# with the modified cohesion model at Bo* = 960 (A^R = 1e-18 J, as the workstation case
# d75_A1e-18), alternated run by run; prints the median particle-steps/s (summary.json) and
# peak resident memory of each, and the cost of cohesion relative to the non-cohesive run.
# LIGGGHTS has no equivalent of the modified cohesion model; its side of the non-cohesive
# comparison is bench/liggghts/ (installing it removes libvtk9-dev on Debian 12, see there).
#   bench/dense_packing.sh [BUILD=build] [reps=3] [duration_s=1e-3]
set -euo pipefail
build=${1:-build}
reps=${2:-3}
duration=${3:-1e-3}
here=$(cd "$(dirname "$0")" && pwd)
cgcm="$build/cgcm"
out=$(mktemp -d /tmp/cgcm-dense-XXXX)
scene="$here/scenes/dense_phi0.6.toml"
"$cgcm" run "$scene" --out "$out/start" --quiet --set run.duration=1e-5 >/dev/null
declare -A rate rss
for r in $(seq "$reps"); do
  for v in plain cohesive; do
    extra=()
    [ "$v" = cohesive ] && extra=(--set 'effects.cohesion="modified"' --set material.A_real=1e-18)
    m=$(/usr/bin/time -f "%M" "$cgcm" run "$scene" --out "$out/$v" --force --quiet --start-from "$out/start" \
          --set run.duration="$duration" "${extra[@]}" 2>&1 >/dev/null | tail -1)
    p=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['particle_steps_per_s'])" "$out/$v/summary.json")
    rate[$v]+="$p "
    rss[$v]+="$m "
    echo "rep $r $v: $p particle-steps/s, peak RSS $((m / 1024)) MB"
  done
done
python3 - "${rate[plain]}" "${rate[cohesive]}" "${rss[plain]}" "${rss[cohesive]}" <<'PY'
import statistics, sys
p, c, mp, mc = ([float(x) for x in a.split()] for a in sys.argv[1:5])
med = statistics.median
print(f"median: non-cohesive {med(p):.3e} particle-steps/s ({med(mp)/1024:.1f} MB), "
      f"Bo* = 960 {med(c):.3e} ({med(mc)/1024:.1f} MB); cohesion costs {med(p)/med(c):.2f}x "
      f"(per repetition: {' '.join(f'{a/b:.2f}' for a, b in zip(p, c))})")
PY
rm -rf "$out"
