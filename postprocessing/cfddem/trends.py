"""The quantities of the paper's trends (SPEC section 6, "Trends the paper reports"), each
with its 95 % confidence interval, for one run after its start-up: what a study needs to say
whether a trend holds.

Time series (one value a snapshot) are not independent from snapshot to snapshot; their
CIs come from the means of `blocks` consecutive blocks (Student's t over the blocks). The
event ratio's CI treats the coalescence and break-up counts as Poisson (the normal
approximation of the log of a ratio of rates).
"""
import numpy as np
from scipy import stats

from .bubbles import BUBBLE_VOIDAGE
from .statistics import CONFIDENCE

EMULSION_VOIDAGE_BELOW = 0.8   # a cell denser than this is emulsion (bubbles: above 0.9)
BED_SHARE = 0.95               # of the beads, below the bed's height in a snapshot
BLOCKS = 10


def block_mean(values, blocks=BLOCKS, confidence=CONFIDENCE):
    """(mean, half-width of its CI) of a time series from the means of `blocks` blocks;
    (mean, None) where there are fewer values than 2 blocks."""
    values = np.asarray(values, float)
    if len(values) == 0:
        return None, None
    if len(values) < 2 * blocks:
        return float(values.mean()), None
    means = np.array([b.mean() for b in np.array_split(values, blocks)])
    t = stats.t.ppf(0.5 + confidence / 2.0, blocks - 1)
    return float(values.mean()), float(t * means.std(ddof=1) / np.sqrt(blocks))


def ratio_interval(coalescences, breakups, confidence=CONFIDENCE):
    """(ratio, low, high) of two Poisson counts; None for the bounds where either is 0."""
    if breakups == 0:
        return None, None, None
    ratio = coalescences / breakups
    if coalescences == 0:
        return ratio, None, None
    z = stats.norm.ppf(0.5 + confidence / 2.0)
    spread = z * np.sqrt(1.0 / coalescences + 1.0 / breakups)
    return ratio, ratio * np.exp(-spread), ratio * np.exp(spread)


def emulsion_voidage_series(run, start_time):
    """(times, values) per gas snapshot from start_time: the mean voidage of the cells above
    the plate that are emulsion (voidage below EMULSION_VOIDAGE_BELOW); a snapshot without
    emulsion is left out."""
    above = run.grid.z >= 0.0
    times, series = [], []
    for k, time in enumerate(run.snapshot_time):
        if time < start_time:
            continue
        eps = np.asarray(run.voidage[k])[above]
        dense = eps[np.isfinite(eps) & (eps < EMULSION_VOIDAGE_BELOW)]
        if dense.size:
            times.append(float(time))
            series.append(float(dense.mean()))
    return times, series


def bed_snapshots(run, start_time):
    """(time, particles, mask of the beads in the bed: below the height of BED_SHARE of them)
    for each particle snapshot from start_time."""
    for k, time in enumerate(run.snapshot_time):
        if time >= start_time and run.has_particles(k):
            p = run.particles(k)
            yield time, p, p.position[:, 2] <= np.quantile(p.position[:, 2], BED_SHARE)


def particle_series(run, start_time):
    """Per particle snapshot from start_time: (time, mean particle speed, mean vertical
    velocity of the beads in the bed in the centre (the middle half of the width), the same
    at the walls (the outer quarters)); the bed: the beads below the height of BED_SHARE of
    them."""
    width = run.width
    times, speed, centre, walls = [], [], [], []
    for time, p, in_bed in bed_snapshots(run, start_time):
        times.append(float(time))
        speed.append(float(np.mean(np.linalg.norm(p.velocity, axis=1))))
        middle = np.abs(p.position[:, 0] - 0.5 * width) < 0.25 * width
        uz = p.velocity[:, 2]
        centre.append(float(np.mean(uz[in_bed & middle])))
        walls.append(float(np.mean(uz[in_bed & ~middle])))
    return times, speed, centre, walls


def trend_series(run, start_time):
    """The time series the trends are made of, from start_time. analysis.json keeps them
    (``trend_series``), so that a study's trends need only its runs' analysis.json files,
    not their HDF5 files (an archived study, or runs of other machines)."""
    gas_time, emulsion = emulsion_voidage_series(run, start_time)
    particle_time, speed, centre, walls = particle_series(run, start_time)
    return {"start_time": float(start_time), "gas_time": gas_time, "emulsion_voidage": emulsion,
            "particle_time": particle_time, "mean_particle_speed": speed,
            "centre_vertical_velocity": centre, "wall_vertical_velocity": walls}


def series_from(series, start_time):
    """The series of trend_series from start_time on (a later start than theirs drops the
    early values); ValueError where they start after start_time."""
    if series["start_time"] > start_time + 1e-9:
        raise ValueError(f"the trend series start at {series['start_time']:.4g} s, after {start_time:.4g} s")
    gas = [t >= start_time - 1e-9 for t in series["gas_time"]]
    particle = [t >= start_time - 1e-9 for t in series["particle_time"]]
    kept = {"start_time": float(start_time)}
    for key, keep in (("gas_time", gas), ("emulsion_voidage", gas), ("particle_time", particle),
                      ("mean_particle_speed", particle), ("centre_vertical_velocity", particle),
                      ("wall_vertical_velocity", particle)):
        kept[key] = [v for v, k in zip(series[key], keep) if k]
    return kept


def velocity_across_width(run, start_time, strips=7, window=0.1):
    """The beads' mean vertical velocity in `strips` strips of equal width, wall to wall (the
    beads in the bed: below the height of BED_SHARE of them), over windows of `window` s from
    start_time: [(window start, window end, [mean per strip])], NaN for an empty strip.
    A circulation cell shows as opposite signs across the width within a window; a bed that
    moves up and down as a whole (slugs) as one sign across the width that changes from
    window to window. A last window with fewer than half the snapshots of the fullest is left
    out (a run's end on a window's start: its last snapshot alone)."""
    edges = np.linspace(0.0, run.width, strips + 1)
    sums, snapshots = {}, {}
    for time, p, in_bed in bed_snapshots(run, start_time):
        strip = np.clip(np.searchsorted(edges, p.position[in_bed, 0], side="right") - 1, 0, strips - 1)
        w = int(np.floor((time - start_time) / window + 1e-9))
        total, count = sums.setdefault(w, (np.zeros(strips), np.zeros(strips)))
        total += np.bincount(strip, weights=p.velocity[in_bed, 2], minlength=strips)
        count += np.bincount(strip, minlength=strips)
        snapshots[w] = snapshots.get(w, 0) + 1
    kept = sorted(sums)
    if kept and 2 * snapshots[kept[-1]] < max(snapshots.values()):
        kept.pop()
    return [(start_time + w * window, start_time + (w + 1) * window,
             [float(t / c) if c else float("nan") for t, c in zip(*sums[w])]) for w in kept]


def circulates(strip_means):
    """Whether one window's strips (velocity_across_width) show the paper's circulation:
    the middle strip rising and both wall strips falling."""
    return strip_means[len(strip_means) // 2] > 0 and strip_means[0] < 0 and strip_means[-1] < 0


def run_trends(series, summary, start_time, blocks=BLOCKS):
    """The trend quantities of one run from its trend_series (from start_time on): a dict of
    (value, CI half-width) pairs, the event ratio with its bounds, and the bands of A3 and A4
    from its analysis summary."""
    series = series_from(series, start_time)
    events = summary["bubble_events"]
    ratio, low, high = ratio_interval(events["coalescences"], events["breakups"])
    return {"bond_number": summary["run"]["bond_number"],
            "hamaker_constant": summary["run"]["hamaker_constant"],
            "start_time": start_time,
            "emulsion_voidage": block_mean(series["emulsion_voidage"], blocks),
            "mean_particle_speed": block_mean(series["mean_particle_speed"], blocks),
            "centre_vertical_velocity": block_mean(series["centre_vertical_velocity"], blocks),
            "wall_vertical_velocity": block_mean(series["wall_vertical_velocity"], blocks),
            "coalescences": events["coalescences"], "breakups": events["breakups"],
            "event_ratio": (ratio, low, high),
            "bubble_diameter": summary["bubble_diameter"]["bands"],
            "bubble_rise_velocity": summary["bubble_rise_velocity"]["bands"],
            "bubble_voidage": BUBBLE_VOIDAGE}


def trend_points(rows, key):
    """One trend quantity of the runs (name, run_trends) against Bo, for a figure: Bo, value
    and the 95 % CI below and above it (0 where a run has none), ordered by Bo; runs
    without the value are left out. The event ratio's bounds are its Poisson ones."""
    points = []
    for _, r in rows:
        value, *interval = r[key]
        if value is None:
            continue
        if len(interval) == 2:  # (ratio, low, high)
            low, high = interval
            below, above = (0.0, 0.0) if low is None else (value - low, high - value)
        else:  # (mean, CI half-width)
            below = above = interval[0] or 0.0
        points.append((r["bond_number"], value, below, above))
    points.sort()
    return tuple(list(column) for column in zip(*points)) if points else ([], [], [], [])


def format_bands(items, scale, spec):
    """Bands of A3/A4 as "mean±ci, ..." (x scale); "-" for a band without bubbles."""
    return ", ".join("-" if b["mean"] is None else
                     format(b["mean"] * scale, spec) + ("" if b["ci95"] is None else
                                                        "±" + format(b["ci95"] * scale, spec))
                     for b in items) or "-"


def markdown_trends(rows):
    """One line a run (by Bo): each trend's quantity with its 95 % CI."""
    def pm(pair, spec):
        value, ci = pair
        if value is None:
            return "-"
        return format(value, spec) + ("" if ci is None else "±" + format(ci, spec.replace("+", "")))

    def ratio(r):
        value, low, high = r["event_ratio"]
        if value is None:
            return f"- ({r['coalescences']}/{r['breakups']})"
        bounds = "" if low is None else f" [{low:.2f}, {high:.2f}]"
        return f"{value:.2f}{bounds} ({r['coalescences']}/{r['breakups']})"

    lines = ["| run | Bo | emulsion voidage | coal./break-up ratio [95 % CI] (counts) | "
             "D per band (mm) | rise per band (m/s) | mean speed (m/s) | "
             "u_z centre / walls (m/s) |",
             "|---|---|---|---|---|---|---|---|"]
    for name, r in sorted(rows, key=lambda item: item[1]["bond_number"]):
        lines.append(f"| {name} | {r['bond_number']:.0f} | {pm(r['emulsion_voidage'], '.3f')} | "
                     f"{ratio(r)} | {format_bands(r['bubble_diameter'], 1e3, '.1f')} | "
                     f"{format_bands(r['bubble_rise_velocity'], 1.0, '.2f')} | "
                     f"{pm(r['mean_particle_speed'], '.3f')} | "
                     f"{pm(r['centre_vertical_velocity'], '+.3f')} / "
                     f"{pm(r['wall_vertical_velocity'], '+.3f')} |")
    return "\n".join(lines)
