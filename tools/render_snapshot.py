#!/usr/bin/python3
"""Render a polydem particles snapshot to a PNG, optionally with the force chains on top.

    tools/render_snapshot.py out/drained.pvd drained.png
    tools/render_snapshot.py out/drained.pvd first.png --frame 0
    tools/render_snapshot.py out/drained_0000020000.vtp p.png --array mean_stress --min 0 --max 4e5
    tools/render_snapshot.py out/drained.pvd chains.png --chains out/chains.pvd --array id

INPUT is a particles snapshot (`dump ID particles N FILE` or `write_dump particles FILE`): a
.vtp, or a .pvd series, of which the last frame is drawn unless --frame picks another (0 the
first, -1 the last). The particles are drawn as their true outlines, filled with the colour of a
cell array (default mean_stress; a vector or tensor array by its magnitude unless --component
picks one), with a colour bar; --min and --max fix the colour range (default: the range of the
data). --chains adds the force chains of a contacts snapshot (.vtp, or a .pvd whose frame of the
same step is taken): one line per contact from centroid to centroid, its width proportional to
the normal force (the largest force gets --chain-width points).

Uses Debian's Python (/usr/bin/python3) with VTK's Python module to read the files
(python3-vtk9) and matplotlib to draw (no display needed).
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ElementTree

import matplotlib

matplotlib.use("Agg")
import matplotlib.collections  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402


# Units of the particles arrays (manual/formats.md), for the colour bar.
UNITS = {"mean_stress": "Pa", "deviatoric_stress": "Pa", "stress": "Pa", "velocity": "m/s",
         "angular_velocity": "rad/s", "force": "N", "torque": "N m", "angle": "rad"}


class SnapshotError(Exception):
    """A file that cannot be drawn as asked: the message says why."""


def series_frames(pvd_path):
    """The frames of a .pvd collection: a list of (time, path of the .vtp), in file order."""
    try:
        root = ElementTree.parse(pvd_path).getroot()
    except (OSError, ElementTree.ParseError) as error:
        raise SnapshotError(f"cannot read the collection '{pvd_path}': {error}")
    folder = os.path.dirname(pvd_path)
    frames = [(float(d.get("timestep", "0")), os.path.join(folder, d.get("file")))
              for d in root.iter("DataSet")]
    if not frames:
        raise SnapshotError(f"the collection '{pvd_path}' lists no snapshot")
    return frames


def select_frame(path, frame=None):
    """The .vtp to draw: `path` itself, or frame `frame` (default the last) of a .pvd."""
    if not path.endswith(".pvd"):
        if frame is not None:
            raise SnapshotError("--frame needs a .pvd series")
        return path
    frames = series_frames(path)
    index = -1 if frame is None else frame
    if not -len(frames) <= index < len(frames):
        raise SnapshotError(f"frame {frame} of '{path}': it has {len(frames)} frames "
                            f"(0 to {len(frames) - 1}, or -1 for the last)")
    return frames[index][1]


def read_snapshot(path):
    if not os.path.isfile(path):
        raise SnapshotError(f"no snapshot file '{path}'")
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    if data is None or data.GetNumberOfPoints() == 0 and data.GetNumberOfCells() == 0:
        raise SnapshotError(f"'{path}' holds no snapshot (empty or not a polydem .vtp)")
    return data


def snapshot_step(data):
    steps = data.GetFieldData().GetArray("step")
    return None if steps is None else int(steps.GetTuple1(0))


def snapshot_time(data):
    times = data.GetFieldData().GetArray("TimeValue")
    return None if times is None else times.GetTuple1(0)


def polygons(data):
    """The outline of every polygon cell, as a list of (n, 2) arrays of x, y."""
    cells = data.GetPolys()
    if cells.GetNumberOfCells() == 0:
        raise SnapshotError("the snapshot has no particles (is it a particles snapshot?)")
    points = vtk_to_numpy(data.GetPoints().GetData())[:, :2]
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    connectivity = vtk_to_numpy(cells.GetConnectivityArray())
    return [points[connectivity[offsets[k]:offsets[k + 1]]] for k in range(len(offsets) - 1)]


def cell_values(data, name, component=None):
    """One value per cell: the array's value, its component `component`, or its magnitude."""
    cells = data.GetCellData()
    array = cells.GetArray(name)
    if array is None:
        names = [cells.GetArrayName(k) for k in range(cells.GetNumberOfArrays())]
        raise SnapshotError(f"no cell array '{name}' (available: {', '.join(names)})")
    values = vtk_to_numpy(array).astype(float)
    if values.ndim == 1:
        if component not in (None, 0):
            raise SnapshotError(f"'{name}' has 1 component")
        return values, name
    if component is None:
        return numpy.linalg.norm(values, axis=1), f"|{name}|"
    if not 0 <= component < values.shape[1]:
        raise SnapshotError(f"'{name}' has {values.shape[1]} components (0 to "
                            f"{values.shape[1] - 1})")
    return values[:, component], f"{name}[{component}]"


def colour_limits(values, lower=None, upper=None):
    """The colour range: the data's range unless fixed; never empty (a constant is widened)."""
    low = float(numpy.min(values)) if lower is None else float(lower)
    high = float(numpy.max(values)) if upper is None else float(upper)
    if high < low:
        raise SnapshotError(f"the colour range is empty: min {low} > max {high}")
    if high == low:
        pad = abs(low) * 0.01 or 1.0
        low, high = low - pad, high + pad
    return low, high


def chain_widths(forces, max_width):
    """Line widths proportional to the normal forces, the largest `max_width`."""
    forces = numpy.abs(numpy.asarray(forces, dtype=float))
    largest = forces.max() if forces.size else 0.0
    if largest <= 0.0:
        return numpy.zeros_like(forces)
    return max_width * forces / largest


def chain_segments(contacts):
    """The contact lines of a contacts snapshot: an (n, 2, 2) array and the normal forces."""
    lines = contacts.GetLines()
    forces = contacts.GetCellData().GetArray("normal_force")
    if forces is None:
        raise SnapshotError("the chains file is not a contacts snapshot (no normal_force)")
    if lines.GetNumberOfCells() == 0:
        return numpy.zeros((0, 2, 2)), numpy.zeros(0)
    points = vtk_to_numpy(contacts.GetPoints().GetData())[:, :2]
    connectivity = vtk_to_numpy(lines.GetConnectivityArray()).reshape(-1, 2)
    return points[connectivity], vtk_to_numpy(forces).astype(float)


def matching_chains(chains_path, particles):
    """The contacts snapshot of the particles' step: a .vtp as given, or the frame of a .pvd."""
    if not chains_path.endswith(".pvd"):
        return read_snapshot(chains_path)
    step = snapshot_step(particles)
    for _, path in series_frames(chains_path):
        contacts = read_snapshot(path)
        if snapshot_step(contacts) == step:
            return contacts
    raise SnapshotError(f"'{chains_path}' has no frame of step {step}")


def draw(particles, array="mean_stress", component=None, lower=None, upper=None,
         contacts=None, chain_width=3.0, width=1000, colour_map="viridis"):
    """The figure and axes of a snapshot (and its chains), ready to save."""
    outlines = polygons(particles)
    values, label = cell_values(particles, array, component)
    low, high = colour_limits(values, lower, upper)
    points = numpy.concatenate(outlines)
    x0, y0 = points.min(axis=0)
    x1, y1 = points.max(axis=0)
    margin = 0.025 * max(x1 - x0, y1 - y0)
    dpi = 100
    aspect = (y1 - y0 + 2 * margin) / (x1 - x0 + 2 * margin)
    figure = plt.figure(figsize=(width / dpi, max(width * 0.82 * aspect, 120) / dpi), dpi=dpi)
    axes = figure.add_axes([0.02, 0.02, 0.78, 0.92])
    patches = matplotlib.collections.PolyCollection(
        outlines, cmap=colour_map, edgecolors=(0.15, 0.15, 0.15), linewidths=0.4)
    patches.set_array(values)
    patches.set_clim(low, high)
    axes.add_collection(patches)
    if contacts is not None:
        segments, forces = chain_segments(contacts)
        axes.add_collection(matplotlib.collections.LineCollection(
            segments, linewidths=chain_widths(forces, chain_width), colors="black",
            capstyle="round"))
    axes.set_xlim(x0 - margin, x1 + margin)
    axes.set_ylim(y0 - margin, y1 + margin)
    axes.set_aspect("equal")
    axes.set_axis_off()
    bar = figure.colorbar(patches, cax=figure.add_axes([0.84, 0.1, 0.03, 0.8]))
    bar.set_label(f"{label} ({UNITS[array]})" if array in UNITS else label)
    step, time = snapshot_step(particles), snapshot_time(particles)
    if step is not None:
        axes.set_title(f"step {step}, t = {time:.6g} s", fontsize=10)
    return figure, axes


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("input", help="particles snapshot: a .vtp, or a .pvd series")
    parser.add_argument("output", help="PNG file to write")
    parser.add_argument("--frame", type=int, default=None,
                        help="frame of a .pvd: 0 the first, -1 the last (default)")
    parser.add_argument("--array", default="mean_stress", help="cell array to colour by")
    parser.add_argument("--component", type=int, default=None,
                        help="component of a vector/tensor array (default: magnitude)")
    parser.add_argument("--min", type=float, default=None, help="bottom of the colour range")
    parser.add_argument("--max", type=float, default=None, help="top of the colour range")
    parser.add_argument("--colour-map", default="viridis", help="matplotlib colour map")
    parser.add_argument("--chains", default=None,
                        help="contacts snapshot (.vtp or .pvd) to draw the force chains of")
    parser.add_argument("--chain-width", type=float, default=3.0,
                        help="width of the strongest chain (points)")
    parser.add_argument("--width", type=int, default=1000, help="image width in pixels")
    args = parser.parse_args(argv)
    try:
        particles = read_snapshot(select_frame(args.input, args.frame))
        contacts = matching_chains(args.chains, particles) if args.chains else None
        figure, _ = draw(particles, args.array, args.component, args.min, args.max, contacts,
                         args.chain_width, args.width, args.colour_map)
        figure.savefig(args.output, dpi=100)
    except SnapshotError as error:
        sys.exit(f"render_snapshot: {error}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
