#!/usr/bin/python3
"""The standard figures of a critical-state study, as PNG files.

    tools/study_figures.py out/study/study.json --out out/study/figures

From the members of a study manifest (study.py), their last shears and the critical state
line (csl.py, same detection options), writes into the output folder:

    q_ea.png              deviatoric stress against axial strain, one panel per method
    ev_ea.png             volumetric strain against axial strain (drained members)
    e_ea.png              void ratio against axial strain, one panel per method
    u_ea.png              excess pore pressure against axial strain (undrained members)
    stress_paths.png      q against p' with each method's CSL and the common CSL
    e_lnp.png             e against p' (log scale) with the common CSL
    cv_vs_cylinder.png    constant volume against cylinder at --compare-pc (default 200 kPa)
    kw_study.png          cylinder members at the Kw study's pressure, by water bulk modulus

Stresses in kPa, strains in %. Colour: confining pressure; solid lines dense, dashed loose.
Critical-state points (window means) are drawn only for members that reached one; members
that did not are drawn as curves and marked "no critical state" in the legend. A figure whose
members are not in the study (e.g. no cylinder members yet) is still written and says so.
p' and q are drawn from the columns given by --p-column and --q-column (default p and q).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np  # noqa: E402

import critical_state  # noqa: E402
import csl  # noqa: E402
import tool_options  # noqa: E402
from study import METHODS, ManifestError, read_manifest  # noqa: E402
from thermo_table import ThermoTable  # noqa: E402

FIGURES = ("q_ea", "ev_ea", "e_ea", "u_ea", "stress_paths", "e_lnp", "cv_vs_cylinder",
           "kw_study")
METHOD_TITLES = {"drained": "drained", "constant_volume": "constant volume",
                 "cylinder": "cylinder method"}
MARKERS = {"drained": "o", "constant_volume": "s", "cylinder": "^"}
LINESTYLES = {"dense": "-", "loose": "--"}


class Style:
    """Colour by confining pressure (log scale over the study's pressures)."""

    def __init__(self, entries):
        pcs = sorted({x["run"].pc for x in entries})
        self.pcs = pcs
        self.colormap = plt.get_cmap("viridis")
        lo, hi = np.log(pcs[0]), np.log(pcs[-1])
        self.span = (lo, hi if hi > lo else lo + 1.0)

    def colour(self, pc):
        lo, hi = self.span
        return self.colormap(0.85 * (np.log(pc) - lo) / (hi - lo))


def _label(x, with_method=False):
    run = x["run"]
    text = f"{run.density} {run.pc / 1e3:g} kPa"
    if with_method:
        text = f"{METHOD_TITLES[run.method]}, {text}"
    return text + ("" if x["status"] == "reached" else " (no critical state)")


def _curve(ax, x, column, style, scale, colour=None, label=None, **kw):
    shear = x["shear"]
    if column not in shear:
        return
    ax.plot(100 * shear["ea"], np.asarray(shear[column]) * scale, LINESTYLES[x["run"].density],
            color=colour if colour is not None else style.colour(x["run"].pc),
            label=label if label is not None else _label(x), lw=1.2, **kw)


def _note(ax, text):
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", wrap=True,
            fontsize=9, color="0.3", bbox={"facecolor": "white", "edgecolor": "0.7", "alpha": 0.9})


def _finish(ax, xlabel, ylabel, title=None):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7)


def _shown(entries, method=None, series="main", pc=None):
    return [x for x in entries if "shear" in x and (method is None or x["run"].method == method)
            and (series is None or x["run"].series == series)
            and (pc is None or np.isclose(x["run"].pc, pc))]


def _per_method(entries, style, column, scale, ylabel, methods=METHODS):
    fig, axes = plt.subplots(1, len(methods), figsize=(5 * len(methods), 4), squeeze=False)
    for ax, method in zip(axes[0], methods):
        shown = _shown(entries, method)
        for x in shown:
            _curve(ax, x, column, style, scale)
        if not shown:
            _note(ax, f"no {METHOD_TITLES[method]} members in this study")
        _finish(ax, "axial strain ea (%)", ylabel, METHOD_TITLES[method])
    fig.tight_layout()
    return fig


def figure_q_ea(entries, fits, style, options):
    return _per_method(entries, style, "q", 1e-3, "deviatoric stress q (kPa)")


def figure_ev_ea(entries, fits, style, options):
    return _per_method(entries, style, "ev", 100.0, "volumetric strain ev (%, contraction > 0)",
                       methods=("drained",))


def figure_e_ea(entries, fits, style, options):
    return _per_method(entries, style, "e", 1.0, "void ratio e")


def figure_u_ea(entries, fits, style, options):
    return _per_method(entries, style, "u", 1e-3, "excess pore pressure u (kPa)",
                       methods=("constant_volume", "cylinder"))


def _critical_points(ax, entries, method, x_of, y_of, **kw):
    reached = [x for x in _shown(entries, method) if x["status"] == "reached"]
    if reached:
        ax.plot([x_of(x["result"]["mean"]) for x in reached],
                [y_of(x["result"]["mean"]) for x in reached], MARKERS[method], mfc="none",
                color="k", ms=7, label=f"critical states ({METHOD_TITLES[method]})", **kw)


def figure_stress_paths(entries, fits, style, options):
    fig, axes = plt.subplots(1, len(METHODS), figsize=(15, 4.5), squeeze=False)
    for ax, method in zip(axes[0], METHODS):
        shown = _shown(entries, method)
        p_max = max([np.nanmax(x["shear"]["p"]) for x in shown] + [1.0]) / 1e3
        for x in shown:
            ax.plot(np.asarray(x["shear"]["p"]) / 1e3, np.asarray(x["shear"]["q"]) / 1e3,
                    LINESTYLES[x["run"].density], color=style.colour(x["run"].pc), lw=1.0,
                    label=_label(x))
        _critical_points(ax, entries, method, lambda m: m["p"] / 1e3, lambda m: m["q"] / 1e3)
        p_line = np.array([0.0, 1.05 * p_max])
        for group, ls in ((method, "-"), ("all", ":")):
            if "M" in fits[group]:
                m = fits[group]["M"]["value"]
                ax.plot(p_line, m * p_line, ls, color="r", lw=1.2,
                        label=f"CSL {'all members' if group == 'all' else 'this method'}: "
                              f"M = {m:.3f}")
        if not shown:
            _note(ax, f"no {METHOD_TITLES[method]} members in this study")
        _finish(ax, "mean effective stress p' (kPa)", "deviatoric stress q (kPa)",
                METHOD_TITLES[method])
    fig.tight_layout()
    return fig


def figure_e_lnp(entries, fits, style, options):
    fig, ax = plt.subplots(figsize=(7, 5))
    for x in _shown(entries):
        p = np.asarray(x["shear"]["p"]) / 1e3
        keep = p > 0
        ax.plot(p[keep], np.asarray(x["shear"]["e"])[keep], LINESTYLES[x["run"].density],
                color=style.colour(x["run"].pc), lw=0.8, alpha=0.5)
    for method in METHODS:
        _critical_points(ax, entries, method, lambda m: m["p"] / 1e3, lambda m: m["e"])
    fit = fits["all"]
    if "lambda" in fit:
        p_cs = [x["result"]["mean"]["p"] / 1e3 for x in _shown(entries)
                if x["status"] == "reached"]
        p_line = np.geomspace(0.7 * min(p_cs), 1.4 * max(p_cs), 50)
        lam, gam = fit["lambda"]["value"], fit["Gamma"]["value"]
        ax.plot(p_line, gam - lam * np.log(p_line), "r-", lw=1.2,
                label=f"CSL all members: e = {gam:.4f} - {lam:.4f} ln(p'/kPa)")
    else:
        _note(ax, "too few members at a critical state for the e - ln p' line")
    ax.set_xscale("log")
    _finish(ax, "mean effective stress p' (kPa, log scale)", "void ratio e",
            "void ratio against mean effective stress (faint: shear paths)")
    fig.tight_layout()
    return fig


def _comparison_rows(fig_rows, title):
    fig, axes = plt.subplots(fig_rows, 2, figsize=(11, 4 * fig_rows), squeeze=False)
    fig.suptitle(title)
    return fig, axes


def figure_cv_vs_cylinder(entries, fits, style, options):
    pc = options["compare_pc"]
    fig, axes = _comparison_rows(1, f"constant volume against cylinder method, "
                                    f"pc = {pc / 1e3:g} kPa")
    colours = {"dense": "C0", "loose": "C3"}
    lines = {"constant_volume": "-", "cylinder": "--"}
    for method in ("constant_volume", "cylinder"):
        for x in _shown(entries, method, pc=pc):
            for ax, column in zip(axes[0], ("q", "u")):
                if column in x["shear"]:
                    ax.plot(100 * x["shear"]["ea"], np.asarray(x["shear"][column]) / 1e3,
                            lines[method], color=colours[x["run"].density],
                            label=f"{METHOD_TITLES[method]}, {x['run'].density}")
    missing = [METHOD_TITLES[m] for m in ("constant_volume", "cylinder")
               if not _shown(entries, m, pc=pc)]
    for ax, ylabel in zip(axes[0], ("deviatoric stress q (kPa)", "excess pore pressure u (kPa)")):
        if missing:
            _note(ax, f"no {' and no '.join(missing)} members at {pc / 1e3:g} kPa in this study")
        _finish(ax, "axial strain ea (%)", ylabel)
    fig.tight_layout()
    return fig


def figure_kw_study(entries, fits, style, options):
    kw_runs = _shown(entries, "cylinder", series="kw")
    pc = kw_runs[0]["run"].pc if kw_runs else options["compare_pc"]
    fig, axes = _comparison_rows(2, f"water bulk modulus Kw, cylinder method, pc = {pc / 1e3:g} kPa"
                                    " (black: constant volume)")
    cylinders = sorted((x for x in _shown(entries, "cylinder", series=None, pc=pc)
                        if x["run"].kw is not None), key=lambda x: x["run"].kw)
    kws = sorted({x["run"].kw for x in cylinders})
    cmap = plt.get_cmap("plasma")
    for row, density in enumerate(("dense", "loose")):
        for ax, column in zip(axes[row], ("q", "u")):
            for x in _shown(entries, "constant_volume", pc=pc):
                if x["run"].density == density:
                    _curve(ax, x, column, style, 1e-3, colour="k", label="constant volume")
            for x in cylinders:
                if x["run"].density == density:
                    shade = cmap(0.8 * kws.index(x["run"].kw) / max(len(kws) - 1, 1))
                    _curve(ax, x, column, style, 1e-3, colour=shade,
                           label=f"cylinder, Kw = {x['run'].kw:.3g} Pa")
            if not any(x["run"].density == density for x in cylinders):
                _note(ax, f"no {density} cylinder members with Kw at {pc / 1e3:g} kPa "
                          "in this study")
            _finish(ax, "axial strain ea (%)", {"q": "deviatoric stress q (kPa)",
                                                 "u": "excess pore pressure u (kPa)"}[column],
                    density)
    fig.tight_layout()
    return fig


def use_columns(entries, columns):
    """Draws p' and q from the columns the detection used (e.g. {"p": "pb"})."""
    for x in entries:
        if "shear" not in x:
            continue
        shear = x["shear"]
        renamed = {**shear.columns, **{k: shear[c] for k, c in columns.items() if c in shear}}
        x["shear"] = ThermoTable(list(renamed), renamed, shear.source)


def write_figures(entries, fits, folder, compare_pc=200e3):
    """Writes every figure of FIGURES into folder; returns the paths."""
    os.makedirs(folder, exist_ok=True)
    style = Style(entries)
    options = {"compare_pc": compare_pc}
    paths = []
    for name in FIGURES:
        fig = globals()[f"figure_{name}"](entries, fits, style, options)
        path = os.path.join(folder, f"{name}.png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        paths.append(path)
    return paths


def build_parser():
    """The command line, every option with its type and range (tool_options)."""
    parser = tool_options.parser(
        prog=os.path.basename(__file__),
        description="Standard figures of a polydem study (PNG). Exit status 0, 1 when the "
                    "manifest is unreadable or no member has a table, 2 on a bad command line.")
    parser.add_argument("manifest", type=tool_options.existing_file,
                        help="study manifest (JSON or JSON Lines, see study.py)")
    parser.add_argument("--out", type=tool_options.output_folder, default="figures",
                        help="output folder, created if missing in a folder that exists "
                             "(default figures)")
    parser.add_argument("--compare-pc", type=tool_options.positive_float, default=200e3,
                        help="confining pressure of the constant volume / cylinder comparison "
                             "(Pa, > 0, default 200e3)")
    critical_state.add_detection_options(parser)
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    options = critical_state.detection_options(args)
    outputs = [(f"figure {name}.png of --out", os.path.join(args.out, f"{name}.png")) for name in FIGURES]
    inputs = [("manifest", args.manifest)]
    tool_options.check_outputs(parser, outputs, inputs)
    try:
        runs = read_manifest(args.manifest)
    except ManifestError as err:
        print(f"study_figures: {err}", file=sys.stderr)
        return 1
    inputs += csl.member_inputs(runs)
    tool_options.check_outputs(parser, outputs, inputs)
    entries = csl.analyse(runs, options)
    use_columns(entries, options["columns"])
    for x in entries:
        if x["status"] in ("missing", "unreadable"):
            print(f"study_figures: {x['run'].name}: {x['status']} {x['error']}".rstrip(),
                  file=sys.stderr)
    if not any("shear" in x for x in entries):
        print("study_figures: no member has a table to draw", file=sys.stderr)
        return 1
    try:
        paths = write_figures(entries, csl.fit_study(entries), args.out, args.compare_pc)
    except OSError as err:
        print(f"study_figures: cannot write {err.filename}: {err.strerror}", file=sys.stderr)
        return 1
    for path in paths:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
