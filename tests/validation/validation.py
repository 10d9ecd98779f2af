"""The VALIDATION line of SPEC section 7 checks (issue: coupled CFD-DEM), shared by the
case scripts:  VALIDATION <name> measured=<x> reference=<y> rel_error=<e> tolerance=<t> PASS|FAIL
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "postprocessing"))
from cfddem.restart_tables import restart_tables  # noqa: E402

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


def momentum_imbalance(row):
    """V7's momentum balance at one coupling step, from the impulses (N s) the coupling log
    (postProcessing/demCoupling/<t>/coupling.dat) sums, not from its own imbalance column: the
    gas's taken (columns 4-6) less its pending (7-9) is what the particles were given
    (10-12); |taken - pending - given| / |taken|, 0 where nothing was taken."""
    residual = [a - b - c for a, b, c in zip(row[4:7], row[7:10], row[10:13])]
    taken = sum(x * x for x in row[4:7]) ** 0.5
    return (sum(x * x for x in residual) ** 0.5 / taken) if taken > 0 else 0.0


def largest(values):
    """The largest of values, NaN where any is NaN: Python's max() drops a NaN that is not
    first (NaN > x is false), and a check on a NaN must fail, not pass on the rest."""
    values = list(values)
    if any(v != v for v in values):
        return float("nan")
    return max(values)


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


def function_object_rows(case, name, file):
    """Rows of a function object's table, postProcessing/<name>/<start time>/<file>, over all
    its start times as one series (a resumed run's: cfddem.restart_tables). Returns (rows,
    the first table's path)."""
    base = os.path.join(case, "postProcessing", name)
    tables = restart_tables(base, file)
    if not tables:
        fail(f"{base}: no <start time>/{file}")
    rows = [r for path, until in tables for r in read_columns(path) if r[0] <= until]
    return rows, tables[0][0]


def patch_average(case, name):
    """(times, values, area) of the surfaceFieldValue areaAverage(p) function object `name`
    (postProcessing/<name>/<start time>/surfaceFieldValue.dat, over restarts)."""
    rows, first = function_object_rows(case, name, "surfaceFieldValue.dat")
    with open(first) as f:
        area = next(float(line.split(":")[1]) for line in f if line.startswith("# Area"))
    return [r[0] for r in rows], [r[1] for r in rows], area


def fail(message):
    print(f"VALIDATION error: {message}", file=sys.stderr)
    sys.exit(1)


def _vectors(body, n):
    """The first n "(x y z)" of an OpenFOAM ascii list's body, as tuples of floats."""
    import re
    num = r"([^\s()]+)"
    rows = re.findall(r"\(\s*" + num + r"\s+" + num + r"\s+" + num + r"\s*\)", body)[:n]
    return [tuple(float(c) for c in r) for r in rows]


def internal_field(path, kind="scalar"):
    """Cell values of an OpenFOAM ascii volScalarField (a list of floats) or, with
    kind="vector", of a volVectorField (a list of (x, y, z))."""
    import re
    with open(path) as f:
        text = f.read()
    m = re.search(r"internalField\s+nonuniform\s+List<" + kind + r">\s*(\d+)\s*\(", text)
    if not m:
        if re.search(r"internalField\s+uniform\s", text):
            fail(f"{path}: uniform internalField; cannot tell the cells apart")
        fail(f"{path}: no ascii internalField of {kind}s")
    n = int(m.group(1))
    body = text[m.end():]
    if kind == "scalar":
        return [float(v) for v in body.split(")")[0].split()[:n]]
    return _vectors(body, n)


def internal_faces(case):
    """{(owner, neighbour): (face index, area)} of the internal faces of a case's ascii
    constant/polyMesh (quadrilaterals: the area of the mean of its two diagonals' cross)."""
    import os
    import re

    def read(name):
        with open(os.path.join(case, "constant", "polyMesh", name)) as f:
            text = f.read()
        m = re.search(r"\n(\d+)\s*\(", text)
        if not m:
            fail(f"{case}: constant/polyMesh/{name} is not an ascii list")
        return text[m.end():], int(m.group(1))

    def labels(name):
        body, n = read(name)
        return [int(v) for v in body.split(")")[0].split()[:n]]

    owner, neighbour = labels("owner"), labels("neighbour")
    points = _vectors(*read("points"))
    body, _ = read("faces")
    faces = [[int(v) for v in m.split()] for m in re.findall(r"\d+\(([^)]*)\)", body)[:len(neighbour)]]

    def area(face):
        a, b, c, d = (points[i] for i in face)
        u = [c[k] - a[k] for k in range(3)]
        v = [d[k] - b[k] for k in range(3)]
        cross = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        return 0.5 * sum(x * x for x in cross) ** 0.5

    return {(owner[f], neighbour[f]): (f, area(faces[f])) for f in range(len(neighbour))}


def latest_time(case):
    """The latest time folder of a case (not 0)."""
    import os
    times = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        if t > 0 and os.path.isdir(os.path.join(case, name)):
            times.append((t, name))
    if not times:
        fail(f"{case}: no time folder written")
    return max(times)[1]


def layer_means(values, cells_per_layer):
    """Means over each horizontal layer of cells (blockMesh numbers x, then y, then z)."""
    n = cells_per_layer
    return [sum(values[k * n:(k + 1) * n]) / n for k in range(len(values) // n)]


def packed_layers(layer_voidage):
    """(k1, k2): the packed bed's interior layers, one above its first layer (eps < 0.6) to
    one below its last full one (the layer under the first with eps > 0.5), away from the
    distributor and surface cells, whose cell-centre gradients mix bed and free gas."""
    E = layer_voidage
    bottom = next(k for k in range(len(E)) if E[k] < 0.6)
    top = next(k for k in range(bottom, len(E)) if E[k] > 0.5) - 1
    if top - bottom < 5:
        fail(f"the bed has too few layers of cells ({bottom}..{top})")
    return bottom + 1, top - 1


def transport_properties(case):
    """(rho [kg/m^3], mu [Pa s]) of a case's constant/transportProperties."""
    import re
    with open(os.path.join(case, "constant", "transportProperties")) as f:
        text = f.read()
    rho = float(re.search(r"^rho\s+([^;]+);", text, re.M).group(1))
    nu = float(re.search(r"^nu\s+([^;]+);", text, re.M).group(1))
    return rho, rho * nu
