"""The settled height of a packed bed from its beads (SPEC section 3: the paper's bed settles
to 85 mm). The top bead is no measure of it: one bead resting loose on the surface, or still
bouncing after the settling, moves it by a diameter or more. The height used here is the
bed's solid volume over the cross-section and the solids fraction of the bed's core,
h = V_s / (A phi_core): the height of a bed of uniform packing holding the same beads. The
core is the middle half of the bed by the beads' median height, clear of the looser packing
at the distributor and at the surface.
"""
import numpy as np


def settled_height(heights, radii, cross_section):
    """h = V_s / (A phi_core) (m) of beads at ``heights`` above the distributor (m), of
    ``radii`` (m), in a slot of ``cross_section`` (m^2). phi_core is the solids fraction of
    the slab [h50/2, 3 h50/2], h50 the beads' median height (for a bed of uniform packing,
    half its height: the slab is its middle half)."""
    heights = np.asarray(heights, float)
    volumes = 4.0 / 3.0 * np.pi * np.broadcast_to(np.asarray(radii, float), heights.shape) ** 3
    if heights.size == 0 or cross_section <= 0:
        raise ValueError("settled_height: no beads or no cross-section")
    median = float(np.median(heights))
    core = (heights >= 0.5 * median) & (heights < 1.5 * median)
    core_fraction = volumes[core].sum() / (cross_section * median)
    return float(volumes.sum() / (cross_section * core_fraction))
