"""A member of a study run on several independent samples (seeds): its mean curve and the
spread of its seeds.

A member's large-strain state is chaotic (manual/study.md: a change of the last bit moves q and
p' at 20-40% by tens of %), so only means over seeds (or over long windows) carry meaning. Given
the last shear of each seed:

* mean_curve: q, p', e, u, ev (every column) averaged over the seeds at common axial strains. The grid is the
  first seed's rows up to the smallest final strain of the seeds (every seed covers it), each
  seed's column interpolated linearly in ea onto it; with one seed it is that seed's table as
  it is. The mean curve also carries each column's standard deviation over the seeds
  (NAME_sd, ddof 1; 0 with one seed).
* seed_spread: the mean, standard deviation and Student-t interval half-width (ddof 1, S - 1
  degrees of freedom) of one value over the seeds (a window mean, a peak).

The critical state of the member is detected on its mean curve (critical_state.detect with the
options of a single shear): averaging over S seeds divides the fluctuations' variance by S, so
a tolerance that a steady single run passes 93% of the time is passed at least as often by a
steady mean.
"""
import math

import numpy as np

from stats import student_t_quantile
from thermo_table import ThermoError, ThermoTable

NOT_AVERAGED = ("ea", "step", "time", "stage")  # the grid, counters and labels


def mean_curve(shears):
    """The mean over seeds of their shears (ThermoTables with an `ea` column): a ThermoTable of
    ea and every other column that all seeds have (but step, time and stage), each with NAME_sd
    beside it."""
    if not shears:
        raise ValueError("a mean curve needs at least one shear")
    for shear in shears:
        if len(shear) == 0:
            raise ThermoError(f"{shear.source}: no rows")
        if "ea" not in shear:
            raise ThermoError(f"{shear.source}: no column 'ea'")
    first = shears[0]
    end = min(float(np.asarray(s["ea"], float)[-1]) for s in shears)
    ea_first = np.asarray(first["ea"], float)
    grid = ea_first[ea_first <= end + 1e-12]
    if len(grid) == 0:
        grid = ea_first[:1]
    names = [n for n in first.names if n not in NOT_AVERAGED and all(n in s for s in shears)]
    columns = {"ea": grid}
    for name in names:
        values = np.array([np.interp(grid, np.asarray(s["ea"], float),
                                     np.asarray(s[name], float)) for s in shears])
        columns[name] = values.mean(axis=0)
        columns[name + "_sd"] = (values.std(axis=0, ddof=1) if len(shears) > 1
                                 else np.zeros_like(grid))
    order = ["ea"] + [n for name in names for n in (name, name + "_sd")]
    source = first.source if len(shears) == 1 else f"mean of {len(shears)} seeds ({first.source}, ...)"
    return ThermoTable(order, columns, source)


def seed_spread(values, confidence=0.95):
    """{"mean", "sd", "ci", "n"} of one quantity over the seeds; sd and ci None with one seed."""
    values = np.asarray(values, float)
    n = len(values)
    if n == 0:
        raise ValueError("no values")
    out = {"mean": float(values.mean()), "n": n, "sd": None, "ci": None}
    if n > 1:
        sd = float(values.std(ddof=1))
        out.update(sd=sd, ci=student_t_quantile(0.5 + confidence / 2.0, n - 1) * sd / math.sqrt(n))
    return out
