"""The split of a coupled run over MPI ranks, ``cfdDemDecompose`` (issue: any number of ranks,
balanced).

The paper's bed is a slab: nx cells across, nz cells high, one cell through the slot. A run
on N ranks cuts it into Px columns x Pz bands (Px Pz = N); the DEM's processor grid
(``processors Px 1 Pz map xyz`` and the plugin's ``subdomain_cuts``) and OpenFOAM's manual
decomposition (``constant/cellDecomposition``) cut at the same cell faces, so that each
rank's particles lie in its own cells and the coupling exchanges only the spheres that
straddle a processor face.

Where the work is: the particles (the DEM and the coupling's locate, voidage and forces) and
the cells (the gas equations). A rank's work is modelled as
    n_particles + cell_weight n_cells + ghost_weight n_ghosts,
with cell_weight = 5 particles a cell (measured: the workstation bed, 16 200 beads and 600
cells, spends 15 % in the CFD and 85 % in the DEM and coupling, so a cell costs about
(0.15/600) / (0.85/16200) = 4.8 particles) and the ghosts (copies of the neighbours' beads
within the DEM's ghost cut-off, a bead diameter plus the neighbour skin, of every interior
face) at half a particle each. The particles are expected spread evenly over the bed's
fluidized height: its settled height (a packed bed of bulk voidage 0.386, the frictionless
settling's) times ``expansion`` (default 1.3, an assumption: the runs print the measured
balance, particles per rank max/mean, at their start and with their progress).

Columns take whole cell columns, as evenly as the cell count allows; bands are the contiguous
cell rows that minimise the most work of a band (a linear partition). Among the grids
Px x Pz = N that fit the cells, those within 5 % of the least work on the busiest rank are
kept and the one with the fewest bands wins: a column's share of the beads holds whatever the
bed does, a band's only for the height it was cut for.

    cfdDemDecompose -np N -cells NX NZ -cellSize S -slot T -plate Z0 -particles NP -diameter D
                    [-grid PXxPZ] [-expansion E] [-cellDecomposition FILE]

prints ``processorGrid Px 1 Pz``, ``subdomainCuts x ... z ...`` (positions in m) and a
summary; writes the cellDecomposition (cell i + nx k to rank column + Px band).
"""
import argparse
import math
import sys

CELL_WEIGHT = 5.0
GHOST_WEIGHT = 0.5
SETTLED_VOIDAGE = 0.386
NEIGHBOUR_SKIN = 1e-4
BAND_TOLERANCE = 0.05


class DecompositionError(ValueError):
    """A split that cannot be made (more ranks than cells, a bad grid)."""


def even_columns(nx, px):
    """Cell counts of px columns over nx cells, as even as whole cells allow."""
    return [nx // px + (1 if i < nx % px else 0) for i in range(px)]


def linear_partition(costs, parts):
    """Cut ``costs`` (a list, in order) into ``parts`` contiguous non-empty runs minimising the
    largest run's sum; returns the run lengths. Binary search on the largest sum with a greedy
    check, exact for non-negative costs up to the search's tolerance."""
    n = len(costs)
    if not 1 <= parts <= n:
        raise DecompositionError(f"{parts} bands over {n} cell rows")

    def greedy(limit):
        # fewest runs with sums <= limit, each run leaving at least one row per run to come
        lengths, run, length = [], 0.0, 0
        for k, c in enumerate(costs):
            rows_left = n - k
            runs_left = parts - len(lengths)
            if length and (run + c > limit or rows_left < runs_left):
                lengths.append(length)
                run, length = 0.0, 0
            run += c
            length += 1
        lengths.append(length)
        return lengths

    lo, hi = max(costs), sum(costs)
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if len(greedy(mid)) <= parts:
            hi = mid
        else:
            lo = mid
    lengths = greedy(hi)
    # fewer runs than asked (a light tail): split the longest runs until there are enough
    while len(lengths) < parts:
        k = max(range(len(lengths)), key=lambda i: lengths[i])
        lengths[k:k + 1] = [lengths[k] - lengths[k] // 2, lengths[k] // 2]
    return lengths


def row_particles(nz, cell, plate, top, particles):
    """Expected particles per cell row: spread evenly over [plate, top]."""
    rows = []
    for k in range(nz):
        lo, hi = k * cell, (k + 1) * cell
        overlap = max(0.0, min(hi, top) - max(lo, plate))
        rows.append(particles * overlap / (top - plate))
    return rows


class Split:
    """A grid px x pz with its column widths and band heights (in cells) and its modelled
    work per rank."""

    def __init__(self, px, pz, columns, bands, work):
        self.px, self.pz = px, pz
        self.columns, self.bands = columns, bands
        self.work = work            # [band][column]

    @property
    def busiest(self):
        return max(max(row) for row in self.work)

    @property
    def imbalance(self):
        flat = [w for row in self.work for w in row]
        return max(flat) / (sum(flat) / len(flat))

    def column_of_cell(self):
        owner = []
        for i, width in enumerate(self.columns):
            owner += [i] * width
        return owner

    def band_of_row(self):
        owner = []
        for j, height in enumerate(self.bands):
            owner += [j] * height
        return owner


def ghost_count(particles, width, height, faces_x, faces_z, diameter):
    """Ghosts of a subdomain width x height (m) holding ``particles``: the beads within the
    ghost cut-off (a diameter plus the neighbour skin) of each of its interior faces."""
    return particles * (diameter + NEIGHBOUR_SKIN) * (faces_x / width + faces_z / height)


def evaluate(px, pz, nx, rows, cell, diameter):
    """The split px x pz: even columns, bands by linear partition of particles + cells."""
    columns = even_columns(nx, px)
    row_work = [p + CELL_WEIGHT * nx for p in rows]
    bands = linear_partition(row_work, pz)
    work = []
    start = 0
    for j, height in enumerate(bands):
        band_particles = sum(rows[start:start + height])
        start += height
        faces_z = (j > 0) + (j < pz - 1)
        work_row = []
        for i, width in enumerate(columns):
            share = width / nx
            particles = band_particles * share
            faces_x = (i > 0) + (i < px - 1)
            ghosts = ghost_count(particles, width * cell, height * cell, faces_x, faces_z, diameter)
            work_row.append(particles + CELL_WEIGHT * width * height + GHOST_WEIGHT * ghosts)
        work.append(work_row)
    return Split(px, pz, columns, bands, work)


def choose(n_ranks, nx, nz, cell, rows, diameter, grid=None):
    """The split of n_ranks: the given grid (px, pz), or the best grid that fits."""
    if n_ranks < 1:
        raise DecompositionError(f"-np is {n_ranks}; it must be at least 1")
    if grid is not None:
        px, pz = grid
        if px * pz != n_ranks:
            raise DecompositionError(f"the grid {px}x{pz} has {px * pz} ranks, not -np {n_ranks}")
        if not (1 <= px <= nx and 1 <= pz <= nz):
            raise DecompositionError(f"the grid {px}x{pz} does not fit the {nx} x {nz} cells")
        return evaluate(px, pz, nx, rows, cell, diameter)
    candidates = [evaluate(px, n_ranks // px, nx, rows, cell, diameter)
                  for px in range(1, n_ranks + 1)
                  if n_ranks % px == 0 and px <= nx and n_ranks // px <= nz]
    if not candidates:
        raise DecompositionError(f"-np {n_ranks} does not split {nx} x {nz} cells into "
                                 "columns x bands of at least one cell each")
    # within 5 % of the least busiest rank, the fewest bands: a column's share of the beads
    # holds whatever the bed does, a band's only for the bed height it was cut for
    least = min(s.busiest for s in candidates)
    return min((s for s in candidates if s.busiest <= (1 + BAND_TOLERANCE) * least),
               key=lambda s: (s.pz, s.busiest))


def settled_top(plate, particles, diameter, width, slot):
    """The settled bed's top: a packed bed of bulk voidage 0.386 on the distributor."""
    volume = particles * math.pi * diameter ** 3 / 6
    return plate + volume / ((1 - SETTLED_VOIDAGE) * width * slot)


def cuts(sizes, cell):
    """Interior cut positions (m) of runs of ``sizes`` cells."""
    out, at = [], 0
    for s in sizes[:-1]:
        at += s
        out.append(at * cell)
    return out


def write_cell_decomposition(path, split, nx, nz):
    column, band = split.column_of_cell(), split.band_of_row()
    with open(path, "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class labelList; "
                "object cellDecomposition; }\n")
        f.write("// cfdDemDecompose: %d x %d ranks (columns x bands); cell i + %d k of the "
                "blockMesh -> rank column + %d band\n" % (split.px, split.pz, nx, split.px))
        f.write(f"{nx * nz}\n(\n")
        for k in range(nz):
            for i in range(nx):
                f.write(f"{column[i] + split.px * band[k]}\n")
        f.write(")\n")


def parse_grid(text):
    try:
        px, pz = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise DecompositionError(f"-grid is {text}; it must be <columns>x<bands>, e.g. 2x3")
    return px, pz


def main(argv=None):
    parser = argparse.ArgumentParser(prog="cfdDemDecompose", description=__doc__.split("\n\n")[0])
    parser.add_argument("-np", type=int, required=True)
    parser.add_argument("-cells", type=int, nargs=2, required=True, metavar=("NX", "NZ"))
    parser.add_argument("-cellSize", type=float, required=True)
    parser.add_argument("-slot", type=float, required=True)
    parser.add_argument("-plate", type=float, required=True)
    parser.add_argument("-particles", type=int, required=True)
    parser.add_argument("-diameter", type=float, required=True)
    parser.add_argument("-grid")
    parser.add_argument("-expansion", type=float, default=1.3)
    parser.add_argument("-cellDecomposition")
    args = parser.parse_args(argv)
    nx, nz = args.cells
    cell = args.cellSize
    if args.expansion < 1:
        raise DecompositionError(f"-expansion is {args.expansion}; it must be at least 1")
    settled = settled_top(args.plate, args.particles, args.diameter, nx * cell, args.slot)
    top = min(nz * cell, args.plate + args.expansion * (settled - args.plate))
    rows = row_particles(nz, cell, args.plate, top, args.particles)
    split = choose(args.np, nx, nz, cell, rows, args.diameter,
                   parse_grid(args.grid) if args.grid else None)
    print(f"processorGrid {split.px} 1 {split.pz}")
    print("subdomainCuts x " + " ".join(f"{c:.9g}" for c in cuts(split.columns, cell))
          + " z " + " ".join(f"{c:.9g}" for c in cuts(split.bands, cell)))
    print(f"cfdDemDecompose: {split.px} x {split.pz} ranks (columns x bands) over {nx} x {nz} "
          f"cells; columns of {'/'.join(map(str, split.columns))} cells, bands of "
          f"{'/'.join(map(str, split.bands))} cell rows; modelled work busiest/mean "
          f"{split.imbalance:.3f} (particles spread to {top:.4g} m)")
    if args.cellDecomposition:
        write_cell_decomposition(args.cellDecomposition, split, nx, nz)
    return 0


def guarded_main(argv=None):
    try:
        return main(argv)
    except DecompositionError as error:
        print(f"cfdDemDecompose: error: {error}", file=sys.stderr)
        return 1
