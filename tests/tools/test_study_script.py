"""scripts/study.sh refuses an extension it cannot run before it runs anything: -extend continues
the members from their final strain (`strain`) to `more`, so `more` must be a number above
`strain` and below 1, whether each comes from settings.in or from -var."""
import os
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "study.sh")
OUT = os.path.join(ROOT, "examples", "study", "out")


@pytest.mark.parametrize("args, more, strain", [
    (["-var", "more", "0.3"], "0.3", "0.40"),            # below the settings' strain
    (["-var", "more", "0.40"], "0.40", "0.40"),          # at it
    (["-var", "strain", "0.5", "-var", "more", "0.45"], "0.45", "0.5"),
    (["-var", "more", "1.2"], "1.2", "0.40"),            # not below 1
    (["-var", "more", "abc"], "abc", "0.40"),            # not a number
])
def test_extension_to_a_strain_it_cannot_reach_is_refused_before_anything_runs(args, more, strain):
    existed = os.path.exists(OUT)
    result = subprocess.run(["bash", SCRIPT, "-extend"] + args, capture_output=True, text=True,
                            timeout=60)
    assert result.returncode == 1
    assert (f"more = {more}, which must be a number above their final strain, "
            f"strain = {strain}, and below 1") in result.stderr
    assert result.stdout == ""
    assert os.path.exists(OUT) == existed  # nothing ran


def test_unknown_option_is_refused():
    result = subprocess.run(["bash", SCRIPT, "-extnd"], capture_output=True, text=True, timeout=60)
    assert result.returncode == 1
    assert "unknown option '-extnd'" in result.stderr


def test_the_manual_quotes_the_help_as_it_is():
    """manual/study.md copies `scripts/study.sh -h` (the script's opening comment): the copy
    must not drift from the script."""
    result = subprocess.run(["bash", SCRIPT, "-h"], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0
    assert result.stdout.startswith("# The whole critical-state study")
    with open(os.path.join(ROOT, "manual", "study.md")) as page:
        assert "```\n" + result.stdout + "```\n" in page.read()
