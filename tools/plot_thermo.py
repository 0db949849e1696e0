#!/usr/bin/python3
"""Columns of polydem thermo tables against one column, one panel per column, as a PNG.

    tools/plot_thermo.py out/cavitation_cv_200e3.txt out/cavitation_cyl_200e3.txt \
        --y q p u cavfrac --label "constant volume" cylinder --out cavitation.png

Each input (a thermo table of `thermo_modify table` or a log.polydem; tools/thermo_table.py)
is one line in every panel; with --last-shear only the rows of its last shear are drawn.
Stresses and pressures (p q u s1 s3 sxx syy sxy wxx wyy pb qb ptot umin umax uspread uflow)
are drawn in kPa, strains (ea ev) in %; any other column as it is. Exit status 0, 1 on an
unreadable input or a column it does not have, 2 on a bad command line.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

import tool_options  # noqa: E402
from thermo_table import ThermoError, read  # noqa: E402

STRESSES = {"p", "q", "u", "s1", "s3", "sxx", "syy", "sxy", "wxx", "wyy", "pb", "qb", "ptot",
            "umin", "umax", "uspread", "uflow"}
STRAINS = {"ea", "ev"}


def scaled(name, values):
    """The column in the unit it is drawn in, and its axis label."""
    if name in STRESSES:
        return values / 1e3, f"{name} (kPa)"
    if name in STRAINS:
        return values * 1e2, f"{name} (%)"
    return values, name


def build_parser():
    """The command line, every option with its type and range (tool_options)."""
    parser = tool_options.parser(
        prog=os.path.basename(__file__),
        description="Columns of polydem thermo tables against one column, as a PNG. Exit "
                    "status 0, 1 on an unreadable input or a missing column, 2 on a bad "
                    "command line.")
    parser.add_argument("tables", type=tool_options.existing_file, nargs="+",
                        help="thermo tables (thermo_modify table) or logs")
    parser.add_argument("--x", type=tool_options.column_name, default="ea",
                        help="the column along the horizontal axis (default ea)")
    parser.add_argument("--y", type=tool_options.column_name, nargs="+", required=True,
                        help="the columns to draw, one panel each")
    parser.add_argument("--label", type=tool_options.label, nargs="+",
                        help="one legend label per table (default: the file names)")
    parser.add_argument("--last-shear", action="store_true",
                        help="only the rows of each table's last shear")
    parser.add_argument("--width", type=tool_options.int_range(100, 10000), default=1200,
                        help="image width in pixels, 100 to 10000 (default 1200)")
    parser.add_argument("--out", type=tool_options.image_output, required=True,
                        help="the PNG (or another matplotlib format) to write")
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.label is not None and len(args.label) != len(args.tables):
        parser.error(f"argument --label: {len(args.label)} labels for {len(args.tables)} tables")
    tool_options.check_outputs(parser, [("--out", args.out)],
                               [("table", t) for t in args.tables])
    labels = args.label or [os.path.basename(t) for t in args.tables]
    try:
        tables = []
        for path in args.tables:
            table = read(path)
            if args.last_shear:
                table = table.last_shear()
            for name in [args.x] + args.y:
                if name not in table.names:
                    raise ThermoError(f"{path}: no column '{name}' (it has: "
                                      f"{' '.join(table.names)})")
            tables.append(table)
    except ThermoError as err:
        print(f"plot_thermo: {err.args[0]}", file=sys.stderr)
        return 1
    count = len(args.y)
    dpi = 100
    figure, axes = plt.subplots(count, 1, sharex=True, squeeze=False,
                                figsize=(args.width / dpi, 0.45 * args.width / dpi * count / 2 + 1))
    for k, name in enumerate(args.y):
        axis = axes[k][0]
        for table, label in zip(tables, labels):
            x, x_label = scaled(args.x, table[args.x])
            y, y_label = scaled(name, table[name])
            axis.plot(x, y, label=label, linewidth=1.2)
        axis.set_ylabel(y_label)
        axis.grid(True, alpha=0.3)
    axes[0][0].legend()
    axes[-1][0].set_xlabel(x_label)
    figure.tight_layout()
    figure.savefig(args.out, dpi=dpi)
    print(f"plot_thermo: wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
