"""A6: dominant frequency of a pressure-drop signal (SPEC section 6, paper Table 4)."""
import unittest

import numpy as np

import synthetic  # noqa: F401
from cfddem.frequency import dominant_frequency, estimator_check


def signal(frequency, duration=20.0, dt=5e-4, noise=20.0, seed=3):
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, duration, dt)
    p = 1000.0 + 5.0 * t + 50.0 * np.sin(2 * np.pi * frequency * t + 0.3) + rng.normal(0, noise, t.size)
    return t, p


class DominantFrequency(unittest.TestCase):
    def test_7_6_hz_with_noise_and_drift(self):
        t, p = signal(7.6)
        self.assertLess(abs(dominant_frequency(t, p).dominant_frequency - 7.6), 0.1)

    def test_another_frequency(self):
        t, p = signal(11.3, duration=15.0)
        self.assertLess(abs(dominant_frequency(t, p).dominant_frequency - 11.3), 0.1)

    def test_slow_drift_below_the_cut_off_is_ignored(self):
        t, p = signal(7.8)
        p = p + 400.0 * np.sin(2 * np.pi * 0.2 * t)
        self.assertLess(abs(dominant_frequency(t, p).dominant_frequency - 7.8), 0.1)

    def test_no_frequency_below_one_period_of_the_record(self):
        # 0.3 s of a 0.7 Hz swing plus a 12 Hz oscillation: the swing is a fifth of its
        # period long, so it cannot be resolved (a record of T s resolves frequencies from
        # 1/T = 3.3 Hz; Welch's zero-padding made a peak of it at 1.3 Hz); the dominant
        # frequency is the 12 Hz one
        t = np.arange(0.0, 0.3, 5e-5)
        p = (1000.0 + 200.0 * np.sin(2 * np.pi * 0.7 * t + 1.0) + 10.0 * np.sin(2 * np.pi * 12.0 * t)
             + np.random.default_rng(3).normal(0.0, 2.0, t.size))
        found = dominant_frequency(t, p).dominant_frequency
        self.assertIsNotNone(found)
        self.assertLess(abs(found - 12.0), 1.0)

    def test_non_uniform_steps_are_resampled(self):
        t, p = signal(7.6, dt=1e-3)
        jitter = np.random.default_rng(4).uniform(-2e-4, 2e-4, t.size)
        tj = t + jitter
        pj = 1000.0 + 50.0 * np.sin(2 * np.pi * 7.6 * tj)
        self.assertLess(abs(dominant_frequency(tj, pj).dominant_frequency - 7.6), 0.1)

    def test_constant_signal_has_no_frequency(self):
        t = np.arange(0.0, 5.0, 1e-3)
        self.assertIsNone(dominant_frequency(t, np.full(t.size, 1000.0)).dominant_frequency)

    def test_summary_keeps_the_spectrum_around_the_peak(self):
        # analysis.json keeps the spectrum (summary()): the study's spectra figure and a reader
        # checking A6 need it at the spectrum's own resolution where bubbles oscillate, not
        # 400 points spread to the Nyquist frequency (10 kHz at the solver's step: 25 Hz apart)
        t, p = signal(7.6, duration=0.9, dt=5e-5)
        spectrum = dominant_frequency(t, p)
        summary = spectrum.summary()
        f, power = np.array(summary["frequency"]), np.array(summary["power"])
        self.assertLessEqual(f[1] - f[0], np.diff(spectrum.frequency)[0] + 1e-12)
        self.assertGreaterEqual(f[-1], 50.0 - (f[1] - f[0]))
        self.assertLess(abs(f[np.argmax(power)] - spectrum.dominant_frequency), 0.2)
        self.assertLessEqual(len(f), 2000)

    def test_too_short_a_series_has_no_frequency(self):
        self.assertIsNone(dominant_frequency(np.arange(5.0), np.ones(5)).dominant_frequency)


class EstimatorCheck(unittest.TestCase):
    # the H studies' records are 0.9 s (0.6-1.5 s); their A6 is quoted with the estimates of
    # shorter Welch segments and of each half to show which peaks are the bed's own
    def setUp(self):
        self.t = np.arange(0.6, 1.5, 5e-5)
        self.noise = np.random.default_rng(3).normal(0.0, 10.0, self.t.size)

    def test_a_steady_rate_holds_for_every_segment_and_half(self):
        p = 800.0 + 50.0 * np.sin(2 * np.pi * 5.0 * self.t + 0.3) + self.noise
        check = estimator_check(self.t, p)
        segments = [s["segment"] for s in check["segments"]]
        np.testing.assert_allclose(segments, [0.9, 0.45, 0.3], rtol=1e-3)
        for found in [s["dominant_frequency"] for s in check["segments"]] + check["halves"]:
            self.assertLess(abs(found - 5.0), 0.2)

    def test_a_rate_that_changes_shows_in_the_halves(self):
        # 4 Hz over the first half, 7 Hz over the second: the whole record's peak lies between
        # them, each half's on its own rate (to a fifth of the half's 2.2 Hz resolution)
        p = 800.0 + 50.0 * np.where(self.t < 1.05, np.sin(2 * np.pi * 4.0 * self.t),
                                    np.sin(2 * np.pi * 7.0 * self.t)) + self.noise
        first, second = estimator_check(self.t, p)["halves"]
        self.assertLess(abs(first - 4.0), 0.45)
        self.assertLess(abs(second - 7.0), 0.45)

    def test_too_short_a_series_is_not_checked(self):
        self.assertEqual(estimator_check(np.arange(10.0), np.ones(10)), {"segments": [], "halves": []})


if __name__ == "__main__":
    unittest.main()
