#!/usr/bin/env bash
# Two cgcm binaries on the states of the quick profile, alternated (issue 14): each run of a
# finished quick profile continues from its final checkpoint (`cgcm run --start-from`, the
# particles of that state, springs from zero, fresh gas) for STEPS DEM steps, with the old
# and the new binary in turn, REPS times. Prints per run the particle-steps/s of each, the
# median ratio new/old, and whether the final budgets of summary.json (energies, momentum,
# mass) are equal number for number: a speed change meant to be bit for bit must say "same".
# These are the states whose cost is the quick profile's wall time (dilute clusters, a slug,
# cohesive agglomerates, a static clump), not a start from rest.
#
#   bench/quick_states.sh OLD_CGCM NEW_CGCM [QUICK_OUT=reproduce/output/quick]
#
# Environment: STEPS (20000), REPS (3), OUT (a temporary folder). The machines are shared
# and noisy: compare the two binaries of one invocation only.
set -euo pipefail
old=${1:?usage: bench/quick_states.sh OLD_CGCM NEW_CGCM [QUICK_OUT]}
new=${2:?usage: bench/quick_states.sh OLD_CGCM NEW_CGCM [QUICK_OUT]}
here=$(cd "$(dirname "$0")/.." && pwd)
quick=${3:-$here/reproduce/output/quick}
steps=${STEPS:-20000}
reps=${REPS:-3}
out=${OUT:-$(mktemp -d)}
[ -f "$quick/index.json" ] || { echo "bench/quick_states.sh: no finished quick profile in $quick (make reproduce)" >&2; exit 2; }

python3 - "$old" "$new" "$quick" "$steps" "$reps" "$out" <<'EOF'
import json, statistics, subprocess, sys
from pathlib import Path

old, new, quick, steps, reps, out = sys.argv[1], sys.argv[2], Path(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5]), Path(sys.argv[6])
index = json.loads((quick / "index.json").read_text())
print(f"{'run':<24} {'old [p-s/s]':>12} {'new [p-s/s]':>12} {'new/old':>8}  budgets")
for run in index["runs"]:
    name = run["name"]
    run_dir = quick / "runs" / name
    summary = json.loads((run_dir / "summary.json").read_text())
    scene = run_dir / summary["scene"]["effective"]  # the scene as run, its overrides applied
    rates, budgets = {"old": [], "new": []}, {"old": [], "new": []}
    for rep in range(reps):
        for label, exe in (("old", old), ("new", new)):
            d = out / f"{name}.{label}.{rep}"
            cmd = [exe, "run", str(scene), "--start-from", str(run_dir / "checkpoint.h5"),
                   "--max-steps", str(steps), "--set", "run.vtk=false", "--set", "run.hdf5=false",
                   "--out", str(d), "--force", "--quiet"]
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            s = json.loads((d / "summary.json").read_text())
            rates[label].append(s["particle_steps_per_s"])
            budgets[label].append(s["budget_final"])
    ratio = statistics.median(n / o for n, o in zip(rates["new"], rates["old"]))
    same = all(b == budgets["old"][0] for b in budgets["old"] + budgets["new"])
    print(f"{name:<24} {statistics.median(rates['old']):12.4g} {statistics.median(rates['new']):12.4g} {ratio:8.3f}  "
          f"{'same' if same else 'DIFFER'}", flush=True)
print(f"(medians of {reps} alternated repetitions of {steps} steps; folders: {out})")
EOF
