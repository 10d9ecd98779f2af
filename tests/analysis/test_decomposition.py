"""cfdDemDecompose (postprocessing/cfddem/decomposition.py): the split of the slab into
columns x bands, checked against brute force and against the cells it writes."""
import io
import itertools
import os
import random
import tempfile
import unittest
from contextlib import redirect_stdout

from cfddem import decomposition as dec

CI = dict(nx=6, nz=50, cell=0.0024)        # the ci bed: 6 x 50 cells, 4950 beads


def ci_rows(particles=4950):
    top = dec.settled_top(0.0024, particles, 580e-6, 6 * 0.0024, 0.0058)
    return dec.row_particles(50, 0.0024, 0.0024, 0.0024 + 1.3 * (top - 0.0024), particles)


def brute_force_max(costs, parts):
    n = len(costs)
    best = float("inf")
    for cut in itertools.combinations(range(1, n), parts - 1):
        edges = (0,) + cut + (n,)
        best = min(best, max(sum(costs[a:b]) for a, b in zip(edges, edges[1:])))
    return best


class LinearPartition(unittest.TestCase):
    def test_least_largest_run_as_brute_force(self):
        rng = random.Random(7)
        for _ in range(200):
            n = rng.randint(1, 9)
            costs = [rng.choice([0.0, 1.0, rng.uniform(0, 10)]) for _ in range(n)]
            parts = rng.randint(1, n)
            lengths = dec.linear_partition(costs, parts)
            self.assertEqual(len(lengths), parts)
            self.assertEqual(sum(lengths), n)
            self.assertTrue(all(l >= 1 for l in lengths))
            edges = [0] + list(itertools.accumulate(lengths))
            largest = max(sum(costs[a:b]) for a, b in zip(edges, edges[1:]))
            self.assertLessEqual(largest, brute_force_max(costs, parts) * (1 + 1e-9) + 1e-12,
                                 (costs, parts, lengths))

    def test_more_parts_than_rows(self):
        with self.assertRaises(dec.DecompositionError):
            dec.linear_partition([1.0, 2.0], 3)


class Choose(unittest.TestCase):
    def test_columns_are_whole_cells_as_even_as_possible(self):
        self.assertEqual(dec.even_columns(21, 4), [6, 5, 5, 5])
        self.assertEqual(dec.even_columns(6, 2), [3, 3])

    def test_serial_is_one_rank(self):
        split = dec.choose(1, CI["nx"], CI["nz"], CI["cell"], ci_rows(), 580e-6)
        self.assertEqual((split.px, split.pz), (1, 1))

    def test_four_ranks_on_the_ci_bed_cut_columns_and_bands(self):
        # 2 x 2: 4 columns of 1.5 cells cannot be, 4 bands of the 15 mm bed are thinner
        split = dec.choose(4, CI["nx"], CI["nz"], CI["cell"], ci_rows(), 580e-6)
        self.assertEqual((split.px, split.pz), (2, 2))
        # the band cut lies in the bed: the dense bed's half of the work below it
        self.assertLess(split.bands[0], 8)
        self.assertLess(split.imbalance, 1.15)

    def test_more_ranks_than_columns_take_bands(self):
        split = dec.choose(7, CI["nx"], CI["nz"], CI["cell"], ci_rows(), 580e-6)
        self.assertEqual((split.px, split.pz), (1, 7))

    def test_a_given_grid_is_kept(self):
        split = dec.choose(6, CI["nx"], CI["nz"], CI["cell"], ci_rows(), 580e-6, grid=(3, 2))
        self.assertEqual((split.px, split.pz, split.columns), (3, 2, [2, 2, 2]))

    def test_bad_grids_and_counts(self):
        rows = ci_rows()
        for n, grid, message in ((6, (2, 2), "has 4 ranks"), (8, (8, 1), "does not fit"),
                                 (400, None, "does not split"), (0, None, "at least 1")):
            with self.assertRaisesRegex(dec.DecompositionError, message):
                dec.choose(n, CI["nx"], CI["nz"], CI["cell"], rows, 580e-6, grid=grid)


class Command(unittest.TestCase):
    def run_main(self, *args):
        out = io.StringIO()
        with redirect_stdout(out):
            self.assertEqual(dec.main(list(args)), 0)
        return out.getvalue()

    def test_cells_of_each_rank_are_its_box_and_match_the_dem_cuts(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "cellDecomposition")
            out = self.run_main("-np", "6", "-grid", "3x2", "-cells", "6", "50",
                                "-cellSize", "0.0024", "-slot", "0.0058", "-plate", "0.0024",
                                "-particles", "4950", "-diameter", "580e-6",
                                "-cellDecomposition", path)
            lines = dict(l.split(" ", 1) for l in out.splitlines() if not l.startswith("cfdDem"))
            self.assertEqual(lines["processorGrid"], "3 1 2")
            cuts = lines["subdomainCuts"].split()
            zat = cuts.index("z")
            xcuts = [float(c) for c in cuts[1:zat]]
            zcuts = [float(c) for c in cuts[zat + 1:]]
            self.assertEqual(xcuts, [0.0048, 0.0096])
            self.assertEqual(len(zcuts), 1)
            with open(path) as f:
                text = f.read()
            body = text[text.index("(\n") + 2:text.rindex(")")].split()
            owners = [int(v) for v in body]
            self.assertEqual(len(owners), 300)
            # a cell's rank is the DEM subdomain (map xyz: column + 3 band) of its centre
            for k in range(50):
                for i in range(6):
                    x, z = (i + 0.5) * 0.0024, (k + 0.5) * 0.0024
                    column = sum(x > c for c in xcuts)
                    band = sum(z > c for c in zcuts)
                    self.assertEqual(owners[i + 6 * k], column + 3 * band, (i, k))

    def test_bad_input_is_one_line(self):
        err = io.StringIO()
        from contextlib import redirect_stderr
        with redirect_stderr(err):
            status = dec.guarded_main(["-np", "5", "-grid", "2y3", "-cells", "6", "50",
                                       "-cellSize", "0.0024", "-slot", "0.0058", "-plate",
                                       "0.0024", "-particles", "10", "-diameter", "580e-6"])
        self.assertEqual(status, 1)
        self.assertIn("cfdDemDecompose: error: -grid is 2y3", err.getvalue())


if __name__ == "__main__":
    unittest.main()
