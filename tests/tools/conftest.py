"""pytest set-up of the tools' tests: tools/ on the import path, the committed data folder."""
import os
import sys

import matplotlib
import pytest

matplotlib.use("Agg")

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TOOLS = os.path.join(ROOT, "tools")
DATA = os.path.join(HERE, "data")
sys.path.insert(0, TOOLS)
sys.path.insert(0, HERE)


@pytest.fixture(scope="session")
def data():
    """Path of a file in tests/tools/data/."""
    return lambda *parts: os.path.join(DATA, *parts)


@pytest.fixture(scope="session")
def study_entries():
    """The committed synthetic study, analysed with the default detection options."""
    import csl
    from study import read_manifest

    return csl.analyse(read_manifest(os.path.join(DATA, "study.json")))
