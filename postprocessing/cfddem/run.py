"""Reading a cfdDemFoam run: the HDF5 file of docs/hdf5-output.md (format ``cfdDem-1``).

The beds are pseudo-2D (SPEC section 3: one cell through the thickness), so the gas cells are
mapped onto a structured (x, z) grid; cells that share (x, z) (a mesh with several cells in y)
are averaged. Coordinates of the analyses: x from the left wall (domainMin x), z above the
distributor plate (``/parameters`` attribute ``distributorHeight``, else 0.0024 m, the
plenum cell of our meshes; a CLI option overrides it).

Every problem with the input raises :class:`AnalysisInputError`, which names the file and what
is wrong; the command-line tools print it as ``cfdDemAnalyse: error: <file>: <what>``.
"""
import os
from dataclasses import dataclass, field

import numpy as np

try:
    import h5py
except ImportError:  # pragma: no cover - h5py is a requirement of the package
    h5py = None

DEFAULT_DISTRIBUTOR_HEIGHT = 0.0024  # m: the plenum cell under the plate in our meshes
GRAVITY = 9.81                        # m/s^2 (SPEC section 2)
MIN_SEPARATION = 0.4e-9               # m, h_min (SPEC section 2)
RUN_FILE_IN_CASE = os.path.join("postProcessing", "cfdDem.h5")


class AnalysisInputError(Exception):
    """Unusable input: ``path`` is the file, ``what`` says what is wrong with it."""

    def __init__(self, path, what):
        super().__init__(f"{path}: {what}")
        self.path = str(path)
        self.what = what


def particle_weight(particle_diameter, particle_density):
    """m g of a sphere (N), of a diameter or an array of them."""
    return particle_density * np.pi / 6.0 * np.asarray(particle_diameter, float) ** 3 * GRAVITY


def bond_number(hamaker_constant, particle_diameter, particle_density):
    """Bond number Bo = F_max / (m g) of equal spheres (SPEC section 2, paper Table 3):
    F_max = H R* / (6 h_min^2) with R* = R/2, m from the diameter and the density."""
    radius = 0.5 * particle_diameter
    f_max = hamaker_constant * (radius / 2.0) / (6.0 * MIN_SEPARATION ** 2)
    return float(f_max / particle_weight(particle_diameter, particle_density))


def resolve_run_file(path):
    """The HDF5 file of a case folder (``<case>/postProcessing/cfdDem.h5``) or the file itself."""
    path = str(path)
    if os.path.isdir(path):
        candidate = os.path.join(path, RUN_FILE_IN_CASE)
        if not os.path.exists(candidate):
            raise AnalysisInputError(candidate, "no such file (the case folder has no run output; "
                                                "run the case first or give the .h5 file)")
        return candidate
    if not os.path.exists(path):
        raise AnalysisInputError(path, "no such file or folder")
    return path


@dataclass
class CellGrid:
    """Structured (x, z) grid of the gas cells. ``x``/``z``: cell-centre coordinates of the
    columns/rows in analysis coordinates; ``x_edges``/``z_edges``: cell faces;
    ``index``: for each mesh cell its (row, column)."""
    x: np.ndarray
    z: np.ndarray
    x_edges: np.ndarray
    z_edges: np.ndarray
    row_of_cell: np.ndarray
    column_of_cell: np.ndarray

    @property
    def shape(self):
        return (len(self.z), len(self.x))

    @property
    def cell_areas(self):
        """Area of each (row, column) cell in the x-z plane (m^2)."""
        return np.outer(np.diff(self.z_edges), np.diff(self.x_edges))

    def to_grid(self, cell_values):
        """Cell values (nCells) as a (rows, columns) array; NaN where the grid has no cell."""
        total = np.zeros(self.shape)
        count = np.zeros(self.shape)
        np.add.at(total, (self.row_of_cell, self.column_of_cell), cell_values)
        np.add.at(count, (self.row_of_cell, self.column_of_cell), 1.0)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(count > 0, total / np.maximum(count, 1), np.nan)


def _unique_coordinates(values, tolerance):
    """Sorted distinct values, merging those closer than ``tolerance``."""
    ordered = np.sort(values)
    keep = np.concatenate(([True], np.diff(ordered) > tolerance))
    groups = np.cumsum(keep) - 1
    return np.array([ordered[groups == g].mean() for g in range(groups[-1] + 1)])


def _faces(centres, low, high):
    """Faces between sorted centres, the outer ones at ``low``/``high`` (or mirrored)."""
    if len(centres) == 1:
        return np.array([low, high])
    mid = 0.5 * (centres[1:] + centres[:-1])
    first = low if low is not None else centres[0] - (mid[0] - centres[0])
    last = high if high is not None else centres[-1] + (centres[-1] - mid[-1])
    return np.concatenate(([first], mid, [last]))


def build_cell_grid(cell_centres, x_origin, z_origin, domain_min=None, domain_max=None):
    """Map the cell centres (nCells x 3) to a structured (x, z) grid (see :class:`CellGrid`)."""
    xs, zs = cell_centres[:, 0], cell_centres[:, 2]
    span = max(np.ptp(xs), np.ptp(zs), 1e-12)
    tolerance = 1e-6 * span
    x_columns = _unique_coordinates(xs, tolerance)
    z_rows = _unique_coordinates(zs, tolerance)
    column = np.clip(np.searchsorted(x_columns, xs - tolerance), 0, len(x_columns) - 1)
    row = np.clip(np.searchsorted(z_rows, zs - tolerance), 0, len(z_rows) - 1)
    x_low = domain_min[0] if domain_min is not None else None
    x_high = domain_max[0] if domain_max is not None else None
    z_low = domain_min[2] if domain_min is not None else None
    z_high = domain_max[2] if domain_max is not None else None
    x_edges = _faces(x_columns, x_low, x_high)
    z_edges = _faces(z_rows, z_low, z_high)
    return CellGrid(x=x_columns - x_origin, z=z_rows - z_origin,
                    x_edges=x_edges - x_origin, z_edges=z_edges - z_origin,
                    row_of_cell=row, column_of_cell=column)


@dataclass
class ParticleSnapshot:
    """Particles of one snapshot, sorted by id, in analysis coordinates."""
    time: float
    id: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    radius: np.ndarray


@dataclass
class Run:
    """A run read from its HDF5 file (SI units, analysis coordinates).

    ``voidage`` is (nSnapshots, rows, columns) on ``grid``; particles are read on demand by
    :meth:`particles` (they can be large)."""
    path: str
    parameters: dict
    distributor_height: float
    x_origin: float
    width: float
    height: float
    grid: CellGrid
    series_time: np.ndarray
    pressure_drop: np.ndarray
    probe_voidage: np.ndarray
    snapshot_time: np.ndarray
    voidage: np.ndarray
    snapshot_names: list = field(default_factory=list)
    band_scale: float = 1.0   # A3/A4 bands x this (a reduced bed's analysisScale, SPEC 5)

    @property
    def hamaker_constant(self):
        return _float_or_none(self.parameters.get("hamakerConstant"))

    @property
    def hamaker_slot(self):
        """H of the beads against the slot faces (None in files written before it was kept)."""
        return _float_or_none(self.parameters.get("hamakerSlot"))

    @property
    def hamaker_wall(self):
        """H of the beads against the side walls and the distributor (None: an older file)."""
        return _float_or_none(self.parameters.get("hamakerWall"))

    @property
    def friction_slot(self):
        """The beads' friction coefficient on the slot faces (None: an older file, or an
        input without that wall type)."""
        return _friction_or_none(self.parameters.get("frictionSlot"))

    @property
    def friction_wall(self):
        """The beads' friction coefficient on the side walls and the distributor (None: as above)."""
        return _friction_or_none(self.parameters.get("frictionWall"))

    @property
    def normal_stiffness(self):
        """The beads' normal contact stiffness k_n (N/m; Allrun -kn; None: an older file or
        an input without a linear spring)."""
        value = _float_or_none(self.parameters.get("normalStiffness"))
        return None if value is None or value <= 0 else value

    @property
    def friction_limit(self):
        """The Coulomb limit's normal force (Allrun -frictionLimit): "contact" (the spring +
        dashpot force, the paper's literal reading) or "net" (that minus the van der Waals
        pull); None in files written before it was kept."""
        value = self.parameters.get("frictionLimit")
        if isinstance(value, bytes):
            value = value.decode()
        return None if value is None else str(value)

    @property
    def real_stiffness(self):
        """k_real of stiffness-consistent cohesion (N/m; Allrun -kReal); None when off or
        not recorded."""
        value = _float_or_none(self.parameters.get("realStiffness"))
        return None if value is None or value <= 0 else value

    @property
    def cohesion_scale(self):
        """The factor sqrt(k_n / k_real) on the van der Waals force of stiffness-consistent
        cohesion (SPEC section 2, Kobayashi et al. 2013); 1 when it is off."""
        if self.real_stiffness is None or self.normal_stiffness is None:
            return 1.0
        return float(np.sqrt(self.normal_stiffness / self.real_stiffness))

    @property
    def superficial_velocity(self):
        return _float_or_none(self.parameters.get("superficialVelocity"))

    @property
    def superficial_velocity_from(self):
        """The time since which the inlet has had superficial_velocity (0: from the start;
        a gas speed ramped up, Allrun -ramp, reaches it later; None: an older file)."""
        return _float_or_none(self.parameters.get("superficialVelocityFrom"))

    @property
    def cross_section(self):
        """The domain's x-y extent (m^2), the slot's cross-section; None where not recorded."""
        p = self.parameters
        if "domainMin" not in p or "domainMax" not in p:
            return None
        low, high = np.asarray(p["domainMin"], float), np.asarray(p["domainMax"], float)
        return float((high[0] - low[0]) * (high[1] - low[1]))

    @property
    def bed_weight_per_area(self):
        """The beads' weight over the slot's cross-section (Pa): nParticles beads of the run's
        diameter and density over the domain's x-y extent; None where one is missing."""
        p = self.parameters
        n, d, rho = (_float_or_none(p.get(k)) for k in ("nParticles", "particleDiameter",
                                                         "particleDensity"))
        area = self.cross_section
        if n is None or d is None or rho is None or area is None:
            return None
        return float(n * particle_weight(d, rho) / area)

    @property
    def bond(self):
        h = self.hamaker_constant
        d = _float_or_none(self.parameters.get("particleDiameter"))
        rho = _float_or_none(self.parameters.get("particleDensity"))
        if h is None or d is None or rho is None:
            return None
        return float(bond_number(h, d, rho))

    @property
    def bond_effective(self):
        """The Bond number the beads feel: ``bond`` x ``cohesion_scale`` (equal to ``bond``
        unless stiffness-consistent cohesion is on)."""
        bond = self.bond
        return None if bond is None else bond * self.cohesion_scale

    def particles(self, k):
        """The particles of snapshot ``k`` (sorted by id), positions in analysis coordinates."""
        name = self.snapshot_names[k]
        with _open(self.path) as f:
            group = f"/snapshots/{name}/particles"
            ids = _dataset(f, self.path, group + "/id", ndim=1).astype(np.int64)
            n = len(ids)
            position = _dataset(f, self.path, group + "/position", shape=(n, 3))
            velocity = _dataset(f, self.path, group + "/velocity", shape=(n, 3))
            radius = _dataset(f, self.path, group + "/radius", shape=(n,))
        order = np.argsort(ids, kind="stable")
        position = position[order].copy()
        position[:, 0] -= self.x_origin
        position[:, 2] -= self.distributor_height
        return ParticleSnapshot(float(self.snapshot_time[k]), ids[order], position,
                                velocity[order], radius[order])

    def has_particles(self, k):
        name = self.snapshot_names[k]
        with _open(self.path) as f:
            return f"/snapshots/{name}/particles/position" in f


def _float_or_none(value):
    if value is None:
        return None
    try:
        return float(np.asarray(value).reshape(-1)[0])
    except (TypeError, ValueError):
        return None


def _friction_or_none(value):
    """A friction coefficient of the run's parameters: runOutput writes -1 where the input
    has no such atom type."""
    value = _float_or_none(value)
    return None if value is None or value < 0 else value


def _decode(value):
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    if isinstance(value, np.ndarray):
        if value.dtype.kind in "SO":
            items = [_decode(v) for v in value.reshape(-1)]
            return items[0] if len(items) == 1 else items
        return value.tolist() if value.size > 1 else value.reshape(-1)[0].item()
    if isinstance(value, np.generic):
        return value.item()
    return value


class _open:
    """``h5py.File`` opened read-only, with its failures as :class:`AnalysisInputError`."""

    def __init__(self, path):
        self.path = path

    def __enter__(self):
        if not os.path.exists(self.path):
            raise AnalysisInputError(self.path, "no such file")
        with open(self.path, "rb") as raw:
            signature = raw.read(8)
        if signature != b"\x89HDF\r\n\x1a\n":
            # HDF5 also allows a user block before the signature; h5py decides in that case.
            if not h5py.is_hdf5(self.path):
                raise AnalysisInputError(self.path, "not an HDF5 file (no HDF5 signature)")
        try:
            self.file = h5py.File(self.path, "r")
        except OSError as error:
            raise AnalysisInputError(self.path, f"unreadable HDF5 file (truncated or corrupt?): {error}")
        return self.file

    def __exit__(self, *exc):
        self.file.close()
        return False


def _dataset(f, path, name, ndim=None, shape=None):
    """Read dataset ``name`` as a float/int array, checking it exists and has the right shape."""
    if name not in f:
        raise AnalysisInputError(path, f"missing dataset {name} (see docs/hdf5-output.md)")
    try:
        data = f[name][()]
    except (OSError, KeyError, ValueError) as error:
        raise AnalysisInputError(path, f"dataset {name} is unreadable (truncated file?): {error}")
    data = np.asarray(data)
    if ndim is not None and data.ndim != ndim:
        raise AnalysisInputError(path, f"dataset {name} has {data.ndim} dimensions, expected {ndim}")
    if shape is not None:
        if data.ndim != len(shape) or any(s is not None and s != d for s, d in zip(shape, data.shape)):
            raise AnalysisInputError(path, f"dataset {name} has shape {data.shape}, expected "
                                           f"{tuple('n' if s is None else s for s in shape)}")
    return data


def load_run(path, distributor_height=None, band_scale=None):
    """Read a run (case folder or .h5 file) into a :class:`Run`.

    ``distributor_height`` (m, mesh z of the plate) overrides the file's ``distributorHeight``."""
    path = resolve_run_file(path)
    try:
        with _open(path) as f:
            run = _read_run(f, path, distributor_height)
    except AnalysisInputError:
        raise
    except (OSError, KeyError, RuntimeError) as error:
        raise AnalysisInputError(path, f"unreadable HDF5 content (truncated or corrupt?): {error}")
    if band_scale is not None:
        if not band_scale > 0:
            raise AnalysisInputError(path, f"the band scale is {band_scale}; it must be > 0")
        run.band_scale = float(band_scale)
    return run


def _read_run(f, path, distributor_height):
    parameters = {}
    if "parameters" in f:
        parameters = {key: _decode(value) for key, value in f["parameters"].attrs.items()}
    centres = _dataset(f, path, "/mesh/cellCentres", shape=(None, 3))
    if len(centres) == 0:
        raise AnalysisInputError(path, "dataset /mesh/cellCentres is empty")
    series_time = _dataset(f, path, "/series/time", ndim=1)
    n_steps = len(series_time)
    pressure_drop = _dataset(f, path, "/series/pressureDrop", shape=(n_steps,))
    probe_voidage = _dataset(f, path, "/series/probeVoidage", shape=(n_steps,))
    snapshot_time = _dataset(f, path, "/snapshots/time", ndim=1)

    domain_min = np.asarray(parameters["domainMin"], float) if "domainMin" in parameters else None
    domain_max = np.asarray(parameters["domainMax"], float) if "domainMax" in parameters else None
    if distributor_height is None:
        distributor_height = _float_or_none(parameters.get("distributorHeight"))
    if distributor_height is None:
        distributor_height = DEFAULT_DISTRIBUTOR_HEIGHT
    grid0 = build_cell_grid(centres, 0.0, 0.0, domain_min, domain_max)
    x_origin = grid0.x_edges[0]
    grid = build_cell_grid(centres, x_origin, distributor_height, domain_min, domain_max)
    width = grid.x_edges[-1] - grid.x_edges[0]
    height = grid.z_edges[-1]

    names = sorted(key for key in f["snapshots"].keys() if key.isdigit()) if "snapshots" in f else []
    if len(names) < len(snapshot_time):
        raise AnalysisInputError(path, f"/snapshots/time lists {len(snapshot_time)} snapshots but "
                                       f"only {len(names)} snapshot groups exist")
    names = names[:len(snapshot_time)]
    n_cells = len(centres)
    voidage = np.empty((len(names),) + grid.shape)
    for k, name in enumerate(names):
        cells = _dataset(f, path, f"/snapshots/{name}/gas/voidage", shape=(n_cells,))
        voidage[k] = grid.to_grid(cells)
    return Run(path=path, parameters=parameters, distributor_height=float(distributor_height),
               x_origin=float(x_origin), width=float(width), height=float(height), grid=grid,
               series_time=series_time.astype(float), pressure_drop=pressure_drop.astype(float),
               probe_voidage=probe_voidage.astype(float), snapshot_time=snapshot_time.astype(float),
               voidage=voidage, snapshot_names=names,
               band_scale=_float_or_none(parameters.get("analysisScale")) or 1.0)


def add_run_options(parser):
    """The options of every command that reads one of our runs (cfdDemAnalyse, cfdDemCompare,
    cfdDemExportReference)."""
    from .solid_velocity import DEFAULT_WINDOW
    parser.add_argument("--window", type=float, default=DEFAULT_WINDOW,
                        help="A2 averaging window: the last SECONDS of the run (default 1)")
    parser.add_argument("--start", type=float, default=0.0,
                        help="ignore series and gas snapshots before this time (s), the start-up")
    parser.add_argument("--distributor", type=float, default=None,
                        help="mesh z of the distributor plate (m); default the file's "
                             "distributorHeight, else 0.0024")
    parser.add_argument("--band-scale", type=float, default=None,
                        help="multiply the A3/A4 band heights and widths (default the file's "
                             "analysisScale, else 1: the paper's bands)")


def load_run_of(args, source):
    """:func:`load_run` with the options of :func:`add_run_options`."""
    return load_run(source, args.distributor, args.band_scale)
