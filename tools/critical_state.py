#!/usr/bin/python3
"""Critical-state detection on one shear of a polydem thermo table or log.

    tools/critical_state.py out/drained_thermo.txt
    tools/critical_state.py log.polydem --window 0.25 --json

The critical state is deformation at constant stress and constant volume. The test is made on
the window of the last `window` of axial strain of the last shear, [ea_end - window, ea_end]:
straight lines are fitted by least squares to q, p and e against ea over the whole window
(DEM values fluctuate from row to row; a fit over many rows averages that out, where slopes
from one row to the next would not), and the critical state is reached when every relative
slope |dX/dea| / |mean X| is below its tolerance. Then the window's mean values and standard
deviations are reported. Otherwise the run is reported as not at a critical state, with the
reason, and no critical-state values: a run still moving gives no point of a critical state
line.

Defaults, and why. They come from the fluctuations of a real run, examples/biaxial/in.drained
(1000 grains, dense, 200 kPa, drained to 40% axial strain, a thermo row every 0.11% of strain).
Beyond 15% of strain its Love-Weber q fluctuates about its trend by 10% (standard deviation),
p' by 5% and e by 1.4%, correlated over about 1% of strain (autocorrelation of q 0.53 at 0.5%,
0.31 at 1%). A block bootstrap of these residuals (tools/fluctuations.py) gives the relative
slopes that the fluctuations alone produce; the 95th percentile of |slope| is, for a window of
0.10 of strain, q 2.1, p' 1.0, e 0.37, and for a window of 0.20, q 0.75, p' 0.35, e 0.14 (the
constant-volume shear of the same sample, examples/biaxial/in.constant_volume: q 0.82,
p' 0.19 over 0.20).
* window = 0.20 of axial strain: over 0.10 a steady run can show a fitted drift of 20% of q,
  which no useful tolerance can tell from softening; 0.20 is the last half of a 40% shear.
* tolerances on |dX/dea| / |mean X| per unit axial strain: q 0.8, p 0.4, e 0.15, about the
  95th percentiles above: a steady 1000-grain drained run passes about 93% of the time (q and p'
  must both pass), a drift of q of twice its tolerance is caught about 96% of the time. Over
  the 0.20 window they allow a change of 16% of q, 8% of p' and 3% of e (a volumetric strain
  rate of about 2.5% of the axial one at e = 0.2). p' fluctuates half as much as q (drained:
  p' = s3 + q/2; constant volume: q 9%, p' 2%), so its slope is resolved twice as well and
  its tolerance is half of q's.
* min_strain = 0.30: the shear must reach ea >= 30%, so that the window starts at 10% or later.
  Dense samples peak at a few % and soften over 10-20% (the run above: 620 kPa at 3%, about
  370 kPa at 20%); 2D biaxial tests reach the critical state at 30-50%.
* min_rows = 20 rows in the window (a row every 1% of strain at least): fewer sample the
  fluctuations too coarsely for a slope.
The slope error reported is the least-squares standard error enlarged for the lag-1
autocorrelation r1 of the residuals by sqrt((1 + r1) / (1 - r1)) (an AR(1) model of the
fluctuations; conservative when they decorrelate faster, as DEM fluctuations do).
"""
import json
import os
import sys

import numpy as np

import tool_options
from thermo_table import ThermoError, read

DEFAULT_WINDOW = 0.20
DEFAULT_MIN_STRAIN = 0.30
DEFAULT_TOLERANCES = {"q": 0.8, "p": 0.4, "e": 0.15}
DEFAULT_MIN_ROWS = 20
MIN_ROWS_LEAST = 3  # a line through fewer rows has no residual, hence no slope error
STEADY = ("q", "p", "e")  # the quantities that must be steady
REPORTED = ("q", "p", "e", "u", "ev")  # mean and spread reported when the column exists


def relative_slope(ea, values):
    """Least-squares slope of values against ea, divided by |mean value|, and its standard
    error enlarged for the lag-1 autocorrelation of the residuals (same scaling). inf when the
    mean is 0."""
    ea, values = np.asarray(ea, float), np.asarray(values, float)
    em = ea - ea.mean()
    sxx = float(np.sum(em * em))
    slope = float(np.sum(em * (values - values.mean()))) / sxx
    residual = values - values.mean() - slope * em
    stderr = np.sqrt(float(np.sum(residual ** 2)) / max(len(ea) - 2, 1) / sxx)
    power = float(np.sum(residual * residual))
    r1 = float(np.sum(residual[1:] * residual[:-1])) / power if power > 0.0 else 0.0
    r1 = min(max(r1, 0.0), 0.99)
    stderr *= np.sqrt((1.0 + r1) / (1.0 - r1))
    scale = abs(float(values.mean()))
    if scale == 0.0:
        return np.inf, np.inf
    return slope / scale, stderr / scale


def check_options(window, tolerances, min_strain, min_rows):
    """ValueError unless the detection options are in their ranges (those of the command line:
    add_detection_options)."""
    if not 0.0 < window < 1.0:
        raise ValueError(f"window must be in (0, 1) (got {window})")
    if not 0.0 <= min_strain < 1.0:
        raise ValueError(f"min_strain must be in [0, 1) (got {min_strain})")
    for k, v in tolerances.items():
        if k not in DEFAULT_TOLERANCES:
            raise ValueError(f"no tolerance '{k}' (tolerances: {', '.join(DEFAULT_TOLERANCES)})")
        if not (0.0 < v < np.inf):
            raise ValueError(f"the tolerance of {k} must be a positive finite number (got {v})")
    if isinstance(min_rows, bool) or int(min_rows) != min_rows or min_rows < MIN_ROWS_LEAST:
        raise ValueError(f"min_rows must be an integer >= {MIN_ROWS_LEAST} (got {min_rows})")


def detect(shear, window=DEFAULT_WINDOW, tolerances=None, min_strain=DEFAULT_MIN_STRAIN,
           min_rows=DEFAULT_MIN_ROWS, columns=None):
    """Critical state of one shear (a ThermoTable of its rows).

    columns maps q, p, e (and u, ev) to the table's column names (default: the same names;
    e.g. {"p": "pb", "q": "qb"} for stresses from another source). Returns a dict: reached
    (bool), reason (str; why not, or "steady"), ea_start, ea_end, rows, relative_slope and
    slope_error (per quantity), tolerance, and only when reached: mean and spread (std) per
    quantity."""
    tol = dict(DEFAULT_TOLERANCES, **(tolerances or {}))
    check_options(window, tol, min_strain, min_rows)
    names = {k: k for k in REPORTED}
    names.update(columns or {})
    result = {"reached": False, "window": window, "tolerance": tol, "min_strain": min_strain}
    ea = np.asarray(shear["ea"], float)
    if len(ea) == 0:
        result["reason"] = "no rows"
        return result
    end = float(ea[-1])
    if not np.isfinite(end):
        result["reason"] = "ea is not finite at the end of the shear"
        return result
    rows = ea >= end - window - 1e-9  # 1e-9: a row at exactly end - window, up to rounding
    result.update(ea_start=float(ea[rows][0]), ea_end=end, rows=int(np.count_nonzero(rows)))
    if end < min_strain:
        result["reason"] = f"the shear ends at ea = {end:.4g}, below min_strain = {min_strain:g}"
        return result
    if result["rows"] < min_rows:
        result["reason"] = f"{result['rows']} rows in the window, fewer than {min_rows}"
        return result
    if not np.ptp(ea[rows]) > 0.0:
        result["reason"] = "ea does not change in the window"
        return result
    missing = [names[k] for k in STEADY if names[k] not in shear]
    if missing:
        raise ThermoError(f"{shear.source}: no column {', '.join(missing)} (columns: "
                          f"{' '.join(shear.names)})")
    data = {k: np.asarray(shear[names[k]], float)[rows] for k in REPORTED if names[k] in shear}
    bad = [k for k in STEADY if not np.all(np.isfinite(data[k]))]
    data = {k: v for k, v in data.items() if k in STEADY or np.all(np.isfinite(v))}
    if bad:
        result["reason"] = f"non-finite {', '.join(bad)} in the window"
        return result
    if float(np.mean(data["p"])) <= 0.0:
        result["reason"] = "p' <= 0 in the window (liquefied)"
        return result
    slopes = {k: relative_slope(ea[rows], data[k]) for k in STEADY}
    result["relative_slope"] = {k: s[0] for k, s in slopes.items()}
    result["slope_error"] = {k: s[1] for k, s in slopes.items()}
    moving = [f"{k} (|slope| {abs(s[0]):.3g} > {tol[k]:g})" for k, s in slopes.items()
              if not abs(s[0]) <= tol[k]]
    if moving:
        result["reason"] = "still moving: " + ", ".join(moving)
        return result
    result.update(reached=True, reason="steady",
                  mean={k: float(np.mean(v)) for k, v in data.items()},
                  spread={k: float(np.std(v)) for k, v in data.items()})
    return result


def detect_in_file(path, **options):
    """Critical state of the last shear of a thermo table or log file."""
    return detect(read(path).last_shear(), **options)


def json_safe(value):
    """value with every non-finite float replaced by None (JSON has no inf or NaN)."""
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


def _slopes_line(result):
    r, err, tol = result["relative_slope"], result["slope_error"], result["tolerance"]
    return "  relative slopes per unit ea: " + ", ".join(
        f"{k} {r[k]:+.3f} +- {err[k]:.3f} (tolerance {tol[k]:g})" for k in STEADY)


def format_result(result, label=""):
    head = f"{label}: " if label else ""
    span = (f"window ea {100 * result['ea_start']:.1f}-{100 * result['ea_end']:.1f}%, "
            f"{result['rows']} rows" if "rows" in result else "")
    if not result["reached"]:
        lines = [f"{head}critical state NOT reached ({result['reason']}); {span}".rstrip("; ")]
        if "relative_slope" in result:
            lines.append(_slopes_line(result))
        return "\n".join(lines)
    m, s = result["mean"], result["spread"]
    lines = [f"{head}critical state reached; {span}",
             f"  q  = {m['q'] / 1e3:.2f} kPa (spread {s['q'] / 1e3:.2f})",
             f"  p' = {m['p'] / 1e3:.2f} kPa (spread {s['p'] / 1e3:.2f})",
             f"  e  = {m['e']:.4f} (spread {s['e']:.4f})",
             f"  q/p' = {m['q'] / m['p']:.4f}"]
    if "u" in m:
        lines.append(f"  u  = {m['u'] / 1e3:.2f} kPa (spread {s['u'] / 1e3:.2f})")
    return "\n".join(lines + [_slopes_line(result)])


def add_detection_options(parser):
    """The options of detect(), shared by the tools that call it, with their ranges."""
    parser.add_argument("--window", type=tool_options.fraction_open, default=DEFAULT_WINDOW,
                        help=f"axial strain of the window, in (0, 1) (default {DEFAULT_WINDOW})")
    parser.add_argument("--min-strain", type=tool_options.fraction_from_zero,
                        default=DEFAULT_MIN_STRAIN,
                        help=f"least final axial strain, in [0, 1) (default {DEFAULT_MIN_STRAIN})")
    for k, v in DEFAULT_TOLERANCES.items():
        parser.add_argument(f"--tol-{k}", type=tool_options.positive_float, default=v,
                            help=f"tolerance on |d{k}/dea|/{k}, > 0 (default {v})")
    parser.add_argument("--min-rows", type=tool_options.int_at_least(MIN_ROWS_LEAST),
                        default=DEFAULT_MIN_ROWS,
                        help=f"least rows in the window, >= {MIN_ROWS_LEAST} "
                             f"(default {DEFAULT_MIN_ROWS})")
    parser.add_argument("--p-column", type=tool_options.column_name, default="p",
                        help="column of p' (default p)")
    parser.add_argument("--q-column", type=tool_options.column_name, default="q",
                        help="column of q (default q)")


def detection_options(args):
    return {"window": args.window, "min_strain": args.min_strain, "min_rows": args.min_rows,
            "tolerances": {k: getattr(args, f"tol_{k}") for k in DEFAULT_TOLERANCES},
            "columns": {"p": args.p_column, "q": args.q_column}}


def build_parser():
    """The command line, every option with its type and range (tool_options)."""
    parser = tool_options.parser(
        prog=os.path.basename(__file__),
        description="Critical state of the last shear of a polydem thermo table or log. "
                    "Exit status 0 when reached, 3 when not, 1 on an unreadable input, 2 on a "
                    "bad command line.")
    parser.add_argument("file", type=tool_options.existing_file,
                        help="thermo table (thermo_modify table) or log.polydem")
    add_detection_options(parser)
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        result = detect_in_file(args.file, **detection_options(args))
    except (ThermoError, KeyError) as err:
        print(f"critical_state: {err.args[0]}", file=sys.stderr)
        return 1
    if args.json:
        print(json.dumps(json_safe(result), indent=2))
    else:
        print(format_result(result, args.file))
    return 0 if result["reached"] else 3


if __name__ == "__main__":
    sys.exit(main())
