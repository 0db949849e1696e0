"""A member over seeds (tools/seeds.py, csl.analyse_member): the mean curve against curves
averaged by hand, the seeds' spread against its formula, and a study of two seeds per member
whose mean curves sit on the line the synthetic members were made on."""
import json
import math
import os

import numpy as np
import pytest

import csl
import make_synthetic
from seeds import mean_curve, seed_spread
from stats import student_t_quantile
from study import ManifestError, read_manifest
from thermo_table import ThermoTable


def table(ea, **columns):
    names = ["ea"] + list(columns)
    return ThermoTable(names, dict(ea=np.asarray(ea, float),
                                   **{k: np.asarray(v, float) for k, v in columns.items()}),
                       "t")


def test_mean_curve_interpolates_each_seed_onto_the_first_ones_rows():
    a = table([0.0, 0.1, 0.2, 0.3], q=[0.0, 10.0, 20.0, 30.0], p=[1.0, 1.0, 1.0, 1.0])
    # The second seed has rows at other strains and ends earlier: its q = 100 ea + 4.
    b = table([0.0, 0.05, 0.25], q=[4.0, 9.0, 29.0], p=[3.0, 3.0, 3.0])
    curve = mean_curve([a, b])
    assert list(curve["ea"]) == [0.0, 0.1, 0.2]  # up to the smaller final strain
    np.testing.assert_allclose(curve["q"], [2.0, 12.0, 22.0])
    np.testing.assert_allclose(curve["q_sd"], [math.sqrt(8.0)] * 3)  # values 0 and 4 apart
    np.testing.assert_allclose(curve["p"], [2.0] * 3)
    assert "e" not in curve  # a column only some seeds have is left out


def test_one_seed_is_its_own_mean():
    a = table([0.0, 0.1], q=[1.0, 2.0], e=[0.3, 0.29])
    curve = mean_curve([a])
    np.testing.assert_array_equal(curve["q"], [1.0, 2.0])
    np.testing.assert_array_equal(curve["q_sd"], [0.0, 0.0])


def test_seed_spread_is_the_t_interval_of_the_mean():
    values = [0.80, 0.84, 0.79]
    out = seed_spread(values)
    sd = float(np.std(values, ddof=1))
    assert out["mean"] == pytest.approx(np.mean(values))
    assert out["sd"] == pytest.approx(sd)
    assert out["ci"] == pytest.approx(student_t_quantile(0.975, 2) * sd / math.sqrt(3))
    assert seed_spread([0.8])["ci"] is None


def write_seeded_study(folder, seeds=3):
    """The synthetic study's main drained and constant-volume members, each made `seeds` times
    with independent noise, as a study with -seeds would list them."""
    records = []
    truth = {}
    base = 500
    for density in ("dense", "loose"):
        for pc in (200e3, 400e3, 800e3, 1600e3):
            for method in ("drained", "constant_volume"):
                member = f"{density}_{method}_{pc / 1e3:g}kPa"
                for k in range(1, seeds + 1):
                    name = member if k == 1 else f"{member}_s{k}"
                    record, blocks, cs = make_synthetic.member(name, method, density, pc,
                                                               seed=base)
                    base += 1
                    with_stage = method == "drained" and density == "dense"
                    make_synthetic.write_lines(os.path.join(folder, record["table"]),
                                               make_synthetic.table_lines(blocks, with_stage))
                    records.append(dict(record, member=member, seed=k))
                truth[member] = cs
    with open(os.path.join(folder, "study.jsonl"), "w", encoding="utf-8") as f:
        for record in records:
            f.write(json.dumps(record) + "\n")
    return os.path.join(folder, "study.jsonl"), truth


def test_a_seeded_study_is_fitted_on_its_members_means(tmp_path):
    manifest, truth = write_seeded_study(str(tmp_path))
    entries = csl.analyse(read_manifest(manifest))
    assert len(entries) == len(truth)  # one entry per member, not per seed
    reached = [x for x in entries if x["status"] == "reached"]
    assert len(reached) >= 14
    for x in reached:
        assert len(x["seeds"]) == 3
        cs = truth[x["run"].name]
        mean = x["result"]["mean"]
        # The mean of three seeds lies closer to the analytic state than one seed's 5% noise
        # on q allows a single run to.
        assert mean["q"] == pytest.approx(cs["q"], rel=0.06)
        assert mean["e"] == pytest.approx(cs["e"], abs=0.006)
        stats = x["seed_stats"]
        assert stats["q"]["n"] == 3 and stats["q"]["ci"] > 0.0
    fits = csl.fit_study(entries)
    assert fits["all"]["M"]["value"] == pytest.approx(make_synthetic.M, abs=0.03)
    assert fits["all"]["lambda"]["value"] == pytest.approx(make_synthetic.LAMBDA, abs=0.01)
    comparison = csl.compare_methods(entries)
    # The synthetic members all end on one line: the analysis of covariance must not find two.
    assert comparison["methods"]["M"]["p_value"] > 0.01
    assert "note" in comparison["undrained_methods"]  # no cylinder member here
    text = csl.report(entries, fits, 0.95, comparison)
    assert "mean of 3 seeds" in text and "analysis of covariance" in text


def test_the_seeds_of_a_member_must_be_one_test(tmp_path):
    path = tmp_path / "study.jsonl"
    rows = [{"name": "a", "table": "a.txt", "method": "drained", "density": "dense", "pc": 2e5,
             "member": "m", "seed": 1},
            {"name": "b", "table": "b.txt", "method": "drained", "density": "loose", "pc": 2e5,
             "member": "m", "seed": 2}]
    path.write_text("\n".join(json.dumps(r) for r in rows) + "\n")
    with pytest.raises(ManifestError, match="differ in 'density'"):
        csl.analyse(read_manifest(str(path)))
    rows[1].update(density="dense", seed=1)
    path.write_text("\n".join(json.dumps(r) for r in rows) + "\n")
    with pytest.raises(ManifestError, match="seed 1 appears under two names"):
        csl.analyse(read_manifest(str(path)))
    rows[1]["seed"] = 0
    path.write_text("\n".join(json.dumps(r) for r in rows) + "\n")
    with pytest.raises(ManifestError, match="'seed' must be an integer >= 1"):
        read_manifest(str(path))
