"""The study manifest: which thermo table belongs to which member of a study.

A manifest is a JSON file, either one object {"runs": [RUN, ...]} or JSON Lines, one RUN object
per line (so that each study deck can add its own line with `print '{...}' append FILE`; when
a name appears twice the later line wins, so a resumed study may append again). A RUN:

    {"name": "dense_drained_200", "table": "dense_drained_200e3.txt",
     "method": "drained", "density": "dense", "pc": 200e3}

* name: unique name of the member (default: the table's file name without its extension)
* table: its thermo table or log file, relative to the manifest's folder
* method: drained, constant_volume or cylinder (the shear's drainage)
* density: dense or loose
* pc: confining pressure of the consolidation, Pa
* kw: bulk modulus of the water, Pa (cylinder runs; null or absent otherwise)
* series: "main" (default) for the members of the critical-state line, "kw" for the extra
  members of the water bulk-modulus study (left out of the CSL fit: they change the water)
* continued: thermo tables that continue the member's shear (`shear resume strain S` from its
  final state, examples/study/in.extend), relative to the manifest's folder, in order; the tools
  join each one's last shear to the member's, without its first row (a re-measurement of the
  state the shear ended in)
* member: the member this run is a seed of (default: its name); runs of one member are the
  same test on independent samples (`-seeds S` of scripts/study.sh), averaged by the tools
* seed: which of the member's samples it is, 1, 2, ... (default 1)

A member whose table does not exist (yet) is missing: the tools list it and go on.
"""
import json
import math
import os
from dataclasses import dataclass

METHODS = ("drained", "constant_volume", "cylinder")
DENSITIES = ("dense", "loose")
SERIES = ("main", "kw")
KEYS = ("name", "table", "method", "density", "pc", "kw", "series", "continued", "member",
        "seed")


class ManifestError(Exception):
    """A manifest that cannot be used; the message names the file and the member."""


@dataclass(frozen=True)
class Run:
    name: str
    table: str  # absolute path
    method: str
    density: str
    pc: float  # Pa
    kw: float = None  # Pa
    series: str = "main"
    continued: tuple = ()  # absolute paths of the tables that continue the shear
    member: str = ""  # the member this run is a seed of ("": its own name)
    seed: int = 1

    @property
    def member_name(self):
        return self.member or self.name

    @property
    def exists(self):
        return os.path.isfile(self.table)

    def label(self):
        text = f"{self.density} {self.method.replace('_', ' ')} {self.pc / 1e3:g} kPa"
        return text + (f" Kw {self.kw:.3g} Pa" if self.kw is not None else "")


def _number(record, key, where, required):
    value = record.get(key)
    if value is None and not required:
        return None
    if isinstance(value, str):
        try:
            value = float(value)
        except ValueError:
            value = None
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not 0 < value < math.inf:
        raise ManifestError(f"{where}: '{key}' must be a positive finite number (Pa)")
    return float(value)


def _choice(record, key, choices, where, default=None):
    value = record.get(key, default)
    if value not in choices:
        raise ManifestError(f"{where}: '{key}' must be one of {', '.join(choices)} (got {value!r})")
    return value


def run_from_record(record, folder, where):
    """A Run from one manifest object; table paths are relative to folder."""
    if not isinstance(record, dict):
        raise ManifestError(f"{where}: a run must be a JSON object")
    unknown = [k for k in record if k not in KEYS]
    if unknown:
        raise ManifestError(f"{where}: unknown key '{unknown[0]}' (keys: {', '.join(KEYS)})")
    table = record.get("table")
    if not isinstance(table, str) or not table:
        raise ManifestError(f"{where}: 'table' must be a file name")
    name = record.get("name") or os.path.splitext(os.path.basename(table))[0]
    continued = record.get("continued", [])
    if not isinstance(continued, list) or not all(isinstance(c, str) and c for c in continued):
        raise ManifestError(f"{where}: 'continued' must be a list of file names")
    member = record.get("member") or ""
    if not isinstance(member, str):
        raise ManifestError(f"{where}: 'member' must be a name")
    seed = record.get("seed", 1)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 1:
        raise ManifestError(f"{where}: 'seed' must be an integer >= 1 (got {seed!r})")
    return Run(name=str(name), member=member, seed=seed, table=os.path.normpath(os.path.join(folder, table)),
               method=_choice(record, "method", METHODS, where),
               density=_choice(record, "density", DENSITIES, where),
               pc=_number(record, "pc", where, True), kw=_number(record, "kw", where, False),
               series=_choice(record, "series", SERIES, where, "main"),
               continued=tuple(os.path.normpath(os.path.join(folder, c)) for c in continued))


def _records(path, text):
    """(where, record) pairs of a JSON object with "runs" or of JSON Lines."""
    try:
        document, whole_error = json.loads(text), None
    except json.JSONDecodeError as err:
        document, whole_error = None, err
    if isinstance(document, dict) and "runs" in document:
        if not isinstance(document["runs"], list):
            raise ManifestError(f"{path}: 'runs' must be a list of runs")
        return [(f"{path}: run {k + 1}", r) for k, r in enumerate(document["runs"])]
    if isinstance(document, dict):
        return [(f"{path}:1", document)]  # JSON Lines of one line
    if document is not None:
        raise ManifestError(f"{path}: expected {{\"runs\": [...]}} or one run per line")
    pairs = []
    for n, line in enumerate(text.splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        try:
            pairs.append((f"{path}:{n}", json.loads(line)))
        except json.JSONDecodeError as err:
            if not pairs:  # not JSON Lines either: report the error of the whole document
                raise ManifestError(f"{path}:{whole_error.lineno}: {whole_error.msg}") from None
            raise ManifestError(f"{path}:{n}: {err.msg}") from None
    return pairs


def read_manifest(path):
    """The runs of a manifest, in order of first appearance of their names."""
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as err:
        raise ManifestError(f"{path}: {err.strerror}") from None
    except UnicodeDecodeError as err:
        raise ManifestError(f"{path}: not a text file (byte {err.start}: {err.reason})") from None
    folder = os.path.dirname(os.path.abspath(path))
    runs = {}
    for where, record in _records(path, text):
        run = run_from_record(record, folder, where)
        runs[run.name] = run  # a later record of the same name replaces the earlier one
    if not runs:
        raise ManifestError(f"{path}: no runs")
    return list(runs.values())


def group_members(runs):
    """[(member name, [its runs by seed])] in order of first appearance: the seeds of a member
    must be one test (method, density, pc, kw, series) on different samples."""
    members = {}
    for run in runs:
        members.setdefault(run.member_name, []).append(run)
    out = []
    for name, seeds in members.items():
        first = seeds[0]
        for run in seeds[1:]:
            for key in ("method", "density", "pc", "kw", "series"):
                if getattr(run, key) != getattr(first, key):
                    raise ManifestError(f"member {name}: its seeds {first.name} and {run.name} "
                                        f"differ in '{key}' ({getattr(first, key)!r} and "
                                        f"{getattr(run, key)!r})")
        numbers = [run.seed for run in seeds]
        if len(set(numbers)) != len(numbers):
            raise ManifestError(f"member {name}: seed {max(set(numbers), key=numbers.count)} "
                                "appears under two names")
        out.append((name, sorted(seeds, key=lambda run: run.seed)))
    return out
