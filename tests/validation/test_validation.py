"""The validations' readers of function-object tables (validation.py) on a resumed run: the
run cut off at 0.4275 s went on from its 0.4 s checkpoint, so its tables are in
postProcessing/<name>/0 and postProcessing/<name>/0.4, and the rows past 0.4 s in the first
are the interrupted run's, replaced by the second's (the row at 0.4 s itself is the
checkpoint's state, kept)."""
import math
import os
import tempfile
import unittest

import references
import validation

HEADER = """# Region type :          patch inlet
# Faces                  : 12
# Area                   : 1.67040000000000027e-04
# Scale factor           : 1.00000000000000000e+00
# Time                   \tareaAverage(p)
"""


def write_table(case, name, start, rows, file="surfaceFieldValue.dat"):
    folder = os.path.join(case, "postProcessing", name, start)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, file), "w") as f:
        f.write(HEADER)
        for t, p in rows:
            f.write(f"{t:.5f}\t{p}\n")


class ResumedRunTables(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.case = self.tmp.name
        # the interrupted run: every 0.1 s to 0.4275 s (value 1); the resumed one from 0.4 s (2)
        write_table(self.case, "inletPressure", "0", [(0.1 * k, 1.0) for k in range(5)] + [(0.4275, 1.0)])
        write_table(self.case, "inletPressure", "0.4", [(0.4 + 0.1 * k, 2.0) for k in range(1, 7)])
        os.makedirs(os.path.join(self.case, "postProcessing", "inletPressure", "notATime"))

    def tearDown(self):
        self.tmp.cleanup()

    def test_series_goes_on_after_the_restart(self):
        t, p, area = validation.patch_average(self.case, "inletPressure")
        self.assertAlmostEqual(t[-1], 1.0)
        self.assertAlmostEqual(area, 1.6704e-4)

    def test_resumed_rows_replace_the_interrupted_ones(self):
        t, p, _ = validation.patch_average(self.case, "inletPressure")
        self.assertEqual(t, sorted(set(t)))                      # once each, in order
        self.assertEqual([round(x, 4) for x in t],
                         [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0])
        self.assertEqual(p, [1.0] * 5 + [2.0] * 6)               # 0.4275 is gone

    def test_a_second_go_from_the_same_checkpoint_replaces_the_first(self):
        # the resume from 0.4 s cut off at 0.45 s (value 2), then resumed from 0.4 s again to
        # 1.0 s (value 4): OpenFOAM found 0.4/surfaceFieldValue.dat and wrote
        # 0.4/surfaceFieldValue_0.4.dat
        case = os.path.join(self.case, "twice")
        write_table(case, "inletPressure", "0", [(0.1 * k, 1.0) for k in range(5)] + [(0.4275, 1.0)])
        write_table(case, "inletPressure", "0.4", [(0.425, 2.0), (0.45, 2.0)])
        write_table(case, "inletPressure", "0.4", [(0.4 + 0.1 * k, 4.0) for k in range(1, 7)],
                    file="surfaceFieldValue_0.4.dat")
        t, p, area = validation.patch_average(case, "inletPressure")
        self.assertEqual([round(x, 4) for x in t],
                         [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0])
        self.assertEqual(p, [1.0] * 5 + [4.0] * 6)
        self.assertAlmostEqual(area, 1.6704e-4)

    def test_a_run_never_resumed_reads_as_before(self):
        case = os.path.join(self.case, "single")
        write_table(case, "outletPressure", "0", [(0.1 * k, 3.0) for k in range(4)])
        t, p, _ = validation.patch_average(case, "outletPressure")
        self.assertEqual(len(t), 4)
        self.assertEqual(p, [3.0] * 4)


class SettlingReference(unittest.TestCase):
    """V6's expected values (references.py) in the Stokes limit, where they have a closed
    form: a 5 um bead, Re about 1e-5, where Dallavalle's C_D is 23.04 / Re (the cross term
    6.05 / sqrt(Re) adds under 1 %): w_t = (24 / 23.04) (rho_p - rho_f) g d^2 / (18 mu), and
    from rest w(t) = w_t (1 - exp(-t / tau)), tau = w_t rho_p / ((rho_p - rho_f) g)."""
    bead = (5e-6, 1556.0, 1.2, 1.85e-5, 9.81)

    def test_stokes_terminal_speed(self):
        d, rho_p, rho_f, mu, g = self.bead
        stokes = 24.0 / 23.04 * (rho_p - rho_f) * g * d ** 2 / (18.0 * mu)
        self.assertAlmostEqual(references.terminal_speed(*self.bead) / stokes, 1.0, delta=0.01)

    def test_stokes_relaxation_from_rest(self):
        d, rho_p, rho_f, mu, g = self.bead
        w_t = references.terminal_speed(*self.bead)
        tau = w_t * rho_p / ((rho_p - rho_f) * g)
        history = references.settling_history(*self.bead, [tau, 3 * tau])
        for t, w in history.items():
            self.assertAlmostEqual(w / (w_t * (1 - math.exp(-t / tau))), 1.0, delta=0.01)


class NotANumberFails(unittest.TestCase):
    """A NaN among a check's values fails it: max() would drop any NaN but the first."""
    def test_largest_is_nan_where_any_value_is(self):
        self.assertTrue(math.isnan(validation.largest([0.1, float("nan"), 0.2])))
        self.assertTrue(math.isnan(validation.largest(x for x in (0.0, float("nan")))))
        self.assertEqual(validation.largest([0.1, 0.3, 0.2]), 0.3)

    def test_a_check_on_nan_fails(self):
        self.assertFalse(validation.report("nan_check", 1.0, 1.0, 0.1,
                                           rel_error=validation.largest([0.0, float("nan")])))


class RoundoffGuard(unittest.TestCase):
    """spreadTable.py's guard (tests/validation/spread -guard, V3_guard): two members of a run,
    each check's figures compared in units of half its tolerance: within passes, beyond or a
    flipped verdict fails; a check in one member only fails too."""
    import spreadTable as table

    def member(self, folder, name, lines):
        path = os.path.join(folder, name)
        with open(path, "w") as f:
            for check, measured, reference, tolerance in lines:
                error = abs(measured - reference) / abs(reference)
                f.write(f"VALIDATION {check} measured={measured:.6g} reference={reference:.6g} "
                        f"rel_error={error:.3g} tolerance={tolerance:g} {'PASS' if error <= tolerance else 'FAIL'}\n")
        return ("member", self.table.read_checks(path))

    def guard(self, a, b):
        with tempfile.TemporaryDirectory() as folder:
            return self.table.guard([self.member(folder, "a.log", a), self.member(folder, "b.log", b)])

    def test_figures_within_half_the_tolerance_pass(self):
        # 93.0 and 94.0 against 93.76: 1.07 % apart, half the 5 % is 2.5 %
        problems, worst = self.guard([("V3_pressure_drop", 93.0, 93.76, 0.05)],
                                     [("V3_pressure_drop", 94.0, 93.76, 0.05)])
        self.assertEqual(problems, [])
        self.assertAlmostEqual(worst, (1.0 / 93.76) / 0.025, places=3)

    def test_figures_further_apart_fail(self):
        # today's V3_pressure_drop_centre, members 0 and 3: 89.62 and 92.38 Pa, 2.9 % apart
        problems, worst = self.guard([("V3_pressure_drop_centre", 89.62, 93.76, 0.05)],
                                     [("V3_pressure_drop_centre", 92.38, 93.76, 0.05)])
        self.assertEqual(len(problems), 1)
        self.assertGreater(worst, 1.0)

    def test_a_reference_of_each_run_compares_the_errors(self):
        # the weight budget: each run's reference is its own (walls, momentum rate); the
        # residuals 0.16 % and 0.11 % are 0.05 % apart, the pressure drops 0.9 %
        problems, worst = self.guard([("V3_weight_budget_closes_centre", 0.969719, 0.968115, 0.02)],
                                     [("V3_weight_budget_closes_centre", 0.97847, 0.977413, 0.02)])
        self.assertEqual(problems, [])
        self.assertLess(worst, 0.1)

    def test_a_flipped_verdict_fails(self):
        problems, worst = self.guard([("V8_not_held", 87.2, 93.76, 0.15)], [("V8_not_held", 110.4, 93.76, 0.15)])
        self.assertTrue(any("flips" in p for p in problems))
        self.assertEqual(worst, math.inf)

    def test_a_check_in_one_member_only_fails(self):
        problems, _ = self.guard([("V3_a", 1.0, 1.0, 0.05), ("V3_b", 1.0, 1.0, 0.05)], [("V3_a", 1.0, 1.0, 0.05)])
        self.assertTrue(any("one member only" in p for p in problems))


if __name__ == "__main__":
    unittest.main()
