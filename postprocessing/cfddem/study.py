"""Plots of a parameter study (the paper's Figures 5, 6, 8 and 10), ``cfdDemStudyPlots``.

A study folder holds one sub-folder per run, each with ``postProcessing/analysis/analysis.json``
(from ``cfdDemAnalyse``) or with the run's HDF5 file (``postProcessing/cfdDem.h5`` or a
``*.h5`` in the folder), which is analysed first. Every run is placed by its Hamaker constant
H, superficial velocity U_g and Bond number (SPEC section 2, from ``analysis.json``'s ``run``).

- Figure 5: voidage PDFs for each H at one U_g (default 0.9 m/s, else the highest present).
- Figure 6: coalescence / break-up frequency ratio against Bo (default U_g 0.7 m/s).
- Figure 8: bubble diameter in the four bands against Bo with 95 % CI (default 0.9 m/s).
- Figure 10: rise velocity in the two bands against Bo (default 0.9 m/s).
- Emulsion voidage and mean particle speed against Bo, one line per U_g.
- A6: each run's pressure-drop spectrum at one U_g (default 0.9 m/s) below 20 Hz, its dominant
  frequency marked, beside Table 4's 7.62 and 7.8 Hz (a run whose analysis.json predates the
  spectrum's keeping, 2026-12-23, is named instead of drawn).
``--U`` picks the velocity of Figures 5, 6, 8, 10 and A6; where the preferred one is absent the highest
present is used. ``study.json`` has the table of runs.

``--table`` prints the table in Markdown too (the window analysed, pressure drop over the
beads' weight, mean speed, emulsion peak, bubble size and rise per band with 95 % CIs, event
counts). An analysis.json of before the bed's weight was recorded is analysed again from its
run's HDF5 file. A run analysed here starts at ``--from`` where given, else at its start (as
Allrun's own analysis). Runs analysed over different windows (one re-analysed after its
start-up, one still running) are named in a warning: their figures are not alike.

``--trends`` takes each run's time series from its analysis.json (``trend_series``), so a
folder of analysis.json files alone makes the study (an archive: no HDF5 files needed); a
run whose series start after ``--from`` is read from its HDF5 file.

    cfdDemStudyPlots <study folder> [--U M_PER_S] [--out DIR] [--table] [--trends] [--from S]
"""
import argparse
import glob
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .analyse import analyse_to_folder, write_json  # noqa: E402
from .run import AnalysisInputError, RUN_FILE_IN_CASE, load_run  # noqa: E402
from .trends import (format_bands, markdown_trends, ratio_interval, run_trends, trend_points,  # noqa: E402
                     trend_series)

ANALYSIS_IN_RUN = os.path.join("postProcessing", "analysis", "analysis.json")
PREFERRED_VELOCITY = {"figure5": 0.9, "figure6": 0.7, "figure8": 0.9, "figure10": 0.9, "a6": 0.9}
TABLE4_FREQUENCY = (7.62, 7.8)   # Hz at H = 0 and 3.6e-19 J, the paper's Table 4 (2D simulation)
SPECTRUM_PLOT_MAX = 20.0         # Hz


def collect_runs(study, start_time=0.0):
    """(sub-folder name, analysis summary) of each run of the study folder; a run without a
    usable analysis.json is analysed from ``start_time``."""
    if not os.path.isdir(study):
        raise AnalysisInputError(study, "no such study folder")
    runs = []
    for name in sorted(os.listdir(study)):
        folder = os.path.join(study, name)
        if not os.path.isdir(folder):
            continue
        json_path = os.path.join(folder, ANALYSIS_IN_RUN)
        h5 = os.path.join(folder, RUN_FILE_IN_CASE)
        candidates = [h5] if os.path.isfile(h5) else sorted(glob.glob(os.path.join(folder, "*.h5")))
        summary = _read_summary(json_path)
        # analysed again where missing, or written before the bed's weight was kept
        if candidates and (summary is None or "bed_weight_per_area" not in summary.get("run", {})):
            analyse_to_folder(candidates[0], os.path.dirname(json_path), start_time=start_time,
                              plots=False)
            summary = _read_summary(json_path)
        elif summary is None and not os.path.isfile(json_path):
            continue
        if summary is None or "run" not in summary:
            raise AnalysisInputError(json_path, "not an analysis.json of cfdDemAnalyse")
        run = summary["run"]
        for section in ("voidage_pdf", "solid_velocity", "bubble_diameter", "bubble_rise_velocity",
                        "bubble_events", "pressure_drop"):
            if section not in summary:
                raise AnalysisInputError(json_path, f"has no '{section}' section (rerun cfdDemAnalyse)")
        for key in ("hamaker_constant", "superficial_velocity", "bond_number"):
            if run.get(key) is None:
                raise AnalysisInputError(json_path, f"run.{key} is missing (the run's HDF5 "
                                                    "/parameters lack it)")
        runs.append((name, summary))
    if not runs:
        raise AnalysisInputError(study, "no run sub-folders with analysis.json or a .h5 file")
    return runs


def _read_summary(json_path):
    """The analysis.json's content; None where it is missing or not JSON."""
    try:
        with open(json_path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def pick_velocity(runs, preferred):
    """``preferred`` if some run has it (to 1e-6 m/s), else the highest present."""
    velocities = sorted({round(s["run"]["superficial_velocity"], 6) for _, s in runs})
    for u in velocities:
        if abs(u - preferred) < 1e-6:
            return u
    return velocities[-1]


def at_velocity(runs, u):
    chosen = [s for _, s in runs if abs(s["run"]["superficial_velocity"] - u) < 1e-6]
    return sorted(chosen, key=lambda s: s["run"]["bond_number"])


def study_table(runs):
    table = []
    for name, s in runs:
        run = s["run"]
        table.append({
            "run": name, "hamaker_constant": run["hamaker_constant"],
            "hamaker_slot": run.get("hamaker_slot"), "hamaker_wall": run.get("hamaker_wall"),
            "superficial_velocity": run["superficial_velocity"], "bond_number": run["bond_number"],
            "analysed_from": run.get("start_time"), "analysed_to": run.get("end_time"),
            "normal_stiffness": run.get("normal_stiffness"), "friction_limit": run.get("friction_limit"),
            "real_stiffness": run.get("real_stiffness"),
            "bond_number_effective": run.get("bond_number_effective"),
            "emulsion_voidage": s["voidage_pdf"]["emulsion_voidage"],
            "bubble_peak_voidage": s["voidage_pdf"]["bubble_peak_voidage"],
            "mean_particle_speed": s["solid_velocity"]["mean_particle_speed"],
            "bubble_diameter": [{k: b[k] for k in ("centre", "n", "mean", "ci95")}
                                for b in s["bubble_diameter"]["bands"]],
            "bubble_rise_velocity": [{k: b[k] for k in ("centre", "n", "mean", "ci95")}
                                     for b in s["bubble_rise_velocity"]["bands"]],
            "pressure_drop_over_weight": s["pressure_drop"].get("over_weight"),
            "walls_carry": (s.get("weight_budget") or {}).get("walls_carry_total"),
            "coalescences": s["bubble_events"]["coalescences"],
            "breakups": s["bubble_events"]["breakups"],
            "coalescence_frequency": s["bubble_events"]["coalescence_frequency"],
            "breakup_frequency": s["bubble_events"]["breakup_frequency"],
            "frequency_ratio": s["bubble_events"]["frequency_ratio"],
            "dominant_frequency": s["pressure_drop"]["dominant_frequency"]})
    return table


def markdown_table(table):
    """The study's table for a README: per run (by U_g, then Bo) the window analysed, the
    pressure drop over the weight and the share the walls carry, the mean speed, the emulsion
    peak, the bubble diameter and rise velocity per band (mean +- 95 % CI) and the coalescence
    and break-up counts."""
    def value(x, scale=1.0, spec=".3g"):
        return "-" if x is None else format(x * scale, spec)

    lines = ["| run | Bo | U_g (m/s) | analysed (s) | pressure drop / W | walls carry / W | "
             "mean speed (m/s) | emulsion peak | D per band (mm, 95 % CI) | rise per band (m/s) | "
             "coal. / break-ups |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for row in sorted(table, key=lambda r: (r["superficial_velocity"], r["bond_number"])):
        lines.append(
            f"| {row['run']} | {row['bond_number']:.0f} | {row['superficial_velocity']:.2f} | "
            f"{analysed_window(row)} | "
            f"{value(row['pressure_drop_over_weight'], spec='.2f')} | "
            f"{value(row['walls_carry'], spec='.3f')} | "
            f"{value(row['mean_particle_speed'], spec='.3f')} | "
            f"{value(row['emulsion_voidage'], spec='.2f')} | "
            f"{format_bands(row['bubble_diameter'], 1e3, '.1f')} | "
            f"{format_bands(row['bubble_rise_velocity'], 1.0, '.2f')} | "
            f"{row['coalescences']} / {row['breakups']} |")
    return "\n".join(lines)


def analysed_window(row):
    """The run's analysed window as ``from-to`` in s (``-`` where the analysis.json predates it)."""
    if row["analysed_from"] is None or row["analysed_to"] is None:
        return "-"
    return f"{row['analysed_from']:.3g}-{row['analysed_to']:.3g}"


def mixed_windows_warning(table):
    """A warning naming every run's window where the runs were analysed over different windows
    (to 1 ms); None where they share one."""
    windows = {tuple(None if t is None else round(t, 3) for t in (row["analysed_from"], row["analysed_to"]))
               for row in table}
    if len(windows) < 2:
        return None
    named = ", ".join(f"{row['run']} {analysed_window(row)} s" for row in table)
    return (f"cfdDemStudyPlots: warning: the runs were analysed over different windows ({named}); "
            "their figures compare unlike spans (a run still running, or one analysed with another "
            "--start: cfdDemAnalyse <run> --start <s> gives them one)")


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _band_plot(summaries, key, scale, ylabel, title, path):
    fig, ax = plt.subplots(figsize=(5.5, 4))
    n_bands = len(summaries[0][key]["bands"])
    for i in range(n_bands):
        bo, mean, ci = [], [], []
        for s in summaries:
            band = s[key]["bands"][i]
            if band["mean"] is not None:
                bo.append(s["run"]["bond_number"])
                mean.append(scale * band["mean"])
                ci.append(scale * (band["ci95"] or 0.0))
        centre = summaries[0][key]["bands"][i]["centre"]
        ax.errorbar(bo, mean, yerr=ci, fmt="o-", capsize=4, label=f"{100 * centre:.1f} cm")
    ax.set_xlabel("Bond number Bo [-]")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    ax.legend(title="band centre")
    return _save(fig, path)


def _spectra_plot(summaries, u, path):
    fig, ax = plt.subplots(figsize=(6, 4))
    not_kept = []
    for s in summaries:
        spectrum = s["pressure_drop"]
        f, power = spectrum.get("frequency", []), spectrum.get("power", [])
        shown = [(fi, pi) for fi, pi in zip(f, power) if 0 < fi <= SPECTRUM_PLOT_MAX and pi > 0]
        if len(shown) < 10:   # thinned to the Nyquist frequency (analysis.json of before 2026-12-23)
            not_kept.append(s["run"]["case_name"])
            continue
        label = f"{s['run']['case_name']} (Bo {s['run']['bond_number']:.0f})"
        if spectrum["dominant_frequency"] is not None:
            label += f", A6 {spectrum['dominant_frequency']:.2f} Hz"
        line, = ax.semilogy(*zip(*shown), label=label)
        if spectrum["dominant_frequency"] is not None:
            peak = min(shown, key=lambda point: abs(point[0] - spectrum["dominant_frequency"]))
            ax.plot(*peak, "o", color=line.get_color())
    for frequency in TABLE4_FREQUENCY:
        ax.axvline(frequency, ls="--", color="grey", lw=0.8)
    ax.text(sum(TABLE4_FREQUENCY) / len(TABLE4_FREQUENCY), 0.98, "Table 4", transform=ax.get_xaxis_transform(),
            ha="center", va="top", fontsize=8, color="grey")
    if not_kept:
        ax.text(0.99, 0.02, "not drawn (spectrum not kept): " + ", ".join(not_kept), transform=ax.transAxes,
                ha="right", va="bottom", fontsize=7)
    ax.set_xlim(0, SPECTRUM_PLOT_MAX)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("pressure-drop PSD [Pa^2/Hz]")
    ax.set_title(f"A6: pressure-drop spectra, U_g = {u} m/s", fontsize=9)
    if len(not_kept) < len(summaries):
        ax.legend(fontsize=8)
    return _save(fig, path)


def study_plots(runs, out_dir, velocity=None):
    """The figures; returns {figure: (velocity used, path)}."""
    choice = {fig: (velocity if velocity is not None else pick_velocity(runs, preferred))
              for fig, preferred in PREFERRED_VELOCITY.items()}
    made = {}

    u = choice["figure5"]
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for s in at_velocity(runs, u):
        pdf = s["voidage_pdf"]
        ax.plot(pdf["bin_centres"], pdf["density"], label=f"H = {s['run']['hamaker_constant']:.3g} J")
    ax.set_xlabel("voidage [-]")
    ax.set_ylabel("probability density [-]")
    ax.set_title(f"Figure 5: probe voidage PDF, U_g = {u} m/s", fontsize=9)
    ax.legend()
    made["figure5"] = (u, _save(fig, os.path.join(out_dir, "figure5_voidage_pdf.png")))

    u = choice["figure6"]
    fig, ax = plt.subplots(figsize=(5.5, 4))
    bo, ratio, below, above = trend_points(
        [(s["run"]["case_name"],
          {"bond_number": s["run"]["bond_number"],
           "event_ratio": ratio_interval(s["bubble_events"]["coalescences"], s["bubble_events"]["breakups"])})
         for s in at_velocity(runs, u)], "event_ratio")
    if bo:
        ax.errorbar(bo, ratio, yerr=[below, above], fmt="o-", capsize=4)
    ax.set_xlabel("Bond number Bo [-]")
    ax.set_ylabel("coalescence / break-up frequency [-]")
    ax.set_title(f"Figure 6: frequency ratio (95 % CI, Poisson), U_g = {u} m/s", fontsize=9)
    made["figure6"] = (u, _save(fig, os.path.join(out_dir, "figure6_frequency_ratio.png")))

    u = choice["figure8"]
    made["figure8"] = (u, _band_plot(at_velocity(runs, u), "bubble_diameter", 100.0, "bubble diameter [cm]",
                                     f"Figure 8: bubble diameter (95 % CI), U_g = {u} m/s",
                                     os.path.join(out_dir, "figure8_bubble_diameter.png")))
    u = choice["figure10"]
    made["figure10"] = (u, _band_plot(at_velocity(runs, u), "bubble_rise_velocity", 1.0,
                                      "bubble rise velocity [m/s]",
                                      f"Figure 10: bubble rise velocity (95 % CI), U_g = {u} m/s",
                                      os.path.join(out_dir, "figure10_rise_velocity.png")))
    u = choice["a6"]
    made["a6"] = (u, _spectra_plot(at_velocity(runs, u), u, os.path.join(out_dir, "a6_pressure_spectra.png")))

    velocities = sorted({round(s["run"]["superficial_velocity"], 6) for _, s in runs})
    for key, getter, ylabel, name in (
            ("emulsion_voidage", lambda s: s["voidage_pdf"]["emulsion_voidage"], "emulsion voidage [-]",
             "emulsion_voidage.png"),
            ("mean_particle_speed", lambda s: s["solid_velocity"]["mean_particle_speed"],
             "mean particle speed [m/s]", "mean_particle_speed.png")):
        fig, ax = plt.subplots(figsize=(5.5, 4))
        for u in velocities:
            points = [(s["run"]["bond_number"], getter(s)) for s in at_velocity(runs, u) if getter(s) is not None]
            if points:
                ax.plot(*zip(*points), "o-", label=f"U_g = {u} m/s")
        ax.set_xlabel("Bond number Bo [-]")
        ax.set_ylabel(ylabel)
        ax.legend()
        made[key] = (None, _save(fig, os.path.join(out_dir, name)))
    return made


def trends_plot(rows, velocity, t_from, path):
    """The trends of SPEC section 6 against Bo with their 95 % CIs (run_trends rows)."""
    fig, axes = plt.subplots(2, 2, figsize=(9, 6.5))
    panels = ((axes[0, 0], (("emulsion_voidage", None),), "emulsion voidage (cells denser than 0.8) [-]"),
              (axes[0, 1], (("event_ratio", None),), "coalescence / break-up ratio [-]"),
              (axes[1, 0], (("mean_particle_speed", None),), "beads' mean speed [m/s]"),
              (axes[1, 1], (("centre_vertical_velocity", "centre"), ("wall_vertical_velocity", "walls")),
               "beads' vertical velocity [m/s]"))
    for ax, keys, ylabel in panels:
        for key, label in keys:
            bo, value, below, above = trend_points(rows, key)
            ax.errorbar(bo, value, yerr=[below, above], fmt="o-", capsize=4, label=label)
        if len(keys) > 1:
            ax.axhline(0.0, color="grey", lw=0.8)
            ax.legend()
        ax.set_xlabel("Bond number Bo [-]")
        ax.set_ylabel(ylabel)
    fig.suptitle(f"Trends (95 % CI), U_g = {velocity} m/s, from t = {t_from} s", fontsize=10)
    return _save(fig, path)


def series_for_trends(name, summary, t_from):
    """A run's trend series from t_from: those its analysis.json keeps where they start by
    then, else from its HDF5 file (an analysis.json of before they were kept, or analysed
    from after t_from)."""
    kept = summary.get("trend_series")
    if kept is not None and kept["start_time"] <= t_from + 1e-9:
        return kept
    source = summary["run"]["source"]
    if not os.path.isfile(source):
        why = ("keeps no trend series (written before they were kept)" if kept is None else
               f"keeps trend series from {kept['start_time']:.4g} s only")
        raise AnalysisInputError(source, f"run {name}: needed for the trends from {t_from:.4g} s, "
                                         f"since its analysis.json {why}; rerun cfdDemAnalyse "
                                         f"--start {t_from:.4g} on the run, or give a later --from")
    return trend_series(load_run(source), t_from)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="cfdDemStudyPlots", description="the paper's figures "
                                     "from the runs of a study folder")
    parser.add_argument("study", help="folder with one sub-folder per run")
    parser.add_argument("--U", type=float, default=None,
                        help="superficial velocity (m/s) of Figures 5, 6, 8, 10 (default 0.9 for "
                             "5, 8, 10 and 0.7 for 6, else the highest present)")
    parser.add_argument("--out", help="output folder (default the study folder)")
    parser.add_argument("--table", action="store_true",
                        help="also print the table of runs in Markdown (for a README)")
    parser.add_argument("--trends", action="store_true",
                        help="also the paper's trend quantities with their 95 %% CIs (SPEC section 6) "
                             "at --U: trends.json, their figure trends.png and a Markdown table (from "
                             "each run's analysis.json, or its HDF5 file where the analysis.json's "
                             "series start after --from)")
    parser.add_argument("--from", dest="t_from", type=float, default=None,
                        help="start of the trends' time series (s, default 0.5: after the start-up) "
                             "and of the analyses of runs without an analysis.json (default: "
                             "their start)")
    args = parser.parse_args(argv)
    runs = collect_runs(args.study, 0.0 if args.t_from is None else args.t_from)
    t_from = 0.5 if args.t_from is None else args.t_from
    if args.U is not None and not at_velocity(runs, args.U):
        present = sorted({s["run"]["superficial_velocity"] for _, s in runs})
        raise AnalysisInputError(args.study, f"no run at U_g = {args.U} m/s (present: {present})")
    out_dir = args.out or args.study
    os.makedirs(out_dir, exist_ok=True)
    made = study_plots(runs, out_dir, args.U)
    table = study_table(runs)
    warning = mixed_windows_warning(table)
    if warning:
        print(warning, file=sys.stderr)
    write_json({"format": "cfdDem-study-1",
                "figures": {k: {"superficial_velocity": u, "file": os.path.basename(p)} for k, (u, p) in made.items()},
                "runs": table,
                "units": {"hamaker_constant": "J", "hamaker_slot": "J (beads-slot faces; null: not recorded)",
                          "hamaker_wall": "J (beads-side walls and distributor; null: not recorded)",
                          "superficial_velocity": "m/s", "bond_number": "-",
                          "analysed_from": "s (null: not recorded)", "analysed_to": "s (null: not recorded)",
                          "normal_stiffness": "N/m (null: not recorded)",
                          "friction_limit": "contact | net (null: not recorded)",
                          "real_stiffness": "N/m (stiffness-consistent cohesion; null: off)",
                          "bond_number_effective": "- (the Bo the beads feel: x sqrt(k_n / k_real))",
                          "emulsion_voidage": "-", "mean_particle_speed": "m/s",
                          "bubble_diameter[].centre": "m", "bubble_diameter[].mean/ci95": "m",
                          "bubble_rise_velocity[].centre": "m", "bubble_rise_velocity[].mean/ci95": "m/s",
                          "coalescence_frequency": "1/s", "breakup_frequency": "1/s",
                          "frequency_ratio": "-", "dominant_frequency": "Hz",
                          "pressure_drop_over_weight": "- (null: the run's weight unknown)",
                          "walls_carry": "- (of the beads' weight; null: no wall forces)",
                          "coalescences": "-", "breakups": "-"}},
               os.path.join(out_dir, "study.json"))
    print(f"{len(runs)} runs; wrote study.json and the figures in {out_dir}")
    for k, (u, p) in made.items():
        print(f"  {os.path.basename(p)}" + ("" if u is None else f" (U_g = {u} m/s)"))
    if args.table:
        print(markdown_table(table))
    if args.trends:
        velocity = pick_velocity(runs, 0.9 if args.U is None else args.U)
        rows = [(name, run_trends(series_for_trends(name, summary, t_from), summary, t_from))
                for name, summary in runs
                if abs(summary["run"]["superficial_velocity"] - velocity) < 1e-6]
        write_json({"format": "cfdDem-trends-1", "superficial_velocity": velocity,
                    "runs": {name: r for name, r in rows},
                    "units": {"emulsion_voidage": "- [mean, 95 % CI half-width]",
                              "mean_particle_speed": "m/s [mean, CI]",
                              "centre_vertical_velocity": "m/s [mean, CI]",
                              "wall_vertical_velocity": "m/s [mean, CI]",
                              "event_ratio": "- [ratio, low, high]"}},
                   os.path.join(out_dir, "trends.json"))
        trends_plot(rows, velocity, t_from, os.path.join(out_dir, "trends.png"))
        print(f"  trends.png (U_g = {velocity} m/s)")
        print(f"trends at U_g = {velocity} m/s from t = {t_from} s (trends.json):")
        print(markdown_trends(rows))
    return 0
