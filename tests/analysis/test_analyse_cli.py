"""cfdDemAnalyse on a synthetic case folder: analysis.json (every analysis, with units) and the
plots (SPEC section 6)."""
import json
import os
import subprocess
import tempfile
import unittest

import synthetic


class AnalyseCli(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.case = os.path.join(cls.tmp.name, "case")
        synthetic.full_run({"hamakerConstant": 3.6e-19, "superficialVelocity": 0.6,
                            "hamakerWall": 1.8e-19, "hamakerSlot": 2e-20,
                            "frictionWall": 0.3, "frictionSlot": 0.0,
                            "superficialVelocityFrom": 0.3, "normalStiffness": 4000.0,
                            "frictionLimit": "net", "realStiffness": 1e5}).write(
            os.path.join(cls.case, "postProcessing", "cfdDem.h5"))
        cls.result = subprocess.run(["/usr/bin/python3", os.path.join(synthetic.BIN, "cfdDemAnalyse"),
                                     cls.case, "--window", "0.5"],
                                    capture_output=True, text=True, timeout=300)
        cls.out = os.path.join(cls.case, "postProcessing", "analysis")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def summary(self):
        with open(os.path.join(self.out, "analysis.json")) as f:
            return json.load(f)

    def test_exit_status_and_human_summary(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        self.assertIn("A6 pressure-drop dominant frequency 7.", self.result.stdout)
        self.assertIn("A6 by estimator: Welch segments of ", self.result.stdout)

    def test_json_has_every_analysis(self):
        s = self.summary()
        self.assertEqual(s["format"], "cfdDem-analysis-1")
        self.assertAlmostEqual(s["run"]["bond_number"], 34.87, delta=0.01)
        self.assertEqual(s["run"]["superficial_velocity"], 0.6)
        self.assertLess(abs(s["voidage_pdf"]["emulsion_voidage"] - 0.45), 0.011)
        self.assertLess(abs(s["voidage_pdf"]["bubble_peak_voidage"] - 0.97), 0.011)
        self.assertEqual(len(s["solid_velocity"]["ux"]), 80)
        self.assertEqual(len(s["solid_velocity"]["ux"][0]), 20)
        self.assertLessEqual(s["solid_velocity"]["window_end"] - s["solid_velocity"]["window_start"], 0.5 + 1e-9)
        self.assertGreater(s["solid_velocity"]["mean_particle_speed"], 0.0)
        self.assertEqual(len(s["bubble_diameter"]["bands"]), 4)
        self.assertLess(abs(s["bubble_rise_velocity"]["bands"][0]["mean"] - 0.48), 0.01)
        self.assertEqual(s["bubble_events"]["coalescences"], 0)
        self.assertLess(abs(s["pressure_drop"]["dominant_frequency"] - 7.6), 0.1)
        check = s["pressure_drop"]["estimator_check"]
        self.assertEqual(len(check["segments"]), 3)
        self.assertEqual(len(check["halves"]), 2)
        self.assertLess(abs(check["segments"][0]["dominant_frequency"] - 7.6), 0.1)
        for key in ("pressure_drop.dominant_frequency", "pressure_drop.estimator_check", "bubble_diameter.bands[].mean/std/ci95",
                    "solid_velocity.mean_particle_speed", "bubble_events.frequency_ratio"):
            self.assertIn(key, s["units"])

    def test_walls_hamaker_constants(self):
        # the HDF5 parameters hamakerWall and hamakerSlot reach analysis.json and the summary
        run = self.summary()["run"]
        self.assertEqual(run["hamaker_constant"], 3.6e-19)
        self.assertEqual(run["hamaker_wall"], 1.8e-19)
        self.assertEqual(run["hamaker_slot"], 2e-20)
        for key in ("run.hamaker_wall", "run.hamaker_slot"):
            self.assertIn(key, self.summary()["units"])
        self.assertIn("H = 3.6e-19 J, Hwall = 1.8e-19 J, Hslot = 2e-20 J", self.result.stdout)

    def test_walls_friction(self):
        # the HDF5 parameters frictionWall and frictionSlot (Allrun -muWall, -muSlot) reach
        # analysis.json and the summary; 0, frictionless slot faces, is a value, not "none"
        run = self.summary()["run"]
        self.assertEqual(run["friction_wall"], 0.3)
        self.assertEqual(run["friction_slot"], 0.0)
        for key in ("run.friction_wall", "run.friction_slot"):
            self.assertIn(key, self.summary()["units"])
        self.assertIn("friction walls 0.3, slot faces 0", self.result.stdout)

    def test_contact_readings(self):
        # the HDF5 parameters normalStiffness, frictionLimit, realStiffness (Allrun -kn,
        # -frictionLimit, -kReal) reach analysis.json and the summary, with the Bo the beads
        # feel: SPEC section 2's 34.87 for CSB30 x sqrt(k_n / k_real) = sqrt(4000 / 1e5) = 0.2
        run = self.summary()["run"]
        self.assertEqual(run["normal_stiffness"], 4000.0)
        self.assertEqual(run["friction_limit"], "net")
        self.assertEqual(run["real_stiffness"], 1e5)
        self.assertAlmostEqual(run["bond_number_effective"], 0.2 * 34.87, delta=0.002)
        for key in ("run.normal_stiffness", "run.friction_limit", "run.real_stiffness",
                    "run.bond_number_effective"):
            self.assertIn(key, self.summary()["units"])
        self.assertIn("contact: k_n 4000 N/m, friction limit from the net force, stiffness-consistent "
                      "cohesion k_real 1e+05 N/m (Bo felt 6.974)", self.result.stdout)

    def test_gas_ramp_reached_late(self):
        # a gas speed ramped up (Allrun -ramp): U_g holds from superficialVelocityFrom; an
        # analysis starting before it says so, one starting after it does not
        self.assertEqual(self.summary()["run"]["superficial_velocity_from"], 0.3)
        self.assertIn("U_g = 0.6 m/s (from t = 0.3 s)", self.result.stdout)
        self.assertIn("the gas reached U_g only at t = 0.3 s", self.result.stderr)
        later = subprocess.run(["/usr/bin/python3", os.path.join(synthetic.BIN, "cfdDemAnalyse"),
                                self.case, "--window", "0.5", "--start", "0.4",
                                "--out", os.path.join(self.tmp.name, "later")],
                               capture_output=True, text=True, timeout=300)
        self.assertEqual(later.returncode, 0, later.stderr)
        self.assertNotIn("reached U_g", later.stderr)

    def test_plots(self):
        for png in ("voidage_pdf.png", "solid_velocity.png", "bubble_diameter.png",
                    "bubble_rise_velocity.png", "bubble_events.png", "pressure_spectrum.png",
                    "bubble_snapshots.png"):
            path = os.path.join(self.out, png)
            self.assertTrue(os.path.isfile(path) and os.path.getsize(path) > 1000, png)

    def test_distributor_option_moves_the_heights(self):
        out = os.path.join(self.tmp.name, "shifted")
        result = subprocess.run(["/usr/bin/python3", os.path.join(synthetic.BIN, "cfdDemAnalyse"),
                                 self.case, "--distributor", "0.0", "--out", out],
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(out, "analysis.json")) as f:
            shifted = json.load(f)
        self.assertEqual(shifted["run"]["distributor_height"], 0.0)
        first = self.summary()["bubble_diameter"]["bands"][0]["n"]
        self.assertNotEqual(shifted["bubble_diameter"]["bands"][0]["n"], first)


if __name__ == "__main__":
    unittest.main()
