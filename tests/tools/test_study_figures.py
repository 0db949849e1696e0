"""tools/study_figures.py: every figure is written as a PNG, also for a study that lacks the
cylinder members."""
import json

import matplotlib.image
import pytest

import csl
import study_figures
from run_tool import run_tool

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def check_pngs(paths, folder):
    assert [p.rsplit("/", 1)[-1] for p in paths] == [f"{n}.png" for n in study_figures.FIGURES]
    for name in study_figures.FIGURES:
        path = folder / f"{name}.png"
        assert path.read_bytes()[:8] == PNG_MAGIC, name
        image = matplotlib.image.imread(str(path))
        assert image.shape[0] > 300 and image.shape[1] > 500, name
        assert image[..., :3].std() > 0.01, name  # not a blank page


def test_every_figure_of_the_synthetic_study(study_entries, tmp_path):
    paths = study_figures.write_figures(study_entries, csl.fit_study(study_entries), tmp_path)
    check_pngs(paths, tmp_path)


def test_a_study_without_cylinder_members(data, tmp_path):
    # Until the cylinder method lands the study has drained and constant-volume members only:
    # every figure is still written (the cylinder panels say that there are no members), and
    # a member without a table is named.
    with open(data("study.json")) as f:
        runs = [r for r in json.load(f)["runs"] if r["method"] != "cylinder"]
    for r in runs:
        r["table"] = data(r["table"])
    runs.append({"name": "late", "table": "none.txt", "method": "drained", "density": "dense",
                 "pc": 200e3})
    manifest = tmp_path / "study.json"
    manifest.write_text(json.dumps({"runs": runs}))
    out = run_tool("study_figures.py", manifest, "--out", tmp_path / "figures")
    assert out.returncode == 0, out.stderr
    assert "late: missing" in out.stderr
    check_pngs(out.stdout.split(), tmp_path / "figures")


def test_cli_refuses_a_study_without_tables(tmp_path):
    manifest = tmp_path / "empty.json"
    manifest.write_text('{"runs": [{"table": "none.txt", "method": "drained", '
                        '"density": "dense", "pc": 2e5}]}')
    out = run_tool("study_figures.py", manifest, "--out", tmp_path / "x")
    assert out.returncode == 1 and "no member has a table" in out.stderr


@pytest.mark.parametrize("figure", ["cv_vs_cylinder", "kw_study"])
def test_comparison_figures_select_their_members(study_entries, figure):
    # The comparison at 200 kPa draws the constant-volume and cylinder members at 200 kPa; the
    # Kw study every cylinder member at the Kw series' pressure (main and Kw series).
    style = study_figures.Style(study_entries)
    fig = getattr(study_figures, f"figure_{figure}")(study_entries, {}, style,
                                                     {"compare_pc": 200e3})
    labels = sorted({line.get_label() for ax in fig.axes for line in ax.get_lines()})
    if figure == "cv_vs_cylinder":
        assert labels == ["constant volume, dense", "constant volume, loose",
                          "cylinder method, dense", "cylinder method, loose"]
    else:
        assert labels == ["constant volume", "cylinder, Kw = 2.2e+07 Pa",
                          "cylinder, Kw = 2.2e+08 Pa", "cylinder, Kw = 2.2e+09 Pa"]


def test_figures_draw_the_chosen_stress_columns(study_entries):
    # --p-column pb: the stress path is drawn from pb, the detection used pb.
    entries = [dict(x) for x in study_entries if x["run"].name == "dense_drained_200kPa"]
    shear = entries[0]["shear"]
    shear_pb = study_figures.ThermoTable(shear.names + ["pb"],
                                         {**shear.columns, "pb": 2 * shear["p"]}, shear.source)
    entries[0]["shear"] = shear_pb
    study_figures.use_columns(entries, {"p": "pb", "q": "q"})
    assert (entries[0]["shear"]["p"] == 2 * shear["p"]).all()
    assert (shear_pb["p"] == shear["p"]).all()  # the original table is unchanged
