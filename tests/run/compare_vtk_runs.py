#!/usr/bin/python3
"""Opens two cgcm runs of one scene (a serial one and one over several processes) through
their particles.pvd and fields.pvd with VTK's own XML readers (what ParaView uses) and
checks that they are the same dataset:
  - the same snapshots (times) in both indices;
  - per particle snapshot: the same number of points, the same point arrays (names, types,
    components), the same ids; positions (minimum image in the gas grid's periodic box) and
    velocities within RTOL of the array's largest magnitude (the runs differ by the
    pressure solver's tolerance);
  - coordination numbers equal in the first snapshot (later ones: at most MAX_Z_DIFF
    particles may differ, a contact at the edge of overlap decided by round-off);
  - per field snapshot: the same whole extent, origin, spacing and cell arrays, every value
    within RTOL of its field's largest magnitude.
Usage: compare_vtk_runs.py SERIAL_DIR OTHER_DIR [RTOL] [MAX_Z_DIFF]"""
import sys, xml.etree.ElementTree as ET
from pathlib import Path
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

serial, other = Path(sys.argv[1]), Path(sys.argv[2])
rtol = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-6
max_z_diff = int(sys.argv[4]) if len(sys.argv) > 4 else 0
READERS = {".vtp": vtk.vtkXMLPolyDataReader, ".pvtp": vtk.vtkXMLPPolyDataReader,
           ".vti": vtk.vtkXMLImageDataReader, ".pvti": vtk.vtkXMLPImageDataReader}


def series(run, name):
    return [(float(d.get("timestep")), run / d.get("file"))
            for d in ET.parse(run / name).getroot().findall(".//DataSet")]


def read(path):
    r = READERS[path.suffix]()
    r.SetFileName(str(path))
    r.Update()
    assert r.GetErrorCode() == 0, f"{path}: VTK error {r.GetErrorCode()}"
    return r.GetOutput()


def arrays(data):
    return [(data.GetArrayName(i), data.GetArray(i).GetDataTypeAsString(), data.GetArray(i).GetNumberOfComponents())
            for i in range(data.GetNumberOfArrays())]


def close(a, b, what):
    scale = max(np.abs(a).max(), 1e-300)
    err = np.abs(a - b).max() / scale
    assert err <= rtol, f"{what}: differs by {err:.3g} of its largest magnitude (bound {rtol})"
    return err


def same_times(a, b, what):
    assert len(a) == len(b) and len(a) > 0, f"{what}: {len(a)} vs {len(b)} snapshots"
    for (ta, _), (tb, _) in zip(a, b):
        assert abs(ta - tb) <= 1e-12 * abs(ta), f"{what}: times {ta} vs {tb}"


# the periodic box: the gas grid's (a gas scene's grid spans the box)
box = None
if (serial / "fields.pvd").exists():
    g = read(series(serial, "fields.pvd")[0][1])
    e, h = g.GetExtent(), g.GetSpacing()
    box = np.array([(e[2 * d + 1] - e[2 * d]) * h[d] for d in range(3)])

ps, po = series(serial, "particles.pvd"), series(other, "particles.pvd")
same_times(ps, po, "particles.pvd")
worst = 0.0
for k, ((_, fs), (_, fo)) in enumerate(zip(ps, po)):
    a, b = read(fs), read(fo)
    assert a.GetNumberOfPoints() == b.GetNumberOfPoints(), (fo, a.GetNumberOfPoints(), b.GetNumberOfPoints())
    assert arrays(a.GetPointData()) == arrays(b.GetPointData()), (fo, arrays(b.GetPointData()))
    ia, ib = (vtk_to_numpy(d.GetPointData().GetArray("id")) for d in (a, b))
    oa, ob = np.argsort(ia), np.argsort(ib)
    assert np.array_equal(ia[oa], ib[ob]), f"{fo}: other ids"
    pa, pb = vtk_to_numpy(a.GetPoints().GetData())[oa], vtk_to_numpy(b.GetPoints().GetData())[ob]
    if box is not None:  # a resumed run wraps every position at its start, an uninterrupted one at rebuilds
        pb = pa - ((pa - pb) - box * np.round((pa - pb) / box))
    worst = max(worst, close(pa, pb, f"{fo}: positions"))
    va, vb = (vtk_to_numpy(d.GetPointData().GetArray("velocity")) for d in (a, b))
    worst = max(worst, close(va[oa], vb[ob], f"{fo}: velocity"))
    za, zb = (vtk_to_numpy(d.GetPointData().GetArray("coordination_number")) for d in (a, b))
    nz = int((za[oa] != zb[ob]).sum())
    assert nz <= (0 if k == 0 else max_z_diff), f"{fo}: {nz} coordination numbers differ"
    assert za.sum() > 0, f"{fs}: no contacts to compare"
print(f"ok: {len(po)} particle snapshots of {ps and read(ps[0][1]).GetNumberOfPoints()} points, "
      f"positions and velocities within {worst:.2g}, coordination numbers equal")

fsr, fot = series(serial, "fields.pvd"), series(other, "fields.pvd")
same_times(fsr, fot, "fields.pvd")
worst = 0.0
for (_, fs), (_, fo) in zip(fsr, fot):
    a, b = read(fs), read(fo)
    assert a.GetExtent() == b.GetExtent(), (fo, a.GetExtent(), b.GetExtent())
    assert a.GetOrigin() == b.GetOrigin() and a.GetSpacing() == b.GetSpacing(), fo
    assert arrays(a.GetCellData()) == arrays(b.GetCellData()), (fo, arrays(b.GetCellData()))
    for name, _, _ in arrays(a.GetCellData()):
        worst = max(worst, close(vtk_to_numpy(a.GetCellData().GetArray(name)),
                                 vtk_to_numpy(b.GetCellData().GetArray(name)), f"{fo}: {name}"))
print(f"ok: {len(fot)} field snapshots, extent {read(fot[0][1]).GetExtent()}, values within {worst:.2g}")
