#!/usr/bin/python3
"""How large the fluctuations of a shear are, and which slopes they alone produce.

    tools/fluctuations.py out/drained_thermo.txt
    tools/fluctuations.py out/drained_thermo.txt --from 0.15 --windows 0.1 0.2 0.3

For the tolerances of critical_state.py on a sample of another size or another thermo rate.
On the last shear, beyond ea = --from (default 0.15), each of q, p', e is split into a trend
(a least-squares parabola in ea) and relative residuals r = (X - trend) / mean X. Printed per
quantity: the standard deviation of r, its autocorrelation at lags of about 0.5% and 1% of
strain, and, for each window length, the 95th percentile of |relative slope| that r alone gives
over that window: a block bootstrap (blocks of --block of strain, default 0.02, drawn at random
from r with a fixed seed and joined to the window's length), a straight line fitted to each of
2000 samples. A tolerance at that percentile passes a steady run of this kind 95% of the time.
"""
import os
import sys

import numpy as np

import tool_options
from thermo_table import ThermoError, read

QUANTITIES = ("q", "p", "e")


def residuals(ea, values):
    """Relative residuals about a parabola in ea."""
    trend = np.polyval(np.polyfit(ea, values, 2), ea)
    return (values - trend) / abs(float(np.mean(values)))


def autocorrelation(r, lag):
    if lag <= 0 or lag >= len(r):
        return float("nan")
    r = r - r.mean()
    return float(np.sum(r[lag:] * r[:-lag]) / np.sum(r * r))


def bootstrap_slope_percentile(r, row_strain, window, block, samples=2000, seed=1,
                               percentile=95.0):
    """percentile of |fitted slope| over a window, from block-bootstrap samples of r."""
    rng = np.random.default_rng(seed)
    rows = max(int(round(window / row_strain)) + 1, 3)
    block_rows = max(int(round(block / row_strain)), 1)
    ea = np.arange(rows) * row_strain
    em = ea - ea.mean()
    slopes = np.empty(samples)
    for k in range(samples):
        starts = rng.integers(0, len(r), size=rows // block_rows + 1)
        y = np.concatenate([np.take(r, np.arange(a, a + block_rows), mode="wrap")
                            for a in starts])[:rows]
        slopes[k] = np.sum(em * (y - y.mean())) / np.sum(em * em)
    return float(np.percentile(np.abs(slopes), percentile))


def analyse(shear, start=0.15, windows=(0.1, 0.15, 0.2, 0.25), block=0.02):
    """{quantity: {sd, r_half, r_one, p95: {window: value}}} and the mean row spacing."""
    ea = np.asarray(shear["ea"], float)
    keep = ea >= start
    if np.count_nonzero(keep) < 10:
        raise ThermoError(f"{shear.source}: fewer than 10 rows beyond ea = {start:g}")
    ea = ea[keep]
    row_strain = float(np.mean(np.diff(ea)))
    if not row_strain > 0.0:
        raise ThermoError(f"{shear.source}: ea does not grow beyond ea = {start:g}")
    out = {}
    for name in QUANTITIES:
        values = np.asarray(shear[name], float)[keep]
        if not np.all(np.isfinite(values)) or float(np.mean(values)) == 0.0:
            raise ThermoError(f"{shear.source}: {name} is not finite, or its mean is 0, beyond "
                              f"ea = {start:g}: no relative fluctuations")
        r = residuals(ea, values)
        out[name] = {"sd": float(np.std(r)),
                     "r_half": autocorrelation(r, int(round(0.005 / row_strain))),
                     "r_one": autocorrelation(r, int(round(0.01 / row_strain))),
                     "p95": {w: bootstrap_slope_percentile(r, row_strain, w, block)
                             for w in windows}}
    return out, row_strain


def build_parser():
    """The command line, every option with its type and range (tool_options)."""
    parser = tool_options.parser(
        prog=os.path.basename(__file__),
        description="Fluctuations of the last shear of a polydem thermo table or log. Exit "
                    "status 0, 1 on an unreadable input, 2 on a bad command line.")
    parser.add_argument("file", type=tool_options.existing_file,
                        help="thermo table (thermo_modify table) or log.polydem")
    parser.add_argument("--from", dest="start", type=tool_options.fraction_from_zero,
                        default=0.15,
                        help="analyse the rows beyond this axial strain, in [0, 1) "
                             "(default 0.15)")
    parser.add_argument("--windows", type=tool_options.fraction_open, nargs="+",
                        default=[0.1, 0.15, 0.2, 0.25],
                        help="window lengths in axial strain, each in (0, 1) "
                             "(default 0.1 0.15 0.2 0.25)")
    parser.add_argument("--block", type=tool_options.fraction_open, default=0.02,
                        help="bootstrap block length in axial strain, in (0, 1) (default 0.02)")
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        stats, row_strain = analyse(read(args.file).last_shear(), args.start, args.windows,
                                    args.block)
    except (ThermoError, KeyError) as err:
        print(f"fluctuations: {err.args[0]}", file=sys.stderr)
        return 1
    print(f"{args.file}: beyond ea = {args.start:g}, a row every {100 * row_strain:.3g}% of strain")
    print(f"{'':4}{'sd':>8}{'r(0.5%)':>9}{'r(1%)':>8}  95th percentile of |relative slope| "
          "from the fluctuations, by window")
    for name, s in stats.items():
        p95 = "  ".join(f"{w:g}: {v:.3g}" for w, v in s["p95"].items())
        print(f"{name:<4}{100 * s['sd']:7.2f}%{s['r_half']:9.2f}{s['r_one']:8.2f}  {p95}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
