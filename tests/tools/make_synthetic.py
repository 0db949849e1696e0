#!/usr/bin/python3
"""Writes the synthetic thermo tables of the tools' tests (tests/tools/data/), with known answers.

    /usr/bin/python3 tests/tools/make_synthetic.py            # rewrite tests/tools/data/
    /usr/bin/python3 tests/tools/make_synthetic.py DIR        # write elsewhere (the tests do)

Every member of a made-up study follows analytic curves against the axial strain ea that end
on one critical state line,
    q = M p',  e = GAMMA - LAMBDA ln(p'/kPa),  M = 0.9, LAMBDA = 0.02, GAMMA = 0.30,
plus fluctuations like a DEM run's, at half the size measured on a 1000-grain drained run
(q 10%, p' 5%, e 1.4% about the trend, autocorrelation of q 0.53 at 0.5% of strain): AR(1)
noise (correlation length 0.7% of strain) of 5% on q, 2.5% on an undrained p', 1% on a drained
s3 and 0.002 on a drained e, from a generator with a fixed seed per member. The tables are
written as polydem writes them (%10s / %14.7g columns); dense drained members carry a `stage`
column and their consolidation, loose drained members have the consolidation rows but no stage
column, undrained members start at the shear (as from a restart). One member
(dense_drained_3200kPa) is still softening and dilating at 40%: it has not reached a critical
state. The manifest lists a cylinder member whose table does not exist (missing). formats/
holds one run as a table with a stage column, without it, and as a log file.
"""
import json
import os
import sys

import numpy as np

M, LAMBDA, GAMMA = 0.9, 0.02, 0.30
FINAL_STRAIN, ROW_STRAIN = 0.40, 0.005  # rows every 0.5% axial strain to 40%
STEPS_PER_ROW = 20000
COLUMNS = ("step", "ea", "ev", "e", "p", "q", "s3", "u")
KW_WATER = 2.2e9
HERE = os.path.dirname(os.path.abspath(__file__))


def e_csl(p):
    return GAMMA - LAMBDA * np.log(p / 1e3)


def bump(ea, scale):
    """0 at ea = 0, peak 1 at ea = scale, then decays as exp(-ea/scale)."""
    return (ea / scale) * np.exp(1.0 - ea / scale)


def ar1_noise(rng, n, sd, correlation=np.exp(-0.5 / 0.7)):
    """AR(1) noise of standard deviation sd; correlation exp(-0.5/0.7) from row to row (0.5% of
    strain per row against a correlation length of 0.7%)."""
    white = rng.normal(0.0, sd * np.sqrt(1.0 - correlation ** 2), n)
    out = np.empty(n)
    out[0] = rng.normal(0.0, sd)
    for i in range(1, n):
        out[i] = correlation * out[i - 1] + white[i]
    return out


def drained_curves(ea, pc, density, rng, moving=False):
    """s3 held at pc; q rises (dense: to a peak, then softens) to M p_cs with p_cs = pc + q/2."""
    q_cs = M * pc / (1.0 - M / 2.0)
    p_cs = pc + q_cs / 2.0
    e_cs = e_csl(p_cs)
    if moving:  # still softening and dilating at 40%
        q = q_cs * (1.0 - np.exp(-ea / 0.01) + 1.5 * np.exp(-ea / 0.25))
        e = e_cs - 0.05 + 0.12 * ea
    elif density == "dense":
        q = q_cs * (1.0 - np.exp(-ea / 0.01) + 0.6 * bump(ea, 0.03))
        e = e_cs - 0.03 * np.exp(-ea / 0.06) - 0.3 * ea * np.exp(-ea / 0.01)
    else:
        q = q_cs * (1.0 - np.exp(-ea / 0.03))
        e = e_cs + 0.03 * np.exp(-ea / 0.06)
    q = q * (1.0 + ar1_noise(rng, len(ea), 0.05))
    s3 = pc * (1.0 + ar1_noise(rng, len(ea), 0.01))
    e = e + ar1_noise(rng, len(ea), 0.002)
    return {"q": q, "s3": s3, "e": e, "u": np.zeros_like(ea)}


UNDRAINED_P_CS = {"dense": 3.0, "loose": 0.4}  # p'_cs / pc of the undrained members


def undrained_curves(ea, pc, density, rng, method, p_ratio=None):
    """p' from pc to p_cs (dense: a dip at phase transformation, then up), q to M p_cs; e fixed
    for constant volume, drifting slightly (compressible water) for the cylinder method."""
    p_cs = pc * (p_ratio or UNDRAINED_P_CS[density])
    q_cs = M * p_cs
    e_cs = e_csl(p_cs)
    p = p_cs + (pc - p_cs) * np.exp(-ea / 0.05)
    if density == "dense":
        p = p - 0.2 * pc * bump(ea, 0.01)
        q = q_cs * (1.0 - np.exp(-ea / 0.02))
    else:
        q = q_cs * (1.0 - np.exp(-ea / 0.01) + 0.5 * bump(ea, 0.01))
    e = np.full_like(ea, e_cs)
    if method == "cylinder":
        e = e_cs + 0.002 * np.exp(-ea / 0.05) + ar1_noise(rng, len(ea), 2e-5)
    q = q * (1.0 + ar1_noise(rng, len(ea), 0.05))
    p = p * (1.0 + ar1_noise(rng, len(ea), 0.025))
    s3 = p - q / 2.0
    return {"q": q, "s3": s3, "e": e, "u": pc - s3}


def shear_rows(curves, ea, first_step):
    """The thermo columns of a shear from its curves (p = s3 + q/2 since q = s1 - s3)."""
    e = curves["e"]
    ev = (e[0] - e) / (1.0 + e[0])  # A = As (1 + e): ev = (A0 - A)/A0
    s3, q = curves["s3"], curves["q"]
    return {"step": first_step + STEPS_PER_ROW * np.arange(len(ea)), "ea": ea, "ev": ev, "e": e,
            "p": s3 + q / 2.0, "q": q, "s3": s3, "u": curves["u"]}


def consolidation_rows(pc, e_end, rng):
    """Six rows of an isotropic consolidation to pc, ending at e_end (strains 0: no shear yet)."""
    n = 6
    s = np.linspace(0.3, 1.0, n)
    p = pc * s + ar1_noise(rng, n, 0.002 * pc)
    q = 0.05 * pc * (1.0 - s) + np.abs(ar1_noise(rng, n, 0.01 * pc))
    zero = np.zeros(n)
    return {"step": 10000 * np.arange(n), "ea": zero, "ev": zero, "e": e_end + 0.2 * (1.0 - s),
            "p": p, "q": q, "s3": p - q / 2.0, "u": zero}


def _format(name, value):
    if name == "step":
        return f"{int(value):10d}"
    if name == "stage":
        return f"{value:>14s}"
    return f"{value:14.7g}"


def table_lines(blocks, with_stage):
    """blocks: [(stage, rows dict)]. The table as polydem writes it, header once."""
    names = list(COLUMNS) + (["stage"] if with_stage else [])
    lines = [" ".join(f"{n:>10s}" if n == "step" else f"{n:>14s}" for n in names)]
    for stage, rows in blocks:
        for i in range(len(rows["step"])):
            values = [rows[n][i] for n in COLUMNS] + ([stage] if with_stage else [])
            lines.append(" ".join(_format(n, v) for n, v in zip(names, values)))
    return lines


def log_lines(blocks, commands):
    """The same blocks as a log file: echoed commands, a header per run, Loop time, messages."""
    lines = ["polydem (version 0.1.0)", "units        si", "thermo       20000",
             "thermo_style custom " + " ".join(COLUMNS)]
    for (stage, rows), command in zip(blocks, commands):
        lines.append(command)
        table = table_lines([(stage, rows)], False)
        lines.append(table[0])
        lines += table[1:3] + ["WARNING: a message in the middle of the thermo rows"] + table[3:]
        lines += [f"Loop time of 1.5 on 1 threads for {STEPS_PER_ROW * len(rows['step'])} steps "
                  "with 1000 particles", "Performance: 2.6e+06 particle-steps/s",
                  "Section |  time (s)  | %total", "Pair    |      1.364 |  64.43"]
        lines.append(f"{stage} done")
    return lines + ["Total wall time: 0:00:06"]


def critical_state(method, density, pc, moving=False, p_ratio=None):
    """The analytic critical state {q, p, e} (Pa) a member's curves end on; None if moving."""
    if moving:
        return None
    if method == "drained":
        q = M * pc / (1.0 - M / 2.0)
        p = pc + q / 2.0
    else:
        p = pc * (p_ratio or UNDRAINED_P_CS[density])
        q = M * p
    return {"q": q, "p": p, "e": float(e_csl(p))}


def member(name, method, density, pc, kw=None, series="main", seed=0, moving=False,
           p_ratio=None):
    """(manifest record, [(stage, rows)], analytic critical state) of one member."""
    rng = np.random.default_rng(seed)
    ea = np.arange(0.0, FINAL_STRAIN + ROW_STRAIN / 2, ROW_STRAIN)
    if method == "drained":
        curves = drained_curves(ea, pc, density, rng, moving)
        consolidation = consolidation_rows(pc, curves["e"][0], rng)
        shear = shear_rows(curves, ea, int(consolidation["step"][-1]))
        blocks = [("consolidate", consolidation), ("shear", shear)]
    else:
        shear = shear_rows(undrained_curves(ea, pc, density, rng, method, p_ratio), ea, 200000)
        blocks = [("shear", shear)]
    record = {"name": name, "table": f"{name}.txt", "method": method, "density": density,
              "pc": pc}
    if kw is not None:
        record["kw"] = kw
    if series != "main":
        record["series"] = series
    return record, blocks, critical_state(method, density, pc, moving, p_ratio)


def study_members():
    out, seed = [], 100
    for density in ("dense", "loose"):
        for pc in (200e3, 400e3, 800e3, 1600e3):
            out.append(member(f"{density}_drained_{pc / 1e3:g}kPa", "drained", density, pc,
                              seed=seed))
            seed += 1
        for pc in (200e3, 800e3):
            out.append(member(f"{density}_constant_volume_{pc / 1e3:g}kPa", "constant_volume",
                              density, pc, seed=seed))
            seed += 1
        out.append(member(f"{density}_cylinder_200kPa", "cylinder", density, 200e3, KW_WATER,
                          seed=seed, p_ratio=UNDRAINED_P_CS[density] * 0.97))
        seed += 1
        for kw, factor in ((2.2e7, 0.6), (2.2e8, 0.85)):  # softer water: less pore pressure
            ratio = 1.0 + (UNDRAINED_P_CS[density] - 1.0) * factor
            name = f"{density}_cylinder_200kPa_kw{kw:.2g}".replace("e+0", "e")
            out.append(member(name, "cylinder", density, 200e3, kw, "kw", seed=seed,
                              p_ratio=ratio))
            seed += 1
    out.append(member("loose_cylinder_800kPa", "cylinder", "loose", 800e3, KW_WATER, seed=seed))
    out.append(member("dense_drained_3200kPa", "drained", "dense", 3200e3, seed=seed + 1,
                      moving=True))
    return out


def write_lines(path, lines):
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


def write_all(folder):
    os.makedirs(os.path.join(folder, "formats"), exist_ok=True)
    records = []
    for record, blocks, _ in study_members():
        with_stage = record["method"] == "drained" and record["density"] == "dense"
        write_lines(os.path.join(folder, record["table"]), table_lines(blocks, with_stage))
        records.append(record)
    records.append({"name": "loose_cylinder_1600kPa", "table": "loose_cylinder_1600kPa.txt",
                    "method": "cylinder", "density": "loose", "pc": 1600e3, "kw": KW_WATER})
    with open(os.path.join(folder, "study.json"), "w", encoding="utf-8") as f:
        json.dump({"runs": records}, f, indent=1)
        f.write("\n")
    _, blocks, _ = member("format", "drained", "dense", 400e3, seed=7)
    after = {n: v[-1:].copy() for n, v in blocks[-1][1].items()}
    after["step"] = after["step"] + 2000
    blocks.append(("run", after))  # a plain run after the shear: ea constant
    write_lines(os.path.join(folder, "formats", "with_stage.txt"), table_lines(blocks, True))
    write_lines(os.path.join(folder, "formats", "without_stage.txt"), table_lines(blocks, False))
    write_lines(os.path.join(folder, "formats", "synthetic.log"),
                log_lines(blocks, ["consolidate  400e3 friction 0.0",
                                   "shear        axial rate 1.0 strain 0.40 sigma3 400e3",
                                   "run          2000"]))


def write_large_table(path, rows, seed=11):
    """A thermo table of `rows` rows (step ea ev e p q s3 u stage) as polydem writes it: 1% of
    them a consolidation, then one drained shear to 40% with the fluctuations above; for the
    memory and speed of the tools on long runs. Returns the file's size in bytes."""
    rng = np.random.default_rng(seed)
    n_cons = max(rows // 100, 1)
    n_shear = rows - n_cons
    pc = 200e3
    ea = np.linspace(0.0, FINAL_STRAIN, n_shear)
    curves = drained_curves(ea, pc, "dense", rng)
    shear = shear_rows(curves, ea, 0)
    s = np.linspace(0.3, 1.0, n_cons)
    cons = {"step": np.arange(n_cons), "ea": np.zeros(n_cons), "ev": np.zeros(n_cons),
            "e": curves["e"][0] + 0.2 * (1.0 - s), "p": pc * s, "q": 0.05 * pc * (1.0 - s),
            "s3": pc * s, "u": np.zeros(n_cons)}
    shear["step"] = shear["step"] // STEPS_PER_ROW + n_cons
    fmt = "%10d" + " %14.7g" * (len(COLUMNS) - 1) + " %14s\n"
    with open(path, "w", encoding="utf-8") as f:
        f.write(table_lines([], True)[0] + "\n")
        for stage, block in (("consolidate", cons), ("shear", shear)):
            columns = [block[n] for n in COLUMNS]
            columns[0] = columns[0].astype(int)
            for i in range(len(columns[0])):
                f.write(fmt % (*(c[i] for c in columns), stage))
    return os.path.getsize(path)


if __name__ == "__main__":
    write_all(sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "data"))
