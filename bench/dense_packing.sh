#!/usr/bin/env bash
# Dense, enduring contacts (issue 14) through `cgcm run`, the way a user runs it, side by side
# with LIGGGHTS 3.8 from the same start state.
#
# A random dense packing at phi = 0.6 (bench/scenes/dense_phi0.6.toml, 30 940 particles,
# friction and rotation) is built once by cgcm and written out by
# build/bench/programs/checkpoint_particles as a cgcm particle list (CSV, 17 digits) and a
# LIGGGHTS data file: positions and velocities, no spins, no history. From that one state run,
# alternated run by run (the order flips every repetition):
#   plain     cgcm, the non-cohesive law;
#   cohesive  cgcm with the modified cohesion model at Bo* = 960 (A^R = 1e-18 J, as the
#             workstation case d75_A1e-18); LIGGGHTS has no equivalent, so its cost is
#             reported relative to the non-cohesive run;
#   LIGGGHTS  bench/liggghts/dense.in (pair gran hertz tangential history, nve/sphere, the
#             same dt, skin 0.3 d, the same number of steps), when a LIGGGHTS is at hand:
#             `liggghts` on PATH or LIGGGHTS_CHROOT=ROOT (bench/liggghts/chroot.sh).
# Per run: the stepping rate (cgcm: summary.json's particle_steps_per_s; LIGGGHTS: its "Loop
# time" of the timed steps), the whole-process CPU rate (N steps / (user + sys), which sharing
# the cores does not change, while sharing the caches does), peak RSS, and the translational
# kinetic energy at the end (the two codes step the same physics: it agrees to a few per cent
# after a thousand steps of a chaotic packing). Medians and ratios at the end; pause long
# background jobs first.
#   bench/dense_packing.sh [BUILD=build] [reps=3] [duration_s=1e-3]
set -euo pipefail
build=${1:-build}
reps=${2:-3}
duration=${3:-1e-3}
here=$(cd "$(dirname "$0")" && pwd)
cgcm="$build/cgcm"
export_particles="$build/bench/programs/checkpoint_particles"
[ -x "$export_particles" ] || { echo "dense_packing.sh: build $export_particles first (cmake --build $build --target checkpoint_particles)" >&2; exit 2; }
out=$(mktemp -d /tmp/cgcm-dense-XXXX)
trap 'rm -rf "$out"' EXIT
scene="$here/scenes/dense_phi0.6.toml"
"$cgcm" run "$scene" --out "$out/start" --quiet --set run.duration=1e-5 >/dev/null
"$export_particles" "$out/start/checkpoint.h5" "$out/start.csv" "$out/start.data"
# the same scene started from the particle list
python3 - "$scene" "$out/file.toml" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
start = '[initial]\nkind = "file"\nfile = "start.csv"\n'
text, n = re.subn(r"\[initial\]\n(?:[^\[\n][^\n]*\n|\n)*", start + "\n", text)
assert n == 1, "no [initial] table in the scene"
open(sys.argv[2], "w").write(text)
PY
liggghts=()
if [ -n "${LIGGGHTS_CHROOT:-}" ]; then
  liggghts=("$here/liggghts/chroot.sh" -C "$LIGGGHTS_CHROOT" -b "$out" -b "$here/liggghts" -- liggghts)
elif command -v liggghts >/dev/null; then
  liggghts=(liggghts)
fi
variants=(plain cohesive)
[ ${#liggghts[@]} -gt 0 ] && variants+=(LIGGGHTS)
n=$(grep -c '^[0-9-]' "$out/start.csv")

# run VARIANT: appends "rate cpu_rate rss_kB ke_J" to $out/VARIANT.txt
run() {
  local v=$1 t0 t1 res
  if [ "$v" = LIGGGHTS ]; then
    res=$( { /usr/bin/time -f "TIME %U %S %M" "${liggghts[@]}" -in "$here/liggghts/dense.in" -echo none -log none \
               -var data "$out/start.data" -var dt "$dt" -var skin "$skin" -var steps "$((steps - 1))"; } 2>&1 )
    python3 - "$n" "$steps" >>"$out/$v.txt" <<PY
import re, sys
n, steps = int(sys.argv[1]), int(sys.argv[2])
text = """$res"""
loops = [float(x) for x in re.findall(r"Loop time of ([0-9.eE+-]+) on 1 procs", text)]
u, s, m = re.search(r"TIME ([0-9.]+) ([0-9.]+) (\d+)", text).groups()
ke = float(re.findall(r"^\s+%d\s+%d\s+(\S+)" % (steps, n), text, re.M)[-1])
print(n * (steps - 1) / loops[-1], n * steps / (float(u) + float(s)), m, ke)
PY
  else
    local extra=()
    [ "$v" = cohesive ] && extra=(--set 'effects.cohesion="modified"' --set material.A_real=1e-18)
    res=$( { /usr/bin/time -f "TIME %U %S %M" "$cgcm" run "$out/file.toml" --out "$out/$v" --force --quiet \
               --set run.duration="$duration" "${extra[@]}" >/dev/null; } 2>&1 )
    python3 - "$out/$v/summary.json" >>"$out/$v.txt" <<PY
import json, re, sys
s = json.load(open(sys.argv[1]))
u, t, m = re.search(r"TIME ([0-9.]+) ([0-9.]+) (\d+)", """$res""").groups()
print(s["particle_steps_per_s"], s["particles"] * s["steps"] / (float(u) + float(t)), m,
      s["budget_final"]["kinetic_translational_J"])
PY
  fi
  echo "rep $r $v: $(tail -1 "$out/$v.txt" | awk '{printf "%.3e particle-steps/s stepping, %.3e per CPU-s, peak RSS %d MB, KE %.6e J", $1, $2, $3 / 1024, $4}')"
}

# dt and the number of steps from one short non-cohesive run; LIGGGHTS takes the same
"$cgcm" run "$out/file.toml" --out "$out/probe" --quiet --set run.duration="$duration" >/dev/null
read -r dt steps skin < <(python3 - "$out/probe/summary.json" "$scene" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
d = float(next(l.split("=")[1] for l in open(sys.argv[2]) if l.strip().startswith("d =")))
print(repr(s["dt"]), s["steps"], repr(0.3 * d))  # skin: dem::SystemConfig's skin_fraction 0.3 of d
PY
)
echo "dense packing: $n particles, $steps steps of dt = $dt s, skin $skin m; variants: ${variants[*]}"
for r in $(seq "$reps"); do
  order=("${variants[@]}")
  if [ $((r % 2)) -eq 0 ]; then order=(); for ((i = ${#variants[@]} - 1; i >= 0; i--)); do order+=("${variants[i]}"); done; fi
  for v in "${order[@]}"; do run "$v"; done
done
python3 - "$out" "${variants[@]}" <<'PY'
import statistics, sys
out, variants = sys.argv[1], sys.argv[2:]
rows = {v: [[float(x) for x in l.split()] for l in open(f"{out}/{v}.txt")] for v in variants}
med = lambda v, k: statistics.median(r[k] for r in rows[v])
for v in variants:
    print(f"median {v:9s}: {med(v, 0):.3e} particle-steps/s stepping, {med(v, 1):.3e} per CPU-s, "
          f"peak RSS {med(v, 2) / 1024:.1f} MB, final KE {med(v, 3):.6e} J")
print(f"cohesion (Bo* = 960) costs {med('plain', 0) / med('cohesive', 0):.2f}x the non-cohesive run "
      f"(per repetition: {' '.join(f'{a[0] / b[0]:.2f}' for a, b in zip(rows['plain'], rows['cohesive']))})")
if "LIGGGHTS" in rows:
    per = " ".join(f"{a[0] / b[0]:.2f}" for a, b in zip(rows["plain"], rows["LIGGGHTS"]))
    print(f"cgcm / LIGGGHTS: {med('plain', 0) / med('LIGGGHTS', 0):.2f} stepping (per repetition: {per}), "
          f"{med('plain', 1) / med('LIGGGHTS', 1):.2f} per CPU-s, memory {med('plain', 2) / med('LIGGGHTS', 2):.2f}x; "
          f"final KE differs by {med('plain', 3) / med('LIGGGHTS', 3) - 1:+.2%}")
PY
