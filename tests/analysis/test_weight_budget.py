"""The beads' weight budget (cfddem.weight_budget): a synthetic case whose beads accelerate
upwards at a known rate, whose walls carry known shares of their weight and whose pressure
drop is the balance's: the shares, the momentum rate and a zero residual come back; a run
that went on from a checkpoint replaces the rows after it; a case without wall forces has
no budget; a last row cut off while written is left out; a malformed file is named."""
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import synthetic
from cfddem.run import GRAVITY, AnalysisInputError, load_run
from cfddem.weight_budget import read_wall_forces, weight_budget

N_BEADS = 400
RADIUS = 290e-6
DENSITY = 1556.0
ACCELERATION = 0.1        # m/s^2, every bead, upwards
WALLS = ["floor", "ceiling", "xlo", "xhi", "ylo", "yhi"]
CARRIED = {"floor": 0.3, "ceiling": 0.0, "xlo": 0.02, "xhi": 0.02, "ylo": -0.05, "yhi": 0.06}
GAS_DENSITY = 1.2


def bead_weight():
    return N_BEADS * DENSITY * 4.0 / 3.0 * np.pi * RADIUS ** 3 * GRAVITY


def write_walls(case, start, times, carried):
    folder = os.path.join(case, "postProcessing", "demWallForces", f"{start:g}")
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "wallForces.dat"), "w") as f:
        f.write("# time " + " ".join(f"{w}(x y z)" for w in WALLS) + "  [N]: each wall's force\n")
        for t in times:
            row = [t] + [c for w in WALLS for c in (1e-6, -1e-6, carried[w] * bead_weight())]
            f.write(" ".join(f"{v:.12g}" for v in row) + "\n")


def make_case(root, walls=True):
    """The case folder of a 0.1 s run: 11 particle snapshots, a pressure drop that closes the
    balance for CARRIED."""
    run = synthetic.SyntheticRun(n_rows=20, bed_height=0.03,
                                 parameters={"nParticles": float(N_BEADS), "gasDensity": GAS_DENSITY,
                                             "particleDensity": DENSITY, "particleDiameter": 2 * RADIUS})
    rng = np.random.default_rng(3)
    position = np.stack([rng.uniform(0, run.width, N_BEADS), np.full(N_BEADS, 0.0029),
                         rng.uniform(0, 0.03, N_BEADS)], axis=1)
    for k in range(11):
        velocity = np.zeros((N_BEADS, 3))
        velocity[:, 2] = ACCELERATION * 0.01 * k
        run.add_frame(0.01 * k, run.emulsion(), (position, velocity))
    run.series_time = np.arange(1, 2001) * 5e-5
    area = run.width * synthetic.THICKNESS
    height = synthetic.PLENUM + run.n_rows * synthetic.CELL
    gas = GAS_DENSITY * GRAVITY * (height * area - N_BEADS * 4.0 / 3.0 * np.pi * RADIUS ** 3)
    mass = bead_weight() / GRAVITY
    drop = (bead_weight() * (1 - sum(CARRIED.values())) + mass * ACCELERATION + gas) / area
    run.pressure_drop = np.full_like(run.series_time, drop)
    run.probe_voidage = np.full_like(run.series_time, synthetic.EMULSION)
    case = os.path.join(root, "case")
    run.write(os.path.join(case, "postProcessing", "cfdDem.h5"))
    if walls:
        write_walls(case, 0.0, run.series_time, CARRIED)
    return case, gas / bead_weight()


class WeightBudget(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.case, self.gas = make_case(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def test_shares_momentum_and_a_closed_balance(self):
        budget = weight_budget(load_run(self.case))
        for wall, share in CARRIED.items():
            self.assertAlmostEqual(budget["walls_carry"][wall], share, delta=1e-9)
        self.assertAlmostEqual(budget["walls_carry_total"], sum(CARRIED.values()), delta=1e-9)
        self.assertAlmostEqual(budget["momentum_rate_over_weight"], ACCELERATION / GRAVITY, delta=1e-6)
        self.assertAlmostEqual(budget["gas_weight_over_weight"], self.gas, delta=1e-9)
        self.assertAlmostEqual(budget["balance_residual"], 0.0, delta=1e-6)
        self.assertAlmostEqual(budget["pressure_drop_over_weight"],
                               1 - sum(CARRIED.values()) + ACCELERATION / GRAVITY + self.gas, delta=1e-6)

    def test_a_walls_share_left_out_shows_in_the_residual(self):
        walls = dict(CARRIED, floor=0.0)
        write_walls(self.case, 0.0, np.arange(1, 2001) * 5e-5, walls)
        budget = weight_budget(load_run(self.case))
        self.assertAlmostEqual(budget["balance_residual"], -CARRIED["floor"], delta=1e-6)

    def test_a_resumed_run_replaces_the_rows_after_its_checkpoint(self):
        # the first part ran on to 0.08 s after its checkpoint of 0.05 s, then was killed
        write_walls(self.case, 0.0, np.arange(1, 1601) * 5e-5, CARRIED)
        write_walls(self.case, 0.05, np.arange(1001, 2001) * 5e-5, dict(CARRIED, floor=0.1))
        time, names, force = read_wall_forces(self.case)
        self.assertEqual(names, WALLS)
        self.assertEqual(len(time), 2000)
        self.assertTrue(np.all(np.diff(time) > 0))
        floor = force[:, 0, 2] / bead_weight()
        np.testing.assert_allclose(floor[time <= 0.05 + 1e-12], 0.3)
        np.testing.assert_allclose(floor[time > 0.05 + 1e-12], 0.1)

    def test_no_wall_forces_no_budget(self):
        other = os.path.join(self.tmp.name, "other")
        os.makedirs(other)
        case, _ = make_case(other, walls=False)
        self.assertIsNone(weight_budget(load_run(case)))

    def test_a_row_cut_off_while_written_is_left_out(self):
        # a run killed (or still running) stops its file inside a row, without its newline
        path = os.path.join(self.case, "postProcessing", "demWallForces", "0", "wallForces.dat")
        with open(path, "a") as f:
            f.write("0.2 1e-06 -1e-06 0.0")
        time, _, force = read_wall_forces(self.case)
        self.assertEqual(len(time), 2000)
        self.assertAlmostEqual(time[-1], 0.1, delta=1e-12)
        self.assertAlmostEqual(force[-1, 0, 2] / bead_weight(), CARRIED["floor"], delta=1e-9)

    def test_malformed_file_is_named(self):
        path = os.path.join(self.case, "postProcessing", "demWallForces", "0", "wallForces.dat")
        with open(path, "a") as f:
            f.write("0.2 1 2 3\n")
        with self.assertRaises((AnalysisInputError, ValueError)) as caught:
            read_wall_forces(self.case)
        self.assertIn("wallForces.dat", str(caught.exception))

    def test_in_analysis_json(self):
        out = os.path.join(self.tmp.name, "analysis")
        result = subprocess.run(["/usr/bin/python3", os.path.join(synthetic.BIN, "cfdDemAnalyse"),
                                 self.case, "--out", out], capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(out, "analysis.json")) as f:
            budget = json.load(f)["weight_budget"]
        self.assertAlmostEqual(budget["walls_carry"]["floor"], 0.3, delta=1e-9)
        self.assertIn("walls +0.350 (floor +0.300", result.stdout)


if __name__ == "__main__":
    unittest.main()
