"""The trend quantities (cfddem.trends) with known answers: block means and their CI, the
Poisson CI of the coalescence / break-up ratio, and on a synthetic run the emulsion voidage
(0.4 exactly), the beads' vertical velocity in the centre and at the walls (their velocity
is 0.2 cos(2 pi x / W) + 0.01 k, so -0.4/pi and +0.4/pi plus the mean of 0.01 k), and the
Markdown table."""
import os
import tempfile
import unittest

import numpy as np
from scipy import stats

import synthetic
from cfddem.run import load_run
from cfddem.trends import (block_mean, circulates, markdown_trends, ratio_interval, run_trends,
                           series_from, trend_points, trend_series, velocity_across_width)


class BlockMean(unittest.TestCase):
    def test_known_blocks(self):
        # 10 blocks of 5 values each, the block means 0..9
        values = np.repeat(np.arange(10.0), 5)
        mean, ci = block_mean(values, blocks=10)
        self.assertAlmostEqual(mean, 4.5)
        expected = stats.t.ppf(0.975, 9) * np.std(np.arange(10.0), ddof=1) / np.sqrt(10)
        self.assertAlmostEqual(ci, expected, places=12)

    def test_too_short_for_blocks_has_no_interval(self):
        self.assertEqual(block_mean([1.0, 2.0, 3.0], blocks=10), (2.0, None))
        self.assertEqual(block_mean([], blocks=10), (None, None))


class EventRatio(unittest.TestCase):
    def test_poisson_bounds(self):
        ratio, low, high = ratio_interval(40, 20)
        spread = 1.959963984540054 * np.sqrt(1 / 40 + 1 / 20)
        self.assertAlmostEqual(ratio, 2.0)
        self.assertAlmostEqual(low, 2.0 * np.exp(-spread), places=9)
        self.assertAlmostEqual(high, 2.0 * np.exp(spread), places=9)

    def test_zero_counts(self):
        self.assertEqual(ratio_interval(3, 0), (None, None, None))
        self.assertEqual(ratio_interval(0, 4), (0.0, None, None))


class RunTrends(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        path = synthetic.full_run().write(os.path.join(cls.tmp.name, "run", "postProcessing", "cfdDem.h5"))
        summary = {"run": {"bond_number": 0.0, "hamaker_constant": 0.0},
                   "bubble_events": {"coalescences": 6, "breakups": 3},
                   "bubble_diameter": {"bands": [{"mean": 0.01, "ci95": 0.002}, {"mean": None, "ci95": None}]},
                   "bubble_rise_velocity": {"bands": [{"mean": 0.3, "ci95": None}]}}
        cls.loaded = load_run(path)
        cls.series = trend_series(cls.loaded, 0.0)
        cls.trends = run_trends(cls.series, summary, 0.0)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_emulsion_voidage(self):
        mean, ci = self.trends["emulsion_voidage"]
        self.assertAlmostEqual(mean, synthetic.EMULSION, places=6)
        self.assertAlmostEqual(ci, 0.0, places=6)

    def test_rise_in_the_centre_and_fall_at_the_walls(self):
        frames = len(self.loaded.snapshot_time)
        drift = 0.01 * (frames - 1) / 2
        centre, centre_ci = self.trends["centre_vertical_velocity"]
        walls, walls_ci = self.trends["wall_vertical_velocity"]
        # 400 beads a snapshot at random x: a few per cent of 0.2 m/s of sampling noise
        self.assertAlmostEqual(centre, -0.4 / np.pi + drift, delta=0.015)
        self.assertAlmostEqual(walls, 0.4 / np.pi + drift, delta=0.015)
        self.assertGreater(centre_ci, 0.0)
        self.assertGreater(walls_ci, 0.0)

    def test_start_time_drops_the_early_snapshots(self):
        summary = {"run": {"bond_number": 0.0, "hamaker_constant": 0.0},
                   "bubble_events": {"coalescences": 0, "breakups": 0},
                   "bubble_diameter": {"bands": []}, "bubble_rise_velocity": {"bands": []}}
        late = run_trends(self.series, summary, 0.2)
        frames = [t for t in self.loaded.snapshot_time if t >= 0.2]
        drift = 0.01 * np.mean([round(t / 0.01) for t in frames])
        self.assertAlmostEqual(late["centre_vertical_velocity"][0], -0.4 / np.pi + drift, delta=0.02)
        # series kept from 0 and cut at 0.2 s are those made from 0.2 s
        self.assertEqual(series_from(self.series, 0.2), trend_series(self.loaded, 0.2))

    def test_series_have_one_value_per_snapshot(self):
        times = [float(t) for t in self.loaded.snapshot_time]
        self.assertEqual(self.series["gas_time"], times)       # every synthetic snapshot has emulsion
        self.assertEqual(self.series["particle_time"], times)  # and beads
        for key in ("emulsion_voidage", "mean_particle_speed", "centre_vertical_velocity",
                    "wall_vertical_velocity"):
            self.assertEqual(len(self.series[key]), len(times), key)

    def test_series_that_start_later_are_refused(self):
        late = trend_series(self.loaded, 0.2)
        with self.assertRaisesRegex(ValueError, "start at 0.2 s, after 0.1 s"):
            series_from(late, 0.1)

    def test_velocity_across_width(self):
        # the synthetic beads: u_z = 0.2 cos(2 pi x / W) + 0.01 k at snapshot k, so a strip's
        # mean is 0.2 times cos's mean over it plus the window's mean drift
        strips, window = 7, 0.05
        windows = velocity_across_width(self.loaded, 0.0, strips, window)
        times = np.asarray(self.loaded.snapshot_time)
        self.assertEqual(len(windows), int(np.floor(times[-1] / window + 1e-9)) + 1)
        edges = np.linspace(0.0, 2 * np.pi, strips + 1)
        cos_mean = (np.sin(edges[1:]) - np.sin(edges[:-1])) / (edges[1] - edges[0])
        for start, end, means in windows:
            inside = [k for k, t in enumerate(times) if start - 1e-9 <= t < end - 1e-9]
            expected = 0.2 * cos_mean + 0.01 * np.mean(inside)
            # about 60 beads a strip a snapshot at random x: a few mm/s of sampling noise
            np.testing.assert_allclose(means, expected, atol=0.01)
            # less the drift, the synthetic cell turns the other way (up at the walls, down
            # in the middle); reversed, it is the paper's
            cell = np.asarray(means) - 0.01 * np.mean(inside)
            self.assertFalse(circulates(cell))
            self.assertTrue(circulates(-cell))
        self.assertFalse(circulates([0.1] * strips))     # a bed rising as a whole
        self.assertFalse(circulates([-0.1] * strips))    # and falling

    def test_a_last_window_of_one_snapshot_is_left_out(self):
        # the synthetic snapshots every 0.01 s to 0.33 s: windows of 0.11 s hold 11, 11, 11
        # and, from 0.33 s, the last snapshot alone
        windows = velocity_across_width(self.loaded, 0.0, 7, 0.11)
        self.assertEqual([round(start, 2) for start, _, _ in windows], [0.0, 0.11, 0.22])

    def test_markdown(self):
        table = markdown_trends([("SB20", self.trends)])
        row = table.splitlines()[2]
        self.assertIn("| SB20 | 0 | 0.400±0.000 |", row)
        self.assertIn("2.00 [", row)
        self.assertIn("(6/3)", row)
        self.assertIn("10.0±2.0, -", row)


class TrendPoints(unittest.TestCase):
    """What the trends' figure draws: each quantity against Bo, ordered by Bo, with its 95 %
    CI as error bars below and above (the event ratio's Poisson bounds are not symmetric)."""
    rows = [("CSB45", {"bond_number": 94.0, "emulsion_voidage": (0.54, 0.01), "event_ratio": (1.5, 1.0, 2.5)}),
            ("SB20", {"bond_number": 0.0, "emulsion_voidage": (0.52, None), "event_ratio": (None, None, None)}),
            ("CSB30", {"bond_number": 35.0, "emulsion_voidage": (None, None), "event_ratio": (0.8, 0.5, 1.2)})]

    def test_pairs_ordered_by_bond_number_without_missing_values(self):
        bo, value, below, above = trend_points(self.rows, "emulsion_voidage")
        self.assertEqual(bo, [0.0, 94.0])
        self.assertEqual(value, [0.52, 0.54])
        self.assertEqual(below, [0.0, 0.01])
        self.assertEqual(above, [0.0, 0.01])

    def test_ratio_bounds_as_distances_from_the_ratio(self):
        bo, value, below, above = trend_points(self.rows, "event_ratio")
        self.assertEqual(bo, [35.0, 94.0])
        self.assertEqual(value, [0.8, 1.5])
        np.testing.assert_allclose(below, [0.3, 0.5])
        np.testing.assert_allclose(above, [0.4, 1.0])


if __name__ == "__main__":
    unittest.main()
