#!/usr/bin/env bash
# Cost of the CFD-DEM coupled step through the user interface (issue 14): `cgcm run` on the
# workstation fluidization scenes (d = 75 um, Fr_p = 65, <phi> = 0.1 and 0.3), each timed run
# starting (--start-from) from a short warm-up run, so the cost split is that of a fluidized
# state, not of the particles at rest. Prints, per run, the wall time and summary.json's cost
# split: outside = (mapping + gas + interpolation) / wall_s, the share of the wall time spent
# outside the DEM.
#
#   bench/coupled_step.sh [BUILD]                        # BUILD/cgcm alone
#   CGCM_BEFORE=/tmp/cgcm-before bench/coupled_step.sh   # old vs new, alternated A B A B
#
# Environment: REPS (2) repetitions of the alternation, WARMUP (0.5) and DURATION_PHI01 (1.5),
# DURATION_PHI03 (0.5) in tau_p^St, OUT (BUILD/bench-results/coupled_step). The machines are
# shared and noisy: compare runs of one invocation only (each repetition is reported).
set -euo pipefail
build=${1:-build}
new="$build/cgcm"
before=${CGCM_BEFORE:-}
reps=${REPS:-2}
warmup=${WARMUP:-0.5}
out=${OUT:-$build/bench-results/coupled_step}
here=$(cd "$(dirname "$0")/.." && pwd)
scenes=("$here/reproduce/scenes/workstation/d75_g9.81_phi0.1.toml" "$here/reproduce/scenes/workstation/d75_g9.81_phi0.3.toml")
durations=("${DURATION_PHI01:-1.5}" "${DURATION_PHI03:-0.5}")
mkdir -p "$out"
table="$out/results.tsv"
printf 'scene\tbinary\trep\twall_s\tdem_s\tmapping_s\tgas_s\tinterpolation_s\toutside\n' > "$table"

# one line of the table from a run's summary.json
report() {
  python3 - "$1" "$2" "$3" "$4" <<'EOF' | tee -a "$table"
import json, sys
summary, scene, binary, rep = sys.argv[1:]
s = json.load(open(summary))
c = s["gas"]["cost_s"]
outside = (c["mapping"] + c["gas"] + c["interpolation"]) / s["wall_s"]
print(f"{scene}\t{binary}\t{rep}\t{s['wall_s']:.2f}\t{c['dem']:.2f}\t{c['mapping']:.2f}\t{c['gas']:.3f}\t{c['interpolation']:.2f}\t{outside:.3f}")
EOF
}

binaries=("new:$new")
[ -n "$before" ] && binaries=("before:$before" "new:$new")
for k in 0 1; do
  scene=${scenes[$k]}
  name=$(basename "$scene" .toml)
  start="$out/$name.warmup"
  "$new" run "$scene" --set run.duration="$warmup" --set run.snapshot_interval="$warmup" --out "$start" --force --quiet > /dev/null
  for rep in $(seq 1 "$reps"); do
    for b in "${binaries[@]}"; do
      label=${b%%:*}
      exe=${b#*:}
      dir="$out/$name.$label.$rep"
      "$exe" run "$scene" --start-from "$start" --set run.duration="${durations[$k]}" \
        --set run.snapshot_interval="${durations[$k]}" --out "$dir" --force --quiet > /dev/null
      report "$dir/summary.json" "$name" "$label" "$rep"
    done
  done
done
echo "results: $table"
