"""docs/mainJobFigures writes the main job's figures into the README's marked block from what
the job wrote (issue 28 item 4: the README's figures are the current main job's, not typed
in): here on a synthetic case folder, cfdDemAnalyse's analysis.json of a synthetic run and a
solver log with a progress line."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(TOP, "tests", "analysis"))
import synthetic  # noqa: E402
from cfddem.analyse import analyse_to_folder  # noqa: E402

SCRIPT = os.path.join(TOP, "docs", "mainJobFigures")
PROGRESS = ("Progress: t = 1 s of 1 s (100.0 %), ETA 00:00:00 | wall 303.4 s: DEM 169.9 s (56 %), "
            "coupling 66.7 s (22 %), CFD 60.7 s (20 %)\n")


class MainJobFigures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.case = os.path.join(cls.tmp.name, "bubblingBed")
        run = synthetic.full_run({"nProcessors": 2.0, "nParticles": 1000.0})
        run.write(os.path.join(cls.case, "postProcessing", "cfdDem.h5"))
        analyse_to_folder(cls.case, window=0.5, plots=False)
        with open(os.path.join(cls.case, "log.cfdDemFoam"), "w") as f:
            f.write("Time = 1\n" + PROGRESS.replace("303.4", "100.0").replace("t = 1 s", "t = 0.5 s") + PROGRESS)
        with open(os.path.join(cls.case, "postProcessing", "analysis", "analysis.json")) as f:
            cls.analysis = json.load(f)
        cls.readme = os.path.join(cls.tmp.name, "README.md")
        shutil.copy(os.path.join(TOP, "README.md"), cls.readme)
        cls.result = subprocess.run([SCRIPT, cls.case, "--readme", cls.readme], capture_output=True, text=True,
                                    timeout=120)
        with open(cls.readme) as f:
            cls.text = f.read()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def block(self):
        begin = self.text.index("<!-- main-job-figures: begin")
        return self.text[begin:self.text.index("<!-- main-job-figures: end -->")]

    def test_the_block_holds_the_jobs_figures(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        block = self.block()
        # the last progress line's, not the first's
        self.assertIn("1 s of 1 s simulated in 303 s on 2 rank(s) (DEM 56 %, coupling 22 %, CFD 20 %)", block)
        s = self.analysis
        self.assertIn(f"{s['pressure_drop']['dominant_frequency']:.1f} Hz", block)
        self.assertIn(f"{s['bubble_events']['coalescences']} coalescences", block)
        self.assertIn(f"{s['solid_velocity']['mean_particle_speed']:.3f} m/s", block)
        self.assertIn(f"an emulsion peak at voidage {s['voidage_pdf']['emulsion_peak_voidage']:.2f}", block)
        self.assertNotIn("Run `docs/mainJobFigures`", block)

    def test_the_rest_of_the_readme_is_kept(self):
        with open(os.path.join(TOP, "README.md")) as f:
            original = f.read()
        head = original[:original.index("<!-- main-job-figures: begin")]
        tail = original[original.index("<!-- main-job-figures: end -->"):]
        self.assertTrue(self.text.startswith(head) and self.text.endswith(tail))

    def test_no_analysis_is_a_clear_error(self):
        empty = os.path.join(self.tmp.name, "empty")
        os.makedirs(empty, exist_ok=True)
        out = subprocess.run([SCRIPT, empty, "--print"], capture_output=True, text=True, timeout=60)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("analysis.json", out.stderr)


if __name__ == "__main__":
    unittest.main()
