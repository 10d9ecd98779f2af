"""cfdDemStudyPlots on a study of synthetic runs: the table with H, U_g and Bond number, the
velocity each figure uses, and the figures (paper Figures 5, 6, 8, 10)."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np

import synthetic

N_BEADS = 1000.0
# the synthetic runs' weight per area: N beads of 580 um, 1556 kg/m^3 over the slot's x-y extent
WEIGHT = N_BEADS * 1556.0 * 3.141592653589793 / 6 * 580e-6 ** 3 * 9.81 / (
    synthetic.N_COLUMNS * synthetic.CELL * synthetic.THICKNESS)
ANALYSIS = os.path.join("postProcessing", "analysis", "analysis.json")
RUNS = {"SB20_U09": (0.0, 0.9, 0.45), "CSB30_U09": (3.6e-19, 0.9, 0.50),
        "CSB45_U09": (9.7e-19, 0.9, 0.55), "CSB30_U06": (3.6e-19, 0.6, 0.48)}


def study_cli(*args):
    return subprocess.run(["/usr/bin/python3", os.path.join(synthetic.BIN, "cfdDemStudyPlots"), *args],
                          capture_output=True, text=True, timeout=600)


class StudyPlots(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.study = os.path.join(cls.tmp.name, "study")
        for name, (h, u, emulsion) in RUNS.items():
            parameters = {"hamakerConstant": h, "superficialVelocity": u, "nParticles": N_BEADS}
            if name != "SB20_U09":  # a run file of before the walls' constants: null in the table
                parameters.update(hamakerWall=0.5 * h, hamakerSlot=1e-20)
                # ... and of before the contact-scale readings (Allrun -kn, -frictionLimit, -kReal)
                parameters.update(normalStiffness=1000.0, frictionLimit="contact", realStiffness=0.0)
            if name == "CSB45_U09":  # stiffness-consistent cohesion, k_real 1e4 N/m
                parameters.update(frictionLimit="net", realStiffness=1e4)
            run = synthetic.full_run(parameters, emulsion_peak=emulsion)
            run.series_time = run.series_time[:5000]
            run.probe_voidage = run.probe_voidage[:5000]
            run.pressure_drop = run.pressure_drop[:5000]
            run.write(os.path.join(cls.study, name, "postProcessing", "cfdDem.h5"))
        os.makedirs(os.path.join(cls.study, "notes"))          # no run: skipped
        cls.result = study_cli(cls.study)
        with open(os.path.join(cls.study, "study.json")) as f:
            cls.summary = json.load(f)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_table(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        rows = {row["run"]: row for row in self.summary["runs"]}
        self.assertEqual(sorted(rows), sorted(RUNS))
        self.assertAlmostEqual(rows["CSB45_U09"]["bond_number"], 93.95, delta=0.01)
        self.assertEqual(rows["SB20_U09"]["bond_number"], 0.0)
        for name, (h, u, emulsion) in RUNS.items():
            self.assertEqual(rows[name]["superficial_velocity"], u)
            self.assertEqual(rows[name]["hamaker_constant"], h)
            if name == "SB20_U09":
                self.assertIsNone(rows[name]["hamaker_wall"])
                self.assertIsNone(rows[name]["hamaker_slot"])
            else:
                self.assertEqual(rows[name]["hamaker_wall"], 0.5 * h)
                self.assertEqual(rows[name]["hamaker_slot"], 1e-20)
            self.assertLess(abs(rows[name]["emulsion_voidage"] - emulsion), 0.011)
        # the readings; the Bo felt is SPEC section 2's 93.95 x sqrt(1000 / 1e4) for CSB45
        self.assertIsNone(rows["SB20_U09"]["friction_limit"])
        self.assertIsNone(rows["SB20_U09"]["normal_stiffness"])
        self.assertEqual(rows["CSB30_U09"]["friction_limit"], "contact")
        self.assertIsNone(rows["CSB30_U09"]["real_stiffness"])
        self.assertAlmostEqual(rows["CSB30_U09"]["bond_number_effective"], 34.87, delta=0.01)
        self.assertEqual(rows["CSB45_U09"]["friction_limit"], "net")
        self.assertEqual(rows["CSB45_U09"]["real_stiffness"], 1e4)
        self.assertAlmostEqual(rows["CSB45_U09"]["bond_number_effective"], 93.95 * 0.1 ** 0.5, delta=0.01)
        self.assertTrue(os.path.isfile(os.path.join(self.study, "CSB30_U06", "postProcessing",
                                                    "analysis", "analysis.json")))

    def test_pressure_drop_over_weight_and_events(self):
        for row in self.summary["runs"]:
            self.assertAlmostEqual(row["pressure_drop_over_weight"], 1000.0 / WEIGHT, delta=0.02 * 1000.0 / WEIGHT)
            self.assertIsInstance(row["coalescences"], int)
            self.assertIsInstance(row["breakups"], int)

    def test_markdown_table(self):
        result = study_cli(self.study, "--table", "--out", os.path.join(self.tmp.name, "table"))
        self.assertEqual(result.returncode, 0, result.stderr)
        rows = [line for line in result.stdout.splitlines() if line.startswith("| ")]
        self.assertEqual(len(rows), 1 + len(RUNS))                       # the header, a row a run
        self.assertIn("pressure drop / W", rows[0])
        by_run = {line.split("|")[1].strip(): line.split("|") for line in rows[1:]}
        self.assertEqual(by_run["CSB45_U09"][2].strip(), "94")           # Bo
        self.assertAlmostEqual(float(by_run["SB20_U09"][5]), 1000.0 / WEIGHT, delta=0.02 * 1000.0 / WEIGHT)
        self.assertEqual(by_run["SB20_U09"][6].strip(), "-")                # no wall forces written
        order = [line.split("|")[1].strip() for line in rows[1:]]
        self.assertEqual(order[0], "CSB30_U06")                          # by U_g, then Bo

    def test_analysis_without_the_weight_is_analysed_again(self):
        path = os.path.join(self.study, "CSB45_U09", "postProcessing", "analysis", "analysis.json")
        with open(path) as f:
            old = json.load(f)
        del old["run"]["bed_weight_per_area"]
        with open(path, "w") as f:
            json.dump(old, f)
        result = study_cli(self.study, "--out", os.path.join(self.tmp.name, "again"))
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(path) as f:
            self.assertAlmostEqual(json.load(f)["run"]["bed_weight_per_area"], WEIGHT, delta=1e-9 * WEIGHT)

    def test_analysis_windows_are_stated_and_mixed_ones_named(self):
        # a study whose runs were analysed over different windows (a run re-analysed after its
        # start-up, one analysed here from --from, the others from their start): the table says
        # each run's window and the command names the runs that differ
        study = os.path.join(self.tmp.name, "windows")
        self.copy_with_csb30_from(study, 0.2)
        os.remove(os.path.join(study, "SB20_U09", "postProcessing", "analysis", "analysis.json"))
        result = study_cli(study, "--table", "--from", "0.1")
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(study, "study.json")) as f:
            rows = {row["run"]: row for row in json.load(f)["runs"]}
        end = 4.999                                      # the synthetic series' last time
        self.assertAlmostEqual(rows["CSB30_U09"]["analysed_from"], 0.2)
        self.assertAlmostEqual(rows["SB20_U09"]["analysed_from"], 0.1)   # analysed here, from --from
        self.assertEqual(rows["CSB45_U09"]["analysed_from"], 0.0)
        for row in rows.values():
            self.assertAlmostEqual(row["analysed_to"], end, places=6)
        table = [line.split("|") for line in result.stdout.splitlines() if line.startswith("| ")]
        column = [cell.strip() for cell in table[0]].index("analysed (s)")
        by_run = {line[1].strip(): line[column].strip() for line in table[1:]}
        self.assertEqual(by_run["CSB30_U09"], "0.2-5")
        self.assertEqual(by_run["SB20_U09"], "0.1-5")
        self.assertEqual(by_run["CSB45_U09"], "0-5")
        warning = [line for line in result.stderr.splitlines() if "warning" in line]
        self.assertEqual(len(warning), 1, result.stderr)
        self.assertIn("different windows", warning[0])
        for name, window in (("CSB30_U09", "0.2-5 s"), ("SB20_U09", "0.1-5 s"), ("CSB45_U09", "0-5 s")):
            self.assertIn(f"{name} {window}", warning[0])

    def test_one_window_gives_no_warning(self):
        result = study_cli(self.study, "--out", os.path.join(self.tmp.name, "one_window"))
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertNotIn("warning", result.stderr)

    def test_trends_table_and_json(self):
        out = os.path.join(self.tmp.name, "trends")
        result = study_cli(self.study, "--trends", "--from", "0", "--out", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        rows = [line for line in result.stdout.splitlines() if line.startswith("| ") and "U09" in line]
        self.assertEqual([r.split("|")[1].strip() for r in rows], ["SB20_U09", "CSB30_U09", "CSB45_U09"])
        with open(os.path.join(out, "trends.json")) as f:
            trends = json.load(f)
        self.assertEqual(trends["superficial_velocity"], 0.9)
        self.assertAlmostEqual(trends["runs"]["SB20_U09"]["emulsion_voidage"][0], synthetic.EMULSION, places=6)
        # ... and their figure, listed with the others
        self.assertTrue(os.path.getsize(os.path.join(out, "trends.png")) > 10000)
        self.assertIn("  trends.png (U_g = 0.9 m/s)", result.stdout)

    def copy_with_csb30_from(self, study, start):
        """A copy of the study whose CSB30_U09 is analysed again from `start` s."""
        shutil.copytree(self.study, study)
        analysed = subprocess.run(["/usr/bin/python3", os.path.join(synthetic.BIN, "cfdDemAnalyse"),
                                   os.path.join(study, "CSB30_U09"), "--start", str(start)],
                                  capture_output=True, text=True, timeout=600)
        self.assertEqual(analysed.returncode, 0, analysed.stderr)

    def archive(self, name, runs):
        """A copy of the study that keeps each run's analysis.json only (no HDF5 file)."""
        archive = os.path.join(self.tmp.name, name)
        for run in runs:
            target = os.path.join(archive, run, ANALYSIS)
            os.makedirs(os.path.dirname(target))
            shutil.copy(os.path.join(self.study, run, ANALYSIS), target)
        return archive

    def test_trends_from_the_analysis_files_alone(self):
        # an archived study (the runs' analysis.json, no HDF5 files) has the trends of its runs:
        # those of a study whose analysis.json files keep no series, read from the HDF5 files
        archive = self.archive("archive", RUNS)
        from_h5 = os.path.join(self.tmp.name, "from_h5")
        shutil.copytree(self.study, from_h5)
        for run in RUNS:
            path = os.path.join(from_h5, run, ANALYSIS)
            with open(path) as f:
                old = json.load(f)
            self.assertEqual(old["trend_series"]["start_time"], 0.0)
            del old["trend_series"]
            with open(path, "w") as f:
                json.dump(old, f)
        trends = {}
        for study in (archive, from_h5):
            result = study_cli(study, "--trends", "--from", "0.1")
            self.assertEqual(result.returncode, 0, result.stderr)
            with open(os.path.join(study, "trends.json")) as f:
                trends[study] = json.load(f)["runs"]
        self.assertEqual(sorted(trends[archive]), ["CSB30_U09", "CSB45_U09", "SB20_U09"])
        for run, expected in trends[from_h5].items():
            for key in ("emulsion_voidage", "mean_particle_speed", "centre_vertical_velocity",
                        "wall_vertical_velocity"):
                np.testing.assert_allclose(trends[archive][run][key], expected[key], rtol=1e-12, err_msg=key)
        self.assertAlmostEqual(trends[archive]["SB20_U09"]["emulsion_voidage"][0], synthetic.EMULSION, places=6)

    def test_trends_from_before_the_kept_series_need_the_run(self):
        study = os.path.join(self.tmp.name, "late")
        self.copy_with_csb30_from(study, 0.2)
        # with its HDF5 file, the run's trends from 0.1 s are read from it
        result = study_cli(study, "--trends", "--from", "0.1", "--out", os.path.join(study, "with_h5"))
        self.assertEqual(result.returncode, 0, result.stderr)
        # without it, the error names the run and what to do
        os.remove(os.path.join(study, "CSB30_U09", "postProcessing", "cfdDem.h5"))
        result = study_cli(study, "--trends", "--from", "0.1", "--out", os.path.join(study, "without"))
        self.assertEqual(result.returncode, 1)
        self.assertIn("run CSB30_U09: needed for the trends from 0.1 s, since its analysis.json keeps "
                      "trend series from 0.2 s only; rerun cfdDemAnalyse --start 0.1", result.stderr)

    def test_unreadable_analysis_is_analysed_again(self):
        path = os.path.join(self.study, "SB20_U09", "postProcessing", "analysis", "analysis.json")
        with open(path, "w") as f:
            f.write("{ cut short")
        result = study_cli(self.study, "--out", os.path.join(self.tmp.name, "unreadable"))
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(path) as f:
            self.assertEqual(json.load(f)["run"]["hamaker_constant"], 0.0)

    def test_figure_velocities(self):
        figures = self.summary["figures"]
        self.assertEqual(figures["figure5"]["superficial_velocity"], 0.9)
        self.assertEqual(figures["figure6"]["superficial_velocity"], 0.9)  # 0.7 absent: highest
        for name in ("figure5_voidage_pdf.png", "figure6_frequency_ratio.png", "figure8_bubble_diameter.png",
                     "figure10_rise_velocity.png", "emulsion_voidage.png", "mean_particle_speed.png",
                     "a6_pressure_spectra.png"):
            path = os.path.join(self.study, name)
            self.assertTrue(os.path.isfile(path) and os.path.getsize(path) > 1000, name)

    def test_chosen_velocity(self):
        out = os.path.join(self.tmp.name, "u06")
        result = study_cli(self.study, "--U", "0.6", "--out", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(out, "study.json")) as f:
            self.assertEqual(json.load(f)["figures"]["figure8"]["superficial_velocity"], 0.6)

    def test_absent_velocity_is_an_error(self):
        result = study_cli(self.study, "--U", "0.35", "--out", os.path.join(self.tmp.name, "x"))
        self.assertEqual(result.returncode, 1)
        self.assertIn(f"cfdDemStudyPlots: error: {self.study}: no run at U_g = 0.35 m/s", result.stderr)


if __name__ == "__main__":
    unittest.main()
