"""scripts/check_layers.py: an #include that points up a layer is reported with its file, line and
both layers, and fails the check; includes within a layer or down the stack pass; the real tree
passes."""
import os
import subprocess

from conftest import ROOT

SCRIPT = os.path.join(ROOT, "scripts", "check_layers.py")


def check(src):
    return subprocess.run(["/usr/bin/python3", SCRIPT, str(src)], capture_output=True, text=True,
                          timeout=60, env=dict(os.environ, PYTHONDONTWRITEBYTECODE="1"))


def write(src, relative, text):
    path = src / relative
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")


def fake_tree(tmp_path, core_cpp):
    """A small src/: util, core (core_cpp is core/overlap.cpp), physics, sim, and
    script/commands/ (which belongs to script)."""
    src = tmp_path / "src"
    write(src, "util/error.hpp", "#pragma once\n")
    write(src, "core/vec2.hpp", '#pragma once\n#include "util/error.hpp"\n')
    write(src, "core/overlap.cpp", core_cpp)
    write(src, "physics/contact_law.hpp", '#pragma once\n#include "core/vec2.hpp"\n')
    write(src, "sim/simulation.hpp", '#pragma once\n#include "physics/contact_law.hpp"\n')
    write(src, "script/commands/run.cpp",
          '#include <vector>\n#include "sim/simulation.hpp"\n#include "util/error.hpp"\n')
    return src


def test_an_upward_include_fails_with_its_file_line_and_layers(tmp_path):
    src = fake_tree(tmp_path, '// overlap\n#include "core/vec2.hpp"\n'
                              '#include "sim/simulation.hpp"\n#include <cmath>\n')
    result = check(src)
    assert result.returncode == 1, result.stdout + result.stderr
    lines = result.stdout.splitlines()
    assert lines[0] == ("src/core/overlap.cpp:3: core includes sim/simulation.hpp: "
                        "a lower layer must not include a higher one")
    assert len(lines) == 2  # the one offence, then the summary
    assert lines[1].startswith("check_layers: 1 of 7 includes in 6 files point up a layer")


def test_includes_within_a_layer_or_down_the_stack_pass(tmp_path):
    src = fake_tree(tmp_path, '#include "core/vec2.hpp"\n#include "util/error.hpp"\n')
    result = check(src)
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout.splitlines() == [
        "check_layers: 0 of 7 includes in 6 files point up a layer (util -> core -> physics -> "
        "boundary -> fluid -> sim -> analysis -> io -> script -> app)"]


def test_a_commented_out_upward_include_is_not_an_include(tmp_path):
    src = fake_tree(tmp_path, '// #include "sim/simulation.hpp"\n#include "core/vec2.hpp"\n')
    assert check(src).returncode == 0


def test_a_file_outside_every_layer_is_reported(tmp_path):
    src = fake_tree(tmp_path, '#include "core/vec2.hpp"\n')
    write(src, "gui/window.cpp", '#include "core/vec2.hpp"\n')
    result = check(src)
    assert result.returncode == 1
    assert result.stdout.startswith("src/gui/window.cpp: not in a layer")


def test_the_source_tree_passes():
    result = check(os.path.join(ROOT, "src"))
    assert result.returncode == 0, result.stdout
    assert " 0 of " in result.stdout
