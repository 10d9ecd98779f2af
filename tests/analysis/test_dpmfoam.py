"""cfdDemFromDPMFoam (postprocessing/cfddem/dpmfoam.py) on a small DPMFoam case written here in
OpenFOAM's ASCII formats, with known values; and its errors."""
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np

import synthetic
from cfddem.dpmfoam import load_dpmfoam_run
from cfddem.reference import read_reference
from cfddem.run import AnalysisInputError

HEADER = "FoamFile\n{{\n    version 2.0;\n    format ascii;\n    class {cls};\n    object {obj};\n}}\n"
COLUMNS, ROWS, CELL, Z0 = 2, 4, 0.0024, 0.0024   # 2 x 4 cells above a distributor at z0
RHO = 1.2


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def vector_list(rows):
    return f"{len(rows)}\n(\n" + "".join(f"({a:.9g} {b:.9g} {c:.9g})\n" for a, b, c in rows) + ")\n"


def scalar_list(values):
    return f"{len(values)}\n(\n" + "".join(f"{v:.9g}\n" for v in values) + ")\n"


def make_case(root):
    """A case of 8 cells, two write times with 3 parcels each, 5 series rows."""
    centres = [((c + 0.5) * CELL, 0.0029, Z0 + (r + 0.5) * CELL) for r in range(ROWS) for c in range(COLUMNS)]
    write(os.path.join(root, "0", "C"), HEADER.format(cls="volVectorField", obj="C") +
          "dimensions [0 1 0 0 0 0 0];\ninternalField nonuniform List<vector>\n" + vector_list(centres) +
          ";\nboundaryField\n{\n    inlet { type calculated; value uniform (0 0 0.0024); }\n}\n")
    write(os.path.join(root, "constant", "transportProperties"), HEADER.format(cls="dictionary", obj="t") +
          f"continuousPhase air;\nrho.air         {RHO};\nnu              1.5e-05;\n")
    write(os.path.join(root, "constant", "kinematicCloudProperties"), HEADER.format(cls="dictionary", obj="k") +
          "constantProperties\n{\n    rho0            1556;\n}\n")
    for k, time in enumerate(("0.01", "0.02")):
        voidage = [0.4 + 0.01 * i + 0.1 * k for i in range(COLUMNS * ROWS)]
        write(os.path.join(root, time, "alpha.air"), HEADER.format(cls="volScalarField", obj="alpha.air") +
              "dimensions [0 0 0 0 0 0 0];\ninternalField nonuniform List<scalar>\n" + scalar_list(voidage) +
              ";\nboundaryField\n{\n}\n")
        cloud = os.path.join(root, time, "lagrangian", "kinematicCloud")
        positions = [(0.001, 0.0029, Z0 + 0.001 * (k + 1)), (0.003, 0.0029, 0.006), (0.002, 0.001, 0.008)]
        write(os.path.join(cloud, "positions"), HEADER.format(cls="Cloud<basicKinematicCollidingCloud>",
                                                              obj="positions") +
              f"3\n(\n" + "".join(f"({x} {y} {z}) {i}\n" for i, (x, y, z) in enumerate(positions)) + ")\n")
        write(os.path.join(cloud, "U"), HEADER.format(cls="vectorField", obj="U") +
              vector_list([(0, 0, 0.1 * (k + 1)), (0.2, 0, 0), (0, 0, -0.3)]))
        write(os.path.join(cloud, "origId"), HEADER.format(cls="labelField", obj="origId") + scalar_list([7, 2, 5]))
        # OpenFOAM writes a list of equal values as N{value}
        write(os.path.join(cloud, "d"), HEADER.format(cls="scalarField", obj="d") + "3{0.00058}\n")
    times = [0.005 * (i + 1) for i in range(5)]
    write(os.path.join(root, "postProcessing", "probeVoidage", "0", "alpha.air"),
          "# Probe 0 (0.0024 0.0029 0.006)\n#  Probe 0\n#  Time\n" +
          "".join(f"{t:g} {0.45 + t:.9g}\n" for t in times))
    for name, base in (("pInlet", 100.0), ("pOutlet", 20.0)):
        write(os.path.join(root, "postProcessing", name, "0", "surfaceFieldValue.dat"),
              "# Region type : patch inlet\n# Time areaAverage(p)\n" +
              "".join(f"{t:g}\t{base + 1000 * t:.9g}\n" for t in times))


class DpmFoamCase(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp()
        self.case = os.path.join(self.root, "dpm")
        make_case(self.case)

    def tearDown(self):
        shutil.rmtree(self.root)

    def test_reads_grid_voidage_series_and_parcels(self):
        run = load_dpmfoam_run(self.case)
        self.assertEqual(run.grid.shape, (ROWS, COLUMNS))
        np.testing.assert_allclose(run.grid.x, [0.0012, 0.0036])
        np.testing.assert_allclose(run.grid.z, [0.0012, 0.0036, 0.006, 0.0084])  # above the distributor
        np.testing.assert_allclose(run.snapshot_time, [0.01, 0.02])
        self.assertAlmostEqual(run.voidage[1][2, 1], 0.4 + 0.01 * 5 + 0.1)     # row 2, column 1: cell 5
        np.testing.assert_allclose(run.pressure_drop, np.full(5, RHO * 80.0))  # rho (p_in - p_out)
        np.testing.assert_allclose(run.probe_voidage, 0.45 + run.series_time)
        self.assertAlmostEqual(run.width, COLUMNS * CELL)
        self.assertEqual(run.parameters["particleDensity"], 1556.0)
        p = run.particles(1)
        np.testing.assert_array_equal(p.id, [2, 5, 7])                      # sorted by origId
        np.testing.assert_allclose(p.position[2], [0.001, 0.0029, 0.002])   # z above the distributor
        np.testing.assert_allclose(p.velocity[2], [0, 0, 0.2])
        np.testing.assert_allclose(p.radius, 2.9e-4)
        self.assertTrue(run.has_particles(0))

    def test_the_command_writes_the_reference_tables(self):
        out = os.path.join(self.root, "reference")
        done = subprocess.run(["/usr/bin/python3", os.path.join(synthetic.BIN, "cfdDemFromDPMFoam"), self.case, out],
                              capture_output=True, text=True, timeout=120)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("2 snapshots (0.01 to 0.02 s), 5 series rows", done.stdout)
        reference = read_reference(out)
        np.testing.assert_allclose(reference.tables["pressure_drop"]["pressure_drop"], RHO * 80.0)
        self.assertEqual(len(reference.tables["probe_voidage"]["time"]), 5)
        self.assertGreater(len(reference.tables["solid_velocity"]["ux"]), 0)

    def test_missing_cell_centres_say_how_to_write_them(self):
        os.remove(os.path.join(self.case, "0", "C"))
        with self.assertRaisesRegex(AnalysisInputError, r"0/C: no cell centres \(run 'postProcess -func "
                                                        r"writeCellCentres -time 0'"):
            load_dpmfoam_run(self.case)

    def test_a_binary_field_is_named(self):
        path = os.path.join(self.case, "0.02", "alpha.air")
        write(path, HEADER.format(cls="volScalarField", obj="alpha.air") +
              "internalField nonuniform List<scalar> 8(\x00\x01);\n")
        with self.assertRaisesRegex(AnalysisInputError, "0.02/alpha.air: the list says 8 entries"):
            load_dpmfoam_run(self.case)

    def test_parcels_without_cells_are_the_wrong_positions_format(self):
        path = os.path.join(self.case, "0.01", "lagrangian", "kinematicCloud", "positions")
        write(path, HEADER.format(cls="Cloud", obj="positions") + "3\n(\n(1 2 3 4 5 6) 0\n)\n")
        run = load_dpmfoam_run(self.case)
        with self.assertRaisesRegex(AnalysisInputError, "writeLagrangianPositions 1"):
            run.particles(0)


if __name__ == "__main__":
    unittest.main()
