"""cfdDemTimeline: how runs evolve in time, side by side (for instance one bed started packed
and started fluidized, issue 8 item 4): the pressure drop over the beads' weight per area
(means over --window s), the beads' mean height above the distributor with the heights below
which 5 % and 95 % of them lie (a bed lifted as a plug leaves the distributor: its 5 % height
rises with the rest; a bubbling bed's stays near the distributor), and their mean speed at
each particle snapshot; per run, the gas voidage averaged across the width against
height and time (a slug is a dark block that rises and falls, bubbles are light streaks
that climb) and gas-voidage snapshots at --at times, up to --zmax.

Writes ``timeline.png`` and ``timeline.json`` (the plotted series) into --out.
    cfdDemTimeline <run> [<run> ...] [--label name ...] [--window 0.01] [--at 0.3 0.7 1.1 1.5]
                   [--zmax 0.2] [--out folder]
A run is a case folder or its ``postProcessing/cfdDem.h5``.
"""
import argparse
import json
import os

import numpy as np

from .run import AnalysisInputError, load_run

DEFAULT_AT = (0.3, 0.7, 1.1, 1.5)


def window_means(time, values, window):
    """Means of ``values`` over consecutive windows of ``window`` s: (window centres, means)."""
    time, values = np.asarray(time, float), np.asarray(values, float)
    if time.size == 0:
        return np.array([]), np.array([])
    index = np.floor((time - time[0]) / window + 1e-9).astype(int)
    counts = np.bincount(index)
    sums = np.bincount(index, weights=values)
    filled = counts > 0
    centres = time[0] + (np.arange(len(counts)) + 0.5) * window
    return centres[filled], sums[filled] / counts[filled]


def run_timeline(run, window):
    """The series of one run (see the module's docstring)."""
    weight = run.bed_weight_per_area
    if weight is None:
        raise AnalysisInputError(run.path, "no bead count, diameter, density or domain extent in "
                                           "/parameters: the weight per area is unknown")
    t, dp = window_means(run.series_time, run.pressure_drop / weight, window)
    times, heights, bottoms, tops, speeds = [], [], [], [], []
    for k in range(len(run.snapshot_time)):
        if run.has_particles(k):
            p = run.particles(k)
            z = p.position[:, 2]
            times.append(p.time)
            heights.append(float(np.mean(z)))
            bottom, top = np.quantile(z, [0.05, 0.95])
            bottoms.append(float(bottom))
            tops.append(float(top))
            speeds.append(float(np.mean(np.linalg.norm(p.velocity, axis=1))))
    return {"pressure_drop_time": t.tolist(), "pressure_drop_over_weight": dp.tolist(),
            "particle_time": times, "mean_height": heights, "height_5": bottoms, "height_95": tops,
            "mean_speed": speeds, "weight_per_area": weight}


def nearest_snapshots(run, at):
    """For each time of ``at``, the index of the nearest gas snapshot."""
    return [int(np.argmin(np.abs(run.snapshot_time - t))) for t in at]


def plot(runs, labels, series, at, z_max, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n, m = len(runs), len(at)
    fig = plt.figure(figsize=(3.0 * 3 + 0.9 * m, 3.4 + 3.6 * n))
    # the colour bar has a column of its own, so that the last snapshot is as tall as the others
    grid = fig.add_gridspec(1 + n, 3 + m, width_ratios=[3.2, 3.2] + [0.9] * m + [0.12],
                            height_ratios=[1.0] + [1.2] * n)
    ax_dp = fig.add_subplot(grid[0, 0])
    ax_z = fig.add_subplot(grid[0, 1])
    ax_v = fig.add_subplot(grid[0, 2:])
    for label, s in zip(labels, series):
        ax_dp.plot(s["pressure_drop_time"], s["pressure_drop_over_weight"], label=label)
        line, = ax_z.plot(s["particle_time"], 1e3 * np.asarray(s["mean_height"]), label=label)
        ax_z.fill_between(s["particle_time"], 1e3 * np.asarray(s["height_5"]), 1e3 * np.asarray(s["height_95"]),
                          color=line.get_color(), alpha=0.2, lw=0)
        ax_v.plot(s["particle_time"], s["mean_speed"], label=label)
    ax_dp.axhline(1.0, color="k", lw=0.8)
    ax_dp.set_ylabel("pressure drop / weight")
    ax_z.set_ylabel("beads' height (mm): mean, 5-95 %")
    ax_v.set_ylabel("beads' mean speed (m/s)")
    for ax in (ax_dp, ax_z, ax_v):
        ax.set_xlabel("t (s)")
    ax_v.legend(fontsize=7)   # the same runs in all three
    style = dict(vmin=0.35, vmax=1.0, cmap="viridis", origin="lower")
    t_end = max(float(run.snapshot_time[-1]) for run in runs)
    for row, (run, label) in enumerate(zip(runs, labels), start=1):
        top = 1e3 * min(run.grid.z_edges[-1], z_max)
        # the width-averaged voidage against height and time: slugs and bubbles as streaks
        ax_map = fig.add_subplot(grid[row, 0:2])
        t = run.snapshot_time
        profile = run.voidage.mean(axis=2).T
        image = ax_map.imshow(profile, aspect="auto", extent=[t[0], t[-1], 1e3 * run.grid.z_edges[0],
                                                              1e3 * run.grid.z_edges[-1]], **style)
        ax_map.set_ylim(0, top)
        ax_map.set_xlim(0, t_end)
        ax_map.set_title(f"{label}: voidage averaged across the width", fontsize=8)
        ax_map.set_xlabel("t (s)", fontsize=7)
        ax_map.set_ylabel("z above the distributor (mm)", fontsize=7)
        extent = [0, 1e3 * run.width, 1e3 * run.grid.z_edges[0], 1e3 * run.grid.z_edges[-1]]
        for col, k in enumerate(nearest_snapshots(run, at)):
            ax = fig.add_subplot(grid[row, 2 + col])
            ax.imshow(run.voidage[k], extent=extent, aspect="equal", **style)
            ax.set_ylim(0, top)
            ax.set_title(f"{run.snapshot_time[k]:.2f} s", fontsize=7)
            ax.tick_params(labelsize=6)
            if col:
                ax.set_yticklabels([])
        fig.colorbar(image, cax=fig.add_subplot(grid[row, 2 + m]), label="gas voidage")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="cfdDemTimeline", description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", help="case folders or their cfdDem.h5")
    ap.add_argument("--label", nargs="+", help="one name per run (default: the folder names)")
    ap.add_argument("--window", type=float, default=0.01, help="pressure-drop means over this (s)")
    ap.add_argument("--at", type=float, nargs="+", default=list(DEFAULT_AT),
                    help="times of the voidage snapshots (s; the nearest written ones)")
    ap.add_argument("--zmax", type=float, default=0.2,
                    help="height (m above the distributor) shown in the voidage pictures")
    ap.add_argument("--out", default=".", help="output folder (default: here)")
    args = ap.parse_args(argv)
    labels = args.label or [os.path.basename(os.path.normpath(r)) for r in args.runs]
    if len(labels) != len(args.runs):
        ap.error(f"{len(args.runs)} runs but {len(labels)} labels")
    if args.window <= 0:
        ap.error(f"--window must be positive, not {args.window}")
    runs = [load_run(r) for r in args.runs]
    for run in runs:
        if len(run.snapshot_time) == 0:
            raise AnalysisInputError(run.path, "no gas snapshots")
    series = [run_timeline(run, args.window) for run in runs]
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "timeline.json"), "w") as f:
        json.dump({label: {"run": run.path, **s} for label, run, s in zip(labels, runs, series)},
                  f, indent=1)
    plot(runs, labels, series, args.at, args.zmax, os.path.join(args.out, "timeline.png"))
    print(f"cfdDemTimeline: wrote {os.path.join(args.out, 'timeline.png')} and timeline.json "
          f"({len(runs)} run(s))")
