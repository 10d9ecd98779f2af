"""cfdDemTimeline on synthetic runs with known answers: the pressure drop over the weight per
area in windows, the beads' mean height, its 5 % and 95 % heights and their mean speed per
snapshot, the figure, and the errors."""
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import synthetic
from cfddem.timeline import window_means

N = 400
WEIGHT_PER_AREA = N * 1556.0 * np.pi / 6 * 580e-6 ** 3 * 9.81 / (synthetic.N_COLUMNS * synthetic.CELL
                                                                 * synthetic.THICKNESS)


def timeline_cli(*args):
    return subprocess.run(["/usr/bin/python3", os.path.join(synthetic.BIN, "cfdDemTimeline"), *args],
                          capture_output=True, text=True, timeout=600)


def lifting_run(folder, speed, parameters=None):
    """A plug: beads spread evenly over 10-30 mm + speed t, all moving up at ``speed``; pressure
    drop 0.5 W then 1.5 W."""
    run = synthetic.SyntheticRun(parameters={"nParticles": N, **(parameters or {})})
    run.pressure_drop = np.where(run.series_time < 0.5, 0.5, 1.5) * WEIGHT_PER_AREA
    rng = np.random.default_rng(4)
    x = rng.uniform(0.001, synthetic.N_COLUMNS * synthetic.CELL - 0.001, N)
    z = rng.permutation(np.linspace(0.01, 0.03, N))
    for t in np.arange(0.0, 1.0, 0.1):
        position = np.stack([x, np.full(N, synthetic.THICKNESS / 2), z + speed * t], axis=1)
        velocity = np.tile([0.0, 0.0, speed], (N, 1))
        run.add_frame(t, run.emulsion(), (position, velocity))
    return run.write(os.path.join(folder, "postProcessing", "cfdDem.h5"))


class WindowMeans(unittest.TestCase):
    def test_known_windows(self):
        t = np.arange(0.0, 0.1, 0.001)
        centres, means = window_means(t, t, 0.01)
        self.assertEqual(len(means), 10)
        np.testing.assert_allclose(means, np.arange(10) * 0.01 + 0.0045, atol=1e-12)
        np.testing.assert_allclose(centres, np.arange(10) * 0.01 + 0.005, atol=1e-12)


class Timeline(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.packed = os.path.join(cls.tmp.name, "packed")
        cls.fluidized = os.path.join(cls.tmp.name, "fluidized")
        lifting_run(cls.packed, 0.02)
        lifting_run(cls.fluidized, 0.05)
        cls.out = os.path.join(cls.tmp.name, "out")
        cls.result = timeline_cli(cls.packed, cls.fluidized, "--label", "packed", "fluidized",
                                  "--window", "0.1", "--at", "0.2", "0.8", "--out", cls.out)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_writes_figure_and_series(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        self.assertTrue(os.path.getsize(os.path.join(self.out, "timeline.png")) > 10000)
        with open(os.path.join(self.out, "timeline.json")) as f:
            series = json.load(f)
        self.assertEqual(sorted(series), ["fluidized", "packed"])
        packed = series["packed"]
        np.testing.assert_allclose(packed["pressure_drop_over_weight"], [0.5] * 5 + [1.5] * 5, rtol=1e-9)
        self.assertAlmostEqual(packed["weight_per_area"], WEIGHT_PER_AREA, places=6)
        times = np.asarray(packed["particle_time"])
        np.testing.assert_allclose(packed["mean_height"], 0.02 + 0.02 * times, atol=1e-9)
        # the plug's bottom and top rise with it: 5 % and 95 % of the 10-30 mm spread
        np.testing.assert_allclose(packed["height_5"], 0.011 + 0.02 * times, atol=1e-9)
        np.testing.assert_allclose(packed["height_95"], 0.029 + 0.02 * times, atol=1e-9)
        np.testing.assert_allclose(series["fluidized"]["mean_speed"], 0.05, rtol=1e-9)

    def test_label_count_must_match(self):
        result = timeline_cli(self.packed, self.fluidized, "--label", "one", "--out", self.out)
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("2 runs but 1 labels", result.stderr)

    def test_run_without_bead_count_is_named(self):
        folder = os.path.join(self.tmp.name, "no_count")
        run = synthetic.SyntheticRun()
        run.add_frame(0.0, run.emulsion())
        path = run.write(os.path.join(folder, "postProcessing", "cfdDem.h5"))
        result = timeline_cli(folder, "--out", self.out)
        self.assertEqual(result.returncode, 1)
        self.assertIn(f"cfdDemTimeline: error: {path}", result.stderr)
        self.assertIn("weight per area is unknown", result.stderr)


if __name__ == "__main__":
    unittest.main()
