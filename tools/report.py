#!/usr/bin/python3
"""The study's report: the reference study's claims, each with the figures that test it, its
numbers and a verdict (holds / does not hold / not resolved), and the critical state line per
method and together with the test of whether the methods' lines differ.

    tools/report.py out/study.jsonl --out out/report.md

The claims (../shared/reference-study.txt, sections 2.2, 2.3 and 3) and how each is judged:
1. Strength grows with the confining pressure: the drained members' peak q against pc, per
   density; holds when the slope of a line fitted to the members' peaks is positive with its
   95% interval above 0, does not when it is negative with its interval below 0.
2. The volume change tendency grows with the confining pressure: the same for the drained
   members' volumetric strain ev (contraction positive) at the end of the shear.
3. Constant volume and cylinder agree at 200 kPa (strength and pore pressure), dense and loose:
   q and u at 4% axial strain and the peak q, the cylinder's minus constant volume's. Judged
   on the members' seeds: the difference d with its 95% interval h (the two methods' seed
   intervals combined as sqrt(h_cv^2 + h_cyl^2)) against a tolerance of 10% of constant
   volume's value: holds when |d| + h <= 10%, does not when |d| - h > 10%, not resolved
   otherwise, and not resolved with one seed (a single member's large-strain state is chaotic,
   manual/study.md, so one run cannot carry a verdict on agreement).
4. The two methods get closer as Kw rises: the cylinder members at 200 kPa with Kw 2.2e7,
   2.2e8 and 2.2e9 (the Kw series and the main member), the gap |u_cyl - u_cv| at 4%; holds
   when it shrinks strictly with Kw for both densities, does not when it grows somewhere.
5. The undrained method has little effect on the CSL: the analysis of covariance of constant
   volume against cylinder (csl.compare_methods): holds when neither M nor the e-ln p' line
   differs at the 5% level, does not when one does, not resolved without enough members.
6. One CSL for drained and undrained: the same test, drained against undrained.
The critical states and the fits are csl.py's (same detection options).
"""
import datetime
import math
import os
import sys

import numpy as np

import critical_state
import csl
import tool_options
from seeds import seed_spread
from stats import fit_line
from study import ManifestError, read_manifest

TOLERANCE = 0.10  # of constant volume's value, claim 3
STRAIN = 0.04  # axial strain of the comparisons of claims 3 and 4
KW_SERIES = (2.2e7, 2.2e8, 2.2e9)
HOLDS, FAILS, OPEN = "holds", "does not hold", "not resolved"


def _value(shear, column, at=None):
    """A shear's column at axial strain `at` (linear interpolation), its peak (at=None: the
    largest value), its last value (at="end"), or None when the shear does not reach `at` or
    lacks the column."""
    if shear is None or column not in shear:
        return None
    ea = np.asarray(shear["ea"], float)
    values = np.asarray(shear[column], float)
    if at is None:
        return float(np.max(values))
    if at == "end":
        return float(values[-1])
    if len(ea) == 0 or ea[-1] < at:
        return None
    return float(np.interp(at, ea, values))


def seed_values(entry, column, at=None):
    """The value over each seed of a member that has a shear (seeds' own tables)."""
    out = []
    for seed in entry.get("seeds", [entry]):
        v = _value(seed.get("shear"), column, at)
        if v is not None:
            out.append(v)
    return out


def _find(entries, method, density, pc, kw=None, series="main"):
    for x in entries:
        r = x["run"]
        if (r.method, r.density, r.series) == (method, density, series) and \
                math.isclose(r.pc, pc) and (kw is None or (r.kw and math.isclose(r.kw, kw))):
            return x
    return None


def trend_claim(entries, column, at, what):
    """Claims 1 and 2: the drained members' value against pc, per density."""
    rows, verdicts = [], []
    for density in ("dense", "loose"):
        members = sorted((x for x in entries if x["run"].method == "drained" and
                          x["run"].density == density and x["run"].series == "main" and
                          x.get("shear") is not None), key=lambda x: x["run"].pc)
        points = [(x["run"].pc / 1e3, np.mean(seed_values(x, column, at))) for x in members
                  if seed_values(x, column, at)]
        if len(points) < 3:
            rows.append(f"| {density} | {len(points)} members | - | {OPEN} (fewer than 3) |")
            verdicts.append(OPEN)
            continue
        pc, value = zip(*points)
        fit = fit_line(pc, value)
        slope, ci = fit["slope"], fit["slope_ci"]
        verdict = HOLDS if slope - ci > 0 else FAILS if slope + ci < 0 else OPEN
        scale, unit, digits = (1e3, "kPa", 0) if column != "ev" else (1e-2, "%", 2)
        shown = ", ".join(f"{p:g}: {v / scale:.{digits}f}" for p, v in points)
        rows.append(f"| {density} | {what} ({unit}) at pc (kPa) {shown}; slope "
                    f"{slope / scale * 1e3:+.{digits}f} +- {ci / scale * 1e3:.{digits}f} {unit} "
                    f"per MPa | {verdict} |")
        verdicts.append(verdict)
    return rows, _combine(verdicts)


def _combine(verdicts):
    if FAILS in verdicts:
        return FAILS
    if OPEN in verdicts or not verdicts:
        return OPEN
    return HOLDS


def agreement(cv, cyl, column, at):
    """(row text, verdict) of claim 3 for one quantity."""
    a, b = seed_values(cv, column, at), seed_values(cyl, column, at)
    if not a or not b:
        return "no value", OPEN
    sa, sb = seed_spread(a), seed_spread(b)
    diff = sb["mean"] - sa["mean"]
    reference = abs(sa["mean"])
    scale = 1e3
    text = (f"cv {sa['mean'] / scale:.1f}, cylinder {sb['mean'] / scale:.1f} kPa, "
            f"difference {diff / scale:+.1f}")
    if sa["ci"] is None or sb["ci"] is None:
        return text + " (one seed: no interval)", OPEN
    half = math.hypot(sa["ci"], sb["ci"])
    limit = TOLERANCE * reference
    text += f" +- {half / scale:.1f} kPa (tolerance {limit / scale:.1f})"
    if abs(diff) + half <= limit:
        return text, HOLDS
    if abs(diff) - half > limit:
        return text, FAILS
    return text, OPEN


def agreement_claim(entries, pc=200e3):
    rows, verdicts = [], []
    for density in ("dense", "loose"):
        cv, cyl = (_find(entries, "constant_volume", density, pc),
                   _find(entries, "cylinder", density, pc, 2.2e9))
        if cv is None or cyl is None or cv.get("shear") is None or cyl.get("shear") is None:
            rows.append(f"| {density} | members missing | {OPEN} |")
            verdicts.append(OPEN)
            continue
        for label, column, at in ((f"q at {100 * STRAIN:g}%", "q", STRAIN),
                                  (f"u at {100 * STRAIN:g}%", "u", STRAIN),
                                  ("peak q", "q", None)):
            text, verdict = agreement(cv, cyl, column, at)
            rows.append(f"| {density} {label} | {text} | {verdict} |")
            verdicts.append(verdict)
    return rows, _combine(verdicts)


def kw_claim(entries, pc=200e3):
    rows, verdicts = [], []
    for density in ("dense", "loose"):
        cv = _find(entries, "constant_volume", density, pc)
        gaps = []
        for kw in KW_SERIES:
            series = "main" if kw == KW_SERIES[-1] else "kw"
            x = _find(entries, "cylinder", density, pc, kw, series)
            a = seed_values(cv, "u", STRAIN) if cv else []
            b = seed_values(x, "u", STRAIN) if x else []
            gaps.append(abs(np.mean(b) - np.mean(a)) if a and b else None)
        if None in gaps:
            rows.append(f"| {density} | members missing | {OPEN} |")
            verdicts.append(OPEN)
            continue
        shrinking = all(g1 > g2 for g1, g2 in zip(gaps, gaps[1:]))
        verdict = HOLDS if shrinking else FAILS
        shown = ", ".join(f"Kw {kw:.1e}: {g / 1e3:.1f}" for kw, g in zip(KW_SERIES, gaps))
        rows.append(f"| {density} | gap in u at {100 * STRAIN:g}% (kPa): {shown} | {verdict} |")
        verdicts.append(verdict)
    return rows, _combine(verdicts)


def ancova_claim(comparison, key):
    c = comparison[key]
    if "note" in c:
        return [f"| - | {c['note']} | {OPEN} |"], OPEN
    rows, verdicts = [], []
    for name, test in (("M", c["M"]), ("e against ln p'", c["e_line"])):
        if test["F"] is None:
            rows.append(f"| {name} | {test['note']} | {OPEN} |")
            verdicts.append(OPEN)
            continue
        verdict = HOLDS if test["p_value"] >= 0.05 else FAILS
        rows.append(f"| {name} | {' / '.join(c['groups'])}, {c['n']} members: F({test['dof1']}, "
                    f"{test['dof2']}) = {test['F']:.3g}, p = {test['p_value']:.3g} | {verdict} |")
        verdicts.append(verdict)
    return rows, _combine(verdicts)


def _fit_rows(fits):
    rows = ["| group | members | M | phi_cs (deg) | lambda | Gamma |", "|---|---|---|---|---|---|"]
    for group in csl.GROUPS:
        f = fits[group]
        m, lam, gam = f.get("M", {}), f.get("lambda", {}), f.get("Gamma", {})
        phi = f"{f['phi_cs_deg']:.1f}" if "phi_cs_deg" in f else "-"
        rows.append(f"| {group} | {f['n']} | {csl._pm(m.get('value'), m.get('ci'), 3)} | {phi} | "
                    f"{csl._pm(lam.get('value'), lam.get('ci'), 4)} | "
                    f"{csl._pm(gam.get('value'), gam.get('ci'), 3)} |")
    return rows


INERTIAL_LIMIT = 1e-3  # quasi-static: the inertial number on every row at or below it


def inertial_rows(entries):
    """Report lines on the inertial number: its largest value over every row of every seed of
    every member that has an `inertial` column, and the members above INERTIAL_LIMIT."""
    worst, above, without = (0.0, None), [], []
    for x in entries:
        values = [float(np.nanmax(np.asarray(s["shear"]["inertial"], float)))
                  for s in x.get("seeds", [x]) if s.get("shear") is not None
                  and "inertial" in s["shear"] and len(s["shear"]) > 0]
        if not values:
            if x.get("shear") is not None:
                without.append(x["run"].name)
            continue
        largest = max(values)
        if largest > worst[0]:
            worst = (largest, x["run"].name)
        if largest > INERTIAL_LIMIT:
            above.append(f"{x['run'].name} ({largest:.2g})")
    if worst[1] is None:
        return ["No member's table has the `inertial` column."]
    lines = [f"Largest inertial number on any row of any member: {worst[0]:.3g} "
             f"({worst[1]}); limit {INERTIAL_LIMIT:g}: " +
             ("every row at or below it." if not above else
              f"{len(above)} members above it: {', '.join(above)}.")]
    if without:
        lines.append(f"Without the column: {', '.join(without)}.")
    return lines


def build_report(entries, manifest, figures="figures", today=None):
    """The report's markdown text."""
    fits = csl.fit_study(entries)
    comparison = csl.compare_methods(entries)
    seeds = max((len(x.get("seeds", [x])) for x in entries), default=1)
    main = [x for x in entries if x["run"].series == "main"]
    reached = [x for x in main if x["status"] == "reached"]
    date = (today or datetime.date.today()).isoformat()
    out = [f"# Study report ({date})", "",
           f"Manifest {os.path.basename(manifest)}: {len(entries)} members, {seeds} seed(s) per "
           f"member; {len(reached)} of the {len(main)} main members at a critical state by their "
           "final strain (tools/critical_state.py's default test on each member's mean curve).",
           "", "## The critical state line", "",
           "q = M p', e = Gamma - lambda ln(p'/kPa); 95% intervals (Student t on the members' "
           "means, whose scatter about the line holds the seeds' scatter).", ""]
    out += _fit_rows(fits)
    out += ["", "## The reference study's claims", ""]
    claims = [
        ("1. Strength grows with the confining pressure (drained)",
         trend_claim(entries, "q", None, "peak q"), "q_ea.png"),
        ("2. The volume change tendency grows with the confining pressure (drained)",
         trend_claim(entries, "ev", "end", "final ev"), "ev_ea.png"),
        ("3. Constant volume and cylinder agree at 200 kPa", agreement_claim(entries),
         "cv_vs_cylinder.png"),
        ("4. The methods get closer as Kw rises", kw_claim(entries), "kw_study.png"),
        ("5. The undrained method has little effect on the CSL",
         ancova_claim(comparison, "undrained_methods"), "stress_paths.png"),
        ("6. One CSL for drained and undrained", ancova_claim(comparison, "drained_undrained"),
         "e_lnp.png"),
    ]
    summary = ["| claim | verdict |", "|---|---|"]
    for title, (rows, verdict), figure in claims:
        summary.append(f"| {title[3:]} | **{verdict}** |")
        out += [f"### {title}: {verdict}", "", f"Figure: [{figure}]({figures}/{figure})", "",
                "| case | figures | verdict |", "|---|---|---|"] + rows + [""]
    out[out.index("## The reference study's claims") + 2:
        out.index("## The reference study's claims") + 2] = summary + [""]
    out += ["## Quasi-static", ""] + inertial_rows(entries) + [""]
    not_reached = [x for x in main if x["status"] != "reached"]
    out += ["## Members not at a critical state", ""]
    out += [f"* {x['run'].name}: {x['status']}"
            f"{': ' + ((x['result'] or {}).get('reason') or x['error']) if x['status'] != 'missing' else ''}"
            for x in not_reached] or ["(none)"]
    out += ["", "How each verdict is reached: tools/report.py (its opening comment).", ""]
    return "\n".join(out)


def build_parser():
    parser = tool_options.parser(
        prog=os.path.basename(__file__),
        description="The reference study's claims with verdicts, from a polydem study. Exit "
                    "status 0, 1 when the manifest or a member's table is unreadable, 2 on a "
                    "bad command line.")
    parser.add_argument("manifest", type=tool_options.existing_file,
                        help="study manifest (JSON or JSON Lines, see study.py)")
    parser.add_argument("--out", metavar="FILE", type=tool_options.writable_output,
                        default="report.md", help="the report (default report.md)")
    parser.add_argument("--figures", default="figures",
                        help="the figures' folder, relative to the report (default figures)")
    critical_state.add_detection_options(parser)
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    tool_options.check_outputs(parser, [("--out", args.out)], [("manifest", args.manifest)])
    try:
        runs = read_manifest(args.manifest)
        tool_options.check_outputs(parser, [("--out", args.out)], csl.member_inputs(runs))
        entries = csl.analyse(runs, critical_state.detection_options(args))
    except ManifestError as err:
        print(f"report: {err}", file=sys.stderr)
        return 1
    text = build_report(entries, args.manifest, args.figures)
    try:
        with open(args.out, "w", encoding="utf-8") as f:
            f.write(text)
    except OSError as err:
        print(f"report: cannot write {err.filename}: {err.strerror}", file=sys.stderr)
        return 1
    print(f"report: {args.out}")
    return 1 if any(x["status"] == "unreadable" for x in entries) else 0


if __name__ == "__main__":
    sys.exit(main())
