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
import argparse
import re
import sys

import numpy as np

TEXT_COLUMNS = ("stage",)  # the only columns whose values are words; any other must be numbers
STAGE_COMMANDS = ("consolidate", "shear", "run")  # commands that start a run with thermo output
_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_\[\].]*$")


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
        seen = []
        for s in self.columns["stage"]:
            if s not in seen:
                seen.append(str(s))
        return seen

    def stage(self, name):
        """The rows written by one stage (consolidate, shear, run, ...)."""
        if not self.has_stage:
            raise ThermoError(f"{self.source}: no stage column")
        return self.take(self.columns["stage"] == name)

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
    ranges, start = [], None
    for i in range(len(ea) + 1):
        inside = i < len(ea) and is_shear[i]
        if start is not None and (not inside or ea[i] < ea[i - 1]):
            ranges.append((start, i))
            start = None
        if inside and start is None:
            start = i
    return ranges


def _ranges_by_strain(ea):
    ranges, start = [], None
    for i in range(1, len(ea) + 1):
        grows = i < len(ea) and ea[i] > ea[i - 1]
        if grows and start is None:
            start = i - 1
        if not grows and start is not None:
            ranges.append((start, i))
            start = None
    return ranges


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


def read_table(path):
    """A thermo table file: first line the column names, then one row per thermo output."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    numbered = [(n, line.split()) for n, line in enumerate(lines, 1) if line.strip()]
    if not numbered:
        raise ThermoError(f"{path}: empty thermo table")
    header_line, names = numbered[0]
    bad = [n for n in names if not _NAME.match(n) or _is_number(n)]
    if bad:
        raise ThermoError(f"{path}:{header_line}: not a header of column names: '{bad[0]}'")
    if len(set(names)) != len(names):
        raise ThermoError(f"{path}:{header_line}: a column name appears twice")
    rows = numbered[1:]
    for n, tokens in rows:
        if len(tokens) != len(names):
            raise ThermoError(
                f"{path}:{n}: {len(tokens)} values for {len(names)} columns (did thermo_style "
                "change between runs? read the log file instead)")
    return ThermoTable(names, _columns_from_rows(names, rows, path), str(path))


def _is_header(tokens):
    return bool(tokens) and all(_NAME.match(t) and not _is_number(t) for t in tokens)


def _is_row(tokens, header):
    """A row of values under header: numbers, words only in the text columns."""
    return header is not None and len(tokens) == len(header) and all(
        _is_number(t) or name in TEXT_COLUMNS for t, name in zip(tokens, header))


def _log_blocks(lines):
    """Yields (stage, header tokens, [(line number, row tokens)]) for every thermo block."""
    stage, stage_of_block, header, pending, rows = None, None, None, None, None
    for n, line in enumerate(lines, 1):
        tokens = line.split()
        if not tokens:
            continue
        if rows is not None and line.startswith("Loop time"):
            yield stage_of_block, header, rows
            header, rows = None, None
            continue
        if rows is not None and _is_row(tokens, header):
            rows.append((n, tokens))
            continue
        if _is_row(tokens, pending):
            if rows:
                yield stage_of_block, header, rows  # a run that ended without Loop time
            header, stage_of_block, rows = pending, stage, [(n, tokens)]
            pending, stage = None, None  # the next block needs its own command
            continue
        if _is_header(tokens):
            pending = tokens
        if tokens[0] in STAGE_COMMANDS and rows is None:
            stage = tokens[0]
    if rows:
        yield stage_of_block, header, rows  # the log of a run still going


def read_log(path):
    """The thermo blocks of a log file, one after the other (a column missing from a block
    reads NaN there); a `stage` column when every block's command was echoed."""
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = f.read().splitlines()
    blocks = list(_log_blocks(lines))
    if not blocks:
        raise ThermoError(f"{path}: no thermo rows (a header line followed by numeric rows)")
    names = []
    for _, header, _ in blocks:
        names += [n for n in header if n not in names]
    parts = {n: [] for n in names}
    for _, header, rows in blocks:
        columns = _columns_from_rows(header, rows, path)
        for n in names:
            parts[n].append(columns[n] if n in columns else np.full(len(rows), np.nan))
    columns = {n: np.concatenate(parts[n]) for n in names}
    if "stage" not in names and all(stage is not None for stage, _, _ in blocks):
        columns["stage"] = np.concatenate(
            [np.full(len(rows), stage, dtype=object) for stage, _, rows in blocks]).astype(str)
        names.append("stage")
    return ThermoTable(names, columns, str(path))


def is_table_file(path):
    """True when the first non-blank line is a header of names and no run ends in the file
    (a log has "Loop time" lines; a table never has)."""
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = [line for line in f.read().splitlines() if line.strip()]
    if not lines or not _is_header(lines[0].split()):
        return False
    return not any(line.startswith("Loop time") for line in lines)


def read(path):
    """A thermo table file or a log file, recognised from its content."""
    try:
        return read_table(path) if is_table_file(path) else read_log(path)
    except OSError as err:
        raise ThermoError(f"{path}: {err.strerror}") from None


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


def main(argv=None):
    parser = argparse.ArgumentParser(description="Read polydem thermo output (table or log).")
    parser.add_argument("file", help="thermo table (thermo_modify table) or log.polydem")
    parser.add_argument("--columns", action="store_true", help="list the column names")
    parser.add_argument("--stages", action="store_true", help="list the stages and the shears")
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--stage", help="only the rows of this stage (consolidate, shear, run)")
    group.add_argument("--last-shear", action="store_true", help="only the rows of the last shear")
    parser.add_argument("--print", nargs="+", metavar="COLUMN", help="print these columns")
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
