"""The analyses say where they look (issue 28 item 4): the bed's surface from the gas
snapshots, A1's probe against it (no emulsion peak reported where the probe lies above the
bed), and the A3/A4 bands marked inside or above it."""
import os
import tempfile
import unittest

import numpy as np

import synthetic
from cfddem.analyse import analyse_run
from cfddem.bed_surface import surface_height
from cfddem.run import load_run


def analysed(bed_height):
    """A full synthetic run (rising bubble, bimodal probe signal with its emulsion at 0.45)
    whose emulsion ends at ``bed_height`` above the distributor; A1's probe at 65 mm."""
    run = synthetic.full_run()
    run.bed_height = bed_height
    run.frames = [np.where(run.z[:, None] > bed_height, 1.0, frame) for frame in run.frames]
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "cfdDem.h5")
        run.write(path)
        return analyse_run(load_run(path), window=0.5).summary()


class BedSurface(unittest.TestCase):
    def test_surface_of_one_snapshot(self):
        # rows of mean voidage <= 0.95 up to 0.05 m; one column of gas (a rising bubble) in
        # them does not end the bed, a full row of splash at 0.95 < eps does
        run = synthetic.SyntheticRun(n_rows=40)
        field = np.full((40, synthetic.N_COLUMNS), 0.4)
        field[run.z > 0.05] = 0.99
        field[:, 10] = 1.0
        with tempfile.TemporaryDirectory() as tmp:
            run.add_frame(0.0, field)
            path = os.path.join(tmp, "cfdDem.h5")
            run.write(path)
            loaded = load_run(path)
        # the top face of the highest dense row: 21 rows of 2.4 mm (the 21st centred at 49.2 mm)
        self.assertAlmostEqual(surface_height(loaded.grid, loaded.voidage[0]), 21 * synthetic.CELL, places=12)

    def test_probe_inside_the_bed(self):
        s = analysed(0.22)
        self.assertAlmostEqual(s["bed_surface"]["mean"], 0.2208, delta=synthetic.CELL)
        self.assertAlmostEqual(s["bed_surface"]["probe_height"], 0.065, places=9)
        self.assertEqual(s["bed_surface"]["probe_below_fraction"], 1.0)
        self.assertTrue(s["voidage_pdf"]["probe_in_bed"])
        self.assertLess(abs(s["voidage_pdf"]["emulsion_peak_voidage"] - 0.45), 0.011)
        self.assertTrue(all(b["inside_bed"] for b in s["bubble_diameter"]["bands"]))

    def test_probe_above_the_bed(self):
        # a bed 40.8 mm deep: the probe at 65 mm sees no emulsion, whatever its signal; the
        # band at 2.4 cm lies in the bed, those at 7.2, 12 and 16.8 cm above it
        s = analysed(0.04)
        self.assertAlmostEqual(s["bed_surface"]["mean"], 17 * synthetic.CELL, delta=1e-9)
        self.assertEqual(s["bed_surface"]["probe_below_fraction"], 0.0)
        self.assertFalse(s["voidage_pdf"]["probe_in_bed"])
        self.assertIsNone(s["voidage_pdf"]["emulsion_peak_voidage"])
        self.assertEqual([b["inside_bed"] for b in s["bubble_diameter"]["bands"]], [True, False, False, False])
        self.assertEqual([b["inside_bed"] for b in s["bubble_rise_velocity"]["bands"]], [False, False])


if __name__ == "__main__":
    unittest.main()
