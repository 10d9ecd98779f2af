"""Reading a run's HDF5 file (docs/hdf5-output.md) and the errors of bad input: each names the
file and the problem, through the CLI as 'cfdDemAnalyse: error: <file>: <what>', exit 1."""
import os
import subprocess
import tempfile
import unittest

import numpy as np

import synthetic
from cfddem.run import AnalysisInputError, bond_number, load_run


def analyse_cli(*args):
    return subprocess.run(["/usr/bin/python3", os.path.join(synthetic.BIN, "cfdDemAnalyse"), *args],
                          capture_output=True, text=True, timeout=300)


class Reader(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        built, _ = synthetic.rising_bubble_run()
        self.built = built
        self.path = built.write(os.path.join(self.tmp.name, "case", "postProcessing", "cfdDem.h5"))

    def tearDown(self):
        self.tmp.cleanup()

    def test_structured_grid_and_origin(self):
        run = load_run(self.path)
        self.assertEqual(run.grid.shape, (self.built.n_rows + 1, synthetic.N_COLUMNS))
        self.assertAlmostEqual(run.distributor_height, 0.0024)
        self.assertAlmostEqual(run.grid.z[1], 0.0012, places=12)    # first row above the plate
        self.assertAlmostEqual(run.width, 0.0504, places=12)
        np.testing.assert_allclose(run.voidage[0][1:], self.built.frames[0])

    def test_case_folder_and_distributor_override(self):
        run = load_run(os.path.join(self.tmp.name, "case"), distributor_height=0.0)
        self.assertAlmostEqual(run.grid.z[1], 0.0036, places=12)

    def test_distributor_height_attribute(self):
        self.built.parameters["distributorHeight"] = 0.0048
        run = load_run(self.built.write(os.path.join(self.tmp.name, "d.h5")))
        self.assertAlmostEqual(run.distributor_height, 0.0048)

    def test_bond_numbers_of_spec_table(self):
        for h, bo in ((2.68e-19, 25.96), (3.6e-19, 34.87), (5.46e-19, 52.88), (9.7e-19, 93.95)):
            self.assertAlmostEqual(bond_number(h, 580e-6, 1556.0), bo, delta=0.01)
        self.assertAlmostEqual(load_run(self.path).bond, 0.0)


class BadInput(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def assertCliError(self, path, *fragments):
        result = analyse_cli(path, "--out", os.path.join(self.tmp.name, "out"))
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertNotIn("Traceback", result.stderr)
        self.assertTrue(result.stderr.startswith(f"cfdDemAnalyse: error: {path}"), result.stderr)
        for fragment in fragments:
            self.assertIn(fragment, result.stderr)
        return result.stderr

    def test_missing_file(self):
        self.assertCliError(os.path.join(self.tmp.name, "nothing.h5"), "no such file")

    def test_case_folder_without_output(self):
        case = os.path.join(self.tmp.name, "case")
        os.makedirs(case)
        result = analyse_cli(case)
        self.assertEqual(result.returncode, 1)
        self.assertIn(os.path.join(case, "postProcessing", "cfdDem.h5"), result.stderr)
        self.assertIn("no such file", result.stderr)

    def test_not_hdf5(self):
        path = os.path.join(self.tmp.name, "text.h5")
        with open(path, "w") as f:
            f.write("time,voidage\n0,0.4\n")
        self.assertCliError(path, "not an HDF5 file")

    def test_truncated(self):
        path = synthetic.SyntheticRun().write(os.path.join(self.tmp.name, "cut.h5"))
        size = os.path.getsize(path)
        with open(path, "r+b") as f:
            f.truncate(size // 2)
        self.assertCliError(path, "truncated")

    def test_missing_dataset(self):
        for name in ("/series/pressureDrop", "/mesh/cellCentres", "/snapshots/000000/gas/voidage"):
            built = synthetic.SyntheticRun()
            built.add_frame(0.0, built.emulsion())
            built.omit = {name}
            path = built.write(os.path.join(self.tmp.name, "missing.h5"))
            self.assertCliError(path, f"missing dataset {name}")
            with self.assertRaises(AnalysisInputError) as raised:
                load_run(path)
            self.assertEqual(raised.exception.path, path)

    def test_wrong_shape(self):
        built = synthetic.SyntheticRun()
        built.probe_voidage = built.probe_voidage[:-3]
        path = built.write(os.path.join(self.tmp.name, "shape.h5"))
        self.assertCliError(path, "/series/probeVoidage has shape")


if __name__ == "__main__":
    unittest.main()
