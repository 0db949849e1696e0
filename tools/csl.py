#!/usr/bin/python3
"""Critical state line of a study: M, lambda and Gamma with R^2 and confidence intervals.

    tools/csl.py out/study/study.json
    tools/csl.py out/study/study.json --json out/study/csl.json --csv out/study/csl_runs.csv

Each member of the manifest (see study.py) is read, its last shear tested for a critical
state (critical_state.py, same options), and the critical-state points (window means) of the
members that reached one are fitted:
    q = M p'                        through the origin, by least squares;
    e = Gamma - lambda ln(p'/kPa)   by least squares (p' in kPa);
separately for drained, constant-volume and cylinder members and for all of them together
(members of the main series only: the Kw-study members change the water). Intervals are
Student-t intervals on the fitted coefficients (95% by default; n - 1 degrees of freedom for M,
n - 2 for lambda and Gamma). phi_cs = asin(M/2) (2D: q = s1 - s3, p = (s1 + s3)/2).
Members not at a critical state are listed with the reason and never fitted; members without
a table are listed as missing.

A member run on several samples (manifest keys member and seed, `-seeds S` of
scripts/study.sh) is one point: its critical state is detected on the mean curve of its seeds
(seeds.py) and the window means of each seed over that window are reported with their 95%
interval. The CSL is fitted to the members' means, so the scatter of the points about the line,
from which its intervals come, holds the seed-to-seed scatter (divided by S, as a mean's) and
the members' departures from one line alike; it does not need a separate term.

Whether the methods' lines differ is an analysis of covariance (stats.compare_lines) on the
members at a critical state: one line of e on ln p' (and one M) for all against one per method,
an F test with its p-value, for the three methods, drained against undrained, and constant
volume against cylinder.

    tools/csl.py out/study.jsonl --more out/members

--more DIR writes DIR/NAME.more (the reason, one line) for each member still moving at the end
of its shear, the members that more strain may bring to a critical state
(examples/study/in.extend continues exactly those), and removes the NAME.more of the others.
"""
import csv
import json
import math
import os
import sys

import numpy as np

import dataclasses

import critical_state
import tool_options
from seeds import mean_curve, seed_spread
from stats import compare_lines, fit_line, fit_through_origin
from study import ManifestError, group_members, read_manifest
from thermo_table import ThermoError, read

GROUPS = ("drained", "constant_volume", "cylinder", "all")


def analyse_run(run, options):
    """{"run", "status" (missing, unreadable, not reached, reached), "result", "error"}."""
    entry = {"run": run, "status": "missing", "result": None, "error": ""}
    if not run.exists:
        return entry
    try:
        shear = read(run.table).last_shear()
        for path in run.continued:
            if not os.path.isfile(path):
                raise ThermoError(f"{path}: the continuation of {run.name} is missing")
            shear = shear.continued_by(read(path).last_shear())
        entry["result"] = critical_state.detect(shear, **options)
    except (ThermoError, KeyError) as err:
        entry.update(status="unreadable", error=str(err.args[0]))
        return entry
    entry["shear"] = shear
    entry["status"] = "reached" if entry["result"]["reached"] else "not reached"
    return entry


SEED_QUANTITIES = ("q", "p", "e", "u")


def analyse_member(seeds, options, confidence=0.95):
    """A member over its seeds (runs of one test on independent samples): with one seed, that
    run's entry; with several, the critical state detected on the mean curve of the seeds
    present (seeds.mean_curve), "seeds" the seeds' own entries and "seed_stats" the mean, sd
    and interval over the seeds of each one's mean over the mean curve's window. A member is
    unreadable if a seed is, missing if every seed is."""
    runs = [analyse_run(run, options) for run in seeds]
    if len(seeds) == 1:
        return dict(runs[0], seeds=runs)
    run = dataclasses.replace(seeds[0], name=seeds[0].member_name)
    entry = {"run": run, "status": "missing", "result": None, "error": "", "seeds": runs}
    unreadable = [x for x in runs if x["status"] == "unreadable"]
    present = [x for x in runs if x["status"] in ("reached", "not reached")]
    if unreadable:
        entry.update(status="unreadable", error=unreadable[0]["error"])
        return entry
    if not present:
        return entry
    try:
        curve = mean_curve([x["shear"] for x in present])
        entry["result"] = critical_state.detect(curve, **options)
    except (ThermoError, KeyError) as err:
        entry.update(status="unreadable", error=str(err.args[0]))
        return entry
    entry["shear"] = curve
    entry["status"] = "reached" if entry["result"]["reached"] else "not reached"
    result = entry["result"]
    if "ea_start" in result:
        stats = {}
        for name in SEED_QUANTITIES:
            values = []
            for x in present:
                if name not in x["shear"]:
                    break
                ea = np.asarray(x["shear"]["ea"], float)
                rows = (ea >= result["ea_start"] - 1e-9) & (ea <= result["ea_end"] + 1e-9)
                values.append(float(np.mean(np.asarray(x["shear"][name], float)[rows])))
            else:
                stats[name] = seed_spread(values, confidence)
        entry["seed_stats"] = stats
    return entry


def analyse(runs, options=None, confidence=0.95):
    """One entry per member (group_members), in the manifest's order."""
    return [analyse_member(seeds, options or {}, confidence) for _, seeds in group_members(runs)]


def fit_group(points, confidence=0.95):
    """CSL of critical-state points [(p' Pa, q Pa, e)]: dict with n, M, lambda, Gamma (each
    value, ci, and r2 for M and for the e line), phi_cs_deg; a 'note' when too few points."""
    fit = {"n": len(points)}
    if not points:
        fit["note"] = "no member at a critical state"
        return fit
    p_kpa = np.array([pt[0] for pt in points]) / 1e3
    q_kpa = np.array([pt[1] for pt in points]) / 1e3
    e = np.array([pt[2] for pt in points])
    m = fit_through_origin(p_kpa, q_kpa, confidence)
    fit["M"] = {"value": m["slope"], "ci": m["slope_ci"], "r2": m["r2"]}
    fit["phi_cs_deg"] = math.degrees(math.asin(min(m["slope"] / 2.0, 1.0)))
    if len(points) < 2 or np.ptp(p_kpa) == 0.0:
        fit["note"] = "lambda and Gamma need two members at different p'"
        return fit
    line = fit_line(np.log(p_kpa), e, confidence)
    fit["lambda"] = {"value": -line["slope"], "ci": line["slope_ci"]}
    fit["Gamma"] = {"value": line["intercept"], "ci": line["intercept_ci"], "r2": line["r2"]}
    return fit


def fit_study(entries, confidence=0.95):
    """{group: fit} over the main-series members at a critical state."""
    fits = {}
    for group in GROUPS:
        members = [x for x in entries if x["status"] == "reached" and x["run"].series == "main"
                   and (group == "all" or x["run"].method == group)]
        points = [(x["result"]["mean"]["p"], x["result"]["mean"]["q"], x["result"]["mean"]["e"])
                  for x in members]
        fits[group] = dict(fit_group(points, confidence), runs=[x["run"].name for x in members])
    return fits


def _main_points(entries, methods):
    members = [x for x in entries if x["status"] == "reached" and x["run"].series == "main"
               and x["run"].method in methods]
    return ([x["result"]["mean"]["p"] / 1e3 for x in members],
            [x["result"]["mean"]["q"] / 1e3 for x in members],
            [x["result"]["mean"]["e"] for x in members], [x["run"].method for x in members])


def compare_methods(entries):
    """Whether the methods' critical state lines differ (stats.compare_lines, an analysis of
    covariance on the members' critical states): of e on ln(p'/kPa) and of q on p' through the
    origin (M), with the three methods as the factor ("methods") and with drained against
    undrained (constant volume and cylinder together: "drained_undrained") and constant volume
    against cylinder ("undrained_methods")."""
    out = {}
    for key, methods, relabel in (
            ("methods", ("drained", "constant_volume", "cylinder"), None),
            ("drained_undrained", ("drained", "constant_volume", "cylinder"),
             lambda m: "drained" if m == "drained" else "undrained"),
            ("undrained_methods", ("constant_volume", "cylinder"), None)):
        p, q, e, labels = _main_points(entries, methods)
        if relabel:
            labels = [relabel(m) for m in labels]
        if len(set(labels)) < 2:
            out[key] = {"note": "fewer than two groups with members at a critical state"}
            continue
        out[key] = {"groups": sorted(set(labels), key=labels.index), "n": len(labels),
                    "e_line": compare_lines(np.log(p), e, labels)["lines"],
                    "M": compare_lines(p, q, labels, through_origin=True)["lines"]}
    return out


def comparison_table(comparison):
    lines = ["Do the methods' lines differ? (analysis of covariance; p < 0.05: they differ)"]
    for key, title in (("methods", "drained / constant volume / cylinder"),
                       ("drained_undrained", "drained / undrained"),
                       ("undrained_methods", "constant volume / cylinder")):
        c = comparison[key]
        if "note" in c:
            lines.append(f"  {title}: {c['note']}")
            continue
        parts = []
        for name, test in (("M", c["M"]), ("e-ln p' line", c["e_line"])):
            if test["F"] is None:
                parts.append(f"{name}: {test['note']}")
            else:
                parts.append(f"{name}: F({test['dof1']},{test['dof2']}) = {test['F']:.3g}, "
                             f"p = {test['p_value']:.3g}")
        lines.append(f"  {title} ({c['n']} members): " + "; ".join(parts))
    return lines


def _pm(value, ci, digits):
    if value is None:
        return "-"
    text = f"{value:.{digits}f}"
    return text + (f" +- {ci:.{digits}f}" if ci is not None else " (no CI)")


def _r2(value):
    return "-" if value is None else f"{value:.3f}"


def csl_table(fits, confidence):
    head = (f"Critical state line: q = M p', e = Gamma - lambda ln(p'/kPa); "
            f"{100 * confidence:g}% confidence intervals (Student t)")
    lines = [head, f"{'group':<16}{'n':>3}  {'M':<18}{'R2':>7}{'phi_cs':>8}  "
                   f"{'lambda':<18}{'Gamma':<18}{'R2':>7}"]
    for group in GROUPS:
        f = fits[group]
        m, lam, gam = f.get("M", {}), f.get("lambda", {}), f.get("Gamma", {})
        phi = f"{f['phi_cs_deg']:.1f}" if "phi_cs_deg" in f else "-"
        lines.append(f"{group:<16}{f['n']:>3}  {_pm(m.get('value'), m.get('ci'), 4):<18}"
                     f"{_r2(m.get('r2')):>7}{phi:>8}  {_pm(lam.get('value'), lam.get('ci'), 4):<18}"
                     f"{_pm(gam.get('value'), gam.get('ci'), 4):<18}{_r2(gam.get('r2')):>7}"
                     + (f"  ({f['note']})" if "note" in f else ""))
    return lines


def runs_table(entries):
    names = ("q", "p'", "q/p'", "e", "u")
    lines = ["Members at a critical state (window means, kPa):",
             f"  {'name':<32}" + "".join(f"{n:>{w}}" for n, w in zip(names, (10, 10, 8, 8, 10)))
             + "  window ea"]
    for x in entries:
        if x["status"] != "reached":
            continue
        m, r = x["result"]["mean"], x["result"]
        u = f"{m['u'] / 1e3:10.2f}" if "u" in m else f"{'-':>10}"
        series = "  (Kw series)" if x["run"].series == "kw" else ""
        lines.append(f"  {x['run'].name:<32}{m['q'] / 1e3:10.2f}{m['p'] / 1e3:10.2f}"
                     f"{m['q'] / m['p']:8.4f}{m['e']:8.4f}{u}  {100 * r['ea_start']:.1f}-"
                     f"{100 * r['ea_end']:.1f}%{series}")
        stats = x.get("seed_stats")
        if stats:
            n = stats["q"]["n"]
            spread = ", ".join(
                f"{k} {v['ci'] / (1e3 if k != 'e' else 1.0):.{2 if k != 'e' else 4}f}"
                for k, v in stats.items() if v["ci"] is not None)
            lines.append(f"    mean of {n} seeds; 95% interval of the seeds' window means: "
                         f"+- {spread}")
    if not any(x["status"] == "reached" for x in entries):
        lines.append("  (none)")
    for status, title in (("not reached", "Not at a critical state (excluded from the fits):"),
                          ("unreadable", "Unreadable tables (excluded):"),
                          ("missing", "Missing members (no table yet):")):
        rows = [x for x in entries if x["status"] == status]
        if rows:
            lines.append(title)
        for x in rows:
            why = {"not reached": (x["result"] or {}).get("reason", ""), "unreadable": x["error"],
                   "missing": x["run"].table}[status]
            lines.append(f"  {x['run'].name}: {why}")
    return lines


def report(entries, fits, confidence=0.95, comparison=None):
    extra = [""] + comparison_table(comparison) if comparison else []
    return "\n".join(csl_table(fits, confidence) + extra + [""] + runs_table(entries))


def entry_json(x):
    run = x["run"]
    out = {"name": run.name, "table": run.table, "method": run.method, "density": run.density,
           "pc": run.pc, "kw": run.kw, "series": run.series, "status": x["status"]}
    if x["error"]:
        out["error"] = x["error"]
    if x["result"] is not None:
        out["critical_state"] = x["result"]
    if len(x.get("seeds", [])) > 1:
        out["seeds"] = [{"name": s["run"].name, "seed": s["run"].seed, "status": s["status"]}
                        for s in x["seeds"]]
        if "seed_stats" in x:
            out["seed_stats"] = x["seed_stats"]
    return out


def write_json(path, entries, fits, confidence, comparison=None):
    document = {"confidence": confidence, "csl": fits, "runs": [entry_json(x) for x in entries]}
    if comparison is not None:
        document["comparison"] = comparison
    with open(path, "w", encoding="utf-8") as f:
        json.dump(critical_state.json_safe(document), f, indent=2)
        f.write("\n")


CSV_FIELDS = ("name", "method", "density", "series", "pc_kPa", "kw_Pa", "status", "ea_start",
              "ea_end", "q_kPa", "p_kPa", "e", "u_kPa", "q_spread_kPa", "p_spread_kPa",
              "e_spread", "reason")


def write_csv(path, entries):
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=CSV_FIELDS)
        writer.writeheader()
        for x in entries:
            run, r = x["run"], x["result"] or {}
            row = {"name": run.name, "method": run.method, "density": run.density,
                   "series": run.series, "pc_kPa": run.pc / 1e3, "kw_Pa": run.kw or "",
                   "status": x["status"], "ea_start": r.get("ea_start", ""),
                   "ea_end": r.get("ea_end", ""), "reason": r.get("reason", x["error"])}
            if x["status"] == "reached":
                m, s = r["mean"], r["spread"]
                row.update(q_kPa=m["q"] / 1e3, p_kPa=m["p"] / 1e3, e=m["e"],
                           u_kPa=m["u"] / 1e3 if "u" in m else "", q_spread_kPa=s["q"] / 1e3,
                           p_spread_kPa=s["p"] / 1e3, e_spread=s["e"])
            writer.writerow(row)


def write_more_markers(folder, entries):
    """NAME.more in folder for the runs of the members still moving (every seed of a member
    whose mean curve is: they are continued together, so that the mean stays over the same
    seeds); a stale one of the others is removed. Returns the names marked."""
    marked = []
    for x in entries:
        reason = (x["result"] or {}).get("reason", "")
        moving = x["status"] == "not reached" and reason.startswith("still moving")
        for run in [s["run"] for s in x.get("seeds", [x])]:
            path = os.path.join(folder, run.name + ".more")
            if moving:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(reason + "\n")
                marked.append(run.name)
            elif os.path.exists(path):
                os.remove(path)
    return marked


def member_inputs(runs):
    """(label, path) of every file the members of a study are read from (their tables and
    continuations): the inputs an output may not overwrite."""
    inputs = []
    for run in runs:
        inputs.append((f"table of member {run.name}", run.table))
        inputs += [(f"continuation of member {run.name}", path) for path in run.continued]
    return inputs


def build_parser():
    """The command line, every option with its type and range (tool_options)."""
    parser = tool_options.parser(
        prog=os.path.basename(__file__),
        description="Critical state line of a polydem study. Exit status 0, 1 when the manifest "
                    "or a member's table is unreadable, 2 on a bad command line.")
    parser.add_argument("manifest", type=tool_options.existing_file,
                        help="study manifest (JSON or JSON Lines, see study.py)")
    critical_state.add_detection_options(parser)
    parser.add_argument("--confidence", type=tool_options.fraction_open, default=0.95,
                        help="confidence level of the intervals, in (0, 1) (default 0.95)")
    parser.add_argument("--json", metavar="FILE", type=tool_options.writable_output,
                        help="write the fits and members as JSON")
    parser.add_argument("--csv", metavar="FILE", type=tool_options.writable_output,
                        help="write one CSV row per member")
    parser.add_argument("--text", metavar="FILE", type=tool_options.writable_output,
                        help="write the text table to FILE as well")
    parser.add_argument("--more", metavar="DIR", type=tool_options.existing_folder,
                        help="write DIR/NAME.more for each member still moving (for in.extend)")
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    outputs = [("--json", args.json), ("--csv", args.csv), ("--text", args.text)]
    inputs = [("manifest", args.manifest)]
    tool_options.check_outputs(parser, outputs, inputs)
    try:
        runs = read_manifest(args.manifest)
    except ManifestError as err:
        print(f"csl: {err}", file=sys.stderr)
        return 1
    inputs += member_inputs(runs)
    if args.more:  # the markers written, and the stale ones removed, may not be inputs either
        outputs += [(f"--more marker of {run.name}", os.path.join(args.more, run.name + ".more"))
                    for run in runs]
    tool_options.check_outputs(parser, outputs, inputs)
    try:
        entries = analyse(runs, critical_state.detection_options(args), args.confidence)
    except ManifestError as err:
        print(f"csl: {err}", file=sys.stderr)
        return 1
    fits = fit_study(entries, args.confidence)
    comparison = compare_methods(entries)
    text = report(entries, fits, args.confidence, comparison)
    print(text)
    try:
        if args.text:
            with open(args.text, "w", encoding="utf-8") as f:
                f.write(text + "\n")
        if args.json:
            write_json(args.json, entries, fits, args.confidence, comparison)
        if args.csv:
            write_csv(args.csv, entries)
        if args.more:
            marked = write_more_markers(args.more, entries)
            print(f"{len(marked)} members still moving: marked for more strain in {args.more}")
    except OSError as err:
        print(f"csl: cannot write {err.filename}: {err.strerror}", file=sys.stderr)
        return 1
    return 1 if any(x["status"] == "unreadable" for x in entries) else 0


if __name__ == "__main__":
    sys.exit(main())
