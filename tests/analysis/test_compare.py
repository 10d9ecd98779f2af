"""The reference format (docs/reference-format.md), cfdDemExportReference and cfdDemCompare on
synthetic pairs with known differences, and bad reference files."""
import csv
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np
from scipy import stats

import synthetic
from cfddem.reference import read_reference


def cli(program, *args):
    return subprocess.run(["/usr/bin/python3", os.path.join(synthetic.BIN, program), *args],
                          capture_output=True, text=True, timeout=300)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array(rows[1:], float)


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        writer.writerows(rows)


class Comparison(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.ours = synthetic.full_run().write(os.path.join(cls.tmp.name, "ours.h5"))
        cls.exported = os.path.join(cls.tmp.name, "exported")
        result = cli("cfdDemExportReference", cls.ours, cls.exported)
        assert result.returncode == 0, result.stderr
        cls.exported_h5 = os.path.join(cls.tmp.name, "exported.h5")
        result = cli("cfdDemExportReference", cls.ours, cls.exported_h5)
        assert result.returncode == 0, result.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def compare(self, reference, *options):
        out = tempfile.mkdtemp(dir=self.tmp.name)
        result = cli("cfdDemCompare", self.ours, reference, "--out", out, *options)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(out, "comparison.json")) as f:
            return json.load(f), out

    def modified_reference(self, table, change):
        """A copy of the exported reference with ``change(header, data)`` applied to a table."""
        folder = tempfile.mkdtemp(dir=self.tmp.name)
        shutil.rmtree(folder)
        shutil.copytree(self.exported, folder)
        path = os.path.join(folder, table + ".csv")
        header, data = read_csv(path)
        header, data = change(header, data)
        write_csv(path, header, data)
        return folder, path

    def test_export_writes_every_table_with_units(self):
        header, _ = read_csv(os.path.join(self.exported, "solid_velocity.csv"))
        self.assertEqual(header, ["x [m]", "z [m]", "ux [m/s]", "uz [m/s]"])
        data = read_reference(self.exported)
        self.assertEqual(sorted(data.tables), sorted(["probe_voidage", "solid_velocity", "bubbles",
                                                      "bubble_rise", "bubble_events", "pressure_drop"]))

    def check_identical(self, summary):
        self.assertEqual(summary["voidage_pdf"]["l1_distance"], 0.0)
        self.assertEqual(summary["voidage_pdf"]["emulsion_peak"]["shift"], 0.0)
        self.assertAlmostEqual(summary["solid_velocity"]["rms_difference"], 0.0, places=8)
        self.assertAlmostEqual(summary["solid_velocity"]["correlation"], 1.0, places=8)
        self.assertGreater(summary["solid_velocity"]["n_cells"], 100)
        for band in summary["bubble_diameter"]["bands"] + summary["bubble_rise_velocity"]["bands"]:
            if band["ours"]["n"] >= 2:
                self.assertTrue(band["ci_overlap"])
                self.assertAlmostEqual(band["difference"], 0.0, places=8)
        self.assertEqual(summary["bubble_events"]["ours"], summary["bubble_events"]["reference"])
        self.assertAlmostEqual(summary["pressure_drop"]["difference"], 0.0, places=6)
        self.assertAlmostEqual(summary["pressure_drop"]["mean_ratio"], 1.0, places=9)
        self.assertLess(abs(summary["pressure_drop"]["ours_dominant_frequency"] - 7.6), 0.1)
        self.assertEqual(summary["not_compared"], [])

    def test_round_trip_csv_is_identical(self):
        summary, out = self.compare(self.exported)
        self.check_identical(summary)
        for png in ("compare_voidage_pdf.png", "compare_solid_velocity.png",
                    "compare_bubble_diameter.png", "compare_bubble_rise_velocity.png", "compare_pressure_drop.png"):
            self.assertTrue(os.path.getsize(os.path.join(out, png)) > 1000, png)

    def test_round_trip_hdf5_is_identical(self):
        self.check_identical(self.compare(self.exported_h5)[0])

    def test_shifted_emulsion_gives_the_peak_shift(self):
        def shift(header, data):
            emulsion = data[:, 1] < 0.8
            data[emulsion, 1] += 0.1
            return header, data
        summary, _ = self.compare(self.modified_reference("probe_voidage", shift)[0])
        pdf = summary["voidage_pdf"]
        self.assertLess(abs(pdf["emulsion_peak"]["shift"] - 0.1), 0.021)
        self.assertLess(abs(pdf["bubble_peak"]["shift"]), 0.021)
        self.assertGreater(pdf["l1_distance"], 1.0)

    def test_start_drops_both_sides_rows_before_it(self):
        # the reference's pressure drop 1000 times ours before 0.1 s and equal after: from
        # --start 0.1 the means are equal (both sides' rows before 0.1 s dropped)
        def early_spike(header, data):
            data[data[:, 0] < 0.1, 1] *= 1000.0
            return header, data
        reference = self.modified_reference("pressure_drop", early_spike)[0]
        self.assertGreater(self.compare(reference)[0]["pressure_drop"]["mean_ratio"], 1.2)
        self.assertAlmostEqual(self.compare(reference, "--start", "0.1")[0]["pressure_drop"]["mean_ratio"],
                               1.0, places=9)

    def test_scaled_velocity_gives_the_known_rms(self):
        def scale(header, data):
            data[:, 2:] *= 1.5
            return header, data
        summary, _ = self.compare(self.modified_reference("solid_velocity", scale)[0])
        _, ours = read_csv(os.path.join(self.exported, "solid_velocity.csv"))
        expected = 0.5 * np.sqrt(np.mean(ours[:, 2] ** 2 + ours[:, 3] ** 2))
        self.assertAlmostEqual(summary["solid_velocity"]["rms_difference"], expected, places=6)
        self.assertAlmostEqual(summary["solid_velocity"]["correlation"], 1.0, places=6)

    def test_reference_bubbles_give_known_statistics(self):
        def known(header, data):
            rows = [[0.0, 0.02, 0.01, 0.010], [0.1, 0.02, 0.02, 0.020], [0.2, 0.02, 0.03, 0.030],
                    [0.3, 0.02, 0.08, 0.100]]
            return header, rows
        summary, _ = self.compare(self.modified_reference("bubbles", known)[0])
        band = summary["bubble_diameter"]["bands"][0]["reference"]
        self.assertEqual(band["n"], 3)
        self.assertAlmostEqual(band["mean"], 0.02, places=12)
        self.assertAlmostEqual(band["ci95"], stats.t.ppf(0.975, 2) * 0.01 / np.sqrt(3), places=9)
        one = summary["bubble_diameter"]["bands"][1]
        self.assertEqual(one["reference"]["n"], 1)          # z = 0.08 m: one bubble, no CI
        self.assertIsNone(one["ci_overlap"])

    def test_missing_table_is_reported_not_compared(self):
        folder = tempfile.mkdtemp(dir=self.tmp.name)
        shutil.copy(os.path.join(self.exported, "probe_voidage.csv"), folder)
        summary, _ = self.compare(folder)
        self.assertIsNotNone(summary["voidage_pdf"])
        self.assertIsNone(summary["solid_velocity"])
        self.assertIn("velocity", summary["not_compared"])

    def assertBadReference(self, reference, file, *fragments):
        result = cli("cfdDemCompare", self.ours, reference, "--out", os.path.join(self.tmp.name, "bad"))
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertNotIn("Traceback", result.stderr)
        self.assertTrue(result.stderr.startswith(f"cfdDemCompare: error: {file}"), result.stderr)
        for fragment in fragments:
            self.assertIn(fragment, result.stderr)

    def test_wrong_column_name(self):
        def rename(header, data):
            return ["time [s]", "void [-]"], data
        folder, path = self.modified_reference("probe_voidage", rename)
        self.assertBadReference(folder, path, "missing column 'voidage [-]'", "expected columns")

    def test_wrong_unit(self):
        def millimetres(header, data):
            data[:, 0] *= 1000
            return ["x [mm]"] + header[1:], data
        folder, path = self.modified_reference("solid_velocity", millimetres)
        self.assertBadReference(folder, path, "column 'x' is in [mm], expected [m]")

    def test_column_without_unit(self):
        def bare(header, data):
            return ["time", "z [m]", "rise_velocity [m/s]"], data
        folder, path = self.modified_reference("bubble_rise", bare)
        self.assertBadReference(folder, path, "column 'time' has no unit")

    def test_not_a_number(self):
        def text(header, data):
            rows = data.tolist()
            rows[3][1] = "n/a"
            return header, rows
        folder, path = self.modified_reference("pressure_drop", text)
        self.assertBadReference(folder, path, "data row 4", "'n/a'", "pressure_drop [Pa]")

    def test_empty_reference_folder(self):
        folder = tempfile.mkdtemp(dir=self.tmp.name)
        self.assertBadReference(folder, folder, "holds none of the reference tables")

    def test_hdf5_wrong_unit(self):
        import h5py
        path = os.path.join(self.tmp.name, "bad_units.h5")
        shutil.copy(self.exported_h5, path)
        with h5py.File(path, "r+") as f:
            f["bubbles/diameter"].attrs["units"] = "mm"
        self.assertBadReference(path, path, "/bubbles", "column 'diameter' is in [mm], expected [m]")


if __name__ == "__main__":
    unittest.main()
