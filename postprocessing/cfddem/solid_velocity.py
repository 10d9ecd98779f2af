"""A2 (SPEC section 6): Eulerian solid velocity and mean particle speed.

The bed plane is divided into 20 columns across the width and 80 rows of 0.005 m above the
distributor (the paper's 20 x 80 cells of 0.0025 x 0.005 m on its 0.05 x 0.4 m bed). In each
particle snapshot of the averaging window the velocity of a cell is the mean velocity of the
particles whose centres are in it; the field is the average of these over the snapshots in
which the cell holds particles. The window is the last ``window`` seconds (default 1 s, SPEC)
or the whole run if shorter, and never reaches before ``start_time`` (the start-up that
``cfdDemAnalyse --start`` drops from every analysis)."""
from dataclasses import dataclass

import numpy as np

N_COLUMNS = 20
N_ROWS = 80
ROW_HEIGHT = 0.005          # m
DEFAULT_WINDOW = 1.0        # s


@dataclass
class VelocityGrid:
    """Cells of the solid-velocity field: ``x_edges`` (columns), ``z_edges`` (rows), m."""
    x_edges: np.ndarray
    z_edges: np.ndarray

    @classmethod
    def for_width(cls, width, n_columns=N_COLUMNS, n_rows=N_ROWS, row_height=ROW_HEIGHT):
        return cls(np.linspace(0.0, width, n_columns + 1), np.arange(n_rows + 1) * row_height)

    @property
    def x(self):
        return 0.5 * (self.x_edges[1:] + self.x_edges[:-1])

    @property
    def z(self):
        return 0.5 * (self.z_edges[1:] + self.z_edges[:-1])

    @property
    def shape(self):
        return (len(self.z_edges) - 1, len(self.x_edges) - 1)

    def cell_of(self, x, z):
        """(row, column) of points; -1 outside the grid."""
        column = np.searchsorted(self.x_edges, x, side="right") - 1
        row = np.searchsorted(self.z_edges, z, side="right") - 1
        # a point on the far wall belongs to the last cell
        column = np.where(x == self.x_edges[-1], len(self.x_edges) - 2, column)
        outside = (column < 0) | (column >= self.shape[1]) | (row < 0) | (row >= self.shape[0])
        return np.where(outside, -1, row), np.where(outside, -1, column)

    def bin_mean(self, x, z, values):
        """Mean of ``values`` (n x k) in each cell: (rows, columns, k) with NaN where empty,
        and the count of points per cell."""
        values = np.asarray(values, float).reshape(len(x), -1)
        row, column = self.cell_of(np.asarray(x, float), np.asarray(z, float))
        inside = row >= 0
        total = np.zeros(self.shape + (values.shape[1],))
        count = np.zeros(self.shape)
        np.add.at(total, (row[inside], column[inside]), values[inside])
        np.add.at(count, (row[inside], column[inside]), 1.0)
        with np.errstate(invalid="ignore", divide="ignore"):
            mean = np.where(count[..., None] > 0, total / np.maximum(count, 1)[..., None], np.nan)
        return mean, count


@dataclass
class SolidVelocity:
    grid: VelocityGrid
    ux: np.ndarray              # (rows, columns) m/s, NaN where no particle was ever
    uz: np.ndarray
    particles_per_cell: np.ndarray   # mean count over the window's snapshots
    mean_particle_speed: float  # m/s, mean |v| over particles and snapshots (3-D speed)
    window_start: float
    window_end: float
    n_snapshots: int

    @property
    def has_particles(self):
        return np.isfinite(self.ux) & np.isfinite(self.uz)

    def summary(self):
        def as_list(a):
            return [[None if not np.isfinite(v) else float(v) for v in row] for row in a]
        return {"n_snapshots": self.n_snapshots,
                "window_start": self.window_start, "window_end": self.window_end,
                "x": self.grid.x.tolist(), "z": self.grid.z.tolist(),
                "ux": as_list(self.ux), "uz": as_list(self.uz),
                "mean_particle_speed": self.mean_particle_speed}


def average_cell_velocity(grid, snapshots):
    """The field from an iterable of (positions n x 3, velocities n x 3) in analysis coordinates.

    Returns (ux, uz, particles per cell, mean particle speed, number of snapshots)."""
    velocity_sum = np.zeros(grid.shape + (2,))
    snapshots_with_particles = np.zeros(grid.shape)
    particle_count = np.zeros(grid.shape)
    speeds = []
    n = 0
    for position, velocity in snapshots:
        n += 1
        cell_mean, count = grid.bin_mean(position[:, 0], position[:, 2], velocity[:, [0, 2]])
        occupied = count > 0
        velocity_sum[occupied] += cell_mean[occupied]
        snapshots_with_particles += occupied
        particle_count += count
        if len(velocity):
            speeds.append(float(np.linalg.norm(velocity, axis=1).mean()))
    with np.errstate(invalid="ignore", divide="ignore"):
        field = np.where(snapshots_with_particles[..., None] > 0,
                         velocity_sum / np.maximum(snapshots_with_particles, 1)[..., None], np.nan)
    per_cell = particle_count / max(n, 1)
    mean_speed = float(np.mean(speeds)) if speeds else None
    return field[..., 0], field[..., 1], per_cell, mean_speed, n


def window_indices(times, window):
    """Indices of the times within the last ``window`` seconds (all if the run is shorter)."""
    times = np.asarray(times, float)
    if len(times) == 0:
        return np.array([], int)
    start = times[-1] - window
    return np.nonzero(times >= start - 1e-12 * max(1.0, abs(start)))[0]


def analyse_solid_velocity(run, window=DEFAULT_WINDOW, start_time=0.0):
    """A2 on a :class:`cfddem.run.Run`: snapshots with particles within the window, none
    before ``start_time``."""
    grid = VelocityGrid.for_width(run.width)
    with_particles = [k for k in range(len(run.snapshot_time))
                      if run.snapshot_time[k] >= start_time and run.has_particles(k)]
    times = run.snapshot_time[with_particles]
    chosen = [with_particles[i] for i in window_indices(times, window)]

    def snapshots():
        for k in chosen:
            p = run.particles(k)
            yield p.position, p.velocity

    ux, uz, per_cell, speed, n = average_cell_velocity(grid, snapshots())
    start = float(run.snapshot_time[chosen[0]]) if chosen else None
    end = float(run.snapshot_time[chosen[-1]]) if chosen else None
    return SolidVelocity(grid, ux, uz, per_cell, speed, start, end, n)


def field_difference(a_ux, a_uz, b_ux, b_uz):
    """RMS of the vector difference and Pearson correlation of the components (ux and uz
    together) over the cells where both fields are defined; (None, None, 0) with no such cells."""
    both = np.isfinite(a_ux) & np.isfinite(a_uz) & np.isfinite(b_ux) & np.isfinite(b_uz)
    n = int(both.sum())
    if n == 0:
        return None, None, 0
    du = (a_ux - b_ux)[both]
    dw = (a_uz - b_uz)[both]
    rms = float(np.sqrt(np.mean(du ** 2 + dw ** 2)))
    a = np.concatenate([a_ux[both], a_uz[both]])
    b = np.concatenate([b_ux[both], b_uz[both]])
    if np.std(a) == 0 or np.std(b) == 0:
        correlation = 1.0 if np.allclose(a, b) else None
    else:
        correlation = float(np.corrcoef(a, b)[0, 1])
    return rms, correlation, n
