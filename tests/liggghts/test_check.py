"""check.py's comparison of two runs' dumps (the contact-path, np 2 and H = 0 tests): a NaN or
an inf in either run fails it, also where the rest agree to the bit; and of what both runs
print (--expect-same, the neighbour-build tests' counts)."""
import math
import unittest

from check import compare_dumps, same_matches

NAN, INF = float("nan"), float("inf")


def dump(*rows):
    """One snapshot: atom id -> x y z and one more column."""
    return [{i + 1: list(row) for i, row in enumerate(rows)}]


class CompareDumps(unittest.TestCase):
    def test_equal_runs_agree(self):
        a = dump((0.0, 0.0, 0.0, 1.0), (1.0, 0.0, 0.0, 2.0))
        problem, (worst, numbers) = compare_dumps(a, a, 0.0)
        self.assertIsNone(problem)
        self.assertEqual((worst, numbers), (0.0, 8))

    def test_a_nan_in_either_run_fails(self):
        good = dump((0.0, 0.0, 0.0, 1.0), (1.0, 0.0, 0.0, 2.0))
        bad = dump((0.0, 0.0, 0.0, 1.0), (1.0, 0.0, 0.0, NAN))
        for a, b in ((good, bad), (bad, good), (bad, bad)):
            problem, stats = compare_dumps(a, b, 0.0)
            self.assertIn("not finite", problem)
            self.assertIsNone(stats)   # so that --expect-different does not take it as a difference

    def test_an_inf_fails(self):
        problem, _ = compare_dumps(dump((0.0, 0.0, 0.0, INF)), dump((0.0, 0.0, 0.0, INF)), 0.0)
        self.assertIn("not finite", problem)

    def test_a_difference_beyond_the_tolerance_fails(self):
        problem, (worst, _) = compare_dumps(dump((0.0, 0.0, 0.0, 1.0)), dump((0.0, 0.0, 0.0, 1.5)), 0.1)
        self.assertTrue(math.isclose(worst, 0.5))
        self.assertIn("largest difference", problem)


if __name__ == "__main__":
    unittest.main()


COUNTS = r"Total # of neighbors = (\d+)"


class SameMatches(unittest.TestCase):
    def test_the_same_counts_agree(self):
        out = "Total # of neighbors = 1152\nTotal # of neighbors = 1160\n"
        self.assertEqual(same_matches(COUNTS, out, out), (None, ["1152", "1160"]))

    def test_a_count_that_differs_fails(self):
        problem, _ = same_matches(COUNTS, "Total # of neighbors = 1267\n", "Total # of neighbors = 1337\n")
        self.assertIn("the same expected", problem)

    def test_one_count_missing_fails(self):
        problem, _ = same_matches(COUNTS, "Total # of neighbors = 1152\n",
                                  "Total # of neighbors = 1152\nTotal # of neighbors = 1160\n")
        self.assertIn("the same expected", problem)

    def test_nothing_printed_fails(self):
        problem, _ = same_matches(COUNTS, "Loop time of 1 s\n", "Loop time of 1 s\n")
        self.assertIn("neither run printed", problem)
