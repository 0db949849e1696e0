"""Reading long thermo tables and logs: the memory is that of the arrays (a few times the data,
not the 8 times the file's size, 17 times the data, of a reader of lists of tokens), the
answers are those of a line-by-line reading, and a bad row is still named by its line."""
import os
import tracemalloc

import numpy as np
import pytest

import thermo_table
from make_synthetic import write_large_table
from thermo_table import ThermoError, read


def peak_of_reading(path):
    """(tracemalloc peak in bytes, the last shear) of reading a file and taking its last shear."""
    tracemalloc.start()
    try:
        shear = read(path).last_shear()
        return tracemalloc.get_traced_memory()[1], shear
    finally:
        tracemalloc.stop()


def as_log(table_path, log_path):
    """The rows of a table (without its stage column) as the log of one shear."""
    with open(table_path) as table, open(log_path, "w") as log:
        header = table.readline().split()
        log.write("polydem (version 0.1.0)\nshear axial rate 1.0 strain 0.4\n")
        log.write(" ".join(header[:-1]) + "\n")
        for line in table:
            log.write(line.rsplit(None, 1)[0] + "\n")
        log.write("Loop time of 1.0 on 1 threads for 10 steps with 10 particles\n")


@pytest.fixture(scope="module")
def large(tmp_path_factory):
    """A table of 2e5 rows (26 MB) and the log of its first 6e4 rows."""
    folder = tmp_path_factory.mktemp("large")
    path = str(folder / "large.txt")
    write_large_table(path, 200000)
    with open(path) as f:
        head = [next(f) for _ in range(60001)]
    short = str(folder / "short.txt")
    with open(short, "w") as f:
        f.writelines(head)
    as_log(short, str(folder / "large.log"))
    return folder


def test_a_long_table_is_read_in_about_its_own_size(large):
    path = str(large / "large.txt")
    size = os.path.getsize(path)
    peak, shear = peak_of_reading(path)
    # The arrays: 8 float columns (64 bytes a row) and the stage (44): 108 of the file's 131
    # bytes a row. A reader through lists of tokens peaked at 7.7 times the file.
    assert peak < 1.5 * size, f"peak {peak / 1e6:.1f} MB for a file of {size / 1e6:.1f} MB"
    assert len(shear) == 198000 and shear["ea"][-1] == pytest.approx(0.4)


def test_a_long_log_is_read_in_a_few_times_its_size(large):
    path = str(large / "large.log")
    size = os.path.getsize(path)
    peak, shear = peak_of_reading(path)
    # Rows are held as text CHUNK_ROWS at a time, then as arrays (64 bytes a row of 116).
    assert peak < 3 * size, f"peak {peak / 1e6:.1f} MB for a file of {size / 1e6:.1f} MB"
    assert len(shear) == 60000  # every row of the log is of its one command, shear


def test_the_fast_reading_is_the_line_by_line_one(data, large):
    for path in (data("formats", "with_stage.txt"), data("formats", "without_stage.txt"),
                 data("formats", "polydem_small.txt"), str(large / "short.txt")):
        header_line, names = thermo_table._table_header(path)
        fast = thermo_table._load_table_rows(path, header_line, names)
        slow = thermo_table._read_table_rows(path, header_line, names)
        assert list(fast) == list(slow) == names
        for name in names:
            if name == "stage":
                assert fast[name].tolist() == slow[name].tolist()
            else:
                np.testing.assert_array_equal(fast[name], slow[name], err_msg=name)
    log = read(str(large / "large.log"))
    table = read(str(large / "short.txt"))
    assert log.names == table.names  # the log's stage: the command echoed, shear
    for name in log.names[:-1]:
        np.testing.assert_array_equal(log[name], table[name], err_msg=name)


@pytest.mark.parametrize("line, message", [
    ("1 2 3", "3 values for 9 columns"),
    ("1 0.1 0 0.2 1e5 1e4 1e5 0 shear extra", "10 values for 9 columns"),
    ("1 0.1 0 0.2 1e5 x 1e5 0 shear", "column 'q' is not a number"),
])
def test_a_bad_row_far_down_a_long_table_is_named_by_its_line(tmp_path, data, line, message):
    path = tmp_path / "bad.txt"
    with open(data("formats", "with_stage.txt")) as f:
        good = f.read().splitlines()
    rows = good[:1] + good[1:] * 600  # 52800 rows: beyond two chunks of the line-by-line reader
    rows.insert(50001, line)
    path.write_text("\n".join(rows) + "\n")
    with pytest.raises(ThermoError, match=f"bad.txt:50002: {message}"):
        read(str(path))


def test_a_table_of_a_header_alone_and_one_of_one_row(tmp_path):
    (tmp_path / "h.txt").write_text("step ea q stage\n")
    table = read(str(tmp_path / "h.txt"))
    assert len(table) == 0 and table.names == ["step", "ea", "q", "stage"]
    (tmp_path / "one.txt").write_text("step ea q stage\n\n  5 0.1 2.5 shear\n\n")
    table = read(str(tmp_path / "one.txt"))
    assert table["q"].tolist() == [2.5] and table["stage"].tolist() == ["shear"]
    (tmp_path / "nan.txt").write_text("step ea q\n1 0 nan\n2 0.1 -inf\n3 0.2 1_0\n")
    assert read(str(tmp_path / "nan.txt"))["q"].tolist()[1:] == [-np.inf, 10.0]


def _ranges_by_stage_loop(is_shear, ea):
    """The row-by-row definition of the shears of a table with a stage column."""
    ranges, start = [], None
    for i in range(len(ea) + 1):
        inside = i < len(ea) and is_shear[i]
        if start is not None and (not inside or ea[i] < ea[i - 1]):
            ranges.append((start, i))
            start = None
        if inside and start is None:
            start = i
    return ranges


def _ranges_by_strain_loop(ea):
    """The row-by-row definition of the shears of a table without a stage column."""
    ranges, start = [], None
    for i in range(1, len(ea) + 1):
        grows = i < len(ea) and ea[i] > ea[i - 1]
        if grows and start is None:
            start = i - 1
        if not grows and start is not None:
            ranges.append((start, i))
            start = None
    return ranges


def test_the_shears_found_at_once_are_those_found_row_by_row():
    rng = np.random.default_rng(3)
    for n in (0, 1, 2, 3, 10, 200):
        for _ in range(40):
            ea = np.round(rng.uniform(0, 1, n), 1)
            ea[rng.uniform(0, 1, n) < 0.05] = np.nan
            is_shear = rng.uniform(0, 1, n) < 0.7
            assert thermo_table._ranges_by_stage(is_shear, ea) == \
                _ranges_by_stage_loop(is_shear, ea)
            steps = np.cumsum(rng.choice([0.0, 0.0, 0.1, -0.3], n))
            assert thermo_table._ranges_by_strain(steps) == _ranges_by_strain_loop(steps)
            assert thermo_table._ranges_by_strain(ea) == _ranges_by_strain_loop(ea)


def test_an_unknown_stage_is_an_error_naming_the_stages(data):
    table = read(data("formats", "with_stage.txt"))
    assert table.stages() == ["consolidate", "shear", "run"]
    with pytest.raises(ThermoError, match="no row of stage 'shaer' "
                                          r"\(stages: consolidate shear run\)"):
        table.stage("shaer")
