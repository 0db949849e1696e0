"""tools/render_snapshot.py on a pores dump (`dump ID pores N FILE`) that polydem writes here: a
cylinder shear of 30 grains. The pipes are the first cells (lines), the pores the triangles
after them (manual/commands/dump.md, src/io/dump_pores.cpp): each triangle must be coloured by
its own pore's value, never by a pipe's. Needs the polydem executable (POLYDEM_EXECUTABLE)."""
import os
import subprocess

import matplotlib.image
import numpy
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy

import render_snapshot
from conftest import ROOT
from run_tool import run_tool

POLYDEM = os.environ.get("POLYDEM_EXECUTABLE", os.path.join(ROOT, "build", "polydem"))

# The first pores frame (run 0, before `undrained cylinder`) is empty: no pore network yet.
DECK = """units si
shape sq regular 4 radius 0.001
shape tri regular 3 radius 0.0012
material m density 2650 kn 2e8 ks 1e8 friction 0.5
contact linear damping local 0.7
walls box 0 0.012 0 0.012 friction 0.0
create_particles random 30 shapes sq tri material m seed 5
timestep auto 0.1
thermo 0
consolidate 100e3
dump pw pores 200 pw
run 0
undrained cylinder kw 2.2e9 viscosity 1.0e-3 diameter 450e-6 u0 10e3 remesh 50
drain yhi pressure 10e3
dump grains particles 200 grains
shear axial rate 10.0 strain 0.004
"""


@pytest.fixture(scope="module")
def dump(tmp_path_factory):
    """The folder of the pores and particles dumps (pw.pvd, grains.pvd)."""
    if not os.path.exists(POLYDEM):
        pytest.skip(f"no polydem executable at {POLYDEM}")
    folder = tmp_path_factory.mktemp("pores")
    (folder / "in.pores").write_text(DECK)
    result = subprocess.run([POLYDEM, "-in", "in.pores", "-log", "none", "-screen", "none"],
                            cwd=folder, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    return folder


@pytest.fixture(scope="module")
def pores(dump):
    return render_snapshot.read_snapshot(render_snapshot.select_frame(str(dump / "pw.pvd")))


def raw(data, name):
    """A cell array of all the cells, in cell order (pipes first), straight from VTK."""
    return vtk_to_numpy(data.GetCellData().GetArray(name)).astype(float)


def test_the_dump_has_pipes_before_its_pores(pores):
    n_pipes, n_pores = pores.GetNumberOfLines(), pores.GetNumberOfPolys()
    assert n_pipes > 20 and n_pores > 20
    kind = raw(pores, "kind")
    assert list(kind[:n_pipes]) == [0] * n_pipes and list(kind[n_pipes:]) == [1] * n_pores
    assert render_snapshot.snapshot_kind(pores) == "pores"


def test_every_triangle_is_coloured_by_its_own_pressure(pores):
    values, label = render_snapshot.drawn_values(pores, "pressure")
    n_pipes, n_pores = pores.GetNumberOfLines(), pores.GetNumberOfPolys()
    assert label == "pressure" and len(values) == n_pores
    # The values drawn are the pores' cells, the i-th triangle pore i (its pair is (i, i)).
    pairs = vtk_to_numpy(pores.GetCellData().GetArray("pores"))
    numpy.testing.assert_array_equal(pairs[n_pipes:], numpy.column_stack([numpy.arange(n_pores)] * 2))
    numpy.testing.assert_array_equal(values, raw(pores, "pressure")[n_pipes:])
    # Independently of the cell order: a pipe's pressure is the mean of its two pores', so the
    # values drawn for the pores reproduce every pipe's.
    a, b = pairs[:n_pipes, 0], pairs[:n_pipes, 1]
    numpy.testing.assert_allclose(0.5 * (values[a] + values[b]), raw(pores, "pressure")[:n_pipes],
                                  rtol=1e-12)
    assert numpy.ptp(values) > 1e3  # the test means something: the pressures differ
    # The kinds of the cells drawn are all pores.
    kinds, _ = render_snapshot.cell_values(pores, "kind")
    assert numpy.all(kinds == 1)


def test_the_figure_fills_each_triangle_with_the_colour_of_its_pressure(pores):
    figure, axes = render_snapshot.draw(pores, "pressure", width=400)
    patches = axes.collections[0]
    values, _ = render_snapshot.drawn_values(pores, "pressure")
    numpy.testing.assert_array_equal(patches.get_array(), values)
    figure.canvas.draw()
    low, high = values.min(), values.max()
    expected = matplotlib.colormaps["viridis"]((values - low) / (high - low))
    numpy.testing.assert_allclose(patches.get_facecolors(), expected, atol=1e-6)
    # Triangle k is the triangle of pore k: its centroid is the pore centre of the dump.
    points = vtk_to_numpy(pores.GetPoints().GetData())[:, :2]
    centres = points[-pores.GetNumberOfPolys():]
    outlines = render_snapshot.polygons(pores)
    numpy.testing.assert_allclose([o.mean(axis=0) for o in outlines], centres, rtol=0, atol=1e-12)


def test_the_default_is_the_excess_pressure_and_the_pipes_join_pore_centres(pores):
    values, label = render_snapshot.drawn_values(pores)
    assert label == "excess_pressure"
    pressure, _ = render_snapshot.drawn_values(pores, "pressure")
    numpy.testing.assert_allclose(pressure - values, 10e3)  # u0 = 10 kPa
    segments, flows = render_snapshot.pipe_segments(pores)
    centres = vtk_to_numpy(pores.GetPoints().GetData())[-pores.GetNumberOfPolys():, :2]
    pairs = vtk_to_numpy(pores.GetCellData().GetArray("pores"))[:len(segments)]
    numpy.testing.assert_allclose(segments[:, 0], centres[pairs[:, 0]])
    numpy.testing.assert_allclose(segments[:, 1], centres[pairs[:, 1]])
    numpy.testing.assert_array_equal(flows, raw(pores, "flow")[:len(segments)])


@pytest.mark.parametrize("array, message", [
    ("kind", "'kind' is not drawn: it tells the pipes from the pores"),
    ("pores", "'pores' is not drawn"),
    ("flow", "'flow' is an array of the pipes"),
    ("conductance", "'conductance' is an array of the pipes"),
])
def test_an_array_that_is_not_the_pores_own_is_refused(pores, array, message):
    with pytest.raises(render_snapshot.SnapshotError, match=message):
        render_snapshot.drawn_values(pores, array)


def test_command_line_with_pipes_and_grains_and_its_refusals(dump, tmp_path):
    out = tmp_path / "u.png"
    result = run_tool("render_snapshot.py", dump / "pw.pvd", out, "--pipes", "--particles",
                      dump / "grains.pvd", "--width", "300")
    assert result.returncode == 0, result.stderr
    assert matplotlib.image.imread(out).shape[1] == 300
    result = run_tool("render_snapshot.py", dump / "pw.pvd", out, "--array", "kind")
    assert result.returncode == 1 and "'kind' is not drawn" in result.stderr
    result = run_tool("render_snapshot.py", dump / "pw.pvd", out, "--frame", "0")
    assert result.returncode == 1 and "empty snapshot" in result.stderr
    result = run_tool("render_snapshot.py", dump / "grains.pvd", out, "--pipes")
    assert result.returncode == 1 and "--pipes needs a pores snapshot" in result.stderr
    assert "Traceback" not in result.stderr


def test_grains_are_outlined_over_the_pores_of_the_same_step(dump, pores):
    grains = render_snapshot.matching_snapshot(str(dump / "grains.pvd"), pores, "--particles")
    assert render_snapshot.snapshot_step(grains) == render_snapshot.snapshot_step(pores)
    figure, axes = render_snapshot.draw(pores, grains=grains, pipes=True, width=300)
    filled, outlines, pipes = axes.collections[:3]
    assert len(filled.get_paths()) == pores.GetNumberOfPolys()
    assert len(outlines.get_paths()) == grains.GetNumberOfPolys() == 30
    assert len(outlines.get_facecolors()) == 0  # outlines only
    assert len(pipes.get_segments()) == pores.GetNumberOfLines()
