#!/usr/bin/python3
"""Sets this DPMFoam case up as the bed of one of our runs (its HDF5 file): the beads of its
first snapshot (the settled bed) as DPMFoam's manual injection, their diameter and density,
the gas, the mesh above the distributor, U_g and the probe.
    setupFromRun.py <this case> <our case folder or .h5>
The values go into the lines marked "Allrun" (and the blockMeshDict's W T z0 H and cells)."""
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_PROJECT_DIR") or os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."), "postprocessing"))
from cfddem.run import load_run  # noqa: E402


def substitute(path, pattern, replacement):
    """Replace the one line of ``path`` that matches ``pattern`` (a regex with groups)."""
    with open(path) as f:
        text = f.read()
    new, n = re.subn(pattern, replacement, text, count=1, flags=re.MULTILINE)
    if n != 1:
        sys.exit(f"setupFromRun.py: {path}: no line matches {pattern!r}")
    with open(path, "w") as f:
        f.write(new)


def main(case, source):
    run = load_run(source)
    p = run.parameters
    beads = run.particles(0)
    d = 2.0 * float(np.mean(beads.radius))
    if np.ptp(beads.radius) > 1e-9 * d:
        sys.exit("setupFromRun.py: the beads are not of one size; DPMFoam's manualInjection "
                 "here takes one diameter")
    lo, hi = np.asarray(p["domainMin"], float), np.asarray(p["domainMax"], float)
    z0 = run.distributor_height
    columns, rows = len(run.grid.x), int(round((hi[2] - z0) / np.diff(run.grid.z_edges).mean()))

    # mesh coordinates again (the run's analysis coordinates are from the wall and plate)
    xyz = beads.position + np.array([run.x_origin, 0.0, z0])
    with open(os.path.join(case, "constant", "kinematicCloudPositions"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class vectorField; "
                "object kinematicCloudPositions; }\n\n")
        f.write(f"// the {len(xyz)} beads of {run.path} at t = {beads.time:g} s\n{len(xyz)}\n(\n")
        f.writelines(f"({x:.9g} {y:.9g} {z:.9g})\n" for x, y, z in xyz)
        f.write(")\n")

    cloud = os.path.join(case, "constant", "kinematicCloudProperties")
    substitute(cloud, r"^(\s*rho0\s+)\S+;", rf"\g<1>{p['particleDensity']:.6g};")
    substitute(cloud, r"^(\s*fixedValueDistribution \{ value )\S+;", rf"\g<1>{d:.6g};")
    substitute(cloud, r"^(\s*maxInteractionDistance\s+)\S+;", rf"\g<1>{d:.6g};")
    transport = os.path.join(case, "constant", "transportProperties")
    substitute(transport, r"^(rho\.air\s+)\S+;", rf"\g<1>{p['gasDensity']:.9g};")
    substitute(transport, r"^(nu\s+)\S+;", rf"\g<1>{p['gasViscosity'] / p['gasDensity']:.9g};")
    mesh = os.path.join(case, "system", "blockMeshDict")
    for key, value in (("W", hi[0] - lo[0]), ("T", hi[1] - lo[1]), ("z0", z0), ("H", hi[2])):
        substitute(mesh, rf"^({key}\s+)\S+;", rf"\g<1>{value:.9g};")
    substitute(mesh, r"\(\d+ 1 \d+\)", f"({columns} 1 {rows})")
    u = p["superficialVelocity"]
    substitute(os.path.join(case, "0", "U.air"), r"^(\s*inletVelocity\s+uniform )\([^)]*\);",
               rf"\g<1>(0 0 {u:.9g});")
    substitute(os.path.join(case, "0", "U.air"), r"^(\s*value\s+uniform )\([^)]*\);",
               rf"\g<1>(0 0 {u:.9g});")
    probe = " ".join(f"{c:.9g}" for c in p["probeLocation"])
    substitute(os.path.join(case, "system", "controlDict"), r"^(\s*probeLocations\s+)\(\([^)]*\)\);",
               rf"\g<1>(({probe}));")
    print(f"setupFromRun.py: {len(xyz)} beads of {d * 1e3:.4g} mm, {p['particleDensity']:.6g} kg/m3; "
          f"mesh {columns} x 1 x {rows} above z = {z0:g} m; U_g {u:g} m/s; probe ({probe}); "
          f"drag of our run: {p.get('dragModel')}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
