#!/usr/bin/python3
"""Render a polydem particles or pores snapshot to a PNG, optionally with the force chains on top.

    tools/render_snapshot.py out/drained.pvd drained.png
    tools/render_snapshot.py out/drained.pvd first.png --frame 0
    tools/render_snapshot.py out/drained_0000020000.vtp p.png --array mean_stress --min 0 --max 4e5
    tools/render_snapshot.py out/drained.pvd chains.png --chains out/chains.pvd --array id
    tools/render_snapshot.py out/cylinder_pores.pvd u.png --particles out/cylinder.pvd --pipes

INPUT is a particles snapshot (`dump ID particles N FILE` or `write_dump particles FILE`) or a
pores snapshot (`dump ID pores N FILE`): a .vtp, or a .pvd series, of which the last frame is
drawn unless --frame picks another (0 the first, -1 the last). The particles are drawn as their
true outlines, the pores as their triangles, filled with the colour of a cell array of theirs
(default mean_stress for particles, excess_pressure for pores; a vector or tensor array by its
magnitude unless --component picks one), with a colour bar; --min and --max fix the colour range
(default: the range of the data). A pores snapshot holds the pipes too (its first cells, lines
from pore centre to pore centre; the triangles follow, manual/commands/dump.md): the triangles
are coloured by the values of the pore cells, never by those of the pipes; --pipes draws the
pipes on top, their width proportional to |flow|, and --particles FILE the outlines of the
grains of a particles snapshot of the same step. --chains adds the force chains of a contacts
snapshot (.vtp, or a .pvd whose frame of the same step is taken): one line per contact from
centroid to centroid, its width proportional to the normal force (the largest force gets
--chain-width points).

Uses Debian's Python (/usr/bin/python3) with VTK's Python module to read the files
(python3-vtk9) and matplotlib to draw (no display needed).
"""
import os
import sys
import xml.etree.ElementTree as ElementTree

import matplotlib

matplotlib.use("Agg")
import matplotlib.collections  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonCore import vtkObject  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402

import tool_options  # noqa: E402

vtkObject.GlobalWarningDisplayOff()  # a file VTK cannot read is reported here, in one line

# Units of the cell arrays (manual/formats.md, manual/commands/dump.md), for the colour bar.
UNITS = {"mean_stress": "Pa", "deviatoric_stress": "Pa", "stress": "Pa", "velocity": "m/s",
         "angular_velocity": "rad/s", "force": "N", "torque": "N m", "angle": "rad",
         "pressure": "Pa", "excess_pressure": "Pa", "void": "m^3", "storage": "m^3",
         "area": "m^2", "conductance": "m^3/(Pa s)", "flow": "m^3/s"}
# A pores snapshot: the arrays of the pores (drawn on the triangles), those of the pipes alone
# (0 on every pore), and those that only tell the cells apart.
PORE_ARRAYS = ("pressure", "excess_pressure", "void", "storage", "porosity", "area")
PIPE_ARRAYS = ("conductance", "flow")
LAYOUT_ARRAYS = ("kind", "pores")
DEFAULT_ARRAY = {"particles": "mean_stress", "pores": "excess_pressure"}
MAX_WIDTH = 10000  # pixels


class SnapshotError(Exception):
    """A file that cannot be drawn as asked: the message says why."""


def series_frames(pvd_path):
    """The frames of a .pvd collection: a list of (time, path of the .vtp), in file order."""
    try:
        root = ElementTree.parse(pvd_path).getroot()
    except (OSError, ElementTree.ParseError) as error:
        raise SnapshotError(f"cannot read the collection '{pvd_path}': {error}")
    folder = os.path.dirname(pvd_path)
    frames = []
    for d in root.iter("DataSet"):
        try:
            frames.append((float(d.get("timestep", "0")), os.path.join(folder, d.get("file"))))
        except (TypeError, ValueError):
            raise SnapshotError(f"the collection '{pvd_path}' has a DataSet without a file or "
                                "with a timestep that is not a number") from None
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
        step = None if data is None else snapshot_step(data)
        if step is not None:
            raise SnapshotError(f"'{path}' is an empty snapshot (step {step}): a pores dump is "
                                "empty while no pore network runs (before the cylinder shear); "
                                "choose another --frame")
        raise SnapshotError(f"'{path}' holds no snapshot (empty or not a polydem .vtp)")
    return data


def snapshot_step(data):
    steps = data.GetFieldData().GetArray("step")
    return None if steps is None else int(steps.GetTuple1(0))


def snapshot_time(data):
    times = data.GetFieldData().GetArray("TimeValue")
    return None if times is None else times.GetTuple1(0)


def _cell_array_names(data):
    cells = data.GetCellData()
    return [cells.GetArrayName(k) for k in range(cells.GetNumberOfArrays())]


def snapshot_kind(data):
    """"pores" for a pores snapshot (lines, the pipes, then triangles, the pores, with a `kind`
    array), "particles" for one whose polygons are particles, else "other" (contacts, walls)."""
    names = _cell_array_names(data)
    if "kind" in names and "pressure" in names:
        return "pores"
    if data.GetPolys().GetNumberOfCells() > 0:
        return "particles"
    return "other"


def cell_range(data, family="polys"):
    """The slice of cell ids of one family of cells. VTK numbers the cells of a polydata
    vertices first, then lines, then polygons, then strips, whatever the order they were made
    in: a cell array's value for polygon k is at n_verts + n_lines + k."""
    counts = [data.GetVerts().GetNumberOfCells(), data.GetLines().GetNumberOfCells(),
              data.GetPolys().GetNumberOfCells(), data.GetStrips().GetNumberOfCells()]
    k = ("verts", "lines", "polys", "strips").index(family)
    first = sum(counts[:k])
    return slice(first, first + counts[k])


def polygons(data):
    """The outline of every polygon cell, as a list of (n, 2) arrays of x, y."""
    cells = data.GetPolys()
    if cells.GetNumberOfCells() == 0:
        raise SnapshotError("the snapshot has no particles (is it a particles snapshot?)")
    points = vtk_to_numpy(data.GetPoints().GetData())[:, :2]
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    connectivity = vtk_to_numpy(cells.GetConnectivityArray())
    return [points[connectivity[offsets[k]:offsets[k + 1]]] for k in range(len(offsets) - 1)]


def line_segments(data):
    """The line cells (two points each) of a snapshot, as an (n, 2, 2) array of x, y."""
    lines = data.GetLines()
    if lines.GetNumberOfCells() == 0:
        return numpy.zeros((0, 2, 2))
    points = vtk_to_numpy(data.GetPoints().GetData())[:, :2]
    offsets = vtk_to_numpy(lines.GetOffsetsArray())
    if not numpy.all(numpy.diff(offsets) == 2):
        raise SnapshotError("the snapshot has lines of more than two points")
    connectivity = vtk_to_numpy(lines.GetConnectivityArray()).reshape(-1, 2)
    return points[connectivity]


def cell_values(data, name, component=None, family="polys"):
    """One value per cell of a family (default the polygons, the cells drawn): the array's
    value, its component `component`, or its magnitude; and the colour bar's label."""
    cells = data.GetCellData()
    array = cells.GetArray(name)
    if array is None:
        raise SnapshotError(f"no cell array '{name}' (available: "
                            f"{', '.join(_cell_array_names(data))})")
    values = vtk_to_numpy(array).astype(float)
    if len(values) != data.GetNumberOfCells():
        raise SnapshotError(f"the cell array '{name}' has {len(values)} values for "
                            f"{data.GetNumberOfCells()} cells")
    values = values[cell_range(data, family)]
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


def check_pores_layout(data):
    """A pores snapshot as dump_pores writes it: every line a pipe (kind 0), every triangle a
    pore (kind 1)."""
    kind, _ = cell_values(data, "kind", family="lines")
    if not numpy.all(kind == 0):
        raise SnapshotError("not the layout of a pores snapshot: a line cell is not a pipe")
    kind, _ = cell_values(data, "kind", family="polys")
    if not numpy.all(kind == 1):
        raise SnapshotError("not the layout of a pores snapshot: a polygon cell is not a pore")
    if any(len(p) != 3 for p in polygons(data)):
        raise SnapshotError("not the layout of a pores snapshot: a pore is not a triangle")


def drawn_values(data, array=None, component=None):
    """The values the cells drawn (the particles, or the pores of a pores snapshot) are
    coloured with, one per polygon in cell order, and the colour bar's label. A pores
    snapshot's pipe arrays and layout arrays are refused: they are not values of the pores."""
    kind = snapshot_kind(data)
    if array is None:
        array = DEFAULT_ARRAY.get(kind, "mean_stress")
    if kind == "pores":
        check_pores_layout(data)
        if array in PIPE_ARRAYS:
            raise SnapshotError(f"'{array}' is an array of the pipes (0 on every pore): the "
                                f"pores are coloured by one of {', '.join(PORE_ARRAYS)}; "
                                "--pipes draws the pipes, their width proportional to |flow|")
        if array in LAYOUT_ARRAYS:
            raise SnapshotError(f"'{array}' is not drawn: it tells the pipes from the pores "
                                f"(every triangle drawn is a pore); colour the pores by one of "
                                f"{', '.join(PORE_ARRAYS)}")
    elif kind == "other":
        raise SnapshotError("the snapshot has no particles (is it a particles snapshot?)")
    return cell_values(data, array, component)


def colour_limits(values, lower=None, upper=None):
    """The colour range: the data's range unless fixed; never empty (a constant is widened)."""
    finite = numpy.asarray(values, float)
    finite = finite[numpy.isfinite(finite)]
    if finite.size == 0 and (lower is None or upper is None):
        raise SnapshotError("no finite value to colour by: give --min and --max")
    low = float(numpy.min(finite)) if lower is None else float(lower)
    high = float(numpy.max(finite)) if upper is None else float(upper)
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
    if not largest > 0.0 or not numpy.isfinite(largest):
        return numpy.zeros_like(forces)
    return max_width * forces / largest


def chain_segments(contacts):
    """The contact lines of a contacts snapshot: an (n, 2, 2) array and the normal forces."""
    if contacts.GetCellData().GetArray("normal_force") is None:
        raise SnapshotError("the chains file is not a contacts snapshot (no normal_force)")
    if contacts.GetLines().GetNumberOfCells() == 0:
        return numpy.zeros((0, 2, 2)), numpy.zeros(0)
    return line_segments(contacts), cell_values(contacts, "normal_force", family="lines")[0]


def pipe_segments(pores):
    """The pipes of a pores snapshot: an (n, 2, 2) array (pore centre to pore centre) and
    their flows."""
    return line_segments(pores), cell_values(pores, "flow", family="lines")[0]


def matching_snapshot(path, reference, what):
    """The snapshot of the reference's step: a .vtp as given, or the frame of a .pvd."""
    if not path.endswith(".pvd"):
        return read_snapshot(path)
    step = snapshot_step(reference)
    for _, frame in series_frames(path):
        data = read_snapshot(frame)
        if snapshot_step(data) == step:
            return data
    raise SnapshotError(f"'{path}' ({what}) has no frame of step {step}")


def matching_chains(chains_path, particles):
    """The contacts snapshot of the particles' step: a .vtp as given, or the frame of a .pvd."""
    return matching_snapshot(chains_path, particles, "--chains")


def draw(particles, array=None, component=None, lower=None, upper=None,
         contacts=None, chain_width=3.0, width=1000, colour_map="viridis", pipes=False,
         grains=None):
    """The figure and axes of a snapshot (particles, or the pores of a pores snapshot), with
    the chains of contacts, the pipes (pores) and the outlines of grains, ready to save. The
    values the polygons are coloured with: axes.collections[0].get_array()."""
    if not isinstance(width, (int, numpy.integer)) or not 1 <= width <= MAX_WIDTH:
        raise ValueError(f"width must be an integer from 1 to {MAX_WIDTH} pixels (got {width})")
    if not (numpy.isfinite(chain_width) and chain_width > 0.0):
        raise ValueError(f"chain_width must be a positive number (got {chain_width})")
    values, label = drawn_values(particles, array, component)
    name = array if array is not None else DEFAULT_ARRAY.get(snapshot_kind(particles))
    outlines = polygons(particles)
    low, high = colour_limits(values, lower, upper)
    grain_outlines = polygons(grains) if grains is not None else []
    if grains is not None and snapshot_kind(grains) != "particles":
        raise SnapshotError("the --particles file is not a particles snapshot")
    points = numpy.concatenate(outlines + grain_outlines)
    x0, y0 = points.min(axis=0)
    x1, y1 = points.max(axis=0)
    margin = 0.025 * max(x1 - x0, y1 - y0) or 1e-3
    dpi = 100
    aspect = (y1 - y0 + 2 * margin) / (x1 - x0 + 2 * margin)
    figure = plt.figure(figsize=(width / dpi, max(width * 0.82 * aspect, 120) / dpi), dpi=dpi)
    axes = figure.add_axes([0.02, 0.02, 0.78, 0.92])
    pores = snapshot_kind(particles) == "pores"
    patches = matplotlib.collections.PolyCollection(
        outlines, cmap=colour_map, edgecolors=(0.15, 0.15, 0.15), linewidths=0.2 if pores else 0.4)
    patches.set_array(values)
    patches.set_clim(low, high)
    axes.add_collection(patches)
    if grain_outlines:
        axes.add_collection(matplotlib.collections.PolyCollection(
            grain_outlines, facecolors="none", edgecolors="black", linewidths=0.8))
    if pipes:
        if not pores:
            raise SnapshotError("--pipes needs a pores snapshot")
        segments, flows = pipe_segments(particles)
        axes.add_collection(matplotlib.collections.LineCollection(
            segments, linewidths=chain_widths(flows, chain_width), colors="white",
            capstyle="round"))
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
    bar.set_label(f"{label} ({UNITS[name]})" if name in UNITS else label)
    step, time = snapshot_step(particles), snapshot_time(particles)
    if step is not None:
        title = f"step {step}, t = {time:.6g} s" if time is not None else f"step {step}"
        axes.set_title(("pores, " if pores else "") + title, fontsize=10)
    return figure, axes


def series_inputs(path):
    """The files a snapshot argument reads: the file, and the frames of a .pvd."""
    if not path.endswith(".pvd"):
        return [path]
    try:
        return [path] + [frame for _, frame in series_frames(path)]
    except SnapshotError:
        return [path]


def build_parser():
    """The command line, every option with its type and range (tool_options)."""
    parser = tool_options.parser(
        prog=os.path.basename(__file__),
        description=__doc__.splitlines()[0] + " Exit status 0, 1 when a file cannot be drawn "
                    "as asked, 2 on a bad command line.")
    parser.add_argument("input", type=tool_options.existing_file,
                        help="particles or pores snapshot: a .vtp, or a .pvd series")
    parser.add_argument("output", type=tool_options.image_output,
                        help="image file to write (PNG; another format by its extension)")
    parser.add_argument("--frame", type=tool_options.any_int, default=None,
                        help="frame of a .pvd: 0 the first, -1 the last (default)")
    parser.add_argument("--array", type=tool_options.word, default=None,
                        help="cell array to colour by (default mean_stress for particles, "
                             "excess_pressure for pores)")
    parser.add_argument("--component", type=tool_options.int_at_least(0), default=None,
                        help="component of a vector/tensor array, >= 0 (default: magnitude)")
    parser.add_argument("--min", type=tool_options.finite_float, default=None,
                        help="bottom of the colour range")
    parser.add_argument("--max", type=tool_options.finite_float, default=None,
                        help="top of the colour range")
    parser.add_argument("--colour-map", type=tool_options.colormap_name, default="viridis",
                        help="matplotlib colour map (default viridis)")
    parser.add_argument("--chains", type=tool_options.existing_file, default=None,
                        help="contacts snapshot (.vtp or .pvd) to draw the force chains of")
    parser.add_argument("--chain-width", type=tool_options.positive_float, default=3.0,
                        help="width of the strongest chain, or of the pipe of largest |flow| "
                             "(points, > 0, default 3)")
    parser.add_argument("--pipes", action="store_true",
                        help="pores snapshot: draw the pipes, width proportional to |flow|")
    parser.add_argument("--particles", type=tool_options.existing_file, default=None,
                        help="particles snapshot (.vtp or .pvd, the frame of the same step) "
                             "whose grain outlines are drawn on top")
    parser.add_argument("--width", type=tool_options.int_range(100, MAX_WIDTH), default=1000,
                        help=f"image width in pixels, 100 to {MAX_WIDTH} (default 1000)")
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.min is not None and args.max is not None and not args.min < args.max:
        parser.error(f"--min {args.min:g} must be below --max {args.max:g}")
    if args.frame is not None and not args.input.endswith(".pvd"):
        parser.error("--frame needs a .pvd series")
    inputs = [("INPUT", f) for f in series_inputs(args.input)]
    inputs += [("--chains", f) for f in series_inputs(args.chains)] if args.chains else []
    inputs += [("--particles", f) for f in series_inputs(args.particles)] if args.particles else []
    tool_options.check_outputs(parser, [("OUTPUT", args.output)], inputs)
    try:
        data = read_snapshot(select_frame(args.input, args.frame))
        contacts = matching_snapshot(args.chains, data, "--chains") if args.chains else None
        grains = (matching_snapshot(args.particles, data, "--particles") if args.particles
                  else None)
        figure, _ = draw(data, args.array, args.component, args.min, args.max, contacts,
                         args.chain_width, args.width, args.colour_map, args.pipes, grains)
        figure.savefig(args.output, dpi=100)
    except SnapshotError as error:
        sys.exit(f"render_snapshot: {error}")
    except OSError as error:
        sys.exit(f"render_snapshot: cannot write '{args.output}': {error.strerror}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
