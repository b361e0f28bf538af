#!/usr/bin/env bash
# `mpirun -n 2 cgcm run SCENE --max-steps K`, then `--resume` on 2 processes: the same run as
# the uninterrupted 2-process one, bit for bit (issue 15; the checkpoint holds every
# process's exact state and the resume restores it without a rebuild):
#  - the tiny gas-fluidized scene (~590 particles, 4 x 4 x 12 gas cells) stopped at step 700,
#    between snapshots (500, 1050): summary.json says the resume was
#    exact, the final budgets are equal (JSON holds doubles to the last bit), and every
#    particle snapshot after the resume (positions and every point array: id, radius,
#    velocity, angular velocity, force, coordination number, material) and every gas field
#    snapshot (phi, u_g, p_g) are equal value for value to the uninterrupted run's;
#  - the same checkpoint resumed on 3 processes goes through the rebuild (exact false) and
#    finishes like the uninterrupted run to round-off (1e-6 relative, the pressure tolerance);
#  - a bed gathered in the lower half moves its cut planes at the first snapshot; stopped
#    after that and resumed on 2, it goes on on the moved planes bit for bit;
#  - a Lees-Edwards scene (reproduce/scenes/shear/shear_phi0.3.toml, 0.6 ms) stopped and
#    resumed on 2: the final budgets, the final image offset and every whole-box shear record
#    after the resume equal;
#  - the same stress-controlled ([shear] stress = 0: it brakes), stopped between two control
#    updates: resumed on 2 bit for bit, on 3 with the controlled rate carried on.
#   mpirun_exact_resume_test.sh CGCM MPIEXEC SCENE SHEAR_SCENE WORK
set -uo pipefail
cgcm=$1 mpiexec=$2 scene=$3 shear=$4 work=$5
lib=$(cd "$(dirname "$0")" && pwd)/mpirun_lib.sh
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0
source "$lib"
run() { "$mpiexec" -n "$1" "$cgcm" run "${@:2}" --quiet >/dev/null 2>&1; }
same_budgets() {  # the final budgets equal bit for bit; with shear, the final offset and each record
  # of the resumed run (its series starts at the resume) equal to the uninterrupted run's of that step
  python3 - "$1" "$2" <<'PY'
import json, sys
a, b = (json.load(open(f"{d}/summary.json")) for d in sys.argv[1:3])
same = a["budget_final"] == b["budget_final"]
if "shear" in a:
    at = {e["step"]: e for e in a["shear"]["series"]}
    same = same and a["shear"]["offset_final_m"] == b["shear"]["offset_final_m"] and len(b["shear"]["series"]) > 1
    same = same and all(at.get(e["step"]) == e for e in b["shear"]["series"])
if not same:
    print(a["budget_final"], b["budget_final"], sep="\n")
sys.exit(0 if same else 1)
PY
}
same_vtk() {  # every snapshot from step $3 on: points and every array equal value for value
  /usr/bin/python3 - "$1" "$2" "$3" <<'PY'
import sys, xml.etree.ElementTree as ET
from pathlib import Path
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
a_dir, b_dir, first = Path(sys.argv[1]), Path(sys.argv[2]), int(sys.argv[3])
def series(run, name):
    return [(float(d.get("timestep")), run / d.get("file")) for d in ET.parse(run / name).getroot().findall(".//DataSet")]
def read(path):
    r = vtk.vtkXMLPPolyDataReader() if path.suffix == ".pvtp" else vtk.vtkXMLPImageDataReader()
    r.SetFileName(str(path))
    r.Update()
    return r.GetOutput()
def step(path):
    return int(path.stem.split("_")[-1])
compared = 0
for name in ("particles.pvd", "fields.pvd"):
    sa, sb = series(a_dir, name), series(b_dir, name)
    assert [t for t, _ in sa] == [t for t, _ in sb], f"{name}: other snapshot times"
    for (_, fa), (_, fb) in zip(sa, sb):
        if step(fa) < first:
            continue
        da, db = read(fa), read(fb)
        if name == "particles.pvd":
            ia, ib = (np.argsort(vtk_to_numpy(d.GetPointData().GetArray("id"))) for d in (da, db))
            pa, pb = (vtk_to_numpy(d.GetPoints().GetData()) for d in (da, db))
            assert np.array_equal(pa[ia], pb[ib]), f"{fb}: positions differ"
            data_a, data_b, order_a, order_b = da.GetPointData(), db.GetPointData(), ia, ib
        else:
            data_a, data_b, order_a, order_b = da.GetCellData(), db.GetCellData(), slice(None), slice(None)
        assert data_a.GetNumberOfArrays() == data_b.GetNumberOfArrays() > 0, fb
        for k in range(data_a.GetNumberOfArrays()):
            n = data_a.GetArrayName(k)
            x, y = vtk_to_numpy(data_a.GetArray(n))[order_a], vtk_to_numpy(data_b.GetArray(n))[order_b]
            assert x.dtype == y.dtype and np.array_equal(x, y), f"{fb}: {n} differs"
        compared += 1
assert compared >= 4, f"only {compared} snapshots compared"
print(f"{compared} snapshots equal")
PY
}

# the tiny gas-fluidized scene: uninterrupted, and stopped at step 700 then resumed
run 2 "$scene" --out full || { echo "FAIL the uninterrupted 2-process run"; exit 1; }
run 2 "$scene" --out stopped --max-steps 700
check "a run stopped on 2 processes at step 700" "test \"\$(field stopped \"s['status']\")\" = stopped"
cp -r stopped on3
run 2 "$scene" --out stopped --resume; rc=$?
check "resumed on 2: finished, the resume exact" \
  "test $rc -eq 0 && test \"\$(field stopped \"(s['status'], s['resumed_at']['exact'], s['processes'])\")\" = \"('finished', True, 2)\""
check "the final budgets are the uninterrupted run's, bit for bit" "same_budgets full stopped"
check "every snapshot after the resume is the uninterrupted run's, every value equal" "same_vtk full stopped 700"
run 3 "$scene" --out on3 --resume; rc=$?
check "resumed on 3: through a rebuild (not exact), finishing like the uninterrupted run to 1e-6" \
  "test $rc -eq 0 && test \"\$(field on3 \"(s['status'], s['resumed_at']['exact'])\")\" = \"('finished', False)\" && close full on3"

# a bed gathered in the lower half: the planes move at the first snapshot (step 500); stopped
# after it, resumed on the moved planes
lower_bed "$scene"
run 2 lower.toml --out lower_full
run 2 lower.toml --out lower --max-steps 800
check "the uneven bed moved its planes before step 800" \
  "test \"\$(field lower \"(s['status'], len(s['load']['rebalances']))\")\" = \"('stopped', 1)\""
run 2 lower.toml --out lower --resume; rc=$?
check "resumed on its moved planes, exact, equal to the uninterrupted run bit for bit" \
  "test $rc -eq 0 && test \"\$(field lower \"s['resumed_at']['exact']\")\" = True && same_budgets lower_full lower && same_vtk lower_full lower 800"

# a Lees-Edwards scene
sh=(--set run.duration=6e-4 --set run.snapshot_interval=1.5e-4)
run 2 "$shear" --out shear_full "${sh[@]}"
run 2 "$shear" --out shear --max-steps 333 "${sh[@]}"
run 2 "$shear" --out shear --resume "${sh[@]}"; rc=$?
check "a sheared run stopped and resumed on 2: exact, final budgets and shear records bit for bit" \
  "test $rc -eq 0 && test \"\$(field shear \"(s['status'], s['resumed_at']['exact'], len(s['shear']['series']) > 2)\")\" = \"('finished', True, True)\" && same_budgets shear_full shear"

# stress-controlled (no stress applied: the box brakes from 1000 to ~660 1/s), stopped at a
# step between two control updates (333 = 7 x 47 + 4): on 2 exact, on 3 the rate carried on
# (not reset to the scene's start: that would end near 740 1/s)
sc=("${sh[@]}" --set shear.stress=0.0 --set shear.plate_mass=0.005 --set shear.control_interval=7)
run 2 "$shear" --out ctl_full "${sc[@]}"
run 2 "$shear" --out ctl --max-steps 333 "${sc[@]}"
run 2 "$shear" --out ctl --resume "${sc[@]}"; rc=$?
check "a stress-controlled sheared run stopped and resumed on 2: exact, the rates bit for bit" \
  "test $rc -eq 0 && test \"\$(field ctl \"(s['status'], s['resumed_at']['exact'])\")\" = \"('finished', True)\" && same_budgets ctl_full ctl"
run 2 "$shear" --out ctl3 --max-steps 333 "${sc[@]}"
run 3 "$shear" --out ctl3 --resume "${sc[@]}"; rc=$?
check "resumed on 3, it keeps the controlled rate (final rate within 1e-3 of the uninterrupted run's, which braked below 0.8 of the start)" \
  "test $rc -eq 0 && python3 -c \"
import json, sys
a, b = (json.load(open(d + '/summary.json'))['shear']['series'][-1]['rate_1_s'] for d in ('ctl_full', 'ctl3'))
sys.exit(0 if a < 800 and abs(a - b) <= 1e-3 * a else 1)\""
exit $fail
