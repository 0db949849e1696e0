"""tools/csl.py and tools/study.py: the CSL of the synthetic study against its known M, lambda
and Gamma; excluded and missing members; the manifest forms; the outputs."""
import csv
import json
import math

import numpy as np
import pytest

import csl
import make_synthetic
from run_tool import run_tool
from study import ManifestError, read_manifest


def by_status(entries, status):
    return sorted(x["run"].name for x in entries if x["status"] == status)


def test_fit_of_exact_points_is_exact():
    p = np.array([150e3, 364e3, 1455e3, 2400e3])
    points = [(pi, make_synthetic.M * pi, float(make_synthetic.e_csl(pi))) for pi in p]
    fit = csl.fit_group(points)
    assert fit["M"]["value"] == pytest.approx(0.9, rel=1e-12)
    assert fit["lambda"]["value"] == pytest.approx(0.02, rel=1e-10)
    assert fit["Gamma"]["value"] == pytest.approx(0.30, rel=1e-12)
    assert fit["M"]["r2"] == pytest.approx(1.0) and fit["Gamma"]["r2"] == pytest.approx(1.0)
    assert fit["phi_cs_deg"] == pytest.approx(math.degrees(math.asin(0.45)))
    assert fit["M"]["ci"] == pytest.approx(0.0, abs=1e-12)


def test_fit_with_too_few_points():
    one = csl.fit_group([(200e3, 180e3, 0.19)])
    assert one["M"]["value"] == pytest.approx(0.9) and one["M"]["ci"] is None
    assert "lambda" not in one and "two members" in one["note"]
    assert csl.fit_group([])["note"] == "no member at a critical state"
    two = csl.fit_group([(200e3, 180e3, 0.19), (400e3, 360e3, 0.18)])
    assert two["lambda"]["ci"] is None  # two points: an exact line, no interval


def test_study_members_sorted_by_status(study_entries):
    assert by_status(study_entries, "missing") == ["loose_cylinder_1600kPa"]
    assert by_status(study_entries, "not reached") == ["dense_drained_3200kPa"]
    assert by_status(study_entries, "unreadable") == []
    assert len(by_status(study_entries, "reached")) == 19


@pytest.mark.parametrize("group", csl.GROUPS)
def test_csl_of_the_synthetic_study(study_entries, group):
    # Every synthetic member ends on q = 0.9 p', e = 0.30 - 0.02 ln(p'/kPa): each method's fit
    # and the fit of all must find them. (That the intervals hold the true value 95% of the
    # time is tested in test_stats.py over thousands of samples, not on one.)
    fit = csl.fit_study(study_entries)[group]
    expected_n = {"drained": 8, "constant_volume": 4, "cylinder": 3, "all": 15}[group]
    assert fit["n"] == expected_n == len(fit["runs"])
    for name, truth, tol in (("M", 0.9, 0.02), ("lambda", 0.02, 0.002), ("Gamma", 0.30, 0.01)):
        value, ci = fit[name]["value"], fit[name]["ci"]
        assert abs(value - truth) < tol, name
        assert 0 < ci < 5 * tol, name
    assert fit["M"]["r2"] > 0.99


def test_fit_leaves_out_moving_missing_and_kw_members(study_entries):
    fits = csl.fit_study(study_entries)
    fitted = set(fits["all"]["runs"])
    assert "dense_drained_3200kPa" not in fitted and "loose_cylinder_1600kPa" not in fitted
    assert not any("_kw" in name for name in fitted)
    assert set(fits["cylinder"]["runs"]) == {"dense_cylinder_200kPa", "loose_cylinder_200kPa",
                                             "loose_cylinder_800kPa"}


def test_report_lists_exclusions(study_entries):
    text = csl.report(study_entries, csl.fit_study(study_entries))
    assert "Not at a critical state (excluded from the fits):" in text
    assert "dense_drained_3200kPa: still moving" in text
    assert "Missing members (no table yet):" in text and "loose_cylinder_1600kPa" in text
    for group in csl.GROUPS:
        assert any(line.startswith(group) for line in text.splitlines())


def test_cli_writes_text_json_and_csv(data, tmp_path):
    out = run_tool("csl.py", data("study.json"), "--json", tmp_path / "csl.json", "--csv",
                   tmp_path / "runs.csv", "--text", tmp_path / "csl.txt")
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "csl.txt").read_text() == out.stdout
    document = json.loads((tmp_path / "csl.json").read_text())
    assert document["confidence"] == 0.95
    assert document["csl"]["all"]["M"]["value"] == pytest.approx(0.9, abs=0.02)
    statuses = {r["name"]: r["status"] for r in document["runs"]}
    assert statuses["dense_drained_3200kPa"] == "not reached"
    assert statuses["loose_cylinder_1600kPa"] == "missing"
    with open(tmp_path / "runs.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 21 and set(rows[0]) == set(csl.CSV_FIELDS)
    row = next(r for r in rows if r["name"] == "dense_drained_200kPa")
    assert float(row["q_kPa"]) == pytest.approx(0.9 * 200 / 0.55, rel=0.05)
    moving = next(r for r in rows if r["name"] == "dense_drained_3200kPa")
    assert moving["q_kPa"] == "" and moving["reason"].startswith("still moving")


def test_confidence_level(study_entries):
    # A 99% interval is wider than a 95% one by t(0.995) / t(0.975) at the same dof.
    from stats import student_t_quantile

    fit = csl.fit_study(study_entries, 0.95)["drained"]
    m95, m99 = fit["M"], csl.fit_study(study_entries, 0.99)["drained"]["M"]
    dof = fit["n"] - 1
    ratio = student_t_quantile(0.995, dof) / student_t_quantile(0.975, dof)
    assert m99["ci"] / m95["ci"] == pytest.approx(ratio, rel=1e-9)
    text = csl.report(study_entries, csl.fit_study(study_entries, 0.99), 0.99)
    assert "99% confidence intervals" in text


def test_manifest_as_json_lines_later_line_wins(tmp_path, data):
    lines = [
        '{"table": "a.txt", "method": "drained", "density": "dense", "pc": 200e3}',
        '# a comment',
        '{"name": "b", "table": "b.txt", "method": "cylinder", "density": "loose", '
        '"pc": "800e3", "kw": 2.2e9, "series": "kw"}',
        '{"table": "a.txt", "method": "drained", "density": "loose", "pc": 200e3}',
    ]
    path = tmp_path / "study.jsonl"
    path.write_text("\n".join(lines) + "\n")
    runs = read_manifest(str(path))
    assert [r.name for r in runs] == ["a", "b"]
    assert runs[0].density == "loose" and runs[0].table == str(tmp_path / "a.txt")
    assert runs[1].pc == 800e3 and runs[1].kw == 2.2e9 and runs[1].series == "kw"
    assert not runs[0].exists
    single = tmp_path / "one.jsonl"
    single.write_text(lines[0] + "\n")
    assert [r.name for r in read_manifest(str(single))] == ["a"]


@pytest.mark.parametrize("text,message", [
    ('{"runs": [{"table": "a.txt", "method": "wet", "density": "dense", "pc": 1}]}',
     "run 1: 'method' must be one of drained, constant_volume, cylinder"),
    ('{"runs": [{"table": "a.txt", "method": "drained", "density": "dense", "pc": -5}]}',
     "'pc' must be a positive finite number"),
    ('{"runs": [{"table": "a.txt", "method": "drained", "density": "dense", "pc": Infinity}]}',
     "'pc' must be a positive finite number"),
    ('{"runs": [{"table": "a.txt", "method": "drained", "density": "dense", "pc": "nan"}]}',
     "'pc' must be a positive finite number"),
    ('{"runs": [{"table": "a.txt", "method": "drained", "density": "dense", "pc": 1, '
     '"Kw": 1}]}', "unknown key 'Kw'"),
    ('{"runs": [{"method": "drained", "density": "dense", "pc": 1}]}', "'table' must be"),
    ('{"runs": [\n{"table": "a.txt",, }]}', "study.json:2:"),
    ('{"runs": []}', "no runs"),
    ('[1, 2]', "expected"),
])
def test_manifest_errors_name_the_file_and_member(tmp_path, text, message):
    path = tmp_path / "study.json"
    path.write_text(text)
    with pytest.raises(ManifestError, match=message.replace("(", r"\(")):
        read_manifest(str(path))


def test_cli_bad_manifest_and_unreadable_member(tmp_path):
    out = run_tool("csl.py", tmp_path / "none.json")  # not there: a bad command line
    assert out.returncode == 2 and "none.json" in out.stderr
    (tmp_path / "binary.json").write_bytes(b"\xff\xfe\x00garbage")
    out = run_tool("csl.py", tmp_path / "binary.json")  # there, but unreadable
    assert out.returncode == 1 and "not a text file" in out.stderr
    assert "Traceback" not in out.stderr
    (tmp_path / "bad.txt").write_text("step ea q\n0 0 1 2\n")
    (tmp_path / "s.json").write_text('{"runs": [{"table": "bad.txt", "method": "drained", '
                                     '"density": "dense", "pc": 200e3}]}')
    out = run_tool("csl.py", tmp_path / "s.json")
    assert out.returncode == 1
    assert "Unreadable tables (excluded):" in out.stdout and "bad.txt:2" in out.stdout
