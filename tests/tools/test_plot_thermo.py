"""tools/plot_thermo.py: a PNG of the asked columns from thermo tables, stresses in kPa and
strains in %; a column a table lacks is exit 1 with a message naming the file and the columns it
has, never a traceback."""
import shutil

import matplotlib.image
import numpy as np

import plot_thermo


def test_draws_one_panel_per_column_in_its_unit(tmp_path, data, capsys):
    table = tmp_path / "m.txt"
    shutil.copy(data("dense_drained_200kPa.txt"), table)
    out = tmp_path / "f.png"
    assert plot_thermo.main([str(table), str(table), "--y", "q", "p", "--label", "a", "b c",
                             "--width", "640", "--out", str(out)]) == 0
    image = matplotlib.image.imread(str(out))
    assert image.shape[1] == 640
    assert np.std(image) > 0.01  # not a blank image
    values, label = plot_thermo.scaled("q", np.array([2e5]))
    assert values[0] == 200.0 and label == "q (kPa)"
    values, label = plot_thermo.scaled("ea", np.array([0.05]))
    assert values[0] == 5.0 and label == "ea (%)"
    values, label = plot_thermo.scaled("cavfrac", np.array([0.25]))
    assert values[0] == 0.25 and label == "cavfrac"


def test_a_missing_column_is_exit_1_with_the_columns_it_has(tmp_path, data, capsys):
    table = tmp_path / "m.txt"
    shutil.copy(data("dense_drained_200kPa.txt"), table)
    assert plot_thermo.main([str(table), "--y", "cavfrac", "--out", str(tmp_path / "f.png")]) == 1
    err = capsys.readouterr().err
    assert "no column 'cavfrac'" in err and str(table) in err and "it has:" in err
    assert not (tmp_path / "f.png").exists()
