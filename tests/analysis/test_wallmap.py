"""cfdDemWallMap on synthetic runs with known answers: the pressure drop over the weight, the
mean particle speed, the beads at the slot faces and the friction-capacity estimate."""
import json
import math
import os
import subprocess
import tempfile
import unittest

import numpy as np

import synthetic

H = 3.6e-19
R = 290e-6
RHO = 1556.0
N = 200
N_FACE = 30           # beads touching a slot face (the first 15 at y = R, the next 15 at T - R)


def wallmap_cli(*args):
    return subprocess.run(["/usr/bin/python3", os.path.join(synthetic.BIN, "cfdDemWallMap"), *args],
                          capture_output=True, text=True, timeout=600)


def beads(speed, seed):
    rng = np.random.default_rng(seed)
    x = rng.uniform(R, synthetic.N_COLUMNS * synthetic.CELL - R, N)
    y = np.full(N, synthetic.THICKNESS / 2)          # mid-slot: far from the faces
    y[:N_FACE // 2] = R
    y[N_FACE // 2:N_FACE] = synthetic.THICKNESS - R
    z = rng.uniform(R, 0.02, N)
    direction = rng.normal(size=(N, 3))
    velocity = speed * direction / np.linalg.norm(direction, axis=1)[:, None]
    return np.stack([x, y, z], axis=1), velocity


def weight_per_area():
    mass = RHO * 4 / 3 * math.pi * R ** 3
    return N * mass * 9.81 / (synthetic.N_COLUMNS * synthetic.CELL * synthetic.THICKNESS)


class WallMap(unittest.TestCase):
    # slot fraction: (pressure drop / weight, mean speed)
    RUNS = {0.0: (1.0, 0.12), 0.5: (1.6, 0.02), 1.0: (2.4, 0.0005)}
    # slot fraction: the file's frictionSlot (Allrun -muSlot); absent: a file from before it
    FRICTION = {0.0: 0.3, 0.5: 0.15}

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.folder = os.path.join(cls.tmp.name, "map")
        for fraction, (ratio, speed) in cls.RUNS.items():
            parameters = {"hamakerConstant": H, "hamakerSlot": fraction * H, "hamakerWall": 0.0,
                          "superficialVelocity": 0.6}
            if fraction in cls.FRICTION:
                parameters["frictionSlot"] = cls.FRICTION[fraction]
            run = synthetic.SyntheticRun(n_rows=20, parameters=parameters)
            run.series_time = np.arange(0.0, 0.5, 1e-3)
            # a start-up spike, then the plateau: only t >= 0.1 s counts
            run.pressure_drop = np.where(run.series_time < 0.1, 10 * weight_per_area(),
                                         ratio * weight_per_area())
            run.probe_voidage = np.full_like(run.series_time, 0.4)
            for k, t in enumerate(np.arange(0.0, 0.5, 0.05)):
                # the first snapshot at rest, later ones at the run's speed
                run.add_frame(t, run.emulsion(), beads(speed if k else 0.0, k))
            run.write(os.path.join(cls.folder, f"H_slot{fraction}", "postProcessing", "cfdDem.h5"))
        cls.result = wallmap_cli(cls.folder)
        with open(os.path.join(cls.folder, "wallmap.json")) as f:
            cls.rows = {r["slot_over_bead"]: r for r in json.load(f)["runs"]}

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_runs_and_figure(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        self.assertEqual(sorted(self.rows), [0.0, 0.5, 1.0])
        self.assertTrue(os.path.getsize(os.path.join(self.folder, "wallmap.png")) > 10000)

    def test_pressure_drop_after_start_up(self):
        for fraction, (ratio, _) in self.RUNS.items():
            self.assertAlmostEqual(self.rows[fraction]["pressure_drop_over_weight"], ratio, places=9)

    def test_mean_speed_and_plug(self):
        for fraction, (_, speed) in self.RUNS.items():
            self.assertAlmostEqual(self.rows[fraction]["mean_particle_speed"], speed, places=9)
        self.assertEqual([self.rows[f]["plug"] for f in (0.0, 0.5, 1.0)], [False, False, True])

    def test_friction_capacity(self):
        # mu N_face H_slot R / (6 h_min^2) / (N m g), SPEC section 2's wall force at h_min, with
        # each run's own mu (0.15 for the 0.5 run; 0.3, Table 2, for a file without frictionSlot)
        mass = RHO * 4 / 3 * math.pi * R ** 3
        for fraction, mu in ((0.5, 0.15), (1.0, 0.3)):
            row = self.rows[fraction]
            self.assertEqual(row["beads_at_slot_faces"], N_FACE)
            self.assertEqual(row["friction_slot"], mu)
            expected = mu * N_FACE * fraction * H * R / (6 * 0.4e-9 ** 2) / (N * mass * 9.81)
            self.assertAlmostEqual(row["friction_capacity_over_weight"], expected, places=9)
        self.assertEqual(self.rows[0.0]["friction_capacity_over_weight"], 0.0)

    def test_run_without_slot_constant_is_an_error(self):
        folder = os.path.join(self.tmp.name, "old")
        run = synthetic.SyntheticRun(n_rows=20, parameters={"hamakerConstant": H})
        run.add_frame(0.2, run.emulsion(), beads(0.1, 1))
        run.write(os.path.join(folder, "a", "postProcessing", "cfdDem.h5"))
        result = wallmap_cli(folder)
        self.assertEqual(result.returncode, 1)
        self.assertIn("cfdDemWallMap: error:", result.stderr)
        self.assertIn("hamakerSlot", result.stderr)


if __name__ == "__main__":
    unittest.main()
