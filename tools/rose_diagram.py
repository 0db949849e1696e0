#!/usr/bin/python3
"""Draw the rose diagram of the contact normals of a polydem contacts snapshot.

    tools/rose_diagram.py out/chains.pvd rose.png
    tools/rose_diagram.py out/chains_0000020000.vtp rose.png --bins 36 --weight normal_force
    tools/rose_diagram.py out/chains.pvd rose.png --frame 0 --csv rose.csv

INPUT is a contacts snapshot (`dump ID contacts N FILE` or `write_dump contacts FILE`): a .vtp,
or a .pvd series, of which the last frame is drawn unless --frame picks another. Each contact's
normal (the `normal` cell array) is a direction theta in [0, 180) degrees (a normal and its
opposite are one direction); the diagram shows, over the whole circle, the fraction of the
contacts in each of --bins sectors of [0, 180) (mirrored), or with --weight normal_force the
fraction of the total normal force, with the Rothenburg-Bathurst fit of the same quantity drawn
on top: E(theta) = (1 + a cos 2(theta - theta_a)) / (2 pi), a and theta_a by the estimator of the
thermo keywords `ac` and `thetac` (a e^{2i theta_a} = 2 <e^{2i theta}>, weighted by the normal
force with --weight normal_force), which the title gives. --csv writes the sectors (from, to in
degrees, fraction). Exit status 0, 1 when the file cannot be drawn, 2 on a bad command line.

Uses Debian's Python (/usr/bin/python3) with VTK's Python module (python3-vtk9) and matplotlib.
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy  # noqa: E402

import render_snapshot  # noqa: E402
import tool_options  # noqa: E402
from render_snapshot import SnapshotError  # noqa: E402


def contact_directions(data):
    """The directions theta in [0, pi) of the contacts' normals and their normal forces."""
    if data.GetCellData().GetArray("normal") is None or \
            data.GetCellData().GetArray("normal_force") is None:
        raise SnapshotError("not a contacts snapshot (no normal and normal_force cell arrays)")
    normals = render_snapshot.cell_values(data, "normal", component=0, family="lines")[0]
    normals_y = render_snapshot.cell_values(data, "normal", component=1, family="lines")[0]
    forces = render_snapshot.cell_values(data, "normal_force", family="lines")[0]
    theta = numpy.mod(numpy.arctan2(normals_y, normals), math.pi)
    return theta, forces


def fit(theta, weights):
    """a and theta_a (radians, [0, pi)) of E(theta) = (1 + a cos 2(theta - theta_a)) / (2 pi):
    a e^{2i theta_a} = 2 <e^{2i theta}>, the mean weighted by `weights`."""
    total = numpy.sum(weights)
    if not total > 0:
        return 0.0, 0.0
    c = 2.0 * numpy.sum(weights * numpy.cos(2 * theta)) / total
    s = 2.0 * numpy.sum(weights * numpy.sin(2 * theta)) / total
    a = math.hypot(c, s)
    direction = 0.5 * math.atan2(s, c) if a > 0 else 0.0
    return a, direction % math.pi


def sectors(theta, weights, bins):
    """The fraction of the weight in each of `bins` sectors of [0, pi); their edges."""
    edges = numpy.linspace(0.0, math.pi, bins + 1)
    counts, _ = numpy.histogram(theta, bins=edges, weights=weights)
    total = numpy.sum(weights)
    return (counts / total if total > 0 else counts.astype(float)), edges


def draw(fractions, edges, a, direction, title):
    """A polar bar chart of the sectors over the whole circle, with the fit's curve."""
    figure = plt.figure(figsize=(6, 6))
    axes = figure.add_subplot(projection="polar")
    width = edges[1] - edges[0]
    for shift in (0.0, math.pi):
        axes.bar(edges[:-1] + shift, fractions, width=width, align="edge", edgecolor="black",
                 color="tab:blue", alpha=0.6)
    curve = numpy.linspace(0.0, 2 * math.pi, 721)
    # The fit's share of one sector of width w: E(theta) w over the half circle, 2 pi E w / pi.
    axes.plot(curve, (1 + a * numpy.cos(2 * (curve - direction))) * width / math.pi, color="black")
    axes.set_title(title)
    return figure


def build_parser():
    parser = tool_options.parser(prog=os.path.basename(__file__),
                                 description=__doc__.splitlines()[0])
    parser.add_argument("input", type=tool_options.existing_file,
                        help="contacts snapshot: a .vtp, or a .pvd series")
    parser.add_argument("output", type=tool_options.image_output,
                        help="image file to write (PNG; another format by its extension)")
    parser.add_argument("--frame", type=tool_options.any_int, default=None,
                        help="frame of a .pvd: 0 the first, -1 the last (default)")
    parser.add_argument("--bins", type=tool_options.int_range(4, 360), default=18,
                        help="sectors over [0, 180) degrees, 4 to 360 (default 18)")
    parser.add_argument("--weight", type=tool_options.word, choices=("count", "normal_force"),
                        default="count",
                        help="what a sector counts: contacts (default) or their normal force")
    parser.add_argument("--csv", type=tool_options.writable_output, default=None,
                        help="also write the sectors: from, to (degrees), fraction")
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.frame is not None and not args.input.endswith(".pvd"):
        parser.error("--frame needs a .pvd series")
    outputs = [("OUTPUT", args.output)] + ([("--csv", args.csv)] if args.csv else [])
    tool_options.check_outputs(parser, outputs,
                               [("INPUT", f) for f in render_snapshot.series_inputs(args.input)])
    try:
        data = render_snapshot.read_snapshot(render_snapshot.select_frame(args.input, args.frame))
        theta, forces = contact_directions(data)
        if len(theta) == 0:
            raise SnapshotError("the snapshot has no contacts")
        weights = forces if args.weight == "normal_force" else numpy.ones_like(theta)
        fractions, edges = sectors(theta, weights, args.bins)
        a, direction = fit(theta, weights)
        step = render_snapshot.snapshot_step(data)
        title = (f"{len(theta)} contacts{'' if step is None else f', step {step}'}: "
                 f"a = {a:.3f} at {math.degrees(direction):.1f} deg")
        draw(fractions, edges, a, direction, title).savefig(args.output, dpi=100)
        if args.csv:
            with open(args.csv, "w") as out:
                out.write("from to fraction\n")
                for k, f in enumerate(fractions):
                    out.write(f"{math.degrees(edges[k]):.6g} {math.degrees(edges[k + 1]):.6g} "
                              f"{f:.9g}\n")
        print(f"a = {a:.6f}, theta = {math.degrees(direction):.4f} deg, {len(theta)} contacts")
    except SnapshotError as error:
        sys.exit(f"rose_diagram: {error}")
    except OSError as error:
        sys.exit(f"rose_diagram: {error}")


if __name__ == "__main__":
    main()
