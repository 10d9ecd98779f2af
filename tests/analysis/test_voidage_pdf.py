"""A1: probe voidage PDF and its emulsion and bubble peaks (SPEC section 6)."""
import unittest

import numpy as np

import synthetic  # noqa: F401
from cfddem.voidage_pdf import analyse_voidage_pdf, l1_distance


def bimodal(emulsion=0.45, bubble=0.97, n=60000, bubble_fraction=0.3, seed=5):
    rng = np.random.default_rng(seed)
    nb = int(n * bubble_fraction)
    return np.clip(np.concatenate([rng.normal(emulsion, 0.03, n - nb), rng.normal(bubble, 0.01, nb)]), 0, 1)


class VoidagePdf(unittest.TestCase):
    def test_density_integrates_to_one(self):
        pdf = analyse_voidage_pdf(bimodal())
        self.assertAlmostEqual(float(np.sum(pdf.density * np.diff(pdf.bin_edges))), 1.0, places=12)

    def test_emulsion_and_bubble_peaks(self):
        pdf = analyse_voidage_pdf(bimodal())
        self.assertLess(abs(pdf.emulsion_peak - 0.45), 0.011)
        self.assertLess(abs(pdf.bubble_peak - 0.97), 0.011)
        # the emulsion voidage A1 reports is where the emulsion's samples lie (0.45), not
        # merely the emulsion peak's attribute
        self.assertLess(abs(pdf.summary()["emulsion_voidage"] - 0.45), 0.011)

    def test_emulsion_peak_moves_with_the_emulsion(self):
        pdf = analyse_voidage_pdf(bimodal(emulsion=0.55))
        self.assertLess(abs(pdf.emulsion_peak - 0.55), 0.011)

    def test_bubble_peak_at_voidage_one(self):
        samples = np.concatenate([bimodal(bubble_fraction=0.0), np.ones(20000)])
        pdf = analyse_voidage_pdf(samples)
        self.assertAlmostEqual(pdf.bubble_peak, 0.99)

    def test_only_emulsion(self):
        pdf = analyse_voidage_pdf(bimodal(bubble_fraction=0.0))
        self.assertIsNone(pdf.bubble_peak)
        self.assertLess(abs(pdf.emulsion_peak - 0.45), 0.011)

    def test_no_emulsion_above_the_bubble_threshold(self):
        # a probe in the splash above a shallow bed: bubbles at 0.93 and freeboard at 0.99 are
        # two maxima, neither an emulsion (denser than A3's bubble threshold 0.9)
        pdf = analyse_voidage_pdf(bimodal(emulsion=0.93, bubble=0.99, bubble_fraction=0.5))
        self.assertIsNone(pdf.emulsion_peak)
        self.assertAlmostEqual(pdf.bubble_peak, 0.99)

    def test_l1_distance(self):
        a = analyse_voidage_pdf(bimodal())
        self.assertEqual(l1_distance(a, a), 0.0)
        disjoint = analyse_voidage_pdf(np.full(100, 0.75))
        self.assertAlmostEqual(l1_distance(a, disjoint), 2.0, places=9)


if __name__ == "__main__":
    unittest.main()
