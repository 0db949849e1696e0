"""The committed synthetic tables are what tests/tools/make_synthetic.py writes (so the known
answers of the other tests are those of the generator)."""
import filecmp
import os

import make_synthetic


def test_committed_tables_are_the_generator_output(data, tmp_path):
    make_synthetic.write_all(str(tmp_path))
    written = sorted(os.path.relpath(os.path.join(d, f), tmp_path)
                     for d, _, files in os.walk(tmp_path) for f in files)
    assert len(written) == 24
    for name in written:
        assert filecmp.cmp(tmp_path / name, data(name), shallow=False), name
