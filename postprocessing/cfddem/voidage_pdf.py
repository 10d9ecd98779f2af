"""A1 (SPEC section 6): probability density of the probe voidage, its emulsion (low) and
bubble (high) peaks; the emulsion voidage is the position of the emulsion peak."""
from dataclasses import dataclass

import numpy as np
from scipy.signal import find_peaks

DEFAULT_BINS = 50          # over [0, 1]: bins of 0.02
PEAK_PROMINENCE = 0.05     # of the highest density: smaller bumps are noise


@dataclass
class VoidagePdf:
    bin_edges: np.ndarray
    density: np.ndarray
    emulsion_peak: float   # voidage of the emulsion peak (None where there is none)
    bubble_peak: float     # voidage of the bubble peak (None where there is none)
    n_samples: int

    @property
    def bin_centres(self):
        return 0.5 * (self.bin_edges[1:] + self.bin_edges[:-1])

    @property
    def emulsion_voidage(self):
        return self.emulsion_peak

    def summary(self):
        return {"n_samples": self.n_samples,
                "bin_centres": self.bin_centres.tolist(),
                "density": self.density.tolist(),
                "emulsion_peak_voidage": self.emulsion_peak,
                "bubble_peak_voidage": self.bubble_peak,
                "emulsion_voidage": self.emulsion_voidage}


def voidage_density(samples, bins=DEFAULT_BINS):
    """Histogram density (integral 1) of the voidage samples on ``bins`` equal bins of [0, 1]."""
    samples = np.asarray(samples, float)
    samples = samples[np.isfinite(samples)]
    edges = np.linspace(0.0, 1.0, bins + 1)
    if len(samples) == 0:
        return edges, np.zeros(bins)
    density, edges = np.histogram(np.clip(samples, 0.0, 1.0), bins=edges, density=True)
    return edges, density


def locate_peaks(bin_centres, density):
    """(emulsion peak, bubble peak) voidages: of the two most prominent maxima, the lower and the
    higher one, the lower only if below 0.9 (the bubble threshold of A3). A single maximum is the
    emulsion peak if below 0.9, else the bubble peak."""
    if not np.any(density > 0):
        return None, None
    # pad so that maxima in the first and last bins count (voidage 1 in bubbles)
    padded = np.concatenate(([0.0], density, [0.0]))
    peaks, properties = find_peaks(padded, prominence=PEAK_PROMINENCE * density.max())
    peaks = peaks - 1
    if len(peaks) == 0:
        return None, None
    strongest = peaks[np.argsort(properties["prominences"])[::-1][:2]]
    if len(strongest) == 1:
        voidage = float(bin_centres[strongest[0]])
        return (voidage, None) if voidage < 0.9 else (None, voidage)
    low, high = sorted(strongest)
    # an emulsion is denser than a bubble (A3's threshold): two maxima above it are the
    # bubbles and the freeboard, with no emulsion between them
    emulsion = float(bin_centres[low])
    return (emulsion if emulsion < 0.9 else None), float(bin_centres[high])


def analyse_voidage_pdf(samples, bins=DEFAULT_BINS):
    """A1 on a voidage series (e.g. ``Run.probe_voidage``)."""
    edges, density = voidage_density(samples, bins)
    centres = 0.5 * (edges[1:] + edges[:-1])
    emulsion, bubble = locate_peaks(centres, density)
    n = int(np.count_nonzero(np.isfinite(np.asarray(samples, float))))
    return VoidagePdf(edges, density, emulsion, bubble, n)


def l1_distance(pdf_a, pdf_b):
    """Integral of |p_a - p_b| over voidage; both on the same bins (0 equal, 2 disjoint)."""
    if not np.allclose(pdf_a.bin_edges, pdf_b.bin_edges):
        raise ValueError("the two voidage PDFs have different bins")
    return float(np.sum(np.abs(pdf_a.density - pdf_b.density) * np.diff(pdf_a.bin_edges)))
