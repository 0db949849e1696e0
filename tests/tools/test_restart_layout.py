"""Every group, attribute and dataset of a restart file is described in manual/formats.md (the
table of "HDF5 restart files"): a name the writer adds without a line in the manual fails here.
The restart is that of a short cylinder-method shear with a drain, so that the optional groups
(/laboratory, /pore_network) are written with everything in them. Run by ctest with the
executable in POLYDEM_EXECUTABLE (tests/CMakeLists.txt)."""
import os
import re
import subprocess
import tempfile

import h5py
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
POLYDEM = os.environ.get("POLYDEM_EXECUTABLE", os.path.join(ROOT, "build", "polydem"))

DECK = """units si
shape sq regular 4 radius 0.001
material m density 2650 kn 2e8 ks 1e8 friction 0.5
contact linear damping local 0.7
walls box 0 0.008 0 0.01 friction 0.0
create_particles random 16 shapes sq material m seed 3
timestep auto 0.1
consolidate 100e3
undrained cylinder kw 2.2e9 viscosity 1.0e-3 diameter 450e-6 u0 10e3 remesh 50
drain yhi pressure 10e3
shear axial rate 10.0 strain 0.005 inertial 1e-3
write_restart state.h5
"""


def restart_section():
    with open(os.path.join(ROOT, "manual", "formats.md")) as page:
        text = page.read()
    start = text.index("## HDF5 restart files")
    end = text.find("\n## ", start + 1)
    return text[start:end if end > 0 else len(text)]


def table_rows(section):
    """The restart table's rows by group: {"/model": row text, ...}, and the text before it."""
    rows = {}
    for line in section.splitlines():
        m = re.match(r"\| (/\w+)", line)
        if m:
            rows[m.group(1)] = line
    return rows


@pytest.fixture(scope="module")
def restart(tmp_path_factory):
    if not os.path.exists(POLYDEM):
        pytest.skip(f"no polydem executable at {POLYDEM}")
    folder = tmp_path_factory.mktemp("restart")
    (folder / "in.restart").write_text(DECK)
    result = subprocess.run([POLYDEM, "-in", "in.restart", "-log", "none", "-screen", "none"],
                            cwd=folder, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    return folder / "state.h5"


def test_every_name_in_a_restart_is_in_the_manual(restart):
    section = restart_section()
    rows = table_rows(section)
    missing = []
    with h5py.File(restart, "r") as f:
        for name in f.attrs:
            if f"`{name}`" not in section:
                missing.append(f"/ attribute {name}")
        for group_name, group in f.items():
            path = "/" + group_name
            if path not in rows:
                missing.append(f"group {path}")
                continue
            row = rows[path]
            for name in group.attrs:
                # `*_rows` (the row count of a dataset that may be empty) is one line for all
                if name.endswith("_rows") and "`*_rows`" in row and name[:-5] in group:
                    continue
                if f"`{name}`" not in row:
                    missing.append(f"{path} attribute {name}")
            for name in group:
                if f"`{name}`" not in row:
                    missing.append(f"{path} dataset {name}")
    assert not missing, "not in manual/formats.md: " + ", ".join(missing)


def test_the_restart_has_the_optional_groups(restart):
    with h5py.File(restart, "r") as f:
        assert "laboratory" in f and "pore_network" in f
        assert f["pore_network"].attrs["present"] == 1
