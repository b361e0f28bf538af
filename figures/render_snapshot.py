#!/usr/bin/python3
"""Renders the last (or a chosen) particle snapshot of a cgcm run to PNG, headless, with
VTK (the library ParaView is built on): spheres of the true radius, coloured by a point
array (default: speed |v|), seen along x so the y-z plane shows as in the paper's Figs. 1,
4 and 11. Needs an X server: run under xvfb-run (make reproduce does).

  xvfb-run -a figures/render_snapshot.py RUN_DIR OUT.png [--array velocity] [--step N]
"""
import argparse
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import vtk

ap = argparse.ArgumentParser()
ap.add_argument("run")
ap.add_argument("png")
ap.add_argument("--array", default="velocity", help="point array to colour by (vectors: magnitude)")
ap.add_argument("--index", type=int, default=-1, help="which snapshot of particles.pvd (default: last)")
ap.add_argument("--size", type=int, nargs=2, default=[900, 900])
args = ap.parse_args()

run = Path(args.run)
datasets = ET.parse(run / "particles.pvd").getroot().findall(".//DataSet")
if not datasets:
    sys.exit(f"{run}/particles.pvd lists no snapshots")
entry = datasets[args.index]
reader = vtk.vtkXMLPolyDataReader()
reader.SetFileName(str(run / entry.get("file")))
reader.Update()
poly = reader.GetOutput()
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
lo, hi = array.GetRange(-1)
lut = vtk.vtkLookupTable()
lut.SetHueRange(0.667, 0.0)
lut.SetTableRange(lo, hi)
lut.SetVectorModeToMagnitude()
lut.Build()
glyph.SetLookupTable(lut)
glyph.SetScalarRange(lo, hi)
glyph.UseLookupTableScalarRangeOn()

actor = vtk.vtkActor()
actor.SetMapper(glyph)
bar = vtk.vtkScalarBarActor()
bar.SetLookupTable(lut)
bar.SetTitle(args.array + (" |.|" if array.GetNumberOfComponents() > 1 else ""))
bar.SetNumberOfLabels(5)
for text in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
    text.SetColor(0, 0, 0)
    text.ItalicOff()

ren = vtk.vtkRenderer()
ren.SetBackground(1, 1, 1)
ren.AddActor(actor)
ren.AddActor2D(bar)
cam = ren.GetActiveCamera()
b = poly.GetBounds()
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
print(f"render_snapshot: {entry.get('file')} (t = {entry.get('timestep')} s, {poly.GetNumberOfPoints()} particles) -> {args.png}")
