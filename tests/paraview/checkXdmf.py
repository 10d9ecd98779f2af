"""Opens a run's XDMF with ParaView's own reader (Xdmf3ReaderS, as the GUI does) and checks it
against the HDF5 file: both grids at every snapshot time, the gas as hexahedra with voidage,
U and p, the particles as vertex cells (a poly-vertex of one point per particle, so that a Surface or Points view
draws them) with id, velocity, radius and force, array sizes, and one value of every array.
    pvpython checkXdmf.py <run.xmf>
Prints CHECK lines; exit status 1 if any fails."""
import os
import sys

import h5py
import numpy as np
from paraview import servermanager
from paraview.simple import Xdmf3ReaderS
from vtkmodules.numpy_interface import dataset_adapter as dsa

# the XDMF's Polyvertex of one node per element: VTK poly-vertex cells of one point each
VTK_VERTEX, VTK_POLY_VERTEX, VTK_HEXAHEDRON = 1, 2, 12
failures = []


def check(label, ok, detail=""):
    print(f"CHECK {label}: {'PASS' if ok else 'FAIL'} {detail}")
    if not ok:
        failures.append(label)


def blocks(data):
    """The leaves of ParaView's multiblock output, in the XDMF's order: gas, particles."""
    found = []
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        found.append(it.GetCurrentDataObject())
        it.GoToNextItem()
    return found


xmf = sys.argv[1]
h5 = h5py.File(os.path.splitext(xmf)[0] + ".h5", "r")
times = h5["snapshots/time"][()]
names = sorted(k for k in h5["snapshots"].keys() if k.isdigit())
reader = Xdmf3ReaderS(FileName=[xmf])
reader.UpdatePipelineInformation()
check("the reader's times are the snapshot times", np.allclose(reader.TimestepValues, times, atol=1e-12),
      f"{len(reader.TimestepValues)} times, {len(times)} snapshots")

n_cells = len(h5["mesh/cellVolumes"])
# the second snapshot (gas only where particleSnapshotInterval is twice snapshotInterval),
# the first with particles after it, and the last
with_particles = [k for k in range(len(times)) if "particles" in h5[f"snapshots/{names[k]}"]]
check("some snapshots with particles", len(with_particles) > 1, f"{len(with_particles)}")
for k in sorted({1, min(with_particles[1:] or [0]), len(times) - 1}):
    # the XDMF's own time value (10 digits): the HDF5 file's 0.0049999999999999975 lies just
    # below the XDMF's 0.005, and ParaView would give the snapshot before
    reader.UpdatePipeline(reader.TimestepValues[k])
    found = blocks(servermanager.Fetch(reader))
    group = h5[f"snapshots/{names[k]}"]
    gas = found[0]
    gas_w = dsa.WrapDataObject(gas)
    t = f"t = {times[k]:g} s"

    check(f"{t}: gas cells are the mesh's hexahedra", gas.GetNumberOfCells() == n_cells and
          set(np.unique(gas_w.CellTypes)) == {VTK_HEXAHEDRON}, f"{gas.GetNumberOfCells()} of {n_cells}")
    for name in ("voidage", "U", "p"):
        stored = group[f"gas/{name}"][()]
        shown = np.asarray(gas_w.CellData[name]) if name in gas_w.CellData.keys() else None
        check(f"{t}: gas {name}", shown is not None and shown.shape == stored.shape and
              np.array_equal(shown[n_cells // 2], stored[n_cells // 2]),
              "missing" if shown is None else f"shape {shown.shape}, middle cell {shown[n_cells // 2]}")

    if "particles" not in group:  # a gas-only snapshot (particleSnapshotInterval)
        continue
    check(f"{t}: a gas and a particle grid", len(found) == 2, f"{len(found)} grids")
    particles = found[-1]
    particles_w = dsa.WrapDataObject(particles)
    n = len(group["particles/id"])
    check(f"{t}: one vertex cell per particle", particles.GetNumberOfPoints() == n and
          particles.GetNumberOfCells() == n and
          set(np.unique(particles_w.CellTypes)) <= {VTK_VERTEX, VTK_POLY_VERTEX} and
          particles.GetCell(n - 1).GetNumberOfPoints() == 1,
          f"{particles.GetNumberOfPoints()} points, {particles.GetNumberOfCells()} cells, {n} particles")
    check(f"{t}: particle positions", np.array_equal(np.asarray(particles_w.Points)[n // 3],
                                                     group["particles/position"][n // 3]))
    for name in ("id", "velocity", "radius", "force"):
        stored = group[f"particles/{name}"][()]
        shown = np.asarray(particles_w.PointData[name]) if name in particles_w.PointData.keys() else None
        check(f"{t}: particle {name}", shown is not None and shown.shape == stored.shape and
              np.array_equal(shown[n // 3], stored[n // 3]),
              "missing" if shown is None else f"shape {shown.shape}, particle {n // 3}: {shown[n // 3]}")
sys.exit(1 if failures else 0)
