#!/usr/bin/python3
"""Renders a hex mesh (.vtu from hexsmooth) coloured by its per-hex scaled Jacobian to a PNG.

Usage (Debian's python3-vtk9; offscreen through Xvfb):
  xvfb-run -a /usr/bin/python3 docs/render_quality.py MESH.vtu OUT.png [TITLE]
The camera looks from a fixed oblique direction; a clip plane through the centre shows the
inside, where the pillow layer and the interior meet.
"""
import sys

import vtk


def main():
    mesh_path, png_path = sys.argv[1], sys.argv[2]
    title = sys.argv[3] if len(sys.argv) > 3 else mesh_path
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(mesh_path)
    reader.Update()
    grid = reader.GetOutput()
    grid.GetCellData().SetActiveScalars("scaled_jacobian")
    lo, hi = grid.GetCellData().GetArray("scaled_jacobian").GetRange()

    # Keep the hexes on one side of a plane through the centre, so the inside shows.
    centre = grid.GetCenter()
    plane = vtk.vtkPlane()
    plane.SetOrigin(centre)
    plane.SetNormal(0.0, -1.0, 0.0)
    clip = vtk.vtkExtractGeometry()
    clip.SetInputData(grid)
    clip.SetImplicitFunction(plane)
    clip.ExtractInsideOn()
    clip.ExtractBoundaryCellsOn()
    surface = vtk.vtkDataSetSurfaceFilter()
    surface.SetInputConnection(clip.GetOutputPort())

    lut = vtk.vtkLookupTable()
    lut.SetHueRange(0.0, 0.66)  # red (poor) to blue (ideal)
    lut.SetTableRange(0.0, 1.0)
    lut.Build()
    mapper = vtk.vtkDataSetMapper()
    mapper.SetInputConnection(surface.GetOutputPort())
    mapper.SetScalarModeToUseCellData()
    mapper.SetLookupTable(lut)
    mapper.SetScalarRange(0.0, 1.0)
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().EdgeVisibilityOn()
    actor.GetProperty().SetEdgeColor(0.15, 0.15, 0.15)
    actor.GetProperty().SetLineWidth(0.5)

    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetTitle("scaled Jacobian")
    bar.SetNumberOfLabels(6)
    bar.SetWidth(0.08)
    text = vtk.vtkTextActor()
    text.SetInput("%s   (min %.3f, max %.3f)" % (title, lo, hi))
    text.GetTextProperty().SetFontSize(18)
    text.GetTextProperty().SetColor(0, 0, 0)
    text.SetPosition(10, 10)

    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    renderer.AddActor(actor)
    renderer.AddActor2D(bar)
    renderer.AddActor2D(text)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(1.0, -2.2, 1.4)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCamera()
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(900, 700)
    window.Render()
    shot = vtk.vtkWindowToImageFilter()
    shot.SetInput(window)
    shot.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(png_path)
    writer.SetInputConnection(shot.GetOutputPort())
    writer.Write()


if __name__ == "__main__":
    main()
