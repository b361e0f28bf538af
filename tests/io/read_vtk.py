#!/usr/bin/python3
"""Read a cgcm VTK series back with VTK's XML readers (those ParaView uses) and compare
every array with the values the writer recorded in expected.json.

usage: read_vtk.py DIR   (DIR written by io_vtk_sample)"""
import json
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import vtk

failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


def read_pvd(path):
    root = ET.parse(path).getroot()  # well-formed XML or this raises
    check(root.tag == "VTKFile" and root.get("type") == "Collection", f"{path}: not a VTK collection")
    return [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")]


def array_values(arr):
    n, c = arr.GetNumberOfTuples(), arr.GetNumberOfComponents()
    if c == 1:
        return [arr.GetComponent(i, 0) for i in range(n)]
    return [[arr.GetComponent(i, k) for k in range(c)] for i in range(n)]


def main(d):
    d = Path(d)
    exp = json.loads((d / "expected.json").read_text())

    # particles
    entries = read_pvd(d / "particles.pvd")
    check(len(entries) == len(exp["particles"]), f"particles.pvd lists {len(entries)} files")
    for (t, f), e in zip(entries, exp["particles"]):
        check(f == e["file"] and t == e["time"], f"particles.pvd entry {f} @ {t}, expected {e['file']} @ {e['time']}")
        r = vtk.vtkXMLPolyDataReader()
        r.SetFileName(str(d / f))
        r.Update()
        check(r.GetErrorCode() == 0, f"{f}: reader error {r.GetErrorCode()}")
        out = r.GetOutput()
        n = len(e["id"])
        check(out.GetNumberOfPoints() == n, f"{f}: {out.GetNumberOfPoints()} points, expected {n}")
        check(out.GetPoints().GetDataType() == vtk.VTK_DOUBLE, f"{f}: points are not float64")
        pts = [list(out.GetPoint(i)) for i in range(out.GetNumberOfPoints())]
        check(pts == e["points"], f"{f}: point coordinates differ")
        pd = out.GetPointData()
        for name in ("id", "material", "radius", "velocity", "angular_velocity", "force", "coordination_number"):
            a = pd.GetArray(name)
            check(a is not None, f"{f}: no point array {name}")
            if a is None:
                continue
            check(array_values(a) == e[name], f"{f}: array {name} differs")
        fd = out.GetFieldData()
        tv = fd.GetArray("TimeValue")
        check(tv is not None and tv.GetValue(0) == e["time"], f"{f}: TimeValue missing or wrong")
        rid = fd.GetAbstractArray("run_id")
        check(rid is not None and rid.GetValue(0) == exp["run_id"], f"{f}: run_id missing or wrong")

    # fields
    entries = read_pvd(d / "fields.pvd")
    check(len(entries) == len(exp["fields"]), f"fields.pvd lists {len(entries)} files")
    for (t, f), e in zip(entries, exp["fields"]):
        check(f == e["file"] and t == e["time"], f"fields.pvd entry {f} @ {t}")
        r = vtk.vtkXMLImageDataReader()
        r.SetFileName(str(d / f))
        r.Update()
        check(r.GetErrorCode() == 0, f"{f}: reader error {r.GetErrorCode()}")
        img = r.GetOutput()
        nx, ny, nz = e["cells"]
        check(list(img.GetDimensions()) == [nx + 1, ny + 1, nz + 1], f"{f}: dimensions {img.GetDimensions()}")
        check(list(img.GetOrigin()) == e["origin"], f"{f}: origin {img.GetOrigin()}")
        check(list(img.GetSpacing()) == e["spacing"], f"{f}: spacing {img.GetSpacing()}")
        cd = img.GetCellData()
        phi = cd.GetArray("phi")
        us = cd.GetArray("u_s")
        check(phi is not None and us is not None, f"{f}: cell arrays phi/u_s missing")
        if phi is not None:
            check(array_values(phi) == e["phi"], f"{f}: phi differs")
        if us is not None:
            check(us.GetNumberOfComponents() == 3, f"{f}: u_s is not a vector")
            flat = [v for row in array_values(us) for v in row]
            check(flat == e["u_s"], f"{f}: u_s differs")

    if failures:
        print("\n".join(failures))
        return 1
    print(f"OK: {len(exp['particles'])} .vtp and {len(exp['fields'])} .vti files and both .pvd indices match")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
