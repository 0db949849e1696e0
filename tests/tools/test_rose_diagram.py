"""tools/rose_diagram.py on the committed contacts dump (data/chains*.vtp, made by
data/in.snapshot): the sectors and the Rothenburg-Bathurst fit against the normals read here
with VTK, a synthetic snapshot of known anisotropy, and a file that is not a contacts dump."""
import math
import os

import numpy
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

import rose_diagram
from run_tool import run_tool


def normals_of(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return vtk_to_numpy(reader.GetOutput().GetCellData().GetArray("normal"))[:, :2]


def test_sectors_and_fit_are_those_of_the_dumps_normals(tmp_path, data):
    csv = tmp_path / "rose.csv"
    done = run_tool("rose_diagram.py", data("chains.pvd"), tmp_path / "rose.png", "--csv", csv,
                    "--bins", "12")
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "rose.png").stat().st_size > 0
    n = normals_of(data("chains_0000002550.vtp"))  # the last frame
    theta = numpy.mod(numpy.arctan2(n[:, 1], n[:, 0]), math.pi)
    rows = numpy.loadtxt(csv, skiprows=1)
    assert rows.shape == (12, 3)
    expected, _ = numpy.histogram(theta, bins=numpy.linspace(0, math.pi, 13))
    assert numpy.allclose(rows[:, 2], expected / len(theta))
    assert rows[:, 2].sum() == pytest.approx(1.0)
    # The fit is the fabric tensor's: a = 2 sqrt((F11 - F22)^2 + 4 F12^2), F = <n n>.
    u = n / numpy.linalg.norm(n, axis=1)[:, None]
    f11, f22, f12 = (u[:, 0] ** 2).mean(), (u[:, 1] ** 2).mean(), (u[:, 0] * u[:, 1]).mean()
    a = 2 * math.sqrt((f11 - f22) ** 2 + 4 * f12 ** 2)
    assert f"a = {a:.6f}" in done.stdout
    assert f"{len(theta)} contacts" in done.stdout


def write_contacts(path, theta, force):
    """A contacts snapshot of one line per direction, with its normal and normal force."""
    points = vtkPoints()
    lines = vtkCellArray()
    for k, t in enumerate(theta):
        a = points.InsertNextPoint(0, 0, 0)
        b = points.InsertNextPoint(math.cos(t), math.sin(t), 0)
        lines.InsertNextCell(2)
        lines.InsertCellPoint(a)
        lines.InsertCellPoint(b)
    data = vtkPolyData()
    data.SetPoints(points)
    data.SetLines(lines)
    normal = numpy.column_stack([numpy.cos(theta), numpy.sin(theta), numpy.zeros_like(theta)])
    for name, values in (("normal", normal), ("normal_force", numpy.asarray(force, float))):
        array = numpy_to_vtk(numpy.ascontiguousarray(values), deep=True)
        array.SetName(name)
        data.GetCellData().AddArray(array)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(data)
    writer.Write()


def test_a_set_of_known_anisotropy_is_fitted_exactly(tmp_path):
    # 2000 directions at the quantiles of E(theta) = (1 + a cos 2(theta - 60 deg)) / (2 pi).
    a, direction, count = 0.4, math.radians(60), 2000
    theta = []
    for k in range(count):
        target = 2 * math.pi * (k + 0.5) / count
        phi = target
        for _ in range(50):
            phi -= (phi + 0.5 * a * math.sin(2 * phi) - target) / (1 + a * math.cos(2 * phi))
        theta.append(direction + phi)
    theta = numpy.array(theta)
    write_contacts(tmp_path / "c.vtp", theta, numpy.ones(count))
    fitted, fitted_direction = rose_diagram.fit(numpy.mod(theta, math.pi), numpy.ones(count))
    assert fitted == pytest.approx(a, abs=1e-10)
    assert fitted_direction == pytest.approx(direction, abs=1e-9)
    done = run_tool("rose_diagram.py", tmp_path / "c.vtp", tmp_path / "c.png")
    assert done.returncode == 0, done.stderr
    assert "a = 0.400000, theta = 60.0000 deg, 2000 contacts" in done.stdout
    # Weighted by the normal force: forces (1 + cos 2(theta - 60)) add to the fabric's a.
    write_contacts(tmp_path / "f.vtp", theta, 1 + numpy.cos(2 * (theta - direction)))
    done = run_tool("rose_diagram.py", tmp_path / "f.vtp", tmp_path / "f.png", "--weight",
                    "normal_force")
    assert done.returncode == 0, done.stderr
    assert "theta = 60.0000 deg" in done.stdout


def test_a_snapshot_that_is_not_of_contacts_is_refused(tmp_path, data):
    done = run_tool("rose_diagram.py", data("grains.pvd"), tmp_path / "x.png")
    assert done.returncode == 1
    assert "not a contacts snapshot" in done.stderr
    assert not os.path.exists(tmp_path / "x.png")
