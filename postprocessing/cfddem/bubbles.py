"""A3-A5 (SPEC section 6): bubbles in the gas snapshots, their size, rise and coalescence.

- A3: a bubble is a set of face-connected gas cells (scipy.ndimage.label) with voidage above
  0.9. Its area A is the sum of the cells' areas in the x-z plane, its equivalent diameter
  D = sqrt(4 A / pi), its position the area centroid. The freeboard (the connected region
  touching the top of the domain) and the plenum under the distributor are not bubbles.
  Mean D with 95 % confidence interval in the four 4.8 cm bands centred at 2.4, 7.2, 12.0 and
  16.8 cm above the distributor; a bubble belongs to the band of its centroid.
- A4: a bubble of one snapshot is linked to the bubbles of the next it overlaps (shares a
  cell with); one left without any is linked to the nearest centroid, within
  ``max_match_distance``, of a next-frame bubble left without any predecessor. A one-to-one
  link gives a rise velocity (z_next - z) / dt, placed at the mid-height; mean with 95 % CI
  in the bands centred at 9.6 and 14.4 cm (4.8 cm wide).
- A5: a bubble of the next frame linked to several of this frame is a coalescence, a bubble of
  this frame linked to several of the next is a break-up. Frequencies are events per second of
  tracked time; their ratio is coalescence / break-up.
"""
from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage

from .statistics import band_statistics

BUBBLE_VOIDAGE = 0.9
DIAMETER_BAND_CENTRES = (0.024, 0.072, 0.120, 0.168)   # m above the distributor
RISE_BAND_CENTRES = (0.096, 0.144)                       # m
BAND_WIDTH = 0.048                                       # m
DEFAULT_MATCH_DISTANCE = 0.01                            # m


@dataclass
class Bubble:
    label: int          # in the frame's label image
    n_cells: int
    area: float         # m^2
    diameter: float     # m, sqrt(4 A / pi)
    x: float            # m, centroid, from the left wall
    z: float            # m, centroid, above the distributor


@dataclass
class Frame:
    time: float
    labels: np.ndarray  # (rows, columns), 0 = no bubble
    bubbles: list


@dataclass
class BubbleTables:
    """Everything the statistics need (the ``bubbles``/``bubble_rise``/``bubble_events``
    tables of docs/reference-format.md)."""
    time: np.ndarray = field(default_factory=lambda: np.zeros(0))       # per bubble observation
    x: np.ndarray = field(default_factory=lambda: np.zeros(0))
    z: np.ndarray = field(default_factory=lambda: np.zeros(0))
    diameter: np.ndarray = field(default_factory=lambda: np.zeros(0))
    rise_time: np.ndarray = field(default_factory=lambda: np.zeros(0))  # per one-to-one link
    rise_z: np.ndarray = field(default_factory=lambda: np.zeros(0))
    rise_velocity: np.ndarray = field(default_factory=lambda: np.zeros(0))
    interval_start: np.ndarray = field(default_factory=lambda: np.zeros(0))  # per frame pair
    interval_end: np.ndarray = field(default_factory=lambda: np.zeros(0))
    coalescences: np.ndarray = field(default_factory=lambda: np.zeros(0, int))
    breakups: np.ndarray = field(default_factory=lambda: np.zeros(0, int))


def detect_bubbles(voidage, grid, threshold=BUBBLE_VOIDAGE, min_cells=1):
    """A3 on one snapshot: (label image, list of :class:`Bubble`).

    ``voidage`` is (rows, columns) on ``grid`` (a :class:`cfddem.run.CellGrid`)."""
    above_plate = (grid.z >= 0.0)[:, None]
    mask = np.nan_to_num(voidage, nan=0.0) > threshold
    mask &= above_plate
    labels, n = ndimage.label(mask)
    if n == 0:
        return labels, []
    index = np.arange(1, n + 1)
    freeboard = set(np.unique(labels[-1][labels[-1] > 0]).tolist())
    n_cells = ndimage.sum(np.ones_like(voidage), labels, index)
    keep = [i for i, c in zip(index, n_cells) if i not in freeboard and c >= min_cells]
    relabelled = np.zeros_like(labels)
    for new, old in enumerate(keep, start=1):
        relabelled[labels == old] = new
    labels = relabelled
    if not keep:
        return labels, []
    index = np.arange(1, len(keep) + 1)
    areas = grid.cell_areas
    zz, xx = np.meshgrid(grid.z, grid.x, indexing="ij")
    area = ndimage.sum(areas, labels, index)
    x = ndimage.sum(areas * xx, labels, index) / area
    z = ndimage.sum(areas * zz, labels, index) / area
    cells = ndimage.sum(np.ones_like(areas), labels, index)
    bubbles = [Bubble(int(i), int(c), float(a), float(np.sqrt(4.0 * a / np.pi)), float(cx), float(cz))
               for i, c, a, cx, cz in zip(index, cells, area, x, z)]
    return labels, bubbles


def detect_frames(run, start_time=0.0, threshold=BUBBLE_VOIDAGE, min_cells=1):
    """A3 on every gas snapshot of a run from ``start_time`` on: list of :class:`Frame`."""
    frames = []
    for k, time in enumerate(run.snapshot_time):
        if time < start_time:
            continue
        labels, bubbles = detect_bubbles(run.voidage[k], run.grid, threshold, min_cells)
        frames.append(Frame(float(time), labels, bubbles))
    return frames


def link_frames(frame, next_frame, max_match_distance=DEFAULT_MATCH_DISTANCE):
    """Links (i, j) between bubbles (indices into ``bubbles``) of consecutive frames."""
    both = (frame.labels > 0) & (next_frame.labels > 0)
    pairs = np.unique(np.stack([frame.labels[both], next_frame.labels[both]], axis=1), axis=0)
    links = {(int(a) - 1, int(b) - 1) for a, b in pairs}
    without_successor = set(range(len(frame.bubbles))) - {i for i, _ in links}
    without_predecessor = set(range(len(next_frame.bubbles))) - {j for _, j in links}
    candidates = sorted(
        (np.hypot(frame.bubbles[i].x - next_frame.bubbles[j].x,
                  frame.bubbles[i].z - next_frame.bubbles[j].z), i, j)
        for i in without_successor for j in without_predecessor)
    for distance, i, j in candidates:
        if distance > max_match_distance:
            break
        if i in without_successor and j in without_predecessor:
            links.add((i, j))
            without_successor.discard(i)
            without_predecessor.discard(j)
    return sorted(links)


def track(frames, max_match_distance=DEFAULT_MATCH_DISTANCE):
    """A3-A5 tables of a list of frames (see :class:`BubbleTables`)."""
    tables = BubbleTables()
    observations = [(f.time, b.x, b.z, b.diameter) for f in frames for b in f.bubbles]
    if observations:
        tables.time, tables.x, tables.z, tables.diameter = (np.array(c) for c in zip(*observations))
    rises, intervals = [], []
    for frame, next_frame in zip(frames[:-1], frames[1:]):
        dt = next_frame.time - frame.time
        links = link_frames(frame, next_frame, max_match_distance)
        successors, predecessors = {}, {}
        for i, j in links:
            successors.setdefault(i, []).append(j)
            predecessors.setdefault(j, []).append(i)
        coalescences = sum(1 for j in predecessors if len(predecessors[j]) > 1)
        breakups = sum(1 for i in successors if len(successors[i]) > 1)
        intervals.append((frame.time, next_frame.time, coalescences, breakups))
        for i, js in successors.items():
            j = js[0]
            if len(js) == 1 and len(predecessors[j]) == 1 and dt > 0:
                a, b = frame.bubbles[i], next_frame.bubbles[j]
                rises.append((0.5 * (frame.time + next_frame.time), 0.5 * (a.z + b.z), (b.z - a.z) / dt))
    if rises:
        tables.rise_time, tables.rise_z, tables.rise_velocity = (np.array(c) for c in zip(*rises))
    if intervals:
        start, end, coalescences, breakups = zip(*intervals)
        tables.interval_start, tables.interval_end = np.array(start), np.array(end)
        tables.coalescences, tables.breakups = np.array(coalescences, int), np.array(breakups, int)
    return tables


def diameter_statistics(tables, scale=1.0):
    """A3: mean equivalent diameter (m) with 95 % CI per band of centroid height. ``scale``
    shrinks the paper's bands for a reduced bed (the run's ``analysisScale``)."""
    return band_statistics(tables.diameter, tables.z, [c * scale for c in DIAMETER_BAND_CENTRES],
                           BAND_WIDTH * scale)


def rise_statistics(tables, scale=1.0):
    """A4: mean rise velocity (m/s) with 95 % CI per band of mid-height (bands as A3's)."""
    return band_statistics(tables.rise_velocity, tables.rise_z, [c * scale for c in RISE_BAND_CENTRES],
                           BAND_WIDTH * scale)


def event_statistics(tables):
    """A5: counts, frequencies (1/s) and the coalescence / break-up frequency ratio."""
    duration = float(np.sum(tables.interval_end - tables.interval_start))
    n_coalescence = int(np.sum(tables.coalescences))
    n_breakup = int(np.sum(tables.breakups))
    return {"tracked_time": duration,
            "coalescences": n_coalescence,
            "breakups": n_breakup,
            "coalescence_frequency": n_coalescence / duration if duration > 0 else None,
            "breakup_frequency": n_breakup / duration if duration > 0 else None,
            "frequency_ratio": n_coalescence / n_breakup if n_breakup > 0 else None}
