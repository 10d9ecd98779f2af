"""Synthetic runs in the HDF5 layout of docs/hdf5-output.md, with known answers, for the
tests of postprocessing/cfddem (written with h5py)."""
import os
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
POSTPROCESSING = os.path.normpath(os.path.join(HERE, "..", "..", "postprocessing"))
BIN = os.path.join(POSTPROCESSING, "bin")
if POSTPROCESSING not in sys.path:
    sys.path.insert(0, POSTPROCESSING)

CELL = 0.0024          # m, the mesh cells (SPEC section 3)
N_COLUMNS = 21         # 21 x 2.4 mm = 0.0504 m, the paper's bed width
PLENUM = 0.0024        # m, one plenum row under the distributor
THICKNESS = 0.0058
EMULSION = 0.4


class SyntheticRun:
    """A pseudo-2D run: ``n_rows`` cell rows above one plenum row, ``N_COLUMNS`` columns.

    Fill ``frames`` (gas voidage, rows x columns *above the plate*, via :meth:`add_frame`),
    ``series`` and ``particles`` (per snapshot: positions in analysis coordinates and
    velocities), then :meth:`write`."""

    def __init__(self, n_rows=100, bed_height=0.22, parameters=None):
        self.n_rows = n_rows
        self.bed_height = bed_height
        self.width = N_COLUMNS * CELL
        self.x = (np.arange(N_COLUMNS) + 0.5) * CELL                 # from the left wall
        self.z = (np.arange(n_rows) + 0.5) * CELL                    # above the plate
        self.frames, self.times, self.particles = [], [], []
        self.series_time = np.arange(0, 1.0, 1e-3)
        self.pressure_drop = np.full_like(self.series_time, 1000.0)
        self.probe_voidage = np.full_like(self.series_time, EMULSION)
        self.parameters = {"hamakerConstant": 0.0, "superficialVelocity": 0.9,
                           "particleDiameter": 580e-6, "particleDensity": 1556.0,
                           "caseName": "synthetic"}
        self.parameters.update(parameters or {})
        self.omit = set()

    def emulsion(self):
        """A bed of EMULSION voidage up to bed_height, freeboard (voidage 1) above."""
        field = np.full((self.n_rows, N_COLUMNS), EMULSION)
        field[self.z > self.bed_height] = 1.0
        return field

    def circle(self, field, x, z, radius, voidage=1.0):
        """Cells whose centres are within ``radius`` of (x, z) get ``voidage``."""
        zz, xx = np.meshgrid(self.z, self.x, indexing="ij")
        field[(xx - x) ** 2 + (zz - z) ** 2 <= radius ** 2] = voidage
        return field

    def add_frame(self, time, field, particles=None):
        self.times.append(float(time))
        self.frames.append(field)
        self.particles.append(particles)

    def write(self, path):
        zc = np.concatenate(([PLENUM / 2], PLENUM + self.z))
        zz, xx = np.meshgrid(zc, self.x, indexing="ij")
        centres = np.stack([xx.ravel(), np.full(xx.size, THICKNESS / 2), zz.ravel()], axis=1)
        order = np.random.default_rng(1).permutation(len(centres))   # any cell order
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        with h5py.File(path, "w") as f:
            f.attrs["format"] = "cfdDem-1"
            p = f.create_group("parameters")
            for key, value in self.parameters.items():
                p.attrs[key] = value
            p.attrs["domainMin"] = np.array([0.0, 0.0, 0.0])
            p.attrs["domainMax"] = np.array([self.width, THICKNESS, PLENUM + self.n_rows * CELL])
            p.attrs["probeLocation"] = np.array([self.width / 2, THICKNESS / 2, PLENUM + 0.065])
            self._dataset(f, "/mesh/cellCentres", centres[order])
            self._dataset(f, "/mesh/cellVolumes", np.full(len(centres), CELL * CELL * THICKNESS))
            self._dataset(f, "/series/time", self.series_time)
            self._dataset(f, "/series/pressureDrop", self.pressure_drop)
            self._dataset(f, "/series/probeVoidage", self.probe_voidage)
            self._dataset(f, "/snapshots/time", np.array(self.times))
            rng = np.random.default_rng(2)
            for k, (time, field, particles) in enumerate(zip(self.times, self.frames, self.particles)):
                name = f"/snapshots/{k:06d}"
                full = np.vstack([np.full((1, N_COLUMNS), EMULSION), field])
                self._dataset(f, name + "/gas/voidage", full.reshape(-1)[order])
                f.require_group(name).attrs["time"] = time
                if particles is not None:
                    position, velocity = particles
                    n = len(position)
                    shuffle = rng.permutation(n)
                    ids = np.arange(1, n + 1)
                    stored = position + np.array([0.0, 0.0, PLENUM])
                    self._dataset(f, name + "/particles/id", ids[shuffle])
                    self._dataset(f, name + "/particles/position", stored[shuffle])
                    self._dataset(f, name + "/particles/velocity", velocity[shuffle])
                    self._dataset(f, name + "/particles/radius", np.full(n, 290e-6))
        return path

    def _dataset(self, f, name, data):
        if name not in self.omit:
            f.create_dataset(name, data=data)


def rising_bubble_run(speed_cells_per_frame=2, dt=0.01, radius=0.012, z0=0.0312, z_end=0.19):
    """One bubble (circle of voidage 1 in the 0.4 emulsion) rising at
    speed_cells_per_frame * CELL / dt (0.48 m/s by default), centred on cell centres."""
    run = SyntheticRun()
    x = run.x[N_COLUMNS // 2]
    k, z = 0, z0
    while z <= z_end:
        run.add_frame(k * dt, run.circle(run.emulsion(), x, z, radius))
        k += 1
        z += speed_cells_per_frame * CELL
    return run, speed_cells_per_frame * CELL / dt


def merge_and_split_run(dt=0.01):
    """Two bubbles that merge into one (one coalescence), which later splits in two (one
    break-up); plus a lone bubble rising beside them (no events)."""
    run = SyntheticRun()
    centre = run.x[N_COLUMNS // 2]
    lone_x = run.x[2]
    layout = [  # list of (x offset, z, radius) per frame
        [(-0.012, 0.060, 0.006), (0.012, 0.060, 0.006)],
        [(-0.009, 0.065, 0.006), (0.009, 0.065, 0.006)],
        [(0.0, 0.070, 0.013)],                                   # merged
        [(0.0, 0.075, 0.013)],
        [(-0.009, 0.080, 0.006), (0.009, 0.080, 0.006)],         # split
        [(-0.011, 0.085, 0.006), (0.011, 0.085, 0.006)],
    ]
    for k, circles in enumerate(layout):
        field = run.emulsion()
        for dx, z, r in circles:
            run.circle(field, centre + dx, z, r)
        run.circle(field, lone_x, 0.03 + 0.0048 * k, 0.0025)
        run.add_frame(k * dt, field)
    return run


def full_run(parameters=None, emulsion_peak=0.45, frequency=7.6, seed=7):
    """A run with every analysis defined: the rising bubble (A3/A4), a bimodal probe voidage
    (A1), particles in the lower bed rising in the centre and falling at the walls (A2) and a
    pressure drop oscillating at ``frequency`` (A6)."""
    run, _ = rising_bubble_run()
    run.parameters.update(parameters or {})
    rng = np.random.default_rng(seed)
    run.series_time = np.arange(0.0, 20.0, 1e-3)
    n = run.series_time.size
    bubble = rng.uniform(size=n) < 0.3
    run.probe_voidage = np.clip(np.where(bubble, rng.normal(0.97, 0.01, n),
                                         rng.normal(emulsion_peak, 0.03, n)), 0.0, 1.0)
    run.pressure_drop = (1000.0 + 50.0 * np.sin(2 * np.pi * frequency * run.series_time)
                         + rng.normal(0.0, 20.0, n))
    for k in range(len(run.times)):
        x = rng.uniform(0.0, run.width, 400)
        z = rng.uniform(0.0, 0.1, 400)
        ux = 0.05 * np.sin(2 * np.pi * x / run.width)
        uz = 0.2 * np.cos(2 * np.pi * x / run.width) + 0.01 * k
        position = np.stack([x, np.full_like(x, THICKNESS / 2), z], axis=1)
        velocity = np.stack([ux, np.zeros_like(x), uz], axis=1)
        run.particles[k] = (position, velocity)
    return run
