#!/usr/bin/python3
"""The thermo table (`thermo_modify table FILE`, manual/formats.md) as numpy and pandas read it.

polydem runs a consolidation, a shear and a plain run, with a thermo_style change between runs
and a v_NAME column, and the table is read as it is, with no preprocessing, by
numpy.genfromtxt(names=True, dtype=None, encoding=None) and by pandas read_csv / read_table with
sep=r"\\s+". Run by ctest with the executable in POLYDEM_EXECUTABLE (tests/CMakeLists.txt).
"""
import os
import subprocess
import tempfile
import unittest

import numpy
import pandas

POLYDEM = os.environ.get("POLYDEM_EXECUTABLE", "build/polydem")

DECK = """
shape sq vertices 0 0 2 0 2 2 0 2 scale 1e-3
material m density 2650 kn 1e8 ks 5e7 friction 0.5
contact linear damping local 0.7
walls box 0 0.008 0 0.008
create_particles random 6 shapes sq material m seed 3
timestep auto 0.1
thermo 500
variable ratio equal q/max(p,1)
thermo_style custom step time ea ev e p q ncontacts v_ratio
thermo_modify table out/thermo.txt
consolidate 100e3
shear axial rate 5.0 strain 0.004
thermo_style custom step ea q
run 7
"""

COLUMNS = ["step", "time", "ea", "ev", "e", "p", "q", "ncontacts", "v_ratio", "stage"]


class ThermoTable(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        with open(os.path.join(cls.folder.name, "in.table"), "w") as deck:
            deck.write(DECK)
        result = subprocess.run([POLYDEM, "-in", "in.table", "-log", "none"],
                                cwd=cls.folder.name, capture_output=True, text=True)
        if result.returncode != 0:
            raise RuntimeError(f"polydem failed: {result.stderr}")
        cls.screen = result.stdout
        cls.path = os.path.join(cls.folder.name, "out", "thermo.txt")

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def test_numpy_genfromtxt_reads_it_as_it_is(self):
        rows = numpy.genfromtxt(self.path, names=True, dtype=None, encoding=None)
        self.assertEqual(list(rows.dtype.names), COLUMNS)
        self.assertEqual(rows.dtype["step"].kind, "i")
        self.assertEqual(rows.dtype["ncontacts"].kind, "i")
        self.assertEqual(rows.dtype["p"].kind, "f")
        self.assertEqual(rows.dtype["stage"].kind, "U")
        # Each step once, in order: the step ending one run and starting the next is one row.
        self.assertTrue(numpy.all(numpy.diff(rows["step"]) > 0))
        stages = [s for k, s in enumerate(rows["stage"]) if k == 0 or s != rows["stage"][k - 1]]
        self.assertEqual(stages, ["consolidate", "shear", "run"])
        shear = rows[rows["stage"] == "shear"]
        self.assertGreaterEqual(shear["ea"][-1], 0.004)
        # The v_NAME column is the variable at each row.
        numpy.testing.assert_allclose(rows["v_ratio"], rows["q"] / numpy.maximum(rows["p"], 1),
                                      rtol=1e-8, atol=1e-12)
        # The plain run keeps the columns of the table, though thermo_style changed.
        self.assertTrue(numpy.all(numpy.isfinite(rows["e"])))

    def test_pandas_read_csv_and_read_table_read_it_as_it_is(self):
        for read in (pandas.read_csv, pandas.read_table):
            table = read(self.path, sep=r"\s+")
            self.assertEqual(list(table.columns), COLUMNS)
            self.assertEqual(str(table["stage"].dtype), "object")
            self.assertEqual(table["step"].dtype.kind, "i")
            self.assertFalse(table.isna().any().any())
            self.assertEqual(list(table["stage"].unique()), ["consolidate", "shear", "run"])

    def test_every_row_has_every_column(self):
        with open(self.path) as table:
            widths = {len(line.split()) for line in table}
        self.assertEqual(widths, {len(COLUMNS)})

    def test_the_table_has_the_numbers_of_the_screen_to_its_precision(self):
        rows = numpy.genfromtxt(self.path, names=True, dtype=None, encoding=None)
        last = rows[rows["stage"] == "shear"][-1]
        # On the screen, the shear's last row: step time ea ev e p q ncontacts v_ratio.
        for line in self.screen.splitlines():
            words = line.split()
            if len(words) == 9 and words[0] == str(last["step"]):
                screen = [float(w) for w in words]
                break
        else:
            self.fail("the shear's last row is not on the screen")
        for k, name in enumerate(COLUMNS[:9]):
            self.assertAlmostEqual(screen[k], float(last[name]),
                                   delta=1e-6 * max(abs(screen[k]), 1e-300), msg=name)


if __name__ == "__main__":
    unittest.main()
