"""Comparison of our run with a reference-solver run (docs/reference-format.md), the
``cfdDemCompare`` command. Both sides go through the same analyses of SPEC section 6:

- A1: voidage PDFs on the same bins; L1 distance = integral |p_ours - p_ref| d(voidage)
  (0 identical, 2 disjoint) and the peak shifts reference - ours.
- A2: both fields binned onto our 20 x 80 grid (a reference value goes to the cell holding its
  point; several in a cell are averaged); RMS of the vector difference and Pearson correlation
  of the components over the cells where both have particles.
- A3/A4: band means with 95 % CIs side by side, their difference and whether the CIs overlap.
- A5: counts, frequencies and ratios side by side. A6: dominant frequencies.

    cfdDemCompare <ours: case or .h5> <reference: folder or .h5> [--out DIR] [--start S]

--start drops both sides' series rows and bubbles before S s.
"""
import argparse
import os

import numpy as np

from . import bubbles as bubble_analysis
from .analyse import analyse_run, write_json
from .frequency import dominant_frequency
from .reference import read_reference, reference_from_analysis
from .run import add_run_options, load_run_of
from .solid_velocity import VelocityGrid, field_difference
from .statistics import intervals_overlap
from .voidage_pdf import analyse_voidage_pdf, l1_distance

FORMAT = "cfdDem-comparison-1"
UNITS = {
    "voidage_pdf.l1_distance": "- (integral |p_ours - p_ref| d voidage, 0..2)",
    "voidage_pdf.*_peak.ours/reference/shift": "- (voidage; shift = reference - ours)",
    "solid_velocity.rms_difference": "m/s", "solid_velocity.correlation": "-",
    "solid_velocity.n_cells": "cells of the 20 x 80 grid where both have particles",
    "bubble_diameter.bands[].centre": "m", "bubble_diameter.bands[].*.mean/ci95, difference": "m",
    "bubble_rise_velocity.bands[].centre": "m",
    "bubble_rise_velocity.bands[].*.mean/ci95, difference": "m/s",
    "bubble_events.*.coalescence_frequency/breakup_frequency": "1/s",
    "bubble_events.*.tracked_time": "s",
    "pressure_drop.*_dominant_frequency, difference": "Hz",
    "pressure_drop.*_mean": "Pa (mean of the series)", "pressure_drop.mean_ratio": "- (reference / ours)",
}


def _tables_to_bubble_tables(data):
    t = bubble_analysis.BubbleTables()
    if data.has("bubbles"):
        b = data.tables["bubbles"]
        t.time, t.x, t.z, t.diameter = b["time"], b["x"], b["z"], b["diameter"]
    if data.has("bubble_rise"):
        r = data.tables["bubble_rise"]
        t.rise_time, t.rise_z, t.rise_velocity = r["time"], r["z"], r["rise_velocity"]
    if data.has("bubble_events"):
        e = data.tables["bubble_events"]
        t.interval_start, t.interval_end = e["start"], e["end"]
        t.coalescences, t.breakups = e["coalescences"], e["breakups"]
    return t


def analyse_tables(data, grid, band_scale=1.0):
    """The analyses of a :class:`ReferenceData` (ours or the reference): a dict."""
    result = {}
    if data.has("probe_voidage"):
        result["pdf"] = analyse_voidage_pdf(data.tables["probe_voidage"]["voidage"])
    if data.has("solid_velocity"):
        v = data.tables["solid_velocity"]
        mean, _ = grid.bin_mean(v["x"], v["z"], np.stack([v["ux"], v["uz"]], axis=1))
        result["velocity"] = (mean[..., 0], mean[..., 1])
    tables = _tables_to_bubble_tables(data)
    if data.has("bubbles"):
        result["diameter"] = bubble_analysis.diameter_statistics(tables, band_scale)
    if data.has("bubble_rise"):
        result["rise"] = bubble_analysis.rise_statistics(tables, band_scale)
    if data.has("bubble_events"):
        result["events"] = bubble_analysis.event_statistics(tables)
    if data.has("pressure_drop"):
        p = data.tables["pressure_drop"]
        result["spectrum"] = dominant_frequency(p["time"], p["pressure_drop"])
        result["pressure_mean"] = float(np.mean(p["pressure_drop"])) if len(p["pressure_drop"]) else None
        result["pressure_series"] = (np.asarray(p["time"]), np.asarray(p["pressure_drop"]))
    return result


def _peak(ours, reference):
    shift = None if ours is None or reference is None else reference - ours
    return {"ours": ours, "reference": reference, "shift": shift}


def _bands_side_by_side(ours, reference):
    out = []
    for a, b in zip(ours, reference):
        difference = None if a["mean"] is None or b["mean"] is None else b["mean"] - a["mean"]
        out.append({"centre": a["centre"], "low": a["low"], "high": a["high"],
                    "ours": {k: a[k] for k in ("n", "mean", "ci95")},
                    "reference": {k: b[k] for k in ("n", "mean", "ci95")},
                    "difference": difference, "ci_overlap": intervals_overlap(a, b)})
    return out


def compare_data(ours, reference, width, band_scale=1.0):
    """Comparison of two :class:`ReferenceData`: (summary dict, per-side analyses); both sides'
    bubble statistics in the same bands."""
    grid = VelocityGrid.for_width(width)
    a, b = analyse_tables(ours, grid, band_scale), analyse_tables(reference, grid, band_scale)
    summary = {"format": FORMAT, "ours": ours.source, "reference": reference.source, "grid_width": width}
    missing = []

    def both(key):
        if key in a and key in b:
            return True
        missing.append(key)
        return False

    summary["voidage_pdf"] = None
    if both("pdf"):
        summary["voidage_pdf"] = {"l1_distance": l1_distance(a["pdf"], b["pdf"]),
                                  "emulsion_peak": _peak(a["pdf"].emulsion_peak, b["pdf"].emulsion_peak),
                                  "bubble_peak": _peak(a["pdf"].bubble_peak, b["pdf"].bubble_peak)}
    summary["solid_velocity"] = None
    if both("velocity"):
        rms, correlation, n = field_difference(*a["velocity"], *b["velocity"])
        summary["solid_velocity"] = {"rms_difference": rms, "correlation": correlation, "n_cells": n}
    summary["bubble_diameter"] = {"bands": _bands_side_by_side(a["diameter"], b["diameter"])} \
        if both("diameter") else None
    summary["bubble_rise_velocity"] = {"bands": _bands_side_by_side(a["rise"], b["rise"])} \
        if both("rise") else None
    summary["bubble_events"] = {"ours": a["events"], "reference": b["events"]} if both("events") else None
    summary["pressure_drop"] = None
    if both("spectrum"):
        fa, fb = a["spectrum"].dominant_frequency, b["spectrum"].dominant_frequency
        ma, mb = a["pressure_mean"], b["pressure_mean"]
        summary["pressure_drop"] = {"ours_dominant_frequency": fa, "reference_dominant_frequency": fb,
                                    "difference": None if fa is None or fb is None else fb - fa,
                                    "ours_mean": ma, "reference_mean": mb,
                                    "mean_ratio": None if ma is None or mb is None or ma == 0 else mb / ma}
    summary["not_compared"] = missing
    summary["units"] = UNITS
    return summary, (a, b, grid)


def comparison_plots(sides, out_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from .plots import plot_bands
    a, b, grid = sides
    paths = []

    def save(fig, name):
        fig.tight_layout()
        paths.append(os.path.join(out_dir, name))
        fig.savefig(paths[-1], dpi=110)
        plt.close(fig)

    def both_lines(curve, xlabel, ylabel, name, width=5, **style):
        """Ours and the reference's curve(side) = (x, y) in one figure."""
        fig, ax = plt.subplots(figsize=(width, 3.5))
        for side, label in ((a, "ours"), (b, "reference")):
            ax.plot(*curve(side), label=label, **style)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.legend()
        save(fig, name)

    if "pdf" in a and "pdf" in b:
        both_lines(lambda side: (side["pdf"].bin_centres, side["pdf"].density), "voidage [-]",
                   "probability density [-]", "compare_voidage_pdf.png")
    if "velocity" in a and "velocity" in b:
        fig, axes = plt.subplots(1, 2, figsize=(7, 7), sharey=True)
        xx, zz = np.meshgrid(grid.x, grid.z)
        for ax, side, label in ((axes[0], a, "ours"), (axes[1], b, "reference")):
            ux, uz = side["velocity"]
            ok = np.isfinite(ux) & np.isfinite(uz)
            ax.quiver(100 * xx[ok], 100 * zz[ok], ux[ok], uz[ok], angles="xy")
            ax.set_title(label)
            ax.set_xlabel("x [cm]")
            ax.set_aspect("equal")
        axes[0].set_ylabel("height above distributor [cm]")
        save(fig, "compare_solid_velocity.png")
    if "pressure_series" in a and "pressure_series" in b:
        both_lines(lambda side: side["pressure_series"], "time [s]", "pressure drop [Pa]",
                   "compare_pressure_drop.png", width=6, lw=0.8)
    for key, ylabel, scale, name in (("diameter", "bubble diameter [cm]", 100.0, "compare_bubble_diameter.png"),
                                     ("rise", "bubble rise velocity [m/s]", 1.0, "compare_bubble_rise_velocity.png")):
        if key in a and key in b:
            fig, ax = plt.subplots(figsize=(5, 3.5))
            plot_bands(ax, a[key], scale, label="ours", offset=-0.2)
            plot_bands(ax, b[key], scale, label="reference", offset=0.2)
            ax.set_ylabel(ylabel)
            ax.legend()
            save(fig, name)
    return paths


def human_summary(summary):
    lines = []
    pdf = summary["voidage_pdf"]
    if pdf:
        lines.append(f"A1 voidage PDF L1 distance {pdf['l1_distance']:.4g}; emulsion peak shift "
                     f"{pdf['emulsion_peak']['shift']}, bubble peak shift {pdf['bubble_peak']['shift']}")
    vel = summary["solid_velocity"]
    if vel:
        lines.append(f"A2 solid velocity RMS difference {vel['rms_difference']} m/s, correlation "
                     f"{vel['correlation']} over {vel['n_cells']} cells")
    for key, unit in (("bubble_diameter", "m"), ("bubble_rise_velocity", "m/s")):
        if summary[key]:
            for band in summary[key]["bands"]:
                lines.append(f"{key} at {100 * band['centre']:.1f} cm: ours {band['ours']['mean']} "
                             f"+- {band['ours']['ci95']}, reference {band['reference']['mean']} "
                             f"+- {band['reference']['ci95']} {unit}; CIs overlap: {band['ci_overlap']}")
    if summary["bubble_events"]:
        lines.append(f"A5 frequency ratio: ours {summary['bubble_events']['ours']['frequency_ratio']}, "
                     f"reference {summary['bubble_events']['reference']['frequency_ratio']}")
    if summary["pressure_drop"]:
        p = summary["pressure_drop"]
        lines.append(f"A6 dominant frequency: ours {p['ours_dominant_frequency']} Hz, reference "
                     f"{p['reference_dominant_frequency']} Hz; mean pressure drop: ours {p['ours_mean']} Pa, "
                     f"reference {p['reference_mean']} Pa (ratio {p['mean_ratio']})")
    if summary["not_compared"]:
        lines.append("not compared (missing on one side): " + ", ".join(summary["not_compared"]))
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="cfdDemCompare", description="compare our run with a "
                                     "reference-solver run (docs/reference-format.md)")
    parser.add_argument("ours", help="case folder or .h5 file of our run")
    parser.add_argument("reference", help="reference run: folder of CSV files or one .h5 file")
    parser.add_argument("--out", help="output folder (default <ours>/postProcessing/comparison)")
    add_run_options(parser)
    args = parser.parse_args(argv)
    reference = read_reference(args.reference).from_time(args.start)  # both sides from --start
    run = load_run_of(args, args.ours)
    ours = reference_from_analysis(analyse_run(run, args.window, args.start))
    summary, sides = compare_data(ours, reference, run.width, run.band_scale)
    if args.out:
        out_dir = args.out
    elif os.path.isdir(args.ours):
        out_dir = os.path.join(args.ours, "postProcessing", "comparison")
    else:
        out_dir = os.path.join(os.path.dirname(os.path.abspath(args.ours)), "comparison")
    os.makedirs(out_dir, exist_ok=True)
    write_json(summary, os.path.join(out_dir, "comparison.json"))
    comparison_plots(sides, out_dir)
    print(human_summary(summary))
    print(f"wrote {os.path.join(out_dir, 'comparison.json')} and the plots")
    return 0
