#!/usr/bin/python3
"""Checks a `cases/bubblingBed/Allrun -size ci` run (tests/cases/endToEnd): the HDF5 file
has a snapshot per 0.01 s and a series row per CFD step, the XDMF lists every snapshot, the
plots exist, and analysis.json holds every figure of SPEC section 6 with plausible values.
    checkEndToEnd.py <case>
"""
import json
import math
import os
import shutil
import sys

import h5py
import numpy as np

case = sys.argv[1]
failures = []


def check(label, ok, detail=""):
    print(f"CHECK {label}: {'PASS' if ok else 'FAIL'} {detail}")
    if not ok:
        failures.append(label)


def number(value):
    return isinstance(value, (int, float)) and math.isfinite(value)


h5 = os.path.join(case, "postProcessing", "cfdDem.h5")
with h5py.File(h5, "r") as f:
    steps = len(f["series/time"])
    snapshots = list(f["snapshots/time"][:])
    p = f["parameters"].attrs
    n, d, rho = p["nParticles"], p["particleDiameter"], p["particleDensity"]
    lo, hi = p["domainMin"], p["domainMax"]
    weight = n * rho * math.pi / 6 * d**3 * 9.81 / ((hi[0] - lo[0]) * (hi[1] - lo[1]))
    ids = f["snapshots/%06d/particles/id" % (len(snapshots) - 1)][:]
    with_particles = [k for k in range(len(snapshots)) if "particles" in f["snapshots/%06d" % k]]
    velocity = f["snapshots/%06d/particles/velocity" % with_particles[-1]]
    particle_interval = p["particleSnapshotInterval"]
    stored = (velocity.dtype, velocity.compression, velocity.shuffle, velocity.id.get_storage_size() / (n * 3 * 8))
    series_time, series_drop = f["series/time"][:], f["series/pressureDrop"][:]
    speeds = {snapshots[k]: np.linalg.norm(f["snapshots/%06d/particles/velocity" % k][:], axis=1).mean()
              for k in with_particles}
check("series rows: one per CFD step of 0.3 s", steps == 6000, f"{steps}")
check("snapshots every 0.01 s from 0 to 0.3 s", np.allclose(snapshots, np.arange(31) * 0.01), f"{len(snapshots)}")
check("particles with every other snapshot (particleSnapshotInterval 0.02 s)",
      with_particles == list(range(0, 31, 2)) and particle_interval == 0.02, f"{with_particles}")
check("every particle in the last snapshot", len(np.unique(ids)) == n == 4950, f"{len(np.unique(ids))} of {n}")
check("snapshots stored float32, shuffled and deflated, at most 0.6 of their float64 size",
      stored[:3] == (np.dtype("float32"), "gzip", True) and stored[3] < 0.6, f"{stored}")
xmf = open(os.path.join(case, "postProcessing", "cfdDem.xmf")).read()
check("XDMF lists every gas snapshot and every particle snapshot",
      xmf.count("<Time Value=") == len(snapshots) + len(with_particles), f"{xmf.count('<Time Value=')}")
check("XDMF particles as vertex cells", xmf.count('TopologyType="Polyvertex"') == len(with_particles) and
      xmf.count('NodesPerElement="1"') == len(with_particles))
log = open(os.path.join(case, "log.cfdDemFoam")).read()
check("the run prints its output's size at the start and at the end",
      "MB per simulated second" in log and "HDF5 output: 31 snapshots written (31 in the file)" in log)
# with ParaView the main job's snapshot; without it (the paraview test then skips) Allrun
# says so and goes on
if shutil.which("pvpython"):
    check("the ParaView snapshot of the main job", os.path.isfile(os.path.join(case, "postProcessing", "snapshot.png")))
else:
    said = "cfdDemSnapshot failed (ParaView missing?)" in open(os.path.join(case, "Allrun.out")).read()
    check("no pvpython: Allrun warns that the snapshot failed and goes on", said)

out = os.path.join(case, "postProcessing", "analysis")
plots = ["voidage_pdf", "solid_velocity", "bubble_diameter", "bubble_rise_velocity", "bubble_events",
         "pressure_spectrum", "bubble_snapshots"]
missing = [name for name in plots if not os.path.isfile(os.path.join(out, name + ".png"))]
check("the analysis plots", not missing, f"missing {missing}" if missing else "")
check("bed.png", os.path.isfile(os.path.join(case, "bed.png")))

a = json.load(open(os.path.join(out, "analysis.json")))
run = a["run"]
check("run parameters: H 0, U_g 0.6, Bo 0", run["hamaker_constant"] == 0 and
      abs(run["superficial_velocity"] - 0.6) < 1e-12 and run["bond_number"] == 0)
check("run parameters: the walls' H 0 (SPEC section 2, Walls: the default)",
      run.get("hamaker_wall") == 0 and run.get("hamaker_slot") == 0,
      f"hamaker_wall {run.get('hamaker_wall')}, hamaker_slot {run.get('hamaker_slot')}")
check("band scale = settled height / 0.085 m", 0.1 < run["band_scale"] < 0.2, f"{run['band_scale']}")
pdf = a["voidage_pdf"]
# the probe sits at 0.76 of the settled height (the paper's 0.065 of 0.085 m), near the top of
# this shallow, slugging bed: an emulsion peak, but a dilute one
check("A1 emulsion peak below the bubble peak", number(pdf["emulsion_peak_voidage"])
      and number(pdf["bubble_peak_voidage"]) and 0.35 < pdf["emulsion_peak_voidage"] < pdf["bubble_peak_voidage"],
      f"{pdf['emulsion_peak_voidage']} < {pdf['bubble_peak_voidage']}")
check("A1 bubble peak above the bubble threshold", number(pdf["bubble_peak_voidage"])
      and pdf["bubble_peak_voidage"] > 0.8, f"{pdf['bubble_peak_voidage']}")
check("A1 emulsion voidage", number(pdf["emulsion_voidage"]) and 0.35 < pdf["emulsion_voidage"] < 0.9,
      f"{pdf['emulsion_voidage']}")
v = a["solid_velocity"]
check("A2 20 x 80 grid", len(v["ux"]) == 80 and all(len(row) == 20 for row in v["ux"]))
# recomputed from the HDF5 particles: the mean |v| over the beads of the window's snapshots
in_window = [s for t, s in speeds.items() if v["window_start"] - 1e-9 <= t <= v["window_end"] + 1e-9]
recomputed = float(np.mean(in_window)) if in_window else float("nan")
check("A2 mean particle speed = mean |v| of the window's particle snapshots, 0.01-1 m/s",
      number(v["mean_particle_speed"]) and abs(v["mean_particle_speed"] / recomputed - 1) < 1e-5
      and 0.01 < recomputed < 1, f"{v['mean_particle_speed']} m/s, recomputed {recomputed} m/s "
      f"from {len(in_window)} snapshots")
bands = a["bubble_diameter"]["bands"]
check("A3 four bands", len(bands) == 4)
seen = [b for b in bands if b["n"] > 0]
check("A3 bubbles in at least two bands, diameters of mm to cm", len(seen) >= 2 and
      all(number(b["mean"]) and 0.002 < b["mean"] < 0.03 for b in seen), f"{[(b['n'], b['mean']) for b in bands]}")
rise = a["bubble_rise_velocity"]["bands"]
check("A4 two bands, a rise velocity in one at least", len(rise) == 2 and any(number(b["mean"]) for b in rise))
events = a["bubble_events"]
# A5: the frequencies are the counts over the tracked time, the tracked time the analysed
# 0.3 s between the first and last gas snapshot, and this bubbling bed's bubbles merge or
# split at least once in it
tracked = events["tracked_time"]
check("A5 tracked over the 0.3 s of gas snapshots", number(tracked) and abs(tracked - (snapshots[-1] - snapshots[0])) < 1e-6,
      f"{tracked} s")
check("A5 frequencies = counts / tracked time, ratio = coalescence / break-up frequency",
      number(tracked) and tracked > 0
      and abs(events["coalescence_frequency"] - events["coalescences"] / tracked) < 1e-9
      and abs(events["breakup_frequency"] - events["breakups"] / tracked) < 1e-9
      and (events["breakups"] == 0 or abs(events["frequency_ratio"] - events["coalescences"] / events["breakups"]) < 1e-9),
      f"{events['coalescences']} and {events['breakups']} in {tracked} s: {events['coalescence_frequency']}, "
      f"{events['breakup_frequency']} 1/s, ratio {events['frequency_ratio']}")
check("A5 at least one coalescence or break-up", events["coalescences"] + events["breakups"] >= 1,
      f"{events['coalescences']} + {events['breakups']}")
dp = a["pressure_drop"]
# A6 against a plain periodogram (numpy's FFT of the linearly detrended, Hann-windowed
# series): its highest bin from 1/T up, T = 0.3 s, within one bin (1/T) of A6's Welch peak
duration = series_time[-1] - series_time[0]
detrended = series_drop - np.polyval(np.polyfit(series_time, series_drop, 1), series_time)
power = np.abs(np.fft.rfft(detrended * np.hanning(detrended.size))) ** 2
bins = np.fft.rfftfreq(detrended.size, np.median(np.diff(series_time)))
resolved = bins >= (1 - 1e-6) / duration
periodogram_peak = float(bins[resolved][np.argmax(power[resolved])])
check("A6 the dominant frequency within a bin of the periodogram's peak",
      number(dp["dominant_frequency"]) and abs(dp["dominant_frequency"] - periodogram_peak) <= 1 / duration,
      f"{dp['dominant_frequency']} Hz, periodogram {periodogram_peak:.2f} Hz (bins of {1 / duration:.2f} Hz)")
check("mean pressure drop = bed weight per area within 10 %", abs(dp["mean"] / weight - 1) < 0.10,
      f"{dp['mean']:.1f} Pa against {weight:.1f} Pa")
budget = a.get("weight_budget") or {}
walls = budget.get("walls_carry", {})
check("the weight budget of the six walls' forces (postProcessing/demWallForces) closes within 2 %",
      sorted(walls) == ["ceiling", "floor", "xhi", "xlo", "yhi", "ylo"]
      and abs(budget.get("balance_residual", 1)) < 0.02,
      f"walls {budget.get('walls_carry_total')}, residual {budget.get('balance_residual')}")
sys.exit(1 if failures else 0)
