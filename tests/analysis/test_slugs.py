"""Slugs (cfddem.slugs) on voidage fields built by hand: a slab over a void across at least
0.9 of the width (21 cells: 19 in one unbroken run) counts; a narrower bubble, two bubbles
side by side, the freeboard, the plenum and a bed lying on the distributor do not."""
import unittest

import numpy as np

from cfddem.run import build_cell_grid
from cfddem.slugs import slugging, spanning_void_top

CELL = 0.0024
COLUMNS, ROWS = 21, 60          # 50.4 mm x 144 mm, the first row the plenum under the distributor


def grid():
    x, z = np.meshgrid((np.arange(COLUMNS) + 0.5) * CELL, (np.arange(ROWS) + 0.5) * CELL)
    centres = np.stack([x.ravel(), np.zeros(x.size), z.ravel()], axis=1)
    return build_cell_grid(centres, 0.0, CELL, domain_min=(0.0, 0.0, 0.0), domain_max=(COLUMNS * CELL, 0.0, ROWS * CELL))


def bed(surface_row):
    """A packed bed (0.45) up to ``surface_row`` (exclusive), freeboard (1.0) above, the
    plenum row void."""
    voidage = np.full((ROWS, COLUMNS), 1.0)
    voidage[1:surface_row] = 0.45
    return voidage


class _Run:
    def __init__(self, fields, times):
        self.grid, self.voidage, self.snapshot_time = grid(), np.array(fields), np.array(times)


class Slugs(unittest.TestCase):
    def test_slab_over_a_void_across_the_width(self):
        voidage = bed(40)
        voidage[10:15] = 0.95        # rows 10-14 void across the width, the slab above them
        # the row above the void's top face: row 15's bottom, 15 cells (of 2.4 mm) above the
        # plenum's top face, the distributor
        self.assertAlmostEqual(spanning_void_top(grid(), voidage), 14 * CELL, places=12)

    def test_a_void_with_beads_raining_down_a_wall(self):
        voidage = bed(40)
        voidage[10:15, 1:] = 0.99    # one wall column stays dense: 20 of 21 cells void
        self.assertAlmostEqual(spanning_void_top(grid(), voidage), 14 * CELL, places=12)
        self.assertIsNone(spanning_void_top(grid(), voidage, span=1.0))

    def test_narrower_bubbles_do_not_count(self):
        voidage = bed(40)
        voidage[10:15, 3:21] = 0.99  # 18 of 21 cells: below 0.9 of the width
        self.assertIsNone(spanning_void_top(grid(), voidage))
        voidage = bed(40)
        voidage[10:15, :10] = voidage[10:15, 11:] = 0.99   # 10 + 10 cells, a dense one between
        self.assertIsNone(spanning_void_top(grid(), voidage))
        self.assertAlmostEqual(spanning_void_top(grid(), voidage, span=10 / 21), 14 * CELL, places=12)

    def test_the_freeboard_plenum_and_a_settled_bed_do_not_slug(self):
        self.assertIsNone(spanning_void_top(grid(), bed(40)))      # void plenum, void freeboard
        self.assertIsNone(spanning_void_top(grid(), np.full((ROWS, COLUMNS), 1.0)))   # no bed

    def test_the_void_must_lie_under_a_slab(self):
        voidage = bed(40)
        voidage[30:40] = 0.99        # the bed's top rows blown off: that is freeboard now
        self.assertIsNone(spanning_void_top(grid(), voidage))

    def test_fraction_and_heights_over_the_snapshots(self):
        slug_low, slug_high = bed(40), bed(50)
        slug_low[5:8] = 0.99         # void top 7 cells above the distributor
        slug_high[20:31] = 0.99      # void top 30 cells above it
        run = _Run([bed(40), slug_low, bed(40), slug_high, slug_high], [0.0, 0.1, 0.2, 0.3, 0.4])
        result = slugging(run, start_time=0.05)
        self.assertEqual(result["n_snapshots"], 4)
        self.assertAlmostEqual(result["fraction"], 3 / 4)
        self.assertAlmostEqual(result["void_top_mean"], (7 + 30 + 30) * CELL / 3, places=12)
        self.assertAlmostEqual(result["void_top_max"], 30 * CELL, places=12)
        self.assertEqual(result["times"], [0.1, 0.3, 0.4])
        none = slugging(run, start_time=1.0)
        self.assertEqual((none["n_snapshots"], none["fraction"], none["void_top_mean"]), (0, None, None))


if __name__ == "__main__":
    unittest.main()
