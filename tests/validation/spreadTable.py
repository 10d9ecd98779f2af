"""The spread of the validations' checks over a round-off ensemble (tests/validation/spread).
Each argument is <run>:<member>:<log>, the log of one member's run with its VALIDATION lines.

Without --guard it prints a Markdown table, a row per check: the members, the measured
figure's mean, standard deviation and range, the worst error against the tolerance, the
margin (tolerance / worst error: the issue asks for at least 2) and the verdicts.

With --guard (two members of one run): prints VALIDATION roundoff_guard_<run>, the worst
distance over half the tolerance, and exits 1 if any check has another verdict in the
second, or its figures lie more than half the tolerance apart, in the tolerance's units:
|m_0 - m_1| / |reference| against a reference both share, |e_0 - e_1| where each run makes
its own (the weight budget's), where it is 0, or where the check is a one-sided threshold
(tolerance 0).
    spreadTable.py [--step <m>] [--guard] <run>:<member>:<log>...
    spreadTable.py --logs <folder>      every <run>_m<k>.log of a folder (docs/data/roundoff)
"""
import argparse
import glob
import math
import os
import re
import sys

LINE = re.compile(r"^VALIDATION (\S+) measured=(\S+) reference=(\S+) rel_error=(\S+) "
                  r"tolerance=(\S+) (PASS|FAIL)$")


def read_checks(path):
    """{check name: (measured, reference, rel_error, tolerance, passed)} of a log; {} where the
    log is missing (a member that did not run)."""
    checks = {}
    try:
        with open(path) as f:
            for line in f:
                m = LINE.match(line.strip())
                if m:
                    measured, reference, error, tolerance = (float(m.group(i)) for i in range(2, 6))
                    checks[m.group(1)] = (measured, reference, error, tolerance, m.group(6) == "PASS")
    except FileNotFoundError:
        pass
    return checks


def figure_distance(a, b):
    """How far apart two members' figures of one check lie, in the units of its tolerance: the
    measured values against a reference both share (a bed's weight), else the errors (a
    reference each run makes of itself: the weight budget's residual)."""
    measured_a, reference, error_a, tolerance, _ = a
    measured_b, reference_b, error_b, _, _ = b
    if reference == 0 or tolerance == 0 or not math.isclose(reference, reference_b, rel_tol=1e-6):
        return abs(error_a - error_b)
    return abs(measured_a - measured_b) / abs(reference)


def guard(members):
    """members: [(name, checks), (name, checks)]: the failures, one line each, and the worst
    distance in units of half the tolerance (infinite where a verdict flips)."""
    (name_a, a), (name_b, b) = members
    problems, worst = [], 0.0
    if not a or not b:
        problems.append(f"no VALIDATION lines in {name_a if not a else name_b}")
    for check in sorted(set(a) | set(b)):
        if check not in a or check not in b:
            problems.append(f"{check}: in one member only")
            continue
        distance = figure_distance(a[check], b[check])
        verdicts = ["PASS" if x[4] else "FAIL" for x in (a[check], b[check])]
        line = (f"{check}: {a[check][0]:.6g} and {b[check][0]:.6g} (reference {a[check][1]:.6g}), "
                f"{distance:.3g} apart against half its tolerance {a[check][3] / 2:g}; "
                f"{verdicts[0]} and {verdicts[1]}")
        print("guard: " + line)
        half = a[check][3] / 2
        worst = max(worst, distance / half if half > 0 else (math.inf if distance > 0 else 0.0))
        if verdicts[0] != verdicts[1]:
            worst = math.inf
            problems.append(line + ": the verdict flips")
        elif distance > half:
            problems.append(line + ": further apart than half the tolerance")
    if not a or not b or any("one member only" in p for p in problems):
        worst = math.inf
    return problems, worst


def table(runs, step):
    rows = ["| check | members | measured: mean | SD | range | worst error | tolerance | "
            "tolerance / worst | verdicts |", "|---|---|---|---|---|---|---|---|---|"]
    for run, members in runs.items():
        names = []
        for _, checks in members:
            names += [c for c in checks if c not in names]
        for check in names:
            got = [checks[check] for _, checks in members if check in checks]
            measured = [g[0] for g in got]
            mean = sum(measured) / len(measured)
            sd = math.sqrt(sum((x - mean) ** 2 for x in measured) / (len(measured) - 1)) if len(got) > 1 else 0.0
            worst = max(g[2] for g in got)
            tolerance = got[0][3]
            margin = (f"{tolerance / worst:.3g}" if worst > 0 else "inf") if tolerance > 0 else "threshold"
            passed = sum(g[4] for g in got)
            rows.append(f"| `{check}` | {len(got)} of {len(members)} | {mean:.5g} | {sd:.3g} | "
                        f"{min(measured):.5g} to {max(measured):.5g} | {worst:.3g} | {tolerance:g} | "
                        f"{margin} | {passed} PASS, {len(got) - passed} FAIL |")
    print(f"Members perturbed by k x {step} m (bead 1 in x, k = 0 unperturbed).")
    print("\n".join(rows))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--step", default="1e-12")
    ap.add_argument("--guard", action="store_true")
    ap.add_argument("--logs", help="a folder of <run>_m<k>.log files")
    ap.add_argument("members", nargs="*", help="<run>:<member>:<log>")
    args = ap.parse_args()
    items = list(args.members)
    if args.logs:
        found = []
        for path in glob.glob(os.path.join(args.logs, "*_m*.log")):
            m = re.match(r"(.+)_m(\d+)\.log$", os.path.basename(path))
            if m:
                found.append((m.group(1), int(m.group(2)), path))
        items += [f"{run}:{k}:{path}" for run, k, path in sorted(found)]
    if not items:
        sys.exit("spreadTable.py: no member logs given")
    runs = {}
    for item in items:
        run, member, path = item.split(":", 2)
        runs.setdefault(run, []).append((f"{run} member {member}", read_checks(path)))
    if args.guard:
        if len(runs) != 1 or len(next(iter(runs.values()))) != 2:
            sys.exit("spreadTable.py: --guard takes the two members of one run")
        run, members = next(iter(runs.items()))
        problems, worst = guard(members)
        for p in problems:
            print("guard FAIL: " + p)
        # one VALIDATION line: the worst distance over half the tolerance, at most 1
        print(f"VALIDATION roundoff_guard_{run} measured={worst:.3g} reference=0 rel_error={worst:.3g} "
              f"tolerance=1 {'FAIL' if problems else 'PASS'}")
        sys.exit(1 if problems else 0)
    table(runs, args.step)


if __name__ == "__main__":
    main()
