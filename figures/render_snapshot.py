#!/usr/bin/python3
"""Renders the last (or a chosen) snapshot of a cgcm run to PNG, headless, with VTK (the
library ParaView is built on), seen along x so the y-z plane shows as in the paper's
Figs. 1, 4 and 11:
  particles (default): spheres of the true radius coloured by a point array (default |v|);
  --fields: the gas-grid cell field (default phi) on the mid-x plane (Fig. 1 style).
Needs an X server: run under xvfb-run (make reproduce does).

  xvfb-run -a figures/render_snapshot.py RUN_DIR OUT.png [--array velocity] [--index N]
  xvfb-run -a figures/render_snapshot.py RUN_DIR OUT.png --fields [--array phi]
"""
import argparse
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import vtk

ap = argparse.ArgumentParser()
ap.add_argument("run")
ap.add_argument("png")
ap.add_argument("--array", default=None, help="array to colour by (vectors: magnitude); default velocity / phi")
ap.add_argument("--fields", action="store_true", help="render the gas-grid fields (fields.pvd) instead of particles")
ap.add_argument("--index", type=int, default=-1, help="which snapshot of particles.pvd (default: last)")
ap.add_argument("--size", type=int, nargs=2, default=[900, 900])
args = ap.parse_args()

run = Path(args.run)
index = run / ("fields.pvd" if args.fields else "particles.pvd")
datasets = ET.parse(index).getroot().findall(".//DataSet")
if not datasets:
    sys.exit(f"{index} lists no snapshots")
entry = datasets[args.index]
if args.array is None:
    args.array = "phi" if args.fields else "velocity"


def read(reader_class):
    reader = reader_class()
    reader.SetFileName(str(run / entry.get("file")))
    reader.Update()
    return reader.GetOutput()


def colour_table(array):
    """Blue-to-red table over the array's range (vectors: magnitude)."""
    lo, hi = array.GetRange(-1)
    lut = vtk.vtkLookupTable()
    lut.SetHueRange(0.667, 0.0)
    lut.SetTableRange(lo, hi)
    lut.SetVectorModeToMagnitude()
    lut.Build()
    return lut, lo, hi


def render(actors, bounds, lut, title):
    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetTitle(title)
    bar.SetNumberOfLabels(5)
    bar.UnconstrainedFontSizeOn()
    for text in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        text.SetColor(0, 0, 0)
        text.ItalicOff()
        text.SetFontSize(16)
    ren = vtk.vtkRenderer()
    ren.SetBackground(1, 1, 1)
    for a in actors:
        ren.AddActor(a)
    ren.AddActor2D(bar)
    cam = ren.GetActiveCamera()
    b = bounds
    centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    cam.SetFocalPoint(*centre)
    cam.SetPosition(centre[0] + 4 * (b[5] - b[4] + b[3] - b[2]), centre[1], centre[2])
    cam.SetViewUp(0, 0, 1)
    cam.ParallelProjectionOn()
    ren.ResetCamera()
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.AddRenderer(ren)
    win.SetSize(*args.size)
    win.Render()
    shot = vtk.vtkWindowToImageFilter()
    shot.SetInput(win)
    shot.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(args.png)
    writer.SetInputConnection(shot.GetOutputPort())
    writer.Write()


if args.fields:
    image = read(vtk.vtkXMLImageDataReader)
    array = image.GetCellData().GetArray(args.array)
    if array is None:
        sys.exit(f"no cell array '{args.array}' in {entry.get('file')}")
    image.GetCellData().SetActiveScalars(args.array)
    b = image.GetBounds()
    plane = vtk.vtkPlane()
    plane.SetOrigin((b[0] + b[1]) / 2, 0, 0)
    plane.SetNormal(1, 0, 0)
    cut = vtk.vtkCutter()
    cut.SetInputData(image)
    cut.SetCutFunction(plane)
    cut.Update()
    lut, lo, hi = colour_table(array)
    mapper = vtk.vtkDataSetMapper()
    mapper.SetInputConnection(cut.GetOutputPort())
    mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray(args.array)
    mapper.SetLookupTable(lut)
    mapper.SetScalarRange(lo, hi)
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    render([actor], b, lut, args.array)
    print(f"render_snapshot: {entry.get('file')} (t = {entry.get('timestep')} s, mid-x slice of {args.array}) -> {args.png}")
    sys.exit(0)

poly = read(vtk.vtkXMLPolyDataReader)
array = poly.GetPointData().GetArray(args.array)
if array is None:
    sys.exit(f"no point array '{args.array}' in {entry.get('file')}")
poly.GetPointData().SetActiveScalars("radius")

sphere = vtk.vtkSphereSource()
sphere.SetThetaResolution(12)
sphere.SetPhiResolution(12)
sphere.SetRadius(1.0)
glyph = vtk.vtkGlyph3DMapper()
glyph.SetInputData(poly)
glyph.SetSourceConnection(sphere.GetOutputPort())
glyph.SetScaleArray("radius")
glyph.SetScaleModeToScaleByMagnitude()
glyph.SetScalarModeToUsePointFieldData()
glyph.SelectColorArray(args.array)
lut, lo, hi = colour_table(array)
glyph.SetLookupTable(lut)
glyph.SetScalarRange(lo, hi)
glyph.UseLookupTableScalarRangeOn()

actor = vtk.vtkActor()
actor.SetMapper(glyph)
render([actor], poly.GetBounds(), lut, args.array + (" |.|" if array.GetNumberOfComponents() > 1 else ""))
print(f"render_snapshot: {entry.get('file')} (t = {entry.get('timestep')} s, {poly.GetNumberOfPoints()} particles) -> {args.png}")
