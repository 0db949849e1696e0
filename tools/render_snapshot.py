#!/usr/bin/env python3
"""Render a polydem particles snapshot (.vtp, from `dump ID particles N FILE`) to a PNG.

    xvfb-run -a /usr/bin/python3 tools/render_snapshot.py snap.vtp out.png
    xvfb-run -a /usr/bin/python3 tools/render_snapshot.py snap.vtp out.png --array velocity
    xvfb-run -a /usr/bin/python3 tools/render_snapshot.py snap.vtp out.png --array stress --component 4

The particles are drawn as their true outlines, filled with the colour of a cell array (default
mean_stress; a vector or tensor array is shown by its magnitude unless --component picks one),
with a colour bar. Uses VTK's Python module only (Debian: python3-vtk9).
"""
import argparse
import sys

import vtk


def read_snapshot(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    if data is None or data.GetNumberOfCells() == 0:
        sys.exit(f"render_snapshot: no particles in '{path}'")
    return data


def cell_array(data, name):
    cells = data.GetCellData()
    array = cells.GetArray(name)
    if array is None:
        names = [cells.GetArrayName(k) for k in range(cells.GetNumberOfArrays())]
        sys.exit(f"render_snapshot: no cell array '{name}' (available: {', '.join(names)})")
    return array


def colour_table(vector_mode, component):
    # Blue (low) to red (high), the usual diverging-free rainbow of ParaView's "jet" is avoided:
    # a cool-to-warm ramp keeps equal steps looking equal.
    ctf = vtk.vtkColorTransferFunction()
    ctf.SetColorSpaceToDiverging()
    ctf.AddRGBPoint(0.0, 0.230, 0.299, 0.754)
    ctf.AddRGBPoint(1.0, 0.706, 0.016, 0.150)
    table = vtk.vtkLookupTable()
    table.SetNumberOfTableValues(256)
    for k in range(256):
        r, g, b = ctf.GetColor(k / 255.0)
        table.SetTableValue(k, r, g, b, 1.0)
    if vector_mode:
        table.SetVectorModeToMagnitude()
    else:
        table.SetVectorModeToComponent()
        table.SetVectorComponent(component)
    return table


def render(data, array_name, component, output, width):
    array = cell_array(data, array_name)
    magnitude = array.GetNumberOfComponents() > 1 and component is None
    index = 0 if component is None else component
    if index >= array.GetNumberOfComponents():
        sys.exit(f"render_snapshot: '{array_name}' has {array.GetNumberOfComponents()} components")
    value_range = array.GetRange(-1 if magnitude else index)
    if value_range[0] == value_range[1]:
        value_range = (value_range[0] - 1.0, value_range[1] + 1.0)

    table = colour_table(magnitude, index)
    table.SetRange(value_range)
    table.Build()
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(data)
    mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray(array_name)
    mapper.SetLookupTable(table)
    mapper.UseLookupTableScalarRangeOn()
    mapper.ScalarVisibilityOn()

    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().EdgeVisibilityOn()
    actor.GetProperty().SetEdgeColor(0.15, 0.15, 0.15)
    actor.GetProperty().SetLineWidth(0.5)

    title = array_name if not magnitude else f"|{array_name}|"
    if component is not None and array.GetNumberOfComponents() > 1:
        title = f"{array_name}[{component}]"
    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(table)
    bar.SetTitle(title)
    bar.SetNumberOfLabels(5)
    bar.SetLabelFormat("%.3g")
    bar.SetVerticalTitleSeparation(8)
    bar.SetPosition(0.87, 0.1)
    bar.SetWidth(0.1)
    bar.SetHeight(0.8)
    for text in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        text.SetColor(0.1, 0.1, 0.1)
        text.ItalicOff()
        text.ShadowOff()

    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1.0, 1.0, 1.0)
    renderer.AddActor(actor)
    renderer.AddActor2D(bar)
    renderer.SetViewport(0.0, 0.0, 1.0, 1.0)

    # Frame: the particles (plus a 2.5% margin) fill the left 82% of the image, the colour bar
    # the rest; parallel projection, so lengths are to scale.
    x0, x1, y0, y1, _, _ = data.GetBounds()
    margin = 0.025 * max(x1 - x0, y1 - y0)
    visible_height = (y1 - y0) + 2 * margin
    particles_width = (x1 - x0) + 2 * margin
    height = max(int(width * 0.82 * visible_height / particles_width), 100)
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(int(width), height)

    visible_width = visible_height * width / height
    cx = x0 - margin + 0.5 * visible_width
    cy = 0.5 * (y0 + y1)
    camera = renderer.GetActiveCamera()
    camera.ParallelProjectionOn()
    camera.SetFocalPoint(cx, cy, 0.0)
    camera.SetPosition(cx, cy, 1.0)
    camera.SetViewUp(0.0, 1.0, 0.0)
    camera.SetParallelScale(0.5 * visible_height)
    renderer.ResetCameraClippingRange()
    window.Render()

    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(output)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("snapshot", help="particles snapshot (.vtp)")
    parser.add_argument("output", help="PNG file to write")
    parser.add_argument("--array", default="mean_stress", help="cell array to colour by")
    parser.add_argument("--component", type=int, default=None,
                        help="component of a vector/tensor array (default: magnitude)")
    parser.add_argument("--width", type=int, default=1000, help="image width in pixels")
    args = parser.parse_args()
    render(read_snapshot(args.snapshot), args.array, args.component, args.output, args.width)


if __name__ == "__main__":
    main()
