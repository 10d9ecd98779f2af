"""Band statistics shared by A3 and A4 (SPEC section 6): the mean of the samples whose height
lies in a band, with its 95 % confidence interval from Student's t distribution."""
import numpy as np
from scipy import stats

CONFIDENCE = 0.95


def mean_with_confidence(values, confidence=CONFIDENCE):
    """(n, mean, standard deviation, half-width of the confidence interval of the mean).

    The half-width is t_{(1+c)/2, n-1} s / sqrt(n); None where n < 2 (mean None where n = 0)."""
    values = np.asarray(values, float)
    n = len(values)
    if n == 0:
        return 0, None, None, None
    mean = float(values.mean())
    if n < 2:
        return 1, mean, None, None
    std = float(values.std(ddof=1))
    half_width = float(stats.t.ppf(0.5 + confidence / 2.0, n - 1) * std / np.sqrt(n))
    return n, mean, std, half_width


def band_statistics(values, heights, centres, width, confidence=CONFIDENCE):
    """Per band [c - w/2, c + w/2): a dict with centre, low, high (m), n, mean, std, ci95
    (half-width) of ``values`` whose ``heights`` fall in it."""
    values = np.asarray(values, float)
    heights = np.asarray(heights, float)
    result = []
    for centre in centres:
        low, high = centre - width / 2.0, centre + width / 2.0
        inside = (heights >= low) & (heights < high)
        n, mean, std, half_width = mean_with_confidence(values[inside], confidence)
        result.append({"centre": float(centre), "low": float(low), "high": float(high),
                       "n": int(n), "mean": mean, "std": std, "ci95": half_width})
    return result


def intervals_overlap(band_a, band_b):
    """Whether the confidence intervals [mean - ci, mean + ci] of two bands overlap
    (None where either has no interval). Round-off (1e-9 relative) counts as overlap, so that
    equal means with zero-width intervals overlap after a round trip through a CSV file."""
    if band_a["ci95"] is None or band_b["ci95"] is None:
        return None
    tolerance = 1e-9 * max(abs(band_a["mean"]), abs(band_b["mean"]))
    return bool(abs(band_a["mean"] - band_b["mean"]) <= band_a["ci95"] + band_b["ci95"] + tolerance)
