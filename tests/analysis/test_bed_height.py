"""The settled height of a packed bed (cfddem.bed_height) with known answers: beads spread
uniformly to a known height, with and without stray beads above the surface, and a simple
cubic lattice of known layers."""
import unittest

import numpy as np

from cfddem.bed_height import settled_height

RADIUS = 290e-6
AREA = 0.0288 * 0.0058


def uniform_bed(height, solids_fraction=0.6, seed=3):
    volume = 4.0 / 3.0 * np.pi * RADIUS ** 3
    n = int(round(solids_fraction * AREA * height / volume))
    return np.random.default_rng(seed).uniform(0.0, height, n)


class SettledHeight(unittest.TestCase):
    def test_uniform_bed_gives_its_height(self):
        self.assertAlmostEqual(settled_height(uniform_bed(0.085), RADIUS, AREA), 0.085, delta=0.0009)

    def test_stray_beads_above_do_not_raise_it(self):
        beads = np.concatenate([uniform_bed(0.085), np.full(40, 0.1)])
        self.assertGreater(beads.max() - 0.085, 0.01)   # the top bead is 15 mm off
        self.assertAlmostEqual(settled_height(beads, RADIUS, AREA), 0.085, delta=0.0009)

    def test_simple_cubic_lattice(self):
        layers, per_layer = 200, 100
        spacing = 2 * RADIUS
        heights = np.repeat((np.arange(layers) + 0.5) * spacing, per_layer)
        area = per_layer * spacing ** 2
        self.assertAlmostEqual(settled_height(heights, RADIUS, area), layers * spacing,
                               delta=0.01 * layers * spacing)

    def test_no_beads_is_an_error(self):
        with self.assertRaises(ValueError):
            settled_height([], RADIUS, AREA)


if __name__ == "__main__":
    unittest.main()
