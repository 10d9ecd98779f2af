"""Slugs: a slab of beads lifted over a void about as wide as the bed.

Whether a deep cohesive bed bubbles or slugs is issue 30's question, and a bed can pass V8
(bubbles, up in the centre, down at the walls) while voids as wide as the bed lift slabs of
it part of the time. A gas snapshot has such a void where, under the bed's surface
(:mod:`cfddem.bed_surface`) and above the distributor, a row of cells holds an unbroken run
of cells above A3's bubble threshold across at least ``span`` of the width (default 0.9: the
beads raining down a wall may leave a cell or two there). Reported: the share of the analysed
snapshots with one, and where those voids end (the top face of the highest such row: the
slab's bottom).
"""
import math

import numpy as np

from .bed_surface import surface_height
from .bubbles import BUBBLE_VOIDAGE

DEFAULT_SPAN = 0.9


def _longest_void_run(row, threshold):
    """The most consecutive cells of ``row`` above ``threshold``."""
    longest = current = 0
    for void in row > threshold:
        current = current + 1 if void else 0
        longest = max(longest, current)
    return longest


def spanning_void_top(grid, voidage, span=DEFAULT_SPAN, threshold=BUBBLE_VOIDAGE):
    """The top face (m above the distributor) of the highest row of one snapshot's (rows,
    columns) voidage with an unbroken run of cells above ``threshold`` across at least
    ``span`` of the columns, above the distributor and under the surface; None where none."""
    surface = surface_height(grid, voidage)
    needed = math.ceil(span * len(grid.x) - 1e-9)
    rows = [r for r in range(len(grid.z))
            if grid.z[r] > 0.0 and grid.z_edges[r + 1] < surface
            and _longest_void_run(voidage[r], threshold) >= needed]
    return float(grid.z_edges[rows[-1] + 1]) if rows else None


def slugging(run, start_time=0.0, span=DEFAULT_SPAN, threshold=BUBBLE_VOIDAGE):
    """The gas snapshots from ``start_time`` on: {n_snapshots, span, fraction (of them with a
    slab over a void across ``span`` of the width), void_top_mean / void_top_max (m above the
    distributor, over those; None where there are none), times (theirs)}."""
    chosen = [k for k, t in enumerate(run.snapshot_time) if t >= start_time]
    tops = [(float(run.snapshot_time[k]), spanning_void_top(run.grid, run.voidage[k], span, threshold))
            for k in chosen]
    slugs = [(t, top) for t, top in tops if top is not None]
    heights = np.array([top for _, top in slugs])
    return {"n_snapshots": len(chosen), "span": span,
            "fraction": float(len(slugs) / len(chosen)) if chosen else None,
            "void_top_mean": float(heights.mean()) if len(heights) else None,
            "void_top_max": float(heights.max()) if len(heights) else None,
            "times": [t for t, _ in slugs]}
