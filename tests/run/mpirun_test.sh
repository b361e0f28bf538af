#!/usr/bin/env bash
# `mpirun -n N cgcm run` end to end (issue 15), on the tiny gas-fluidized scene of the
# profile tests (~590 particles, 4 x 4 x 12 gas cells):
#  - 2 processes run it to the end: summary.json says finished, 2 processes, every particle,
#    and its per-process load; the final energy and momentum agree with a serial run to the
#    pressure solver's tolerance (rtol 1e-8: bound 1e-6 relative);
#  - the serial analysis (cgcm-analyze) of the collectively written snapshots gives the serial
#    run's tables to 1e-6 of each column's largest value;
#  - a run stopped on 2 processes resumes on 3 (N -> M), and a serial run's checkpoint
#    resumes on 2, both finishing like the serial run;
#  - its VTK series (particles.pvd -> .pvtp, fields.pvd -> .pvti, a piece per process), read
#    with VTK's readers, is the serial run's dataset (compare_vtk_runs.py: same snapshots,
#    points, ids and arrays; positions, velocities and fields within 1e-6 of their scale;
#    coordination numbers equal in the first snapshot, at most 2 particles apart later), also
#    after the resume on 3 processes; run.vtk = false writes none;
#  - a serial run and a 2-process run start from a 2-process run's checkpoint alike, a serial
#    and a 3-process run from one of its snapshots alike (--start-from);
#  - a bed gathered in the lower half moves its cut planes at the first snapshot (rebalance)
#    and still follows the serial run; --no-balance keeps them;
#  - a state exploding on one process stops every process at one step: summary.json says
#    diverged with that process's message, exit 3; a failed write stops them all with exit 4
#    and summary.json says failed, naming the file and the last checkpoint;
#  - a bad start (an existing run without --force) is one message and exit 2, nothing lost.
#   mpirun_test.sh CGCM CGCM_ANALYZE MPIEXEC SCENE WORK
set -uo pipefail
cgcm=$1 analyze=$2 mpiexec=$3 scene=$4 work=$5
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0
source "$here/mpirun_lib.sh"

"$cgcm" run "$scene" --out serial --quiet >/dev/null || { echo "FAIL serial run"; exit 1; }
out=$("$mpiexec" -n 2 "$cgcm" run "$scene" --out mpi2 --quiet 2>&1); rc=$?
echo "$out"
check "2 processes run the scene to its end" "test $rc -eq 0 && test \"\$(field mpi2 \"s['status']\")\" = finished"
check "the summary gives the halos' traffic per step and the output time" \
  "test \"\$(field mpi2 \"s['traffic']['dem_halo_per_step']['messages']['mean'] > 0 and s['traffic']['gas_cells_per_gas_step']['bytes']['max'] > 0 and 0 < s['output_s'] < s['wall_s']\")\" = True"
check "the summary counts 2 processes, every particle and the per-process load" \
  "test \"\$(field mpi2 \"s['processes']\")\" = 2 && test \"\$(field mpi2 \"s['particles']\")\" = \"\$(field serial \"s['particles']\")\" && test \"\$(field mpi2 \"'max_over_mean' in s['load']['particles']\")\" = True"
check "the output line is printed once" "test \$(grep -c '^cgcm run: finished' <<<\"\$out\") -eq 1"
check "the final energy and momentum are the serial run's to 1e-6" "close serial mpi2 >/dev/null"
check "the snapshots are the serial run's" "test \"\$(ls mpi2/hdf5)\" = \"\$(ls serial/hdf5)\""
check "ParaView opens the 2-process run as the serial one (VTK readers, 1e-6)" \
  "/usr/bin/python3 '$here/compare_vtk_runs.py' serial mpi2 1e-6 2"
check "the summary names particles.pvd for ParaView, no warning about VTK" \
  "test \"\$(field mpi2 \"s['outputs']['paraview']\")\" = mpi2/particles.pvd && test \"\$(field mpi2 \"any('VTK' in w for w in s['warnings'])\")\" = False"
"$mpiexec" -n 2 "$cgcm" run "$scene" --out novtk --quiet --set run.vtk=false --max-steps 600 >/dev/null 2>&1
check "run.vtk = false: no VTK files" "test -d novtk/hdf5 && test ! -e novtk/vtk && test ! -e novtk/particles.pvd"
"$analyze" serial --out an_serial --no-vti --min-count 1 >/dev/null 2>&1
"$analyze" mpi2 --out an_mpi2 --no-vti --min-count 1 >/dev/null 2>&1
check "cgcm-analyze reads the collective snapshots and gives the serial tables to 1e-6" \
  "python3 '$here/compare_tables.py' an_serial an_mpi2 1e-6"

"$mpiexec" -n 2 "$cgcm" run "$scene" --out resumed --quiet --max-steps 1000 >/dev/null 2>&1
check "a run stopped on 2 processes" "test \"\$(field resumed \"s['status']\")\" = stopped"
cp resumed/checkpoint.h5 checkpoint_1000.h5
"$mpiexec" -n 3 "$cgcm" run "$scene" --out resumed --quiet --resume >/dev/null 2>&1; rc=$?
check "resumes on 3 and finishes like the serial run" \
  "test $rc -eq 0 && test \"\$(field resumed \"s['status']\")\" = finished && test \"\$(field resumed \"s['resumed_at']['step']\")\" = 1000 && close serial resumed >/dev/null"
check "the resumed run's VTK series (pieces of 2, then 3 processes) is the serial run's" \
  "/usr/bin/python3 '$here/compare_vtk_runs.py' serial resumed 1e-6 2"
cp checkpoint_1000.h5 resumed/checkpoint.h5
"$mpiexec" -n 2 "$cgcm" run "$scene" --out resumed --quiet --resume >/dev/null 2>&1; rc=$?
check "resumed again from step 1000: the later snapshots are dropped from the indices and rewritten" \
  "test $rc -eq 0 && /usr/bin/python3 '$here/compare_vtk_runs.py' serial resumed 1e-6 2 >/dev/null"
"$cgcm" run "$scene" --out from_serial --quiet --max-steps 1000 >/dev/null 2>&1
"$mpiexec" -n 2 "$cgcm" run "$scene" --out from_serial --quiet --resume >/dev/null 2>&1; rc=$?
check "a serial run's checkpoint resumes on 2 processes" "test $rc -eq 0 && close serial from_serial >/dev/null"

"$cgcm" run "$scene" --out started --quiet --start-from mpi2 --set run.duration=0.01 >/dev/null 2>&1; rc=$?
check "a serial run starts from a 2-process run's checkpoint" \
  "test $rc -eq 0 && test \"\$(field started \"s['started_from']['run_id'] == json.load(open('mpi2/summary.json'))['run_id']\")\" = True"
"$mpiexec" -n 2 "$cgcm" run "$scene" --out started2 --quiet --start-from mpi2 --set run.duration=0.01 >/dev/null 2>&1; rc=$?
check "2 processes start from a 2-process run's checkpoint as the serial run does (record, budgets to 1e-6)" \
  "test $rc -eq 0 && test \"\$(field started2 \"s['started_from'] == json.load(open('started/summary.json'))['started_from'] and s['processes'] == 2\")\" = True && close started started2 >/dev/null"
snap=mpi2/hdf5/$(ls mpi2/hdf5 | sed -n 2p)
"$cgcm" run "$scene" --out snap1 --quiet --start-from "$snap" --set run.duration=0.01 >/dev/null 2>&1
"$mpiexec" -n 3 "$cgcm" run "$scene" --out snap3 --quiet --start-from "$snap" --set run.duration=0.01 >/dev/null 2>&1; rc=$?
check "3 processes start from a snapshot as the serial run does (springs reset, fresh gas)" \
  "test $rc -eq 0 && test \"\$(field snap3 \"s['started_from']['contact_history'] == 'reset' and s['started_from']['gas_state'] == 'fresh'\")\" = True && close snap1 snap3 >/dev/null"

# a bed gathered in the lower half: with even planes one process holds every particle; the run
# moves its z planes at the first snapshot and follows the serial run of the same scene
lower_bed "$scene"
"$cgcm" run lower.toml --out lower_serial --quiet >/dev/null 2>&1
"$mpiexec" -n 2 "$cgcm" run lower.toml --out lower_mpi --quiet >/dev/null 2>&1; rc=$?
check "an uneven bed on 2 processes moves its planes (load 2 -> below 1.3) and follows the serial run" \
  "test $rc -eq 0 && test \"\$(field lower_mpi \"s['load']['rebalances'][0]['before'] > 1.9 and s['load']['rebalances'][0]['after'] < 1.3\")\" = True && close lower_serial lower_mpi >/dev/null"
"$mpiexec" -n 2 "$cgcm" run lower.toml --out lower_fixed --quiet --no-balance >/dev/null 2>&1
check "--no-balance keeps the planes" "test \"\$(field lower_fixed \"'rebalances' not in s['load']\")\" = True"

# a state that explodes on one process: every process stops at the same step, the summary
# says diverged with that process's message, exit 3, the last checkpoint kept as the resume point
mkdir -p div
printf '4e-4,4e-4,4.2e-4,5e-5\n4.3e-4,4e-4,4.2e-4,5e-5\n' >div/pair.csv
printf '[domain]\nsize = [8, 8, 8]\n[material]\nd = 1e-4\nY_soft = 1e6\n[initial]\nkind = "file"\nfile = "pair.csv"\n[time_step]\nrule = "explicit"\ndt = 1e-5\nallow_dt_above_limit = true\n[run]\nduration = 1e-3\n' >div/scene.toml
out=$("$mpiexec" -n 2 "$cgcm" run div/scene.toml --out div/run --quiet 2>&1); rc=$?
fail_before=$fail fail=0
check "a divergence on one process: exit 3, summary 'diverged' with its particle and step, on 2 processes" \
  "test $rc -eq 3 && test \"\$(field div/run \"s['status'] == 'diverged' and 'exploded: speed' in s['error'] and '(process 1)' in s['error'] and s['processes'] == 2\")\" = True && test \$(grep -c 'the run diverged: DEM: particle id' <<<\"\$out\") -eq 1"
# this check once failed on a fresh machine and never here: on a failure, show what it saw
[ "$fail" = 0 ] || { echo "  exit $rc; output:"; sed 's/^/  | /' <<<"$out"; echo "  summary: $(field div/run "s.get('status'), s.get('error'), s.get('processes')")"; }
[ "$fail_before" = 0 ] || fail=1

# a write that fails inside the run (the third snapshot's path taken by a directory): every
# process stops, exit 4, summary.json says failed with the message and the last checkpoint
"$mpiexec" -n 2 "$cgcm" run "$scene" --out blk --quiet --max-steps 700 >/dev/null 2>&1
second=$(ls serial/hdf5 | sed -n 2p) third=$(ls serial/hdf5 | sed -n 3p)
mkdir -p "blk/hdf5/$third.tmp" && touch "blk/hdf5/$third.tmp/x"
"$mpiexec" -n 2 "$cgcm" run "$scene" --out blk --quiet --resume >/dev/null 2>&1; rc=$?
check "a failed write on 2 processes: exit 4, summary 'failed' naming the file and the last checkpoint (the second snapshot's)" \
  "test $rc -eq 4 && test \"\$(field blk \"s['status'] == 'failed' and '$third' in s['error'] and s['checkpoint']['step'] == int('$second'[9:21]) and s['processes'] == 2\")\" = True && test -z \"\$(find blk -name 'summary.json.*')\""

before=$(md5sum mpi2/summary.json)
out=$("$mpiexec" -n 2 "$cgcm" run "$scene" --out mpi2 --quiet 2>&1); rc=$?
check "a bad start is exit 2 with one message, the earlier run kept" \
  "test $rc -eq 2 && test \$(grep -c 'already holds a run' <<<\"\$out\") -eq 1 && test \"\$(md5sum mpi2/summary.json)\" = \"$before\""
exit $fail
