"""tools/report.py on small made-up studies whose verdicts are known: two undrained methods
that agree within their seeds' intervals, one that is 30% off, one seed (not resolved),
strengths that grow with pc, a Kw series whose gap shrinks."""
import json
import os

import numpy as np
import pytest

import csl
import report
from make_synthetic import table_lines, write_lines
from study import read_manifest

EA = np.round(np.arange(0.0, 0.4001, 0.005), 10)


def shear(q_cs, u_cs, p_cs, e_cs, rng, noise=0.01):
    """Rows of a shear rising to a critical state (q_cs, p_cs, e_cs, u_cs by 3% strain) with
    small white noise of relative size `noise`."""
    rise = 1.0 - np.exp(-EA / 0.01)
    jitter = lambda: 1.0 + noise * rng.standard_normal(len(EA))
    q, p, u = q_cs * rise * jitter(), p_cs * jitter(), u_cs * rise * jitter()
    e = np.full(len(EA), e_cs) * (1.0 + 0.001 * rng.standard_normal(len(EA)))
    ev = 0.01 * rise
    return {"step": 1000 * np.arange(len(EA)), "ea": EA, "ev": ev, "e": e, "p": p, "q": q,
            "s3": p - q / 2.0, "u": u}


def write_study(folder, members, seeds):
    """members: [(method, density, pc, kw, series, q_cs, u_cs, p_cs, e_cs)]."""
    rng = np.random.default_rng(5)
    lines = []
    for method, density, pc, kw, series, q_cs, u_cs, p_cs, e_cs in members:
        member = f"{density}_{method}_{pc:g}" + (f"_kw{kw:g}" if series == "kw" else "")
        for k in range(1, seeds + 1):
            name = member + ("" if k == 1 else f"_s{k}")
            write_lines(os.path.join(folder, name + ".txt"),
                        table_lines([("shear", shear(q_cs, u_cs, p_cs, e_cs, rng))], True))
            lines.append(json.dumps({"name": name, "table": name + ".txt", "method": method,
                                     "density": density, "pc": pc, "kw": kw, "series": series,
                                     "member": member, "seed": k}))
    path = os.path.join(folder, "study.jsonl")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    return path


def undrained(cylinder_factor, kw_gaps=(0.3, 0.2)):
    """Constant volume and cylinder members at 200 kPa (the cylinder's q and u scaled by
    cylinder_factor) and the Kw series, whose u departs from constant volume's by kw_gaps."""
    out = []
    for density, q, u in (("dense", 600e3, -100e3), ("loose", 100e3, 150e3)):
        out.append(("constant_volume", density, 200e3, None, "main", q, u, q / 0.9, 0.25))
        out.append(("cylinder", density, 200e3, 2.2e9, "main", q * cylinder_factor,
                    u * cylinder_factor, q * cylinder_factor / 0.9, 0.25))
        for kw, gap in zip((2.2e7, 2.2e8), kw_gaps):
            out.append(("cylinder", density, 200e3, kw, "kw", q, u * (1.0 + gap), q / 0.9, 0.25))
    return out


def drained(growth=1.0):
    return [("drained", density, pc, None, "main", 0.9 * growth * pc / 0.55, 0.0,
             growth * pc / 0.55, 0.3 - 0.02 * np.log(pc / 0.55 / 1e3))
            for density in ("dense", "loose") for pc in (200e3, 400e3, 800e3)]


def verdicts(path):
    text = report.build_report(csl.analyse(read_manifest(path)), path)
    return {line.split(": ")[0][7:]: line.rsplit(": ", 1)[1] for line in text.splitlines()
            if line.startswith("### ")}, text


def test_methods_that_agree_within_their_seeds_hold_and_apart_do_not(tmp_path):
    agree, _ = verdicts(write_study(str(tmp_path), undrained(1.0) + drained(), seeds=3))
    assert agree["Constant volume and cylinder agree at 200 kPa"] == "holds"
    assert agree["Strength grows with the confining pressure (drained)"] == "holds"
    assert agree["The methods get closer as Kw rises"] == "holds"
    # every undrained member at one pressure: no e-ln p' line per method to compare
    assert agree["The undrained method has little effect on the CSL"] == "not resolved"
    # the undrained members' e (0.25) is off the drained line: two lines
    assert agree["One CSL for drained and undrained"] == "does not hold"
    apart_dir = tmp_path / "apart"
    apart_dir.mkdir()
    apart, text = verdicts(write_study(str(apart_dir), undrained(1.3, (0.1, 0.5)) + drained(),
                                       seeds=3))
    assert apart["Constant volume and cylinder agree at 200 kPa"] == "does not hold"
    assert apart["The methods get closer as Kw rises"] == "does not hold"
    assert "| claim | verdict |" in text and "## Members not at a critical state" in text
    assert "No member's table has the `inertial` column." in text  # the synthetic tables


def test_one_seed_cannot_resolve_agreement(tmp_path):
    one, text = verdicts(write_study(str(tmp_path), undrained(1.0) + drained(), seeds=1))
    assert one["Constant volume and cylinder agree at 200 kPa"] == "not resolved"
    assert "one seed: no interval" in text


def test_the_command_line_writes_the_report(tmp_path):
    path = write_study(str(tmp_path), undrained(1.0), seeds=2)
    out = tmp_path / "report.md"
    assert report.main([path, "--out", str(out)]) == 0
    text = out.read_text()
    assert text.startswith("# Study report (")
    assert "2 seed(s) per member" in text
    # drained members are absent: those claims are not resolved, and say why
    assert "### 1. Strength grows with the confining pressure (drained): not resolved" in text


def test_the_largest_inertial_number_and_the_members_above_the_limit():
    from thermo_table import ThermoTable

    def entry(name, inertial):
        shear = ThermoTable(["ea", "inertial"], {"ea": 0.1 * np.arange(len(inertial)),
                                                 "inertial": np.array(inertial)})
        seed = {"run": type("Run", (), {"name": name})(), "shear": shear}
        return dict(seed, seeds=[seed])

    lines = report.inertial_rows([entry("a", [1e-4, 5e-4, 2e-4]), entry("b", [3e-4, 9e-4, 1e-4])])
    assert lines == ["Largest inertial number on any row of any member: 0.0009 (b); limit 0.001: "
                     "every row at or below it."]
    lines = report.inertial_rows([entry("a", [1e-4, 5e-4]), entry("b", [3e-4, 2.5e-3])][:1] +
                                 [entry("c", [2e-3, 1e-4, 0.0])])
    assert lines == ["Largest inertial number on any row of any member: 0.002 (c); limit 0.001: "
                     "1 members above it: c (0.002)."]
