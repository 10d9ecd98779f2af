"""All analyses of one run (SPEC section 6, A1-A6): the ``analysis.json`` summary and the
plots, and the ``cfdDemAnalyse`` command.

    cfdDemAnalyse <case folder or .h5> [--out DIR] [--window SECONDS] [--start SECONDS]
                  [--distributor Z]
"""
import argparse
import json
import os
import sys
from dataclasses import dataclass

import numpy as np

from . import bubbles as bubble_analysis
from .bed_surface import bed_surface, mark_bands, probe_in_bed
from .frequency import dominant_frequency, estimator_check
from .run import add_run_options, load_run
from .solid_velocity import DEFAULT_WINDOW, analyse_solid_velocity
from .trends import trend_series
from .voidage_pdf import analyse_voidage_pdf
from .weight_budget import format_budget, weight_budget

FORMAT = "cfdDem-analysis-1"
UNITS = {
    "run.hamaker_constant": "J", "run.superficial_velocity": "m/s", "run.bond_number": "-",
    "run.superficial_velocity_from": "s (the inlet at superficial_velocity since)",
    "run.hamaker_slot": "J (beads-slot faces)", "run.hamaker_wall": "J (beads-side walls and distributor)",
    "run.friction_slot": "- (beads-slot faces)", "run.friction_wall": "- (beads-side walls and distributor)",
    "run.normal_stiffness": "N/m (beads; null: not recorded)",
    "run.friction_limit": "contact | net (the Coulomb limit's normal force; null: not recorded)",
    "run.real_stiffness": "N/m (stiffness-consistent cohesion's k_real; null: off)",
    "run.bond_number_effective": "- (bond_number x sqrt(normal_stiffness / real_stiffness))",
    "run.particle_diameter": "m", "run.particle_density": "kg/m^3",
    "run.distributor_height": "m (mesh z of the plate; heights below are above it)",
    "run.band_scale": "- (A3/A4 bands = the paper's x this; a reduced bed's analysisScale)",
    "run.width": "m", "run.height": "m (above the distributor)",
    "run.bed_weight_per_area": "Pa (the beads' weight over the slot's cross-section)",
    "run.start_time": "s", "run.end_time": "s",
    "voidage_pdf.bin_centres": "-", "voidage_pdf.density": "1 (per unit voidage)",
    "voidage_pdf.emulsion_peak_voidage": "-", "voidage_pdf.bubble_peak_voidage": "-",
    "voidage_pdf.emulsion_voidage": "- (null where the probe lies above the bed: bed_surface)",
    "voidage_pdf.probe_in_bed": "- (the probe under the bed's surface in at least half the snapshots)",
    "bed_surface.mean/min/max": "m above the distributor (the top of the highest row of mean voidage <= 0.95)",
    "bed_surface.probe_height": "m above the distributor",
    "bed_surface.probe_below_fraction": "- (of the analysed gas snapshots)",
    "bubble_diameter.bands[].inside_bed": "- (the band's centre under the mean surface)",
    "solid_velocity.x": "m (cell centres, from the left wall)",
    "solid_velocity.z": "m (cell centres, above the distributor)",
    "solid_velocity.ux": "m/s ([row][column]; null: no particle)", "solid_velocity.uz": "m/s",
    "solid_velocity.mean_particle_speed": "m/s",
    "solid_velocity.window_start": "s", "solid_velocity.window_end": "s",
    "bubble_diameter.bands[].centre/low/high": "m (above the distributor)",
    "bubble_diameter.bands[].mean/std/ci95": "m (ci95: half-width of the 95 % CI)",
    "bubble_rise_velocity.bands[].centre/low/high": "m",
    "bubble_rise_velocity.bands[].mean/std/ci95": "m/s",
    "bubble_events.tracked_time": "s",
    "bubble_events.coalescence_frequency": "1/s", "bubble_events.breakup_frequency": "1/s",
    "bubble_events.frequency_ratio": "- (coalescence / break-up)",
    "pressure_drop.mean": "Pa", "pressure_drop.over_weight": "- (mean / run.bed_weight_per_area)",
    "pressure_drop.dominant_frequency": "Hz",
    "pressure_drop.sampling_frequency": "Hz", "pressure_drop.duration": "s",
    "pressure_drop.frequency": "Hz", "pressure_drop.power": "Pa^2/Hz",
    "pressure_drop.estimator_check": "Hz: A6 with Welch segments of the record, a half and a third "
                                     "of it (segment, s), and on each half of the record",
    "weight_budget": "- (of the beads' weight; null: the run wrote no wall forces): "
                     "pressure_drop_over_weight = 1 - walls_carry_total + momentum_rate_over_weight"
                     " + gas_weight_over_weight + balance_residual",
    "weight_budget.walls_carry": "- (each wall's upward force on the beads / their weight)",
    "weight_budget.window_start": "s", "weight_budget.window_end": "s",
    "trend_series": "the series of cfdDemStudyPlots --trends, from start_time: gas_time and "
                    "particle_time s, emulsion_voidage - (per gas snapshot with emulsion), "
                    "mean_particle_speed, centre_vertical_velocity and wall_vertical_velocity "
                    "m/s (per particle snapshot, the beads in the bed)",
}


@dataclass
class Analysis:
    """The results of A1-A6 on one run."""
    run: object
    start_time: float
    pdf: object
    velocity: object
    frames: list
    tables: object
    diameter_bands: list
    rise_bands: list
    events: dict
    spectrum: object
    spectrum_check: dict
    pressure_mean: float
    budget: dict
    surface: dict
    series: dict

    def run_summary(self):
        run = self.run
        return {"source": os.path.abspath(run.path),
                "case_name": run.parameters.get("caseName"),
                "hamaker_constant": run.hamaker_constant,
                "hamaker_slot": run.hamaker_slot,
                "hamaker_wall": run.hamaker_wall,
                "friction_slot": run.friction_slot,
                "friction_wall": run.friction_wall,
                "superficial_velocity": run.superficial_velocity,
                "superficial_velocity_from": run.superficial_velocity_from,
                "bond_number": run.bond,
                "normal_stiffness": run.normal_stiffness,
                "friction_limit": run.friction_limit,
                "real_stiffness": run.real_stiffness,
                "bond_number_effective": run.bond_effective,
                "particle_diameter": run.parameters.get("particleDiameter"),
                "particle_density": run.parameters.get("particleDensity"),
                "distributor_height": run.distributor_height,
                "band_scale": run.band_scale,
                "width": run.width, "height": run.height,
                "bed_weight_per_area": run.bed_weight_per_area,
                "start_time": self.start_time,
                "end_time": float(run.series_time[-1]) if len(run.series_time) else None}

    def pressure_over_weight(self):
        weight = self.run.bed_weight_per_area
        if weight is None or self.pressure_mean is None:
            return None
        return self.pressure_mean / weight

    def summary(self):
        return {"format": FORMAT,
                "run": self.run_summary(),
                "voidage_pdf": dict(self.pdf.summary(), probe_in_bed=probe_in_bed(self.surface)),
                "bed_surface": self.surface,
                "solid_velocity": self.velocity.summary(),
                "bubble_diameter": {"voidage_threshold": bubble_analysis.BUBBLE_VOIDAGE,
                                    "n_frames": len(self.frames),
                                    "n_bubbles": int(len(self.tables.diameter)),
                                    "bands": mark_bands(self.diameter_bands, self.surface)},
                "bubble_rise_velocity": {"n_links": int(len(self.tables.rise_velocity)),
                                         "bands": mark_bands(self.rise_bands, self.surface)},
                "bubble_events": self.events,
                "pressure_drop": dict(mean=self.pressure_mean, over_weight=self.pressure_over_weight(),
                                      **self.spectrum.summary(), estimator_check=self.spectrum_check),
                "weight_budget": self.budget,
                "trend_series": self.series,
                "units": UNITS}


def analyse_run(run, window=DEFAULT_WINDOW, start_time=0.0,
                max_match_distance=bubble_analysis.DEFAULT_MATCH_DISTANCE):
    """A1-A6 on a :class:`cfddem.run.Run`. ``start_time`` drops the earlier part of the series
    and of the gas and particle snapshots (the start-up); ``window`` is A2's averaging
    window, the last ``window`` seconds after ``start_time``."""
    in_series = run.series_time >= start_time
    surface = bed_surface(run, start_time)
    pdf = analyse_voidage_pdf(run.probe_voidage[in_series])
    if not probe_in_bed(surface):
        # above the bed the probe sees bubbles, splash and freeboard: no emulsion to report
        pdf.emulsion_peak = None
    velocity = analyse_solid_velocity(run, window, start_time)
    frames = bubble_analysis.detect_frames(run, start_time)
    tables = bubble_analysis.track(frames, max_match_distance)
    spectrum = dominant_frequency(run.series_time[in_series], run.pressure_drop[in_series])
    spectrum_check = estimator_check(run.series_time[in_series], run.pressure_drop[in_series])
    pressure_mean = float(np.mean(run.pressure_drop[in_series])) if np.any(in_series) else None
    return Analysis(run, float(start_time), pdf, velocity, frames, tables,
                    bubble_analysis.diameter_statistics(tables, run.band_scale),
                    bubble_analysis.rise_statistics(tables, run.band_scale),
                    bubble_analysis.event_statistics(tables), spectrum, spectrum_check, pressure_mean,
                    weight_budget(run, start_time), surface, trend_series(run, start_time))


def write_json(data, path):
    """JSON with NaN written as null."""
    def clean(value):
        if isinstance(value, dict):
            return {k: clean(v) for k, v in value.items()}
        if isinstance(value, (list, tuple)):
            return [clean(v) for v in value]
        if isinstance(value, (float, np.floating)):
            return None if not np.isfinite(value) else float(value)
        if isinstance(value, np.integer):
            return int(value)
        return value
    with open(path, "w") as f:
        json.dump(clean(data), f, indent=1)
        f.write("\n")


def emulsion_words(pdf):
    """A1's emulsion peak in words, saying why where there is none."""
    if not pdf.get("probe_in_bed", True):
        return "the probe lies above the bed's surface: no emulsion peak there; "
    if pdf.get("emulsion_peak_voidage") is None:
        return "no emulsion peak (no maximum below A3's bubble threshold 0.9: the probe sees bubbles); "
    return f"emulsion peak {pdf['emulsion_peak_voidage']:.3f}, "


def human_summary(summary):
    """A few lines for the terminal."""
    def fmt(value, spec=".4g"):
        return "-" if value is None else format(value, spec)
    run, pdf, vel = summary["run"], summary["voidage_pdf"], summary["solid_velocity"]
    since = run.get("superficial_velocity_from")
    reached = f" (from t = {since:.4g} s)" if since else ""
    surface = summary.get("bed_surface") or {}

    def where(band):
        return "" if band.get("inside_bed", True) is not False else " (above the bed's surface)"
    lines = [f"run: {run['source']}  H = {fmt(run['hamaker_constant'])} J, "
             f"Hwall = {fmt(run.get('hamaker_wall'))} J, Hslot = {fmt(run.get('hamaker_slot'))} J, "
             f"U_g = {fmt(run['superficial_velocity'])} m/s{reached}, Bo = {fmt(run['bond_number'])}, "
             f"friction walls {fmt(run.get('friction_wall'))}, slot faces {fmt(run.get('friction_slot'))}",
             f"contact: k_n {fmt(run.get('normal_stiffness'))} N/m, friction limit from the "
             f"{run.get('friction_limit') or '-'} force, stiffness-consistent cohesion "
             + (f"k_real {fmt(run['real_stiffness'])} N/m (Bo felt {fmt(run.get('bond_number_effective'))})"
                if run.get("real_stiffness") else "off"),
             f"bed surface {fmt(surface.get('mean') and 1e3 * surface['mean'], '.1f')} mm above the distributor "
             f"(mean of {surface.get('n_snapshots', 0)} snapshots; A1's probe at "
             f"{fmt(surface.get('probe_height') and 1e3 * surface['probe_height'], '.1f')} mm)",
             "A1 voidage PDF: " + emulsion_words(pdf)
             + f"bubble peak {fmt(pdf['bubble_peak_voidage'], '.3f')} ({pdf['n_samples']} samples)",
             f"A2 solid velocity: {vel['n_snapshots']} snapshots, mean particle speed "
             f"{fmt(vel['mean_particle_speed'])} m/s"]
    for band in summary["bubble_diameter"]["bands"]:
        lines.append(f"A3 D at {100 * band['centre']:.1f} cm: {fmt(band['mean'])} m "
                     f"+- {fmt(band['ci95'])} (n = {band['n']}){where(band)}")
    for band in summary["bubble_rise_velocity"]["bands"]:
        lines.append(f"A4 rise velocity at {100 * band['centre']:.1f} cm: {fmt(band['mean'])} m/s "
                     f"+- {fmt(band['ci95'])} (n = {band['n']}){where(band)}")
    ev = summary["bubble_events"]
    lines.append(f"A5 coalescences {ev['coalescences']}, break-ups {ev['breakups']} in "
                 f"{fmt(ev['tracked_time'])} s, ratio {fmt(ev['frequency_ratio'])}")
    pressure = summary["pressure_drop"]
    lines.append(f"A6 pressure-drop dominant frequency {fmt(pressure['dominant_frequency'])} Hz")
    check = pressure.get("estimator_check") or {}
    if check.get("segments"):
        lines.append("A6 by estimator: Welch segments of "
                     + ", ".join(f"{s['segment']:.3g} s {fmt(s['dominant_frequency'], '.3g')} Hz" for s in check["segments"])
                     + "; the record's halves " + " and ".join(fmt(f, ".3g") for f in check["halves"]) + " Hz")
    budget = summary.get("weight_budget")
    if budget:
        lines.append(f"weight budget {format_budget(budget)}")
    return "\n".join(lines)


def write_plots(analysis, out_dir):
    """The PNGs of one run; returns their paths."""
    from . import plots
    return plots.analysis_plots(analysis, out_dir)


def default_output_folder(source):
    """``<case>/postProcessing/analysis`` (for a .h5 file: beside it, ``analysis``)."""
    if os.path.isdir(source):
        return os.path.join(source, "postProcessing", "analysis")
    return os.path.join(os.path.dirname(os.path.abspath(source)), "analysis")


def analyse_to_folder(source, out_dir=None, window=DEFAULT_WINDOW, start_time=0.0,
                      distributor_height=None, plots=True, band_scale=None):
    """Analyse a run and write analysis.json (and the plots) in ``out_dir``; returns the summary."""
    run = load_run(source, distributor_height, band_scale)
    analysis = analyse_run(run, window, start_time)
    out_dir = out_dir or default_output_folder(source)
    os.makedirs(out_dir, exist_ok=True)
    summary = analysis.summary()
    write_json(summary, os.path.join(out_dir, "analysis.json"))
    if plots:
        write_plots(analysis, out_dir)
    return summary


def argument_parser():
    parser = argparse.ArgumentParser(prog="cfdDemAnalyse", description=__doc__.split("\n\n")[0])
    parser.add_argument("source", help="case folder (reads postProcessing/cfdDem.h5) or .h5 file")
    parser.add_argument("--out", help="output folder (default <case>/postProcessing/analysis)")
    add_run_options(parser)
    return parser


def main(argv=None):
    args = argument_parser().parse_args(argv)
    out_dir = args.out or default_output_folder(args.source)
    summary = analyse_to_folder(args.source, out_dir, args.window, args.start, args.distributor,
                                band_scale=args.band_scale)
    since = summary["run"]["superficial_velocity_from"]
    if since and since > summary["run"]["start_time"]:
        print(f"cfdDemAnalyse: warning: the gas reached U_g only at t = {since:.4g} s, after the "
              f"analyses' start, t = {summary['run']['start_time']:.4g} s (give --start)", file=sys.stderr)
    print(human_summary(summary))
    print(f"wrote {os.path.join(out_dir, 'analysis.json')} and the plots")
    return 0
