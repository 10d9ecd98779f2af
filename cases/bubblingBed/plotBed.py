#!/usr/bin/python3
"""Pictures of a cases/bubblingBed run: voidage snapshots at the write times (bubbles are the
light regions) and the bed pressure drop against time with the bed weight per area.
Writes bed.png and bed.json (the figures) in the case folder.
    plotBed.py [case]        (after Allrun)
"""
import json
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

case = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_PROJECT_DIR", os.path.join(case, "..", "..")),
                                "tests", "validation"))
import validation  # noqa: E402

RHO, G, DZ = 1.2, 9.81, 0.0024
mesh = open(os.path.join(case, "system", "blockMeshDict")).read()
nx, ny, nz = (int(v) for v in re.search(r"\((\d+) (\d+) (\d+)\) simpleGrading", mesh).groups())
times = sorted((float(d), d) for d in os.listdir(case)
               if re.fullmatch(r"[0-9.e-]+", d) and float(d) > 0 and os.path.isfile(os.path.join(case, d, "voidfraction")))
if not times:
    sys.exit(f"plotBed: no written times in {case}")
snaps = times[-6:]

t, p_in, area = validation.patch_average(case, "inletPressure")
_, p_out, _ = validation.patch_average(case, "outletPressure")
coupling = validation.read_columns(os.path.join(case, "postProcessing", "demCoupling", "0", "coupling.dat"))
t = np.array(t)
dp = RHO * (np.array(p_in) - np.array(p_out))
mass = coupling[-1][2]
weight = mass * G / area

fig = plt.figure(figsize=(2.2 * len(snaps) + 1, 7.5))
grid = fig.add_gridspec(2, len(snaps), height_ratios=[3, 1])
for k, (tk, name) in enumerate(snaps):
    eps = np.array(validation.internal_field(os.path.join(case, name, "voidfraction"))).reshape(nz, ny, nx)[:, 0, :]
    ax = fig.add_subplot(grid[0, k])
    im = ax.imshow(eps, origin="lower", cmap="viridis", vmin=0.35, vmax=1.0,
                   extent=[0, nx * DZ * 1e3, 0, nz * DZ * 1e3], aspect="equal")
    ax.set_title(f"t = {tk:g} s")
    ax.set_xlabel("x (mm)")
    if k == 0:
        ax.set_ylabel("z (mm)")
fig.colorbar(im, ax=fig.axes, shrink=0.6, label="voidage")
ax = fig.add_subplot(grid[1, :])
ax.plot(t, dp, lw=0.8, label="bed pressure drop")
ax.axhline(weight, color="k", ls="--", lw=0.8, label="particle weight / area")
ax.set_ylim(0, 2.5 * weight)
ax.set_xlabel("t (s)")
ax.set_ylabel("Pa")
ax.legend(loc="upper right")
fig.savefig(os.path.join(case, "bed.png"), dpi=110)

late = t >= 0.5 * t[-1]
summary = {"particles": int(coupling[-1][1]), "particleMass_kg": mass, "weightPerArea_Pa": weight,
           "meanPressureDrop_Pa": float(dp[late].mean()), "averagedFrom_s": float(0.5 * t[-1]),
           "endTime_s": float(t[-1]), "momentumImbalance": coupling[-1][13]}
json.dump(summary, open(os.path.join(case, "bed.json"), "w"), indent=2)
print(f"plotBed: {os.path.join(case, 'bed.png')}; mean pressure drop {summary['meanPressureDrop_Pa']:.1f} Pa,"
      f" weight/area {weight:.1f} Pa")
