#!/usr/bin/python3
"""Opens a cgcm run directory with VTK's own XML readers (what ParaView uses) and checks
the particle arrays against the run's summary.json. Usage: read_run_with_vtk.py RUN_DIR"""
import json, sys, xml.etree.ElementTree as ET
from pathlib import Path
import vtk
from vtk.util.numpy_support import vtk_to_numpy

run = Path(sys.argv[1])
summary = json.loads((run / "summary.json").read_text())
datasets = ET.parse(run / "particles.pvd").getroot().findall(".//DataSet")
assert len(datasets) == summary["snapshots"], (len(datasets), summary["snapshots"])
last = run / datasets[-1].get("file")
reader = vtk.vtkXMLPolyDataReader()
reader.SetFileName(str(last))
reader.Update()
poly = reader.GetOutput()
n = poly.GetNumberOfPoints()
assert n == summary["particles"], (n, summary["particles"])
pd = poly.GetPointData()
for name in ["id", "radius", "velocity", "angular_velocity", "force", "coordination_number"]:
    assert pd.GetArray(name) is not None, f"missing point array {name}"
v = vtk_to_numpy(pd.GetArray("velocity"))
m = 1500.0 * 4.0 / 3.0 * 3.141592653589793 * vtk_to_numpy(pd.GetArray("radius")) ** 3
ke = 0.5 * (m * (v ** 2).sum(axis=1)).sum()
expected = summary["budget_final"]["kinetic_translational_J"]
assert abs(ke - expected) <= 1e-9 * expected, (ke, expected)
print(f"ok: {n} particles, {len(datasets)} snapshots, kinetic energy {ke:.6g} J matches the summary")
