"""The VALIDATION line of SPEC section 7 checks (issue: coupled CFD-DEM), shared by the
case scripts:  VALIDATION <name> measured=<x> reference=<y> rel_error=<e> tolerance=<t> PASS|FAIL
"""
import sys

results = []


def report(name, measured, reference, tolerance, rel_error=None):
    """Prints one VALIDATION line; rel_error defaults to |measured - reference| / |reference|."""
    if rel_error is None:
        rel_error = abs(measured - reference) / abs(reference)
    ok = rel_error <= tolerance
    print(f"VALIDATION {name} measured={measured:.6g} reference={reference:.6g} "
          f"rel_error={rel_error:.3g} tolerance={tolerance:g} {'PASS' if ok else 'FAIL'}", flush=True)
    results.append(ok)
    return ok


def exit_status():
    """0 when every check passed."""
    return 0 if results and all(results) else 1


def read_columns(path, comment="#"):
    """Rows of floats of a whitespace table, skipping comment lines."""
    rows = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line and not line.startswith(comment):
                rows.append([float(x) for x in line.replace("(", " ").replace(")", " ").split()])
    return rows


def fail(message):
    print(f"VALIDATION error: {message}", file=sys.stderr)
    sys.exit(1)
