#!/usr/bin/env python3
"""Runs one LIGGGHTS input and checks what it prints.

The input prints its checks as lines
    CHECK <label> measured=<x> reference=<y> tolerance=<t> [absolute]
(relative tolerance unless 'absolute'). The test fails if LIGGGHTS fails, if any check
fails, or if the input printed no check at all, so it cannot pass vacuously. A reference may
be an analytic result of contact_law.py (beside this script), written as a call with numeric
keyword arguments and no spaces, e.g. reference=tangential_ratio(e=0.9,kn=1000,kt=285.7,...).
A --var value may be such a call too: the input then gets the analytic value, e.g. the
capture speed the collision of capture.in is launched at.

With --expect-error REGEX the run must instead stop with a non-zero exit and an output
that matches REGEX (a LIGGGHTS 'ERROR' line), before the first time step (or at any time
with --allow-steps).

With --compare FILE the input runs twice, as given and with --np-b/--var-b, and the two
copies of FILE it writes (a LIGGGHTS dump 'id x y z ...') must agree to --tolerance
(absolute, per number; 0 demands identical numbers). Atoms are matched by their position
in the first snapshot, since atom ids depend on the processor count. --expect-output RE
(--expect-output-b RE) asks the first (second) run's output to match RE, e.g. that it ran
the code path it is meant to compare. --expect-same RE asks both runs to print the same
non-empty list of RE's first group, e.g. LIGGGHTS' neighbour counts.

Usage: check.py --liggghts BIN --input FILE [--np N] [--var NAME VALUE]...
                [--expect-error RE | --compare FILE [--np-b N] [--var-b NAME VALUE]... --tolerance T
                 [--expect-output RE] [--expect-output-b RE] [--expect-same RE]]
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

CHECK = re.compile(r"^CHECK\s+(\S+)\s+measured=(\S+)\s+reference=(\S+)\s+tolerance=(\S+)(\s+absolute)?\s*$")
CALL = re.compile(r"^(\w+)\((.*)\)$")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import contact_law  # noqa: E402  (the analytic references)


def reference_value(text):
    """A number, or NAME(key=number,...) evaluated by contact_law.NAME."""
    m = CALL.match(text)
    if not m:
        return float(text)
    function = getattr(contact_law, m.group(1), None)
    if function is None or m.group(1).startswith("_"):
        raise ValueError(f"contact_law has no function {m.group(1)}")
    kwargs = {}
    for item in filter(None, m.group(2).split(",")):
        key, value = item.split("=")
        kwargs[key] = float(value)
    value = float(function(**kwargs))
    if not math.isfinite(value):
        raise ValueError(f"{text} is {value}")
    return value


def mpi_prefix(np):
    if np <= 1:
        return []
    return ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(np)]


def read_dump(path):
    """A LIGGGHTS dump 'id x y z ...' as a list of snapshots, each {id: [x, y, z, ...]}."""
    snapshots, section = [], None
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM:"):
                section = line.split()[1]
                if section == "ATOMS":
                    snapshots.append({})
                continue
            if section == "ATOMS":
                values = line.split()
                snapshots[-1][int(values[0])] = [float(v) for v in values[1:]]
    return snapshots


def by_initial_position(snapshots):
    """Rows ordered by each atom's position in the first snapshot. create_atoms numbers
    atoms by processor, so ids differ between np = 1 and np = 2; positions do not."""
    first = snapshots[0]
    order = sorted(first, key=lambda i: tuple(round(c, 12) for c in first[i][:3]))
    return [[snap[i] for i in order] for snap in snapshots]


def compare_dumps(a, b, tolerance):
    if len(a) != len(b) or any(len(sa) != len(sb) for sa, sb in zip(a, b)):
        return "different numbers of snapshots or atoms", None
    worst, numbers, non_finite = 0.0, 0, 0
    for sa, sb in zip(by_initial_position(a), by_initial_position(b)):
        for ra, rb in zip(sa, sb):
            for x, y in zip(ra, rb):
                if not (math.isfinite(x) and math.isfinite(y)):
                    non_finite += 1   # max() would drop a NaN: NaN > x is false
                    continue
                worst = max(worst, abs(x - y))
                numbers += 1
    if non_finite:
        return f"{non_finite} values are not finite (NaN or inf)", None
    if numbers == 0:
        return "no numbers to compare", None
    return (None if worst <= tolerance else f"largest difference {worst:.3g} > {tolerance:g}"), (worst, numbers)


def same_matches(pattern, output_a, output_b):
    """(problem or None, the matches): both outputs must print the same non-empty list of
    the first group of pattern (--expect-same)."""
    found = [re.findall(pattern, output, re.MULTILINE) for output in (output_a, output_b)]
    if not found[0] and not found[1]:
        return f"neither run printed /{pattern}/", found[0]
    if found[0] != found[1]:
        return f"the runs printed /{pattern}/ as {found[0]} and {found[1]}, the same expected", found[0]
    return None, found[0]


def run_liggghts(binary, infile, np, variables, workdir, timeout):
    cmd = mpi_prefix(np) + [binary, "-in", os.path.basename(infile), "-log", "log.liggghts"]
    for name, value in variables:
        if CALL.match(value):
            value = repr(reference_value(value))
            print(f"-var {name} {value}")
        cmd += ["-var", name, value]
    # Support files (meshes, data) live beside the input.
    for f in os.listdir(os.path.dirname(os.path.abspath(infile))):
        src = os.path.join(os.path.dirname(os.path.abspath(infile)), f)
        if os.path.isfile(src):
            shutil.copy(src, workdir)
    proc = subprocess.run(cmd, cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, errors="replace", timeout=timeout)
    return proc.returncode, proc.stdout


def evaluate(output):
    checks, failures = 0, []
    for line in output.splitlines():
        m = CHECK.match(line.strip())
        if not m:
            continue
        checks += 1
        label, measured, tol = m.group(1), float(m.group(2)), float(m.group(4))
        try:
            reference = reference_value(m.group(3))
        except (ValueError, TypeError) as error:
            print(f"FAIL {label}: reference {m.group(3)}: {error}")
            failures.append(label)
            continue
        absolute = bool(m.group(5))
        err = abs(measured - reference) if absolute else abs(measured - reference) / max(abs(reference), 1e-300)
        ok = err <= tol
        print(f"{'PASS' if ok else 'FAIL'} {label}: measured={measured:.10g} reference={reference:.10g} "
              f"{'abs' if absolute else 'rel'}_error={err:.3g} tolerance={tol:g}")
        if not ok:
            failures.append(label)
    return checks, failures


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--liggghts", required=True)
    ap.add_argument("--input", required=True)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"))
    ap.add_argument("--expect-error")
    ap.add_argument("--allow-steps", action="store_true",
                    help="with --expect-error: the error may come after time stepping began")
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("--compare")
    ap.add_argument("--np-b", type=int)
    ap.add_argument("--var-b", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"))
    ap.add_argument("--tolerance", type=float, default=0.0)
    ap.add_argument("--expect-output", action="append", default=[], metavar="RE",
                    help="with --compare: the first run's output must match RE")
    ap.add_argument("--expect-output-b", action="append", default=[], metavar="RE",
                    help="with --compare: the second run's output must match RE")
    ap.add_argument("--expect-same", action="append", default=[], metavar="RE",
                    help="with --compare: both runs must print the same non-empty list of RE's first group")
    ap.add_argument("--expect-different", action="store_true",
                    help="the two runs must differ by more than --tolerance (a control for --compare)")
    args = ap.parse_args()

    if args.compare:
        dumps, outputs = [], []
        for np, variables, expected in ((args.np, args.var, args.expect_output),
                                        (args.np_b or args.np, args.var_b or args.var, args.expect_output_b)):
            with tempfile.TemporaryDirectory(prefix="liggghts-test-") as workdir:
                rc, output = run_liggghts(args.liggghts, args.input, np, variables, workdir, args.timeout)
                if rc != 0:
                    print(output[-5000:])
                    print(f"FAIL: LIGGGHTS exited with {rc} (np={np}, vars={variables})")
                    return 1
                dumps.append(read_dump(os.path.join(workdir, args.compare)))
                outputs.append(output)
            missing = [pattern for pattern in expected if not re.search(pattern, output, re.MULTILINE)]
            if missing:
                print(output[-3000:])
                print(f"FAIL: the run np={np} vars={variables} printed nothing matching /{missing[0]}/")
                print("0 passed, 1 failed")
                return 1
            print(f"run np={np} vars={variables}: {output.strip().splitlines()[-1] if output.strip() else ''}")
        for pattern in args.expect_same:
            problem, found = same_matches(pattern, outputs[0], outputs[1])
            if problem:
                print(f"FAIL: {problem}")
                print("0 passed, 1 failed")
                return 1
            print(f"both runs printed /{pattern}/ as {found}")
        problem, stats = compare_dumps(dumps[0], dumps[1], args.tolerance)
        if args.expect_different:
            if problem and stats is not None:
                print(f"PASS: the runs differ as they must ({problem})")
                print("1 passed, 0 failed")
                return 0
            print(f"FAIL: the runs were expected to differ by more than {args.tolerance:g}: {problem or 'they agree'}")
            print("0 passed, 1 failed")
            return 1
        if problem:
            print(f"FAIL: {args.compare} differs between the runs: {problem}")
            print("0 passed, 1 failed")
            return 1
        print(f"PASS: {stats[1]} numbers of {args.compare} agree, largest difference {stats[0]:.3g} "
              f"(tolerance {args.tolerance:g})")
        print("1 passed, 0 failed")
        return 0

    with tempfile.TemporaryDirectory(prefix="liggghts-test-") as workdir:
        rc, output = run_liggghts(args.liggghts, args.input, args.np, args.var, workdir, args.timeout)

    if args.expect_error:
        matched = re.search(args.expect_error, output)
        stepped = re.search(r"^Step\s", output, re.MULTILINE)
        print(output[-3000:])
        if rc == 0 or not matched or (stepped and not args.allow_steps):
            print(f"FAIL: expected a non-zero exit with output matching /{args.expect_error}/ before any "
                  f"time step; got exit {rc}, match={bool(matched)}, stepped={bool(stepped)}")
            return 1
        print(f"PASS: stopped with exit {rc} and /{args.expect_error}/")
        return 0

    if rc != 0:
        print(output[-5000:])
        print(f"FAIL: LIGGGHTS exited with {rc}")
        return 1
    checks, failures = evaluate(output)
    if checks == 0:
        print(output[-5000:])
        print("FAIL: the input printed no CHECK line")
        return 1
    print(f"{checks - len(failures)} passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
