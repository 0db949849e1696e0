#!/usr/bin/python3
"""tools/render_snapshot.py on the small committed dump in data/ (made by data/in.snapshot).

Run by ctest (tests/CMakeLists.txt), or by hand: /usr/bin/python3 tests/tools/test_render_snapshot.py
(unittest; pytest collects the same tests).
"""
import os
import subprocess
import sys
import tempfile
import unittest

import matplotlib.image
import numpy

HERE = os.path.dirname(os.path.abspath(__file__))
TOOLS = os.path.join(HERE, "..", "..", "tools")
SCRIPT = os.path.join(TOOLS, "render_snapshot.py")
DATA = os.path.join(HERE, "data")
sys.path.insert(0, TOOLS)

import render_snapshot  # noqa: E402


def data(name):
    return os.path.join(DATA, name)


def pixel_of(figure, axes, x, y):
    """The (row, column) in the saved PNG of the data point (x, y)."""
    figure.canvas.draw()
    column, row_from_bottom = axes.transData.transform((x, y))
    height = figure.get_size_inches()[1] * figure.dpi
    return int(round(height - row_from_bottom)), int(round(column))


class SeriesAndFrames(unittest.TestCase):
    def test_a_series_gives_its_last_frame_unless_one_is_chosen(self):
        self.assertEqual(os.path.basename(render_snapshot.select_frame(data("grains.pvd"))),
                         "grains_0000002550.vtp")
        self.assertEqual(os.path.basename(render_snapshot.select_frame(data("grains.pvd"), 0)),
                         "grains_0000002400.vtp")
        self.assertEqual(os.path.basename(render_snapshot.select_frame(data("grains.pvd"), -2)),
                         "grains_0000002500.vtp")
        self.assertEqual(render_snapshot.select_frame(data("grains_0000002400.vtp")),
                         data("grains_0000002400.vtp"))

    def test_a_frame_that_is_not_there_is_an_error_saying_how_many_there_are(self):
        with self.assertRaisesRegex(render_snapshot.SnapshotError, "it has 3 frames"):
            render_snapshot.select_frame(data("grains.pvd"), 3)
        with self.assertRaisesRegex(render_snapshot.SnapshotError, "needs a .pvd"):
            render_snapshot.select_frame(data("grains_0000002400.vtp"), 0)

    def test_the_chains_of_the_same_step_are_found_in_a_contacts_series(self):
        particles = render_snapshot.read_snapshot(data("grains_0000002500.vtp"))
        contacts = render_snapshot.matching_chains(data("chains.pvd"), particles)
        self.assertEqual(render_snapshot.snapshot_step(contacts), 2500)


class Colours(unittest.TestCase):
    def test_the_colour_range_is_the_data_unless_fixed_and_never_empty(self):
        values = numpy.array([1.0, 3.0, 2.0])
        self.assertEqual(render_snapshot.colour_limits(values), (1.0, 3.0))
        self.assertEqual(render_snapshot.colour_limits(values, 0.0, 10.0), (0.0, 10.0))
        self.assertEqual(render_snapshot.colour_limits(values, upper=5.0), (1.0, 5.0))
        low, high = render_snapshot.colour_limits(numpy.array([2.0, 2.0]))
        self.assertLess(low, 2.0)
        self.assertGreater(high, 2.0)
        with self.assertRaises(render_snapshot.SnapshotError):
            render_snapshot.colour_limits(values, 5.0, 1.0)

    def test_each_particle_is_filled_with_the_colour_of_its_value_in_the_range_given(self):
        particles = render_snapshot.read_snapshot(data("grains_0000002400.vtp"))
        outlines = render_snapshot.polygons(particles)
        ids, _ = render_snapshot.cell_values(particles, "id")
        # A range twice as wide as the ids: id k must get the colour of (k - 0) / 24.
        figure, axes = render_snapshot.draw(particles, array="id", lower=0.0, upper=24.0,
                                            width=600)
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "ids.png")
            figure.savefig(path, dpi=100)
            image = matplotlib.image.imread(path)
        colours = matplotlib.colormaps["viridis"]
        for outline, value in zip(outlines, ids):
            row, column = pixel_of(figure, axes, *outline.mean(axis=0))
            expected = numpy.array(colours(value / 24.0)[:3])
            numpy.testing.assert_allclose(image[row, column, :3], expected, atol=0.02,
                                          err_msg=f"particle id {value:g}")

    def test_a_vector_array_is_drawn_by_its_magnitude_or_a_component(self):
        particles = render_snapshot.read_snapshot(data("grains_0000002400.vtp"))
        magnitude, label = render_snapshot.cell_values(particles, "force")
        x, _ = render_snapshot.cell_values(particles, "force", 0)
        self.assertEqual(label, "|force|")
        self.assertTrue(numpy.all(magnitude >= numpy.abs(x) - 1e-12))
        with self.assertRaisesRegex(render_snapshot.SnapshotError, "no cell array 'nothing'"):
            render_snapshot.cell_values(particles, "nothing")


class ForceChains(unittest.TestCase):
    def test_widths_are_proportional_to_the_normal_force(self):
        widths = render_snapshot.chain_widths([10.0, 5.0, 0.0, 2.5], 4.0)
        numpy.testing.assert_allclose(widths, [4.0, 2.0, 0.0, 1.0])
        self.assertEqual(len(render_snapshot.chain_widths([], 4.0)), 0)

    def test_the_strongest_chain_is_drawn_over_the_particles(self):
        particles = render_snapshot.read_snapshot(data("grains_0000002400.vtp"))
        contacts = render_snapshot.read_snapshot(data("chains_0000002400.vtp"))
        segments, forces = render_snapshot.chain_segments(contacts)
        self.assertGreater(len(forces), 3)
        strongest = segments[numpy.argmax(forces)]
        middle = strongest.mean(axis=0)
        with tempfile.TemporaryDirectory() as folder:
            images = []
            for chains in (None, contacts):
                figure, axes = render_snapshot.draw(particles, array="id", contacts=chains,
                                                    chain_width=6.0, width=600)
                path = os.path.join(folder, "chains.png")
                figure.savefig(path, dpi=100)
                images.append(matplotlib.image.imread(path))
        row, column = pixel_of(figure, axes, *middle)
        self.assertGreater(images[0][row, column, :3].sum(), 0.3, "no chain: a particle colour")
        self.assertLess(images[1][row, column, :3].sum(), 0.1, "the chain is black")


class CommandLine(unittest.TestCase):
    def run_tool(self, *args):
        return subprocess.run([SCRIPT, *args], capture_output=True, text=True)

    def test_the_tool_is_executable_and_writes_a_png_of_the_width_asked(self):
        self.assertTrue(os.access(SCRIPT, os.X_OK))
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "out.png")
            result = self.run_tool(data("grains.pvd"), path, "--chains", data("chains.pvd"),
                                   "--min", "0", "--max", "5e5", "--width", "400")
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertEqual(matplotlib.image.imread(path).shape[1], 400)

    def test_bad_input_is_one_line_of_error_and_a_non_zero_exit(self):
        with tempfile.TemporaryDirectory() as folder:
            result = self.run_tool(data("grains.pvd"), os.path.join(folder, "x.png"), "--frame",
                                   "7")
            self.assertNotEqual(result.returncode, 0)
            self.assertIn("render_snapshot: frame 7", result.stderr)
            self.assertNotIn("Traceback", result.stderr)
            result = self.run_tool(data("chains_0000002400.vtp"), os.path.join(folder, "x.png"))
            self.assertIn("has no particles", result.stderr)


if __name__ == "__main__":
    unittest.main()
