"""A3-A5 on synthetic bubbles of known size, speed and history (SPEC section 6)."""
import os
import tempfile
import unittest

import numpy as np
from scipy import stats

import synthetic  # noqa: F401  (puts the package on the path)
from cfddem import bubbles
from cfddem.run import load_run
from cfddem.statistics import intervals_overlap


class RisingBubble(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        built, cls.speed = synthetic.rising_bubble_run()
        cls.built = built
        cls.loaded = load_run(built.write(os.path.join(cls.tmp.name, "rise.h5")))
        cls.frames = bubbles.detect_frames(cls.loaded)
        cls.tables = bubbles.track(cls.frames)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_one_bubble_per_frame_and_freeboard_excluded(self):
        self.assertEqual([len(f.bubbles) for f in self.frames], [1] * len(self.frames))

    def test_equivalent_diameter_from_area(self):
        field = self.built.frames[0]
        n_cells = int(np.count_nonzero(field[self.built.z <= self.built.bed_height] > 0.9))
        expected = np.sqrt(4 * n_cells * synthetic.CELL ** 2 / np.pi)
        self.assertAlmostEqual(self.frames[0].bubbles[0].diameter, expected, places=12)
        self.assertLess(abs(expected - 0.024) / 0.024, 0.05)   # the circle's diameter

    def test_centroid_height_above_distributor(self):
        self.assertAlmostEqual(self.frames[0].bubbles[0].z, 0.0312, places=10)
        self.assertAlmostEqual(self.frames[0].bubbles[0].x, self.built.width / 2, places=10)

    def test_diameter_bands(self):
        bands = bubbles.diameter_statistics(self.tables)
        self.assertEqual([b["centre"] for b in bands], [0.024, 0.072, 0.120, 0.168])
        z = self.tables.z
        for band in bands:
            n = int(np.sum((z >= band["low"]) & (z < band["high"])))
            self.assertEqual(band["n"], n)
        self.assertGreater(bands[1]["n"], 5)
        self.assertAlmostEqual(bands[1]["mean"], self.frames[0].bubbles[0].diameter, places=12)
        self.assertAlmostEqual(bands[1]["ci95"], 0.0, places=12)

    def test_bands_of_a_reduced_bed_scale(self):
        # a bed half the paper's height: bands at half the heights, half as wide, and the
        # band a bubble belongs to follows
        bands = bubbles.diameter_statistics(self.tables, scale=0.5)
        self.assertEqual([b["centre"] for b in bands], [0.012, 0.036, 0.060, 0.084])
        self.assertAlmostEqual(bands[0]["high"] - bands[0]["low"], 0.024, places=12)
        z = self.tables.z
        self.assertEqual(bands[2]["n"], int(np.sum((z >= 0.048) & (z < 0.072))))
        self.assertNotEqual([b["n"] for b in bands], [b["n"] for b in bubbles.diameter_statistics(self.tables)])
        rise = bubbles.rise_statistics(self.tables, scale=0.5)
        self.assertEqual([b["centre"] for b in rise], [0.048, 0.072])

    def test_rise_velocity_in_the_two_bands(self):
        bands = bubbles.rise_statistics(self.tables)
        self.assertEqual([b["centre"] for b in bands], [0.096, 0.144])
        for band in bands:
            self.assertGreater(band["n"], 5)
            self.assertLess(abs(band["mean"] - self.speed) / self.speed, 0.02)

    def test_no_events_for_a_single_bubble(self):
        events = bubbles.event_statistics(self.tables)
        self.assertEqual((events["coalescences"], events["breakups"]), (0, 0))
        self.assertIsNone(events["frequency_ratio"])


class MergeAndSplit(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        run = load_run(synthetic.merge_and_split_run().write(os.path.join(self.tmp.name, "m.h5")))
        self.frames = bubbles.detect_frames(run)
        self.tables = bubbles.track(self.frames)

    def tearDown(self):
        self.tmp.cleanup()

    def test_bubble_counts(self):
        self.assertEqual([len(f.bubbles) for f in self.frames], [3, 3, 2, 2, 3, 3])

    def test_one_coalescence_and_one_breakup(self):
        events = bubbles.event_statistics(self.tables)
        self.assertEqual(events["coalescences"], 1)
        self.assertEqual(events["breakups"], 1)
        self.assertAlmostEqual(events["tracked_time"], 0.05, places=12)
        self.assertAlmostEqual(events["coalescence_frequency"], 20.0, places=9)
        self.assertAlmostEqual(events["breakup_frequency"], 20.0, places=9)
        self.assertAlmostEqual(events["frequency_ratio"], 1.0, places=12)
        self.assertEqual(list(self.tables.coalescences), [0, 1, 0, 0, 0])
        self.assertEqual(list(self.tables.breakups), [0, 0, 0, 1, 0])

    def test_merging_links_give_no_rise_velocity(self):
        # one-to-one links only: lone bubble 5, pair 1->2 (x2), 3->4 (1), 5->6 (x2)
        self.assertEqual(len(self.tables.rise_velocity), 5 + 2 + 1 + 2)


class NearestCentroidFallback(unittest.TestCase):
    def test_links_a_bubble_that_jumped_past_its_overlap(self):
        run = synthetic.SyntheticRun()
        x = run.x[10]
        for k, z in enumerate((0.05, 0.0596)):      # 4 cells up, radius < 2 cells: no overlap
            run.add_frame(0.01 * k, run.circle(run.emulsion(), x, z, 0.0035))
        with tempfile.TemporaryDirectory() as tmp:
            frames = bubbles.detect_frames(load_run(run.write(os.path.join(tmp, "j.h5"))))
        self.assertEqual(bubbles.link_frames(frames[0], frames[1], max_match_distance=0.005), [])
        self.assertEqual(bubbles.link_frames(frames[0], frames[1], max_match_distance=0.02), [(0, 0)])


class ConfidenceInterval(unittest.TestCase):
    def test_student_t_half_width(self):
        tables = bubbles.BubbleTables(diameter=np.array([0.01, 0.02, 0.03, 0.05]),
                                      z=np.array([0.01, 0.02, 0.03, 0.10]))
        band = bubbles.diameter_statistics(tables)[0]
        self.assertEqual(band["n"], 3)
        self.assertAlmostEqual(band["mean"], 0.02)
        self.assertAlmostEqual(band["ci95"], stats.t.ppf(0.975, 2) * 0.01 / np.sqrt(3), places=12)
        self.assertAlmostEqual(band["ci95"], 0.0248414, places=6)

    def test_interval_overlap(self):
        a = {"mean": 1.0, "ci95": 0.1}
        self.assertTrue(intervals_overlap(a, {"mean": 1.15, "ci95": 0.1}))
        self.assertFalse(intervals_overlap(a, {"mean": 1.25, "ci95": 0.1}))
        self.assertIsNone(intervals_overlap(a, {"mean": 1.0, "ci95": None}))



class BandScaleOfTheRun(unittest.TestCase):
    """The run's analysisScale (a reduced bed, written by Allrun) sets the bands; an option
    overrides it; a scale <= 0 is refused naming the file."""

    def test_from_the_file_and_overridden(self):
        from cfddem.run import AnalysisInputError
        with tempfile.TemporaryDirectory() as tmp:
            path = synthetic.full_run(parameters={"analysisScale": 0.5}).write(os.path.join(tmp, "r.h5"))
            self.assertEqual(load_run(path).band_scale, 0.5)
            self.assertEqual(load_run(path, band_scale=2.0).band_scale, 2.0)
            with self.assertRaises(AnalysisInputError) as error:
                load_run(path, band_scale=0.0)
            self.assertIn("r.h5", str(error.exception))
            plain = synthetic.full_run().write(os.path.join(tmp, "plain.h5"))
            self.assertEqual(load_run(plain).band_scale, 1.0)


if __name__ == "__main__":
    unittest.main()
