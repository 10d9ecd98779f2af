"""Where a fluidized bed ends, so that the analyses of SPEC section 6 say where they look.

The probe of A1 and the bands of A3/A4 sit at the paper's heights (x a reduced bed's
analysisScale). In a shallow bed bubbles are as large as the bed is deep, and those heights
can lie in the splash above its surface, where the probe sees bubbles and freeboard and no
emulsion. The surface of a gas snapshot is the top face of the highest row of cells whose
voidage, averaged across the width, is at most SURFACE_VOIDAGE: above it every row is
freeboard (a rising bubble spans the width only as a slug). The analyses use its mean over
the snapshots they analyse.
"""
import numpy as np

SURFACE_VOIDAGE = 0.95


def surface_height(grid, voidage):
    """The surface (m above the distributor) of one snapshot's (rows, columns) voidage on
    ``grid`` (a :class:`cfddem.run.CellGrid`); 0 when no row is dense."""
    rows = np.nanmean(voidage, axis=1)
    dense = np.nonzero(rows <= SURFACE_VOIDAGE)[0]
    return float(grid.z_edges[dense[-1] + 1]) if len(dense) else 0.0


def bed_surface(run, start_time=0.0):
    """The bed's surface over the gas snapshots from ``start_time`` on, and where the probe
    lies against it: {mean, min, max (m above the distributor), n_snapshots, probe_height,
    probe_below_fraction (the share of snapshots with the probe under the surface)}."""
    chosen = [k for k, t in enumerate(run.snapshot_time) if t >= start_time]
    heights = np.array([surface_height(run.grid, run.voidage[k]) for k in chosen])
    probe = run.parameters.get("probeLocation")
    probe_height = None if probe is None else float(np.asarray(probe).reshape(-1)[2]) - run.distributor_height
    if len(heights) == 0:
        return {"mean": None, "min": None, "max": None, "n_snapshots": 0,
                "probe_height": probe_height, "probe_below_fraction": None}
    below = None if probe_height is None else float(np.mean(probe_height < heights))
    return {"mean": float(heights.mean()), "min": float(heights.min()), "max": float(heights.max()),
            "n_snapshots": int(len(heights)), "probe_height": probe_height, "probe_below_fraction": below}


def probe_in_bed(surface):
    """Whether A1's probe lies in the bed: under its surface in at least half the snapshots
    (True where that is unknown: no snapshots or no probe recorded)."""
    fraction = surface.get("probe_below_fraction")
    return True if fraction is None else fraction >= 0.5


def mark_bands(bands, surface):
    """Each A3/A4 band (dicts with a ``centre``) marked ``inside_bed``: its centre under the
    mean surface (None where the surface is unknown)."""
    mean = surface.get("mean")
    return [dict(band, inside_bed=None if mean is None else bool(band["centre"] < mean)) for band in bands]
