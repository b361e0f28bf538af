#!/usr/bin/env bash
# `mpirun -n N cgcm run` of a Lees-Edwards scene (issue 15), end to end: the sheared granular
# gas of reproduce/scenes/shear/shear_phi0.3.toml (~990 particles, gamma_dot = 1000 1/s, no
# gas), cut to 1.5 ms (~2000 steps, 6 HDF5 snapshots):
#  - 2 processes run it to the end on a grid that leaves x, the flow direction, uncut;
#    the final kinetic energies, mass and momentum agree with the serial run to 1e-9
#    relative (a DEM run without a pressure solve: they differ by the order of the force sums
#    only; measured 1e-12), and the image offset at the end is the serial run's, bit for bit;
#  - every snapshot carries the /shear group (Lees-Edwards record), and the serial
#    cgcm-analyze gives the serial run's tables to 1e-8 of each column's largest value
#    (measured 4e-10);
#  - a run stopped on 2 processes resumes on 3 (N -> M), and a serial run's checkpoint
#    resumes on 2, both finishing like the serial run;
#  - `cgcm info --ranks 8` plans the grid with x uncut (1 x 2 x 4, where an unsheared cube
#    gets 2 x 2 x 2).
#   mpirun_shear_test.sh CGCM CGCM_ANALYZE MPIEXEC SCENE WORK
set -uo pipefail
cgcm=$1 analyze=$2 mpiexec=$3 scene=$4 work=$5
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0
source "$here/mpirun_lib.sh"
opts=(--quiet --set run.duration=0.0015 --set run.hdf5=true)

"$cgcm" run "$scene" --out serial "${opts[@]}" >/dev/null || { echo "FAIL serial run"; exit 1; }
out=$("$mpiexec" -n 2 "$cgcm" run "$scene" --out mpi2 "${opts[@]}" 2>&1); rc=$?
echo "$out"
check "2 processes run the sheared scene to its end" "test $rc -eq 0 && test \"\$(field mpi2 \"s['status']\")\" = finished"
check "the summary counts 2 processes and every particle" \
  "test \"\$(field mpi2 \"s['processes']\")\" = 2 && test \"\$(field mpi2 \"s['particles']\")\" = \"\$(field serial \"s['particles']\")\""
check "particles changed process" "test \"\$(field mpi2 \"s['traffic']['migrated_particles'] > 0\")\" = True"
close serial mpi2 1e-9
check "the final energies, mass and momentum are the serial run's to 1e-9" "close serial mpi2 1e-9 >/dev/null"
check "the final image offset is the serial run's" \
  "test \"\$(field mpi2 \"repr(s['shear']['offset_final_m'])\")\" = \"\$(field serial \"repr(s['shear']['offset_final_m'])\")\""
check "the summary's shear series (T, p, tau per snapshot) is the serial run's to 1e-9" \
  "python3 -c \"
import json, sys
a, b = (json.load(open(d + '/summary.json'))['shear']['series'] for d in ('serial', 'mpi2'))
ok = len(a) == len(b) > 0 and all(abs(x[k] - y[k]) <= 1e-9 * max(abs(x[k]), 1e-30) for x, y in zip(a, b) for k in x if isinstance(x[k], float))
sys.exit(0 if ok else 1)\""
check "the snapshots are the serial run's" "test \"\$(ls mpi2/hdf5)\" = \"\$(ls serial/hdf5)\" && test -n \"\$(ls mpi2/hdf5)\""
# the /shear group's attributes are named in the object headers: a byte search finds them
check "every snapshot carries the Lees-Edwards record (/shear)" \
  "for f in mpi2/hdf5/*.h5; do grep -q temperature_local \"\$f\" && grep -q layer_mean_cx \"\$f\" || exit 1; done"
"$analyze" serial --out an_serial --no-vti --min-count 1 >/dev/null 2>&1
"$analyze" mpi2 --out an_mpi2 --no-vti --min-count 1 >/dev/null 2>&1
check "cgcm-analyze reads the collective snapshots and gives the serial tables to 1e-8" \
  "python3 '$here/compare_tables.py' an_serial an_mpi2 1e-8"

"$mpiexec" -n 2 "$cgcm" run "$scene" --out resumed "${opts[@]}" --max-steps 1000 >/dev/null 2>&1
check "a sheared run stopped on 2 processes" "test \"\$(field resumed \"s['status']\")\" = stopped"
"$mpiexec" -n 3 "$cgcm" run "$scene" --out resumed "${opts[@]}" --resume >/dev/null 2>&1; rc=$?
check "resumes on 3 and finishes like the serial run" \
  "test $rc -eq 0 && test \"\$(field resumed \"s['status']\")\" = finished && test \"\$(field resumed \"s['resumed_at']['step']\")\" = 1000 && close serial resumed 1e-9 >/dev/null"
"$cgcm" run "$scene" --out from_serial "${opts[@]}" --max-steps 1000 >/dev/null 2>&1
"$mpiexec" -n 2 "$cgcm" run "$scene" --out from_serial "${opts[@]}" --resume >/dev/null 2>&1; rc=$?
check "a serial sheared run's checkpoint resumes on 2 processes" "test $rc -eq 0 && close serial from_serial 1e-9 >/dev/null"

info=$("$cgcm" info "$scene" --ranks 8 2>&1)
check "cgcm info --ranks 8 plans a grid with x uncut" "grep -q '8 ranks as 1 x 2 x 4' <<<\"\$info\" && grep -q 'x uncut' <<<\"\$info\""
exit $fail
