#!/usr/bin/python3
"""Plots the column collapse of Allrun: final particle positions of the non-cohesive and the
cohesive run side by side, and the runout (front position) and height against time.
Writes a PNG and a JSON with the figures it shows.

Usage: plotColumns.py A.dump B.dump [--out columnCollapse.png]
"""
import argparse
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

DIAMETER = 580e-6


def read_snapshots(path):
    """LIGGGHTS custom dump 'id x y z vx vy vz' -> list of (time step, array[N, 7])."""
    if not os.path.isfile(path):
        sys.exit(f"error: {path}: no such dump file (did the run finish?)")
    snapshots = []
    with open(path) as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            rows = np.array([l.split() for l in lines[i + 9:i + 9 + n]], dtype=float)
            if rows.shape != (n, 7):
                sys.exit(f"error: {path}: snapshot at step {step} is truncated or has wrong columns")
            snapshots.append((step, rows))
            i += 9 + n
        else:
            i += 1
    if not snapshots:
        sys.exit(f"error: {path}: no snapshot found")
    return snapshots


def front_and_height(rows):
    """Runout: the 99th percentile of x + radius; height: the 99th percentile of z + radius
    (percentiles, so that a few bouncing beads do not define the deposit)."""
    return (float(np.percentile(rows[:, 1], 99)) + DIAMETER / 2,
            float(np.percentile(rows[:, 3], 99)) + DIAMETER / 2)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dumps", nargs=2)
    ap.add_argument("--out", default="columnCollapse.png")
    args = ap.parse_args()

    runs = {}
    for path in args.dumps:
        name = os.path.splitext(os.path.basename(path))[0]
        runs[name] = read_snapshots(path)

    fig = plt.figure(figsize=(15, 7))
    grid = fig.add_gridspec(2, 2, height_ratios=[1.3, 1])
    summary = {}
    for k, (name, snaps) in enumerate(runs.items()):
        ax = fig.add_subplot(grid[0, k])
        first = snaps[0][1]
        last_step, last = snaps[-1]
        order = np.argsort(first[:, 0])
        z0 = dict(zip(first[order, 0], first[order, 3]))
        colour = np.array([z0[i] for i in last[:, 0]]) * 1e3
        sc = ax.scatter(last[:, 1] * 1e3, last[:, 3] * 1e3, c=colour, s=2, cmap="viridis")
        x0, h0 = front_and_height(first)
        ax.plot([0, x0 * 1e3, x0 * 1e3], [h0 * 1e3, h0 * 1e3, 0], "k--", lw=1, label="initial column")
        x1, h1 = front_and_height(last)
        ax.set_title(f"{name}: after {last_step * 5e-6:.2f} s, runout {x1 * 1e3:.1f} mm, height {h1 * 1e3:.1f} mm")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("z (mm)")
        ax.set_aspect("equal")
        ax.set_xlim(0, 100)
        ax.set_ylim(0, 30)
        ax.legend(loc="upper right")
        fig.colorbar(sc, ax=ax, label="initial height (mm)", shrink=0.7)
        summary[name] = {"particles": int(len(last)), "time_s": last_step * 5e-6,
                         "initial_runout_m": x0, "initial_height_m": h0,
                         "final_runout_m": x1, "final_height_m": h1,
                         "runout_gain_over_initial_width": (x1 - x0) / x0}

    ax = fig.add_subplot(grid[1, :])
    for name, snaps in runs.items():
        t = np.array([s * 5e-6 for s, _ in snaps])
        fh = np.array([front_and_height(r) for _, r in snaps])
        ax.plot(t, fh[:, 0] * 1e3, "-", label=f"{name} runout")
        ax.plot(t, fh[:, 1] * 1e3, "--", label=f"{name} height")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("mm")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.suptitle("Column collapse of 580 um sugar beads: van der Waals cohesion (cohesion vdw) holds the column")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    with open(os.path.splitext(args.out)[0] + ".json", "w") as f:
        json.dump(summary, f, indent=2)
    for name, s in summary.items():
        print(f"{name}: runout {s['final_runout_m'] * 1e3:.2f} mm (initial {s['initial_runout_m'] * 1e3:.2f}), "
              f"height {s['final_height_m'] * 1e3:.2f} mm (initial {s['initial_height_m'] * 1e3:.2f})")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
