"""Every option of every tool refuses its bad values with a message and exit status 2, never a
traceback (tools/tool_options.py), and no output may be an input.

The matrix runs each tool's main() in this process (argparse exits through SystemExit(2));
a sample of the reported cases runs the tools as a user does, through their #! line."""
import os
import shutil

import pytest

import critical_state
import csl
import fluctuations
import plot_thermo
import render_snapshot
import rose_diagram
import study_figures
import thermo_table
import tool_options
from run_tool import run_tool

TOOLS = {"critical_state": critical_state, "csl": csl, "fluctuations": fluctuations,
         "plot_thermo": plot_thermo, "render_snapshot": render_snapshot,
         "rose_diagram": rose_diagram, "study_figures": study_figures,
         "thermo_table": thermo_table}

# Bad values by the range of an option.
BAD = {
    "fraction_open": ["-0.5", "0", "1", "1.5", "nan", "inf", "-inf", "abc"],  # (0, 1)
    "fraction_from_zero": ["-0.5", "1", "1.5", "nan", "inf", "abc"],  # [0, 1)
    "positive": ["-5", "0", "-0", "nan", "inf", "-inf", "abc"],
    "finite": ["nan", "inf", "-inf", "abc", ""],
    "rows": ["2", "0", "-5", "1.5", "nan", "abc"],  # an integer >= 3
    "component": ["-1", "1.5", "abc"],  # an integer >= 0
    "frame": ["1.5", "abc", "nan"],  # an integer
    "width": ["0", "-1", "99", "10001", "1.5", "abc"],  # pixels, 100 to 10000
    "colour_map": ["nope", "", "Viridis"],
    "column": ["1x", "a b", "nan", "inf", ""],
    "word": ["a b", ""],
    "label": ["", "  ", "a\nb"],
    "bins": ["3", "361", "0", "-1", "1.5", "abc"],  # sectors, 4 to 360
    "weight": ["force", "", "Count"],  # count or normal_force
}
DETECTION = [("--window", "fraction_open"), ("--min-strain", "fraction_from_zero"),
             ("--tol-q", "positive"), ("--tol-p", "positive"), ("--tol-e", "positive"),
             ("--min-rows", "rows"), ("--p-column", "column"), ("--q-column", "column")]
# tool: (the arguments before the options, [(option, range)])
OPTIONS = {
    "critical_state": (["{table}"], DETECTION),
    "csl": (["{manifest}"], DETECTION + [("--confidence", "fraction_open")]),
    "study_figures": (["{manifest}", "--out", "{tmp}/figures"],
                      DETECTION + [("--compare-pc", "positive")]),
    "fluctuations": (["{table}"], [("--from", "fraction_from_zero"), ("--windows", "fraction_open"),
                                   ("--block", "fraction_open")]),
    "thermo_table": (["{table}"], [("--stage", "word"), ("--print", "column")]),
    "plot_thermo": (["{table}", "--out", "{tmp}/p.png", "--y", "q"],
                    [("--x", "column"), ("--y", "column"), ("--width", "width"),
                     ("--label", "label")]),
    "render_snapshot": (["{pvd}", "{tmp}/out.png"],
                        [("--frame", "frame"), ("--array", "word"), ("--component", "component"),
                         ("--min", "finite"), ("--max", "finite"), ("--colour-map", "colour_map"),
                         ("--chain-width", "positive"), ("--width", "width")]),
    "rose_diagram": (["{pvd}", "{tmp}/out.png"],
                     [("--frame", "frame"), ("--bins", "bins"), ("--weight", "weight")]),
}
RANGE_CASES = [pytest.param(tool, head + [option, value], f"argument {option}",
                            id=f"{tool} {option} {value!r}")
               for tool, (head, options) in OPTIONS.items()
               for option, kind in options for value in BAD[kind]]

# Command lines wrong as a whole: files, outputs, options that go together.
MISSING = "{tmp}/no/such"
OTHER_CASES = [
    ("critical_state", [MISSING + ".txt"], "no such file"),
    ("critical_state", ["{tmp}"], "is not a file"),
    ("fluctuations", [MISSING + ".txt"], "no such file"),
    ("fluctuations", ["{table}", "--windows", "0.1", "nan"], "argument --windows"),
    ("thermo_table", [MISSING + ".txt"], "no such file"),
    ("csl", [MISSING + ".json"], "no such file"),
    ("study_figures", [MISSING + ".json"], "no such file"),
    ("render_snapshot", [MISSING + ".pvd", "{tmp}/x.png"], "no such file"),
    # outputs in a missing folder, or that are folders
    ("csl", ["{manifest}", "--json", MISSING + "/csl.json"], "does not exist"),
    ("csl", ["{manifest}", "--csv", MISSING + "/csl.csv"], "does not exist"),
    ("csl", ["{manifest}", "--text", MISSING + "/csl.txt"], "does not exist"),
    ("csl", ["{manifest}", "--json", "{tmp}"], "is a folder"),
    ("csl", ["{manifest}", "--csv", ""], "an empty file name"),
    ("csl", ["{manifest}", "--more", MISSING], "no such folder"),
    ("csl", ["{manifest}", "--more", "{table}"], "no such folder"),
    ("study_figures", ["{manifest}", "--out", MISSING + "/figures"], "does not exist"),
    ("study_figures", ["{manifest}", "--out", "{table}"], "is not a folder"),
    ("render_snapshot", ["{pvd}", MISSING + "/x.png"], "does not exist"),
    ("plot_thermo", [MISSING + ".txt", "--y", "q", "--out", "{tmp}/p.png"], "no such file"),
    ("plot_thermo", ["{table}", "--y", "q", "--out", MISSING + "/p.png"], "does not exist"),
    ("plot_thermo", ["{table}", "--y", "q", "--out", "{tmp}/p.txt"],
     "matplotlib writes no .txt images"),
    ("plot_thermo", ["{tmp}/q_ea.png", "--y", "q", "--out", "{tmp}/./q_ea.png"], "is the input table"),
    ("plot_thermo", ["{table}", "--y", "q", "--out", "{tmp}/p.png", "--label", "a", "b"],
     "2 labels for 1 tables"),
    ("plot_thermo", ["{table}", "--out", "{tmp}/p.png"], "--y"),
    ("render_snapshot", ["{pvd}", "{tmp}"], "is a folder"),
    ("render_snapshot", ["{pvd}", "{tmp}/x.txt"], "matplotlib writes no .txt images"),
    ("render_snapshot", ["{pvd}", "{tmp}/x.png", "--chains", MISSING + ".pvd"], "no such file"),
    ("render_snapshot", ["{pvd}", "{tmp}/x.png", "--particles", MISSING + ".vtp"],
     "no such file"),
    ("render_snapshot", ["{vtp}", "{tmp}/x.png", "--frame", "0"], "--frame needs a .pvd"),
    ("render_snapshot", ["{pvd}", "{tmp}/x.png", "--min", "5", "--max", "1"],
     "must be below --max"),
    ("render_snapshot", ["{pvd}", "{tmp}/x.png", "--min", "1", "--max", "1"],
     "must be below --max"),
    ("rose_diagram", [MISSING + ".pvd", "{tmp}/x.png"], "no such file"),
    ("rose_diagram", ["{pvd}", MISSING + "/x.png"], "does not exist"),
    ("rose_diagram", ["{pvd}", "{tmp}/x.png", "--csv", MISSING + "/r.csv"], "does not exist"),
    ("rose_diagram", ["{vtp}", "{tmp}/x.png", "--frame", "0"], "--frame needs a .pvd"),
    ("rose_diagram", ["{png_vtp}", "{png_vtp}"], "is the input INPUT"),
    ("rose_diagram", ["{pvd}", "{tmp}/o.png", "--csv", "{tmp}/o.png"], "is also the output"),
    # outputs that are inputs (also by another spelling of the path), or each other
    ("csl", ["{manifest}", "--csv", "{manifest}"], "is the input manifest"),
    ("csl", ["{manifest}", "--json", "{tmp}/./sub/../s.json"], "is the input manifest"),
    ("csl", ["{manifest}", "--text", "{member}"], "is the input table of member m"),
    ("csl", ["{manifest}", "--json", "{continuation}"], "is the input continuation of member m"),
    ("csl", ["{manifest}", "--json", "{tmp}/o.json", "--csv", "{tmp}/o.json"],
     "is also the output --csv"),
    ("csl", ["{more_manifest}", "--more", "{tmp}"], "--more marker of x"),
    ("study_figures", ["{figure_manifest}", "--out", "{tmp}"], "is the input table of member"),
    ("render_snapshot", ["{png_vtp}", "{png_vtp}"], "is the input INPUT"),
    ("render_snapshot", ["{pvd}", "{png_vtp}", "--chains", "{png_vtp}"], "is the input --chains"),
    ("render_snapshot", ["{pvd}", "{tmp}/link.png", "--particles", "{png_vtp}"],
     "is the input --particles"),
]


@pytest.fixture
def files(tmp_path, data):
    """A table, a manifest of one member m (with a continuation), manifests whose member tables
    are named as the outputs, and snapshots; the paths by name, and each file's content."""
    table = tmp_path / "m.txt"
    shutil.copy(data("dense_drained_200kPa.txt"), table)
    shutil.copy(data("dense_drained_200kPa.txt"), tmp_path / "m.ext.txt")
    (tmp_path / "sub").mkdir()
    (tmp_path / "s.json").write_text(
        '{"runs": [{"name": "m", "table": "m.txt", "method": "drained", "density": "dense", '
        '"pc": 200e3, "continued": ["m.ext.txt"]}]}\n')
    shutil.copy(table, tmp_path / "x.more")
    (tmp_path / "more.json").write_text(
        '{"runs": [{"name": "x", "table": "x.more", "method": "drained", "density": "dense", '
        '"pc": 200e3}]}\n')
    shutil.copy(table, tmp_path / "q_ea.png")
    (tmp_path / "figures.json").write_text(
        '{"runs": [{"name": "f", "table": "q_ea.png", "method": "drained", "density": "dense", '
        '"pc": 200e3}]}\n')
    for name in ("grains.pvd", "grains_0000002400.vtp", "grains_0000002500.vtp",
                 "grains_0000002550.vtp"):
        shutil.copy(data(name), tmp_path / name)
    shutil.copy(data("grains_0000002400.vtp"), tmp_path / "snap.png")  # a .vtp named .png
    os.symlink(tmp_path / "snap.png", tmp_path / "link.png")
    paths = {"tmp": str(tmp_path), "table": str(table), "manifest": str(tmp_path / "s.json"),
             "member": str(table), "continuation": str(tmp_path / "m.ext.txt"),
             "more_manifest": str(tmp_path / "more.json"),
             "figure_manifest": str(tmp_path / "figures.json"),
             "pvd": str(tmp_path / "grains.pvd"), "vtp": str(tmp_path / "grains_0000002400.vtp"),
             "png_vtp": str(tmp_path / "snap.png")}
    contents = {p: open(p, "rb").read() for p in
                (table, tmp_path / "m.ext.txt", tmp_path / "s.json", tmp_path / "x.more",
                 tmp_path / "q_ea.png", tmp_path / "snap.png")}
    return paths, contents


def refused(capsys, tool, args, files):
    """Runs the tool's main in this process; returns its stderr after checking that it exited
    with status 2 and wrote no file over an input."""
    paths, contents = files
    argv = [a.format(**paths) for a in args]
    with pytest.raises(SystemExit) as exit_:
        TOOLS[tool].main(argv)
    err = capsys.readouterr().err
    assert exit_.value.code == 2, f"exit {exit_.value.code}: {err}"
    assert f"{tool}.py: error: " in err
    assert "Traceback" not in err
    for path, content in contents.items():
        assert open(path, "rb").read() == content, f"{path} was overwritten"
    return err


@pytest.mark.parametrize("tool, args, message", RANGE_CASES)
def test_a_value_out_of_the_option_range_is_refused(capsys, files, tool, args, message):
    assert message in refused(capsys, tool, args, files)


@pytest.mark.parametrize("tool, args, message", OTHER_CASES,
                         ids=[f"{t} {' '.join(a)}" for t, a, _ in OTHER_CASES])
def test_a_wrong_command_line_is_refused(capsys, files, tool, args, message):
    assert message in refused(capsys, tool, args, files)


def test_every_option_of_every_tool_has_a_type_and_is_in_the_matrix():
    """A new option must come with its type and its bad values here."""
    flags = {"--json", "--columns", "--stages", "--last-shear", "--pipes", "--help"}
    paths = {"--chains", "--particles", "--out", "--csv", "--text", "--more", "--json"}
    for tool, module in TOOLS.items():
        actions = module.build_parser()._actions
        for action in actions:
            name = action.option_strings[0] if action.option_strings else action.dest
            if action.nargs == 0:  # a flag: no value to check
                continue
            assert action.type is not None, f"{tool} {name}: no type"
        options = {a.option_strings[-1] for a in actions if a.option_strings}
        untested = options - {o for o, _ in OPTIONS[tool][1]} - flags - paths - {"-h"}
        assert not untested, f"{tool}: options without bad values here: {sorted(untested)}"


def test_negative_numbers_are_values_and_good_options_pass(tmp_path, data):
    out = tmp_path / "n.png"
    assert render_snapshot.main([data("grains_0000002400.vtp"), str(out), "--min", "-1e5",
                                 "--max", "5E5", "--chain-width", "2.5", "--width", "100"]) == 0
    assert out.exists()


@pytest.mark.parametrize("tool, args, message", [
    ("critical_state.py", ["{table}", "--window", "-0.1"], "argument --window: must be a number in (0, 1)"),
    ("critical_state.py", ["{table}", "--min-rows", "0"], "argument --min-rows: must be an integer >= 3"),
    ("critical_state.py", ["{table}", "--tol-q", "nan"], "argument --tol-q: must be a finite number"),
    ("csl.py", ["{manifest}", "--confidence", "1.5"], "argument --confidence"),
    ("csl.py", ["{manifest}", "--csv", "{manifest}"], "is the input manifest"),
    ("study_figures.py", ["{manifest}", "--out", "{tmp}/f", "--min-rows", "0"], "--min-rows"),
    ("render_snapshot.py", ["{pvd}", "{tmp}/x.png", "--width", "0"], "argument --width"),
    ("render_snapshot.py", ["{pvd}", "{tmp}/no/x.png"], "does not exist"),
    ("render_snapshot.py", ["{pvd}", "{tmp}/x.png", "--colour-map", "nope"], "unknown colour map"),
    ("render_snapshot.py", ["{pvd}", "{tmp}/x.png", "--min", "nan"], "argument --min"),
    ("render_snapshot.py", ["{pvd}", "{tmp}/x.png", "--chain-width", "-5"], "--chain-width"),
    ("thermo_table.py", ["{table}", "--print", "q", "1x"], "argument --print"),
    ("fluctuations.py", ["{table}", "--block", "inf"], "argument --block"),
])
def test_the_reported_cases_as_a_user_runs_them(files, tool, args, message):
    paths, contents = files
    result = run_tool(tool, *[a.format(**paths) for a in args])
    assert result.returncode == 2, result.stderr
    assert message in result.stderr and "Traceback" not in result.stderr
    assert result.stdout == ""
    for path, content in contents.items():
        assert open(path, "rb").read() == content, f"{path} was overwritten"


def test_same_file_compares_paths_that_do_not_exist_yet(tmp_path):
    a = tmp_path / "a.txt"
    assert tool_options.same_file(str(a), str(tmp_path / "sub" / ".." / "a.txt"))
    assert not tool_options.same_file(str(a), str(tmp_path / "b.txt"))
    a.write_text("x")
    os.link(a, tmp_path / "hard.txt")
    assert tool_options.same_file(str(a), str(tmp_path / "hard.txt"))
    assert tool_options.output_clash([("--csv", None)], [("in", str(a))]) is None
