"""tools/thermo_table.py: tables with and without a stage column, log files, shears, errors."""
import numpy as np
import pytest

from run_tool import run_tool
from thermo_table import ThermoError, read, read_log, read_table

REAL_COLUMNS = "step time ea el ev e p q s1 s3 u cn ufr inertial".split()


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_real_table_columns_and_values(data):
    # polydem_small.txt: 8 consolidation rows, 13 shear rows, 2 rows of a plain run (in.small).
    table = read(data("formats", "polydem_small.txt"))
    assert table.names == REAL_COLUMNS
    assert len(table) == 23
    assert not table.has_stage
    assert table["step"][[0, 7, 8, 22]].tolist() == [0, 33600, 33600, 89632]
    assert table["q"][9] == 68620.97  # the row of step 35000, as written


def test_real_table_agrees_with_genfromtxt(data):
    path = data("formats", "polydem_small.txt")
    reference = np.genfromtxt(path, names=True)
    table = read(path)
    for name in REAL_COLUMNS:
        np.testing.assert_array_equal(table[name], reference[name])


def test_real_table_shear_found_by_strain(data):
    # Without a stage column the shear is the block along which ea grows, from the row it
    # grows from: the consolidation rows (ea = 0) and the plain run after it (ea constant)
    # are left out, the duplicate rows at the run boundaries fall on the right side.
    table = read(data("formats", "polydem_small.txt"))
    assert table.shear_ranges() == [(8, 21)]
    shear = table.last_shear()
    assert shear["ea"][0] == 0.0 and shear["inertial"][0] > 0.0
    assert shear["ea"][-1] == 0.03000035
    assert np.all(np.diff(shear["ea"]) > 0)


def test_real_log_blocks_and_stages(data):
    # polydem_small.log: three runs, each echoed command before its header, with messages,
    # timing tables and a printed line in between.
    log = read(data("formats", "polydem_small.log"))
    assert log.names == REAL_COLUMNS + ["stage"]
    assert log.stages() == ["consolidate", "shear", "run"]
    assert [len(log.stage(s)) for s in log.stages()] == [8, 13, 2]


def test_real_log_and_table_give_the_same_shear(data):
    from_table = read(data("formats", "polydem_small.txt")).last_shear()
    from_log = read(data("formats", "polydem_small.log")).last_shear()
    for name in REAL_COLUMNS:
        np.testing.assert_array_equal(from_log[name], from_table[name])


@pytest.mark.parametrize("name", ["with_stage.txt", "without_stage.txt", "synthetic.log"])
def test_three_forms_of_one_run_give_one_shear(data, name):
    # The same synthetic run (consolidation, shear to 40%, plain run) in three files.
    reference = read(data("formats", "without_stage.txt"))
    shear = read(data("formats", name)).last_shear()
    assert len(shear) == 81
    for column in reference.names:
        np.testing.assert_array_equal(shear[column], reference.last_shear()[column])


def test_stage_column_selects_rows(data):
    table = read(data("formats", "with_stage.txt"))
    assert table.has_stage and table.names[-1] == "stage"
    assert table.stages() == ["consolidate", "shear", "run"]
    assert len(table.stage("consolidate")) == 6
    assert len(table.stage("run")) == 1
    assert np.all(table.stage("consolidate")["ea"] == 0.0)


def test_stage_column_anywhere_and_two_shears(tmp_path):
    # A new shear restarts ea at 0: two shears, even when the stage does not change.
    text = """step stage ea q p e
0 consolidate 0 1 2 0.3
10 shear 0 1 2 0.3
20 shear 0.1 5 4 0.3
30 shear 0.2 6 5 0.3
40 shear 0 6 5 0.3
50 shear 0.05 7 5 0.3
60 run 0.05 7 5 0.3
"""
    table = read(write(tmp_path, "t.txt", text))
    assert table.shear_ranges() == [(1, 4), (4, 6)]
    assert table.last_shear()["step"].tolist() == [40, 50]
    no_stage = read(write(tmp_path, "n.txt", text.replace(" consolidate", "").replace(
        " shear", "").replace(" run", "").replace("stage ", "")))
    assert no_stage.shear_ranges() == [(1, 4), (4, 6)]


def test_ragged_table_names_file_and_line(tmp_path):
    path = write(tmp_path, "r.txt", "step ea q\n0 0 1\n10 0.1 2 3\n")
    with pytest.raises(ThermoError, match=r"r.txt:3: 4 values for 3 columns"):
        read_table(path)


def test_word_in_a_numeric_column_is_an_error(tmp_path):
    path = write(tmp_path, "w.txt", "step ea q\n0 0 1\n10 0.1 abc\n")
    with pytest.raises(ThermoError, match=r"w.txt:3: column 'q' is not a number"):
        read(path)


def test_unknown_column_lists_the_columns(data):
    table = read(data("formats", "polydem_small.txt"))
    with pytest.raises(KeyError, match="no column 'pb'.*columns: step time ea"):
        table["pb"]


def test_empty_and_rowless_files(tmp_path):
    with pytest.raises(ThermoError, match="empty thermo table"):
        read_table(write(tmp_path, "e.txt", "\n\n"))
    with pytest.raises(ThermoError, match="no thermo rows"):
        read(write(tmp_path, "m.log", "polydem (version 0.1.0)\nunits si\n"))
    with pytest.raises(ThermoError, match="no shear"):
        read(write(tmp_path, "c.txt", "step ea q\n0 0 1\n10 0 2\n")).last_shear()


def test_log_blocks_with_different_columns(tmp_path):
    # thermo_style changed between runs: the union of the columns, NaN where a run lacks one.
    text = """run 10
step ke
0 1.5
10 2.5
Loop time of 0.1 on 1 threads for 10 steps with 5 particles
shear axial rate 1 strain 0.1
step ea q
10 0 3
20 0.1 4
Loop time of 0.1 on 1 threads for 10 steps with 5 particles
"""
    log = read_log(write(tmp_path, "d.log", text))
    assert log.names == ["step", "ke", "ea", "q", "stage"]
    assert log["step"].tolist() == [0, 10, 10, 20]
    assert np.isnan(log["q"][:2]).all() and log["q"][2:].tolist() == [3, 4]
    assert np.isnan(log["ke"][2:]).all()
    assert log["stage"].tolist() == ["run", "run", "shear", "shear"]


def test_log_without_echo_and_of_a_run_still_going(tmp_path):
    # No echoed commands: no stage column, the shear found by ea. No Loop time at the end:
    # the rows of the unfinished run are kept.
    text = """polydem (version 0.1.0)
step ea q
0 0 1
10 0 2
Loop time of 0.1 on 1 threads for 10 steps with 5 particles
step ea q
10 0 2
20 0.1 3
message: 12 steps to go
30 0.2 4
"""
    log = read_log(write(tmp_path, "g.log", text))
    assert not log.has_stage
    assert len(log) == 5
    assert log.last_shear()["q"].tolist() == [2, 3, 4]


def test_cli_columns_stages_and_print(data):
    path = data("formats", "with_stage.txt")
    out = run_tool("thermo_table.py", path, "--columns")
    assert out.returncode == 0
    assert out.stdout.split() == "step ea ev e p q s3 u stage".split()
    out = run_tool("thermo_table.py", path, "--stages")
    assert "stage consolidate: 6 rows" in out.stdout
    assert "shear 1: rows 7-87, ea 0 to 0.4" in out.stdout
    out = run_tool("thermo_table.py", path, "--last-shear", "--print", "ea", "q")
    lines = out.stdout.splitlines()
    assert lines[0] == "ea q" and len(lines) == 82
    assert float(lines[-1].split()[0]) == 0.4


def test_cli_error_exit_status(data, tmp_path):
    out = run_tool("thermo_table.py", str(tmp_path / "absent.txt"))  # a bad command line
    assert out.returncode == 2 and "no such file" in out.stderr and "absent.txt" in out.stderr
    out = run_tool("thermo_table.py", data("formats", "with_stage.txt"), "--print", "zz")
    assert out.returncode == 1 and "no column 'zz'" in out.stderr


def test_log_whose_rows_carry_a_stage_column(tmp_path):
    # Should the log rows carry the stage column too, it is read as written.
    text = """step ea q stage
0 0 1 consolidate
10 0.1 2 shear
Loop time of 0.1 on 1 threads for 10 steps with 5 particles
"""
    log = read_log(write(tmp_path, "s.log", text))
    assert log.names == ["step", "ea", "q", "stage"]
    assert log["stage"].tolist() == ["consolidate", "shear"]
