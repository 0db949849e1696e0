"""More strain where the critical state needs it: a member's continued shear (manifest key
`continued`, joined by csl.py without the continuation's first row) and the NAME.more markers
that tell examples/study/in.extend which members to continue."""
import dataclasses
import json
import os

import numpy as np
import pytest

import csl
from make_synthetic import table_lines, write_lines
from study import ManifestError, read_manifest

ROW = 0.005
PC = 200e3


def curves(ea):
    """A drained member whose q still climbs to ea = 0.4 (2.5% of its value per 1% of strain),
    then stays at 0.9 p' with a small deterministic ripple: still moving at 40%, steady on
    [0.6, 0.8]."""
    ripple = 0.005 * np.sin(ea / ROW)
    ratio = np.where(ea < 0.4, 0.9 * (1.0 - 2.5 * (0.4 - ea)), 0.9) * (1.0 + ripple)
    # Drained: s3 = pc, p = s3 + q/2, q = ratio p  =>  p = pc / (1 - ratio/2).
    p = PC / (1.0 - ratio / 2.0)
    q = ratio * p
    e = 0.25 + 0.01 * np.sin(ea / ROW) * 0.01
    return {"ea": ea, "ev": np.zeros_like(ea), "e": e, "p": p, "q": q, "s3": p - q / 2.0,
            "u": np.zeros_like(ea)}


def rows(ea, first_step):
    out = curves(ea)
    out["step"] = first_step + 1000 * np.arange(len(ea))
    return out


def write_member(folder, name="dense_drained_200e3", until=0.4, more_until=0.8,
                 continuation_start=None):
    """The member's table to `until`, a continuation table to `more_until` whose first row
    re-measures the last one (or starts at continuation_start), and a manifest: the member's
    record, then the same record with the continuation (as in.extend appends it)."""
    first = np.round(np.arange(0.0, until + ROW / 2, ROW), 10)
    start = until if continuation_start is None else continuation_start
    second = np.round(np.concatenate([[start], np.arange(until + ROW, more_until + ROW / 2, ROW)]),
                      10)
    more = rows(second, 1000 * len(first))
    more["q"][0] *= 1.001  # the re-measurement is not exactly the row it repeats
    write_lines(os.path.join(folder, f"{name}.txt"),
                table_lines([("shear", rows(first, 0))], True))
    write_lines(os.path.join(folder, f"{name}.ext.txt"), table_lines([("shear", more)], True))
    record = {"name": name, "table": f"{name}.txt", "method": "drained", "density": "dense",
              "pc": PC, "kw": None, "series": "main"}
    with open(os.path.join(folder, "study.jsonl"), "w", encoding="utf-8") as f:
        f.write(json.dumps(record) + "\n")
        f.write(json.dumps(dict(record, continued=[f"{name}.ext.txt"])) + "\n")
    return len(first), len(second)


def test_a_member_still_moving_at_its_end_is_marked_for_more_strain(tmp_path):
    write_member(str(tmp_path))
    manifest = read_manifest(str(tmp_path / "study.jsonl"))
    alone = [csl.analyse_run(dataclasses.replace(manifest[0], continued=()), {})]
    assert alone[0]["status"] == "not reached"
    assert alone[0]["result"]["reason"].startswith("still moving: q")
    stale = tmp_path / "other.more"
    stale.write_text("old\n")
    assert csl.write_more_markers(str(tmp_path), alone) == ["dense_drained_200e3"]
    assert (tmp_path / "dense_drained_200e3.more").read_text().startswith("still moving")
    assert stale.exists()  # not a member of these entries: left alone


def test_the_continued_shear_is_joined_without_its_first_row_and_reaches_the_critical_state(
        tmp_path):
    n1, n2 = write_member(str(tmp_path))
    (run,) = read_manifest(str(tmp_path / "study.jsonl"))  # the later record wins
    assert run.continued == (str(tmp_path / "dense_drained_200e3.ext.txt"),)
    entry = csl.analyse_run(run, {})
    shear = entry["shear"]
    assert len(shear) == n1 + n2 - 1
    assert np.all(np.diff(shear["ea"]) > 0)
    assert entry["status"] == "reached"
    assert entry["result"]["ea_end"] == pytest.approx(0.8)
    assert entry["result"]["mean"]["q"] / entry["result"]["mean"]["p"] == pytest.approx(0.9, 1e-3)
    # The continuation's first row (q 0.1% high) was dropped: the row at 40% is the member's own.
    row = int(np.argmin(np.abs(shear["ea"] - 0.4)))
    assert shear["q"][row] == pytest.approx(curves(np.array([0.4]))["q"][0], rel=1e-6)
    # Reached now: a marker of the earlier, shorter analysis is removed.
    (tmp_path / "dense_drained_200e3.more").write_text("still moving\n")
    assert csl.write_more_markers(str(tmp_path), [entry]) == []
    assert not (tmp_path / "dense_drained_200e3.more").exists()


def test_a_continuation_that_does_not_start_where_the_member_ends_is_refused(tmp_path):
    write_member(str(tmp_path), continuation_start=0.35)
    (run,) = read_manifest(str(tmp_path / "study.jsonl"))
    entry = csl.analyse_run(run, {})
    assert entry["status"] == "unreadable"
    assert "not its continuation" in entry["error"] and "0.35" in entry["error"]


def test_a_missing_continuation_makes_the_member_unreadable_not_shorter(tmp_path):
    write_member(str(tmp_path))
    os.remove(tmp_path / "dense_drained_200e3.ext.txt")
    (run,) = read_manifest(str(tmp_path / "study.jsonl"))
    entry = csl.analyse_run(run, {})
    assert entry["status"] == "unreadable"
    assert "continuation of dense_drained_200e3 is missing" in entry["error"]


@pytest.mark.parametrize("value", ["x.txt", [""], [3], {"a": 1}])
def test_continued_must_be_a_list_of_file_names(tmp_path, value):
    record = {"name": "m", "table": "m.txt", "method": "drained", "density": "dense", "pc": 1e5,
              "continued": value}
    (tmp_path / "s.json").write_text(json.dumps({"runs": [record]}))
    with pytest.raises(ManifestError, match="'continued' must be a list of file names"):
        read_manifest(str(tmp_path / "s.json"))


def test_csl_more_option_writes_the_markers(tmp_path):
    from run_tool import run_tool

    folder = tmp_path / "members"
    folder.mkdir()
    write_member(str(tmp_path), until=0.4, more_until=0.4 + ROW)  # barely continued: moving
    result = run_tool("csl.py", str(tmp_path / "study.jsonl"), "--more", str(folder))
    assert result.returncode == 0, result.stderr
    assert "1 members still moving" in result.stdout
    assert (folder / "dense_drained_200e3.more").exists()
    missing = run_tool("csl.py", str(tmp_path / "study.jsonl"), "--more", str(tmp_path / "no"))
    assert missing.returncode == 2 and "no such folder" in missing.stderr
