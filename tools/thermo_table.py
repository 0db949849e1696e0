#!/usr/bin/python3
"""Read polydem thermo output into numpy arrays by column name.

    tools/thermo_table.py out/drained_thermo.txt --columns
    tools/thermo_table.py log.polydem --stages
    tools/thermo_table.py out/drained_thermo.txt --last-shear --print ea q p e

Two inputs are read (the kind is recognised from the content):

* a thermo table (`thermo_modify table FILE`): a first line of column names, then one row per
  thermo output, separated by blanks; an optional text column `stage` (consolidate, shear,
  run, ...) says which stage wrote each row;
* a log file (`log.polydem`): every run writes a header line of keywords, then numeric rows,
  and ends with a line starting "Loop time"; other lines (echoed commands, messages, the
  timing table) are skipped. The stage of each run is the command echoed before its header
  (consolidate, shear or run); without echo the log has no stage column.

As a module:

    from thermo_table import read
    table = read("out/drained_thermo.txt")
    shear = table.last_shear()
    ea, q = shear["ea"], shear["q"]

A shear is a maximal block of consecutive `shear` rows along which ea does not decrease (a
new shear restarts ea at 0). Without a stage column, a shear is a maximal block of rows along
which ea strictly increases, starting at the row it increases from: consolidation rows
(ea = 0 before any shear) and plain runs after a shear (walls at rest, ea constant) are left out.
"""
import os
import sys
import warnings

import numpy as np

import tool_options

TEXT_COLUMNS = ("stage",)  # the only columns whose values are words; any other must be numbers
STAGE_COMMANDS = ("consolidate", "shear", "run")  # commands that start a run with thermo output
_NAME = tool_options.COLUMN_NAME


class ThermoError(Exception):
    """Unreadable thermo output; the message names the file and line."""


class ThermoTable:
    """Columns of thermo rows by name: float arrays, the `stage` column an array of str."""

    def __init__(self, names, columns, source=""):
        self.names = list(names)
        self.columns = {n: columns[n] for n in self.names}
        self.source = source
        lengths = {len(c) for c in self.columns.values()}
        if len(lengths) > 1:
            raise ValueError("thermo columns of unequal length")

    def __len__(self):
        return len(next(iter(self.columns.values()))) if self.columns else 0

    def __contains__(self, name):
        return name in self.columns

    def __getitem__(self, name):
        if name not in self.columns:
            where = f" in {self.source}" if self.source else ""
            raise KeyError(f"no column '{name}'{where} (columns: {' '.join(self.names)})")
        return self.columns[name]

    @property
    def has_stage(self):
        return "stage" in self.columns

    def take(self, rows):
        """A table of the given rows (index array, slice or boolean mask)."""
        return ThermoTable(self.names, {n: c[rows] for n, c in self.columns.items()}, self.source)

    def stages(self):
        """The distinct stages in order of first appearance ([] without a stage column)."""
        if not self.has_stage:
            return []
        stage = self.columns["stage"]
        if len(stage) == 0:
            return []
        changes = np.concatenate([[0], np.flatnonzero(stage[1:] != stage[:-1]) + 1])
        seen = []
        for s in stage[changes]:  # the stage at each change: few, however long the table
            if str(s) not in seen:
                seen.append(str(s))
        return seen

    def stage(self, name):
        """The rows written by one stage (consolidate, shear, run, ...); an error naming the
        stages there are if none of the rows is of that stage."""
        if not self.has_stage:
            raise ThermoError(f"{self.source}: no stage column")
        rows = self.columns["stage"] == name
        if not np.any(rows):
            raise ThermoError(f"{self.source}: no row of stage '{name}' (stages: "
                              f"{' '.join(self.stages()) or 'none'})")
        return self.take(rows)

    def shear_ranges(self):
        """(first, last + 1) row ranges of the shears, in order."""
        if "ea" not in self.columns:
            raise ThermoError(f"{self.source}: no column 'ea': cannot find the shears")
        ea = self.columns["ea"]
        if self.has_stage:
            return _ranges_by_stage(self.columns["stage"] == "shear", ea)
        return _ranges_by_strain(ea)

    def shears(self):
        """One table per shear, in order."""
        return [self.take(slice(a, b)) for a, b in self.shear_ranges()]

    def continued_by(self, more):
        """This shear followed by `more`, a continuation of it (`shear resume strain S` from its
        final state) whose first row re-measures this one's last: that row is dropped. Both must
        have the same columns, and more must start at the axial strain this one ends at."""
        if more.names != self.names:
            raise ThermoError(f"{more.source}: its columns ({' '.join(more.names)}) are not those "
                              f"of {self.source} ({' '.join(self.names)})")
        if len(self) == 0 or len(more) == 0:
            raise ThermoError(f"{more.source if len(more) == 0 else self.source}: no rows")
        end, start = float(self["ea"][-1]), float(more["ea"][0])
        if not abs(start - end) <= 1e-6 * max(1.0, abs(end)):
            raise ThermoError(f"{more.source}: starts at ea = {start:.6g}, not where "
                              f"{self.source} ends (ea = {end:.6g}): not its continuation")
        columns = {n: np.concatenate([self.columns[n], more.columns[n][1:]]) for n in self.names}
        return ThermoTable(self.names, columns, self.source)

    def last_shear(self):
        ranges = self.shear_ranges()
        if not ranges:
            raise ThermoError(f"{self.source}: no shear (no rows along which ea grows)")
        a, b = ranges[-1]
        return self.take(slice(a, b))


def _ranges_by_stage(is_shear, ea):
    """Maximal blocks of shear rows along which ea does not decrease (vectorised)."""
    is_shear = np.asarray(is_shear, bool)
    n = len(is_shear)
    if n == 0:
        return []
    ea = np.asarray(ea, float)
    joined = np.zeros(n, bool)  # row i continues the shear of row i - 1
    joined[1:] = is_shear[1:] & is_shear[:-1] & ~(ea[1:] < ea[:-1])
    starts = np.flatnonzero(is_shear & ~joined)
    ends = np.flatnonzero(is_shear & ~np.append(joined[1:], False)) + 1
    return [(int(a), int(b)) for a, b in zip(starts, ends)]


def _ranges_by_strain(ea):
    """Maximal blocks of rows along which ea strictly increases, from the row it increases
    from (vectorised)."""
    ea = np.asarray(ea, float)
    if len(ea) < 2:
        return []
    grows = np.concatenate([[False], ea[1:] > ea[:-1], [False]])
    edges = np.diff(grows.astype(np.int8))
    starts = np.flatnonzero(edges == 1)  # grows[starts + 1]: the block starts at row starts
    ends = np.flatnonzero(edges == -1) + 1  # the last growing row is ends - 1
    return [(int(a), int(b)) for a, b in zip(starts, ends)]


def _is_number(token):
    try:
        float(token)
        return True
    except ValueError:
        return False


def _columns_from_rows(names, rows, where):
    """rows: list of (line number, tokens). Returns a name -> array dict."""
    columns = {}
    for k, name in enumerate(names):
        values = [tokens[k] for _, tokens in rows]
        if name in TEXT_COLUMNS:
            columns[name] = np.array(values, dtype=str)
            continue
        try:
            columns[name] = np.array([float(v) for v in values])
        except ValueError:
            line = next(n for n, t in rows if not _is_number(t[k]))
            raise ThermoError(f"{where}:{line}: column '{name}' is not a number") from None
    return columns


CHUNK_ROWS = 10000  # rows held as text at a time: the memory of reading is that of the arrays


class _ColumnBuilder:
    """Columns built from rows of tokens, converted to arrays every CHUNK_ROWS rows, so that
    the text of a long table is never all in memory."""

    def __init__(self, names, where):
        self.names, self.where = list(names), where
        self.pending, self.parts = [], {n: [] for n in self.names}

    def add(self, line, tokens):
        self.pending.append((line, tokens))
        if len(self.pending) >= CHUNK_ROWS:
            self._flush()

    def _flush(self):
        if self.pending:
            for name, values in _columns_from_rows(self.names, self.pending, self.where).items():
                self.parts[name].append(values)
            self.pending = []

    def rows(self):
        return sum(len(p) for p in self.parts[self.names[0]]) + len(self.pending) \
            if self.names else 0

    def columns(self):
        self._flush()
        out = {}
        for name in self.names:
            parts = self.parts.pop(name)
            if not parts:
                out[name] = np.array([], dtype=str if name in TEXT_COLUMNS else float)
            else:
                out[name] = parts[0] if len(parts) == 1 else np.concatenate(parts)
        return out


def _lines(path, errors="strict"):
    """(line number, line) of a text file, read as it goes."""
    with open(path, encoding="utf-8", errors=errors) as f:
        yield from enumerate(f, 1)


def _table_header(path):
    """(line number, names) of the first non-blank line of a table."""
    for n, line in _lines(path):
        names = line.split()
        if names:
            return n, names
    raise ThermoError(f"{path}: empty thermo table")


def _read_table_rows(path, header_line, names):
    """The rows of a table read line by line: slower than numpy's reader, but names the line
    of the first error."""
    builder = _ColumnBuilder(names, path)
    for n, line in _lines(path):
        if n <= header_line:
            continue
        tokens = line.split()
        if not tokens:
            continue
        if len(tokens) != len(names):
            raise ThermoError(
                f"{path}:{n}: {len(tokens)} values for {len(names)} columns (did thermo_style "
                "change between runs? read the log file instead)")
        builder.add(n, tokens)
    return builder.columns()


def _load_table_rows(path, header_line, names):
    """The rows of a table by numpy's C reader (fast, and the memory of the float array alone);
    a text column is read through a converter to category codes. ValueError on any row that is
    not as the header says."""
    text = [k for k, name in enumerate(names) if name in TEXT_COLUMNS]
    categories = {}

    def code(value):
        found = categories.get(value)
        if found is None:
            found = categories[value] = float(len(categories))
        return found

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # "input contained no data": a header alone
        values = np.loadtxt(path, skiprows=header_line, comments=None, ndmin=2, encoding="utf-8",
                            converters={k: code for k in text}, dtype=float)
    if values.size == 0:
        values = np.zeros((0, len(names)))
    if values.shape[1] != len(names):
        raise ValueError("not the header's number of columns")
    labels = np.array(sorted(categories, key=categories.get) or [""], dtype=str)
    columns = {}
    for k, name in enumerate(names):
        if k in text:
            columns[name] = labels[values[:, k].astype(np.intp)]
        else:
            columns[name] = values[:, k]  # a view: the table's memory is the array's
    return columns


def read_table(path):
    """A thermo table file: first line the column names, then one row per thermo output."""
    header_line, names = _table_header(path)
    bad = [n for n in names if not _NAME.match(n) or _is_number(n)]
    if bad:
        raise ThermoError(f"{path}:{header_line}: not a header of column names: '{bad[0]}'")
    if len(set(names)) != len(names):
        raise ThermoError(f"{path}:{header_line}: a column name appears twice")
    try:
        columns = _load_table_rows(path, header_line, names)
    except ValueError:  # a bad row: read again line by line (below) to name it
        columns = None
    if columns is None:
        columns = _read_table_rows(path, header_line, names)
    return ThermoTable(names, columns, str(path))


def _is_header(tokens):
    return bool(tokens) and all(_NAME.match(t) and not _is_number(t) for t in tokens)


def _is_row(tokens, header):
    """A row of values under header: numbers, words only in the text columns."""
    return header is not None and len(tokens) == len(header) and all(
        _is_number(t) or name in TEXT_COLUMNS for t, name in zip(tokens, header))


def _log_blocks(lines, path=""):
    """Yields (stage, header tokens, {name: array}) for every thermo block of (line number,
    line) pairs; the rows are converted to arrays as they are read."""
    stage, stage_of_block, header, pending, rows = None, None, None, None, None
    for n, line in lines:
        tokens = line.split()
        if not tokens:
            continue
        if rows is not None and line.startswith("Loop time"):
            yield stage_of_block, header, rows.columns()
            header, rows = None, None
            continue
        if rows is not None and _is_row(tokens, header):
            rows.add(n, tokens)
            continue
        if _is_row(tokens, pending):
            if rows is not None and rows.rows():
                yield stage_of_block, header, rows.columns()  # a run that ended without Loop time
            header, stage_of_block = pending, stage
            rows = _ColumnBuilder(header, path)
            rows.add(n, tokens)
            pending, stage = None, None  # the next block needs its own command
            continue
        if _is_header(tokens):
            pending = tokens
        if tokens[0] in STAGE_COMMANDS and rows is None:
            stage = tokens[0]
    if rows is not None and rows.rows():
        yield stage_of_block, header, rows.columns()  # the log of a run still going


def read_log(path):
    """The thermo blocks of a log file, one after the other (a column missing from a block
    reads NaN there); a `stage` column when every block's command was echoed."""
    blocks = list(_log_blocks(_lines(path, errors="replace"), path))
    if not blocks:
        raise ThermoError(f"{path}: no thermo rows (a header line followed by numeric rows)")
    names = []
    for _, header, _ in blocks:
        names += [n for n in header if n not in names]
    sizes = [len(next(iter(columns.values()))) for _, _, columns in blocks]
    columns = {}
    for n in names:
        parts = [block[n] if n in block else np.full(size, np.nan)
                 for (_, _, block), size in zip(blocks, sizes)]
        columns[n] = parts[0] if len(parts) == 1 else np.concatenate(parts)
        for _, _, block in blocks:
            block.pop(n, None)  # each column's blocks are freed once joined
    if "stage" not in names and all(stage is not None for stage, _, _ in blocks):
        columns["stage"] = np.concatenate(
            [np.full(size, stage) for (stage, _, _), size in zip(blocks, sizes)]).astype(str)
        names.append("stage")
    return ThermoTable(names, columns, str(path))


def is_table_file(path):
    """True when the first non-blank line is a header of names and no run ends in the file
    (a log has "Loop time" lines; a table never has). Reads the file in blocks."""
    header = None
    for _, line in _lines(path, errors="replace"):
        if line.strip():
            header = line.split()
            break
    if header is None or not _is_header(header):
        return False
    with open(path, "rb") as f:
        tail = b"\n"  # the end of the block before (a line starts after a newline)
        while True:
            block = f.read(1 << 20)
            if not block:
                return True
            if b"\nLoop time" in tail + block:
                return False
            tail = block[-16:]


def read(path):
    """A thermo table file or a log file, recognised from its content."""
    try:
        return read_table(path) if is_table_file(path) else read_log(path)
    except OSError as err:
        raise ThermoError(f"{path}: {err.strerror}") from None
    except UnicodeDecodeError as err:
        raise ThermoError(f"{path}: not a text file (byte {err.start}: {err.reason})") from None


def _selected(table, args):
    if args.stage:
        return table.stage(args.stage)
    if args.last_shear:
        return table.last_shear()
    return table


def _describe_stages(table):
    out = []
    if table.has_stage:
        for s in table.stages():
            out.append(f"stage {s}: {np.count_nonzero(table['stage'] == s)} rows")
    if "ea" in table:
        for k, (a, b) in enumerate(table.shear_ranges(), 1):
            ea = table["ea"]
            out.append(f"shear {k}: rows {a + 1}-{b}, ea {ea[a]:.6g} to {ea[b - 1]:.6g}")
    return out or ["no stage column and no ea column"]


def build_parser():
    """The command line, every option with its type and range (tool_options)."""
    parser = tool_options.parser(
        prog=os.path.basename(__file__),
        description="Read polydem thermo output (table or log). Exit status 0, 1 on an "
                    "unreadable input or a column or stage it does not have, 2 on a bad "
                    "command line.")
    parser.add_argument("file", type=tool_options.existing_file,
                        help="thermo table (thermo_modify table) or log.polydem")
    parser.add_argument("--columns", action="store_true", help="list the column names")
    parser.add_argument("--stages", action="store_true", help="list the stages and the shears")
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--stage", type=tool_options.word,
                       help="only the rows of this stage (consolidate, shear, run)")
    group.add_argument("--last-shear", action="store_true", help="only the rows of the last shear")
    parser.add_argument("--print", nargs="+", metavar="COLUMN", type=tool_options.column_name,
                        help="print these columns")
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        table = _selected(read(args.file), args)
        if args.columns:
            print(" ".join(table.names))
        if args.stages:
            print("\n".join(_describe_stages(table)))
        if args.print:
            cols = [table[c] for c in args.print]
            print(" ".join(args.print))
            for row in zip(*cols):
                print(" ".join(v if isinstance(v, str) else f"{v:.7g}" for v in row))
        if not (args.columns or args.stages or args.print):
            print(f"{table.source}: {len(table)} rows, columns {' '.join(table.names)}")
    except (ThermoError, KeyError) as err:
        print(f"thermo_table: {err.args[0]}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    # Piped into head: stop quietly when the reader goes away, as command-line tools do.
    import signal

    signal.signal(signal.SIGPIPE, signal.SIG_DFL)
    sys.exit(main())
