"""A6 (SPEC section 6): dominant frequency of the bed pressure-drop signal.

The series is resampled onto uniform times if its steps vary, linearly detrended and its
power spectral density estimated with Welch's method (scipy.signal.welch, Hann segments of
``segment`` seconds, zero-padded 8 times); the dominant frequency is the highest local maximum above
``min_frequency`` (default 0.5 Hz: slower drifts are not bubbling) and above one period per
segment (a Welch segment of T s resolves nothing slower than 1/T: zero-padding only
interpolates its spectrum), refined by a parabola
through the log-power of the peak bin and its neighbours."""
from dataclasses import dataclass

import numpy as np
from scipy.signal import detrend, find_peaks, welch

DEFAULT_MIN_FREQUENCY = 0.5   # Hz
DEFAULT_SEGMENT = 4.0         # s
SUMMARY_MAX_FREQUENCY = 50.0  # Hz: the spectrum kept in analysis.json


@dataclass
class PressureSpectrum:
    frequency: np.ndarray   # Hz
    power: np.ndarray       # Pa^2/Hz
    dominant_frequency: float
    sampling_frequency: float
    duration: float

    def summary(self, max_frequency=SUMMARY_MAX_FREQUENCY, max_points=2000):
        """The spectrum up to ``max_frequency`` at its own resolution (thinned only past
        ``max_points``): a bed's bubbling lies below it, and thinning to the Nyquist
        frequency (10 kHz at the solver's step) would leave nothing of it."""
        kept = self.frequency <= max_frequency
        step = max(1, int(np.ceil(np.count_nonzero(kept) / max_points)))
        return {"dominant_frequency": self.dominant_frequency,
                "sampling_frequency": self.sampling_frequency,
                "duration": self.duration,
                "frequency": self.frequency[kept][::step].tolist(),
                "power": self.power[kept][::step].tolist()}


def uniform_series(time, values):
    """(sampling frequency, values on uniform steps): the series as is when its steps are
    uniform to 1e-6, else linearly interpolated onto the median step."""
    time = np.asarray(time, float)
    values = np.asarray(values, float)
    order = np.argsort(time, kind="stable")
    time, values = time[order], values[order]
    keep = np.concatenate(([True], np.diff(time) > 0))
    time, values = time[keep], values[keep]
    step = float(np.median(np.diff(time)))
    if np.max(np.abs(np.diff(time) - step)) > 1e-6 * step:
        uniform = np.arange(time[0], time[-1] + 0.5 * step, step)
        values = np.interp(uniform, time, values)
    return 1.0 / step, values


def dominant_frequency(time, values, min_frequency=DEFAULT_MIN_FREQUENCY, segment=DEFAULT_SEGMENT):
    """A6: :class:`PressureSpectrum` of a series; ``dominant_frequency`` None when there are
    fewer than 16 samples, no oscillation or no peak above ``min_frequency``."""
    time = np.asarray(time, float)
    if len(time) < 16:
        return PressureSpectrum(np.zeros(0), np.zeros(0), None, None, 0.0)
    fs, signal = uniform_series(time, values)
    scale = max(1.0, float(np.max(np.abs(signal))))
    signal = detrend(signal, type="linear")
    if np.std(signal) <= 1e-9 * scale:     # constant (or linear) signal: round-off only
        return PressureSpectrum(np.zeros(0), np.zeros(0), None, float(fs), float(time[-1] - time[0]))
    nperseg = int(min(len(signal), max(16, round(segment * fs))))
    nfft = int(2 ** np.ceil(np.log2(8 * nperseg)))
    frequency, power = welch(signal, fs=fs, window="hann", nperseg=nperseg, nfft=nfft,
                             detrend=False)
    peaks, _ = find_peaks(power)
    resolved = max(min_frequency, fs / nperseg)   # at least one period in a segment
    peaks = peaks[frequency[peaks] > resolved]   # local maxima: no leakage of slower drifts
    dominant = None
    if len(peaks) and np.any(power[peaks] > 0):
        i = peaks[np.argmax(power[peaks])]
        dominant = float(frequency[i])
        if 0 < i < len(power) - 1 and np.all(power[i - 1:i + 2] > 0):
            a, b, c = np.log(power[i - 1:i + 2])
            denominator = a - 2 * b + c
            if denominator < 0:
                dominant += 0.5 * (a - c) / denominator * (frequency[1] - frequency[0])
    return PressureSpectrum(frequency, power, dominant, float(fs), float(time[-1] - time[0]))


def estimator_check(time, values, min_frequency=DEFAULT_MIN_FREQUENCY):
    """How far A6 depends on its estimator, on a record of T s: the dominant frequency with
    Welch segments of T, T/2 and T/3, and on each half of the record (segments of T/2). A
    bed's own rate holds across them; a peak that moves says the record is too short for it,
    or that the bed changed its rate between the halves."""
    time = np.asarray(time, float)
    values = np.asarray(values, float)
    if len(time) < 32:
        return {"segments": [], "halves": []}
    record = float(time[-1] - time[0])
    segments = [{"segment": record / parts,
                 "dominant_frequency": dominant_frequency(time, values, min_frequency,
                                                          record / parts).dominant_frequency}
                for parts in (1, 2, 3)]
    middle = 0.5 * (time[0] + time[-1])
    halves = [dominant_frequency(time[half], values[half], min_frequency, 0.5 * record).dominant_frequency
              for half in (time < middle, time >= middle)]
    return {"segments": segments, "halves": halves}
