"""A2: Eulerian solid velocity on the 20 x 80 grid and mean particle speed (SPEC section 6)."""
import os
import tempfile
import unittest

import numpy as np

import synthetic
from cfddem.run import load_run
from cfddem.solid_velocity import VelocityGrid, analyse_solid_velocity, field_difference


def cell_velocity(row, column, k):
    """Known mean velocity of cell (row, column) in snapshot k."""
    return np.array([0.01 * column - 0.1, 0.0, 0.02 * row - 0.3 + 0.1 * k])


class SolidVelocity(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        built = synthetic.SyntheticRun()
        grid = VelocityGrid.for_width(built.width)
        cls.grid = grid
        cls.cells = [(r, c) for r in range(0, 30) for c in range(20) if (r + c) % 3]
        for k, time in enumerate((0.0, 0.5, 1.0, 1.5, 2.0)):
            positions, velocities = [], []
            for r, c in cls.cells:
                centre = np.array([grid.x[c], 0.0029, grid.z[r]])
                v = cell_velocity(r, c, k)
                for offset, dv in ((-0.0005, -0.05), (0.0005, 0.05)):    # mean exactly v
                    positions.append(centre + np.array([offset, 0.0, offset]))
                    velocities.append(v + np.array([dv, 0.01, -dv]))
            built.add_frame(time, built.emulsion(), (np.array(positions), np.array(velocities)))
        cls.speeds = {}
        run = load_run(built.write(os.path.join(cls.tmp.name, "v.h5")))
        cls.velocity = analyse_solid_velocity(run, window=1.0)
        cls.all = analyse_solid_velocity(run, window=10.0)
        cls.after_start = analyse_solid_velocity(run, window=10.0, start_time=1.2)
        cls.velocities = [np.array(v) for v in velocities]

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_grid_is_20_by_80_cells_of_width_over_20_by_5_mm(self):
        self.assertEqual(self.grid.shape, (80, 20))
        self.assertAlmostEqual(self.grid.x_edges[1], 0.0504 / 20)
        self.assertAlmostEqual(self.grid.z_edges[1], 0.005)

    def test_cell_means_averaged_over_the_last_second(self):
        self.assertEqual(self.velocity.n_snapshots, 3)          # t = 1.0, 1.5, 2.0
        for r, c in self.cells:
            expected = np.mean([cell_velocity(r, c, k) for k in (2, 3, 4)], axis=0)
            self.assertAlmostEqual(self.velocity.ux[r, c], expected[0], places=12)
            self.assertAlmostEqual(self.velocity.uz[r, c], expected[2], places=12)

    def test_whole_run_when_the_window_is_longer(self):
        self.assertEqual(self.all.n_snapshots, 5)
        r, c = self.cells[0]
        expected = np.mean([cell_velocity(r, c, k)[2] for k in range(5)])
        self.assertAlmostEqual(self.all.uz[r, c], expected, places=12)

    def test_window_does_not_reach_before_the_start(self):
        # a run shorter than start + window: the start-up (t < 1.2 s) stays out of A2
        self.assertEqual(self.after_start.n_snapshots, 2)        # t = 1.5, 2.0
        self.assertEqual(self.after_start.window_start, 1.5)
        r, c = self.cells[0]
        expected = np.mean([cell_velocity(r, c, k)[2] for k in (3, 4)])
        self.assertAlmostEqual(self.after_start.uz[r, c], expected, places=12)

    def test_empty_cells_have_no_velocity(self):
        self.assertTrue(np.isnan(self.velocity.ux[0, 0]))        # (0 + 0) % 3 == 0: empty
        self.assertTrue(np.isnan(self.velocity.uz[50, 5]))
        self.assertEqual(int(self.velocity.has_particles.sum()), len(self.cells))

    def test_mean_particle_speed(self):
        speeds = []
        for k in (2, 3, 4):
            v = []
            for r, c in self.cells:
                for dv in (-0.05, 0.05):
                    v.append(cell_velocity(r, c, k) + np.array([dv, 0.01, -dv]))
            speeds.append(np.linalg.norm(np.array(v), axis=1).mean())
        self.assertAlmostEqual(self.velocity.mean_particle_speed, np.mean(speeds), places=12)

    def test_field_difference(self):
        ux, uz = self.velocity.ux, self.velocity.uz
        rms, correlation, n = field_difference(ux, uz, ux, uz)
        self.assertEqual((rms, n), (0.0, len(self.cells)))
        self.assertAlmostEqual(correlation, 1.0, places=12)
        rms, correlation, _ = field_difference(ux, uz, 1.5 * ux, 1.5 * uz)
        ok = np.isfinite(ux)
        self.assertAlmostEqual(rms, 0.5 * np.sqrt(np.mean(ux[ok] ** 2 + uz[ok] ** 2)), places=12)
        self.assertAlmostEqual(correlation, 1.0, places=12)
        _, correlation, _ = field_difference(ux, uz, -ux, -uz)
        self.assertAlmostEqual(correlation, -1.0, places=12)


if __name__ == "__main__":
    unittest.main()
