"""A run of OpenFOAM's DPMFoam (Debian's openfoam, v1912) read as one of ours, and written in the
reference format (docs/reference-format.md) by the same analyses (SPEC section 6):

    cfdDemFromDPMFoam <DPMFoam case> <out folder or .h5> [--start S] [--window S]

What the case must hold (cases/dpmFoamBed sets it up):
- ASCII time folders, each with ``alpha.air`` and ``lagrangian/kinematicCloud/positions``
  (``InfoSwitches { writeLagrangianPositions 1; }``: ``(x y z) celli`` per parcel), ``U``
  and ``origId``;
- the cell centres, ``0/C`` (``postProcess -func writeCellCentres -time 0``);
- the series of function objects: ``postProcessing/probeVoidage/0/alpha.air`` (probes, one
  probe) and ``postProcessing/pInlet/0/surfaceFieldValue.dat``, ``.../pOutlet/...``
  (areaAverage(p), kinematic);
- ``constant/transportProperties`` ``rho.air`` (the pressure drop in Pa).
The mesh's lowest face is the distributor (z = 0 of the analyses) and its x minimum the left
wall. Every problem raises :class:`cfddem.run.AnalysisInputError` naming the file.
"""
import argparse
import os
import re

import numpy as np

from .run import AnalysisInputError, Run, ParticleSnapshot, build_cell_grid

CLOUD = os.path.join("lagrangian", "kinematicCloud")
_NUMBER = r"[-+0-9.eE]+"


def _read(path):
    if not os.path.isfile(path):
        raise AnalysisInputError(path, "no such file")
    with open(path) as f:
        return f.read()


def _body(path, text):
    """The text after the FoamFile header and its comments."""
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    match = re.search(r"FoamFile\s*\{[^}]*\}", text)
    if not match:
        raise AnalysisInputError(path, "no FoamFile header (not an OpenFOAM file?)")
    return text[match.end():]


def _list(path, text, width):
    """An ASCII OpenFOAM list ``N ( ... )`` of scalars (width 1) or of (a b c) vectors, or a
    uniform one, ``N{value}``."""
    uniform = re.search(rf"(\d+)\s*\{{\s*\(?\s*((?:{_NUMBER}\s*){{{width}}})\)?\s*\}}", text)
    first = re.search(r"(\d+)\s*[({]", text)
    if uniform and first and first.start() == uniform.start():
        values = np.array(uniform.group(2).split(), float)
        return np.tile(values, (int(uniform.group(1)), 1)) if width > 1 else np.full(int(uniform.group(1)), values[0])
    match = re.search(r"(\d+)\s*\(", text)
    if not match:
        raise AnalysisInputError(path, "no list 'N ( ... )' (binary writeFormat? the case "
                                       "must write ascii)")
    n = int(match.group(1))
    values = np.array(re.findall(_NUMBER, text[match.end():text.rindex(")")]), float)
    if values.size != n * width:
        raise AnalysisInputError(path, f"the list says {n} entries but holds {values.size} numbers "
                                       f"({width} per entry expected)")
    return values.reshape(n, width) if width > 1 else values


def _read_list(path, width):
    """A file that is one ASCII list (a cloud's field)."""
    return _list(path, _body(path, _read(path)), width)


def read_cell_field(path, n_cells, width=1):
    """internalField of a volField: ``uniform v`` (repeated) or ``nonuniform List<...>``."""
    body = _body(path, _read(path))
    match = re.search(r"internalField\s+(uniform|nonuniform)", body)
    if not match:
        raise AnalysisInputError(path, "no internalField")
    rest = body[match.end():]
    if match.group(1) == "uniform":
        values = np.array(re.findall(_NUMBER, rest[:rest.index(";")]), float)
        return np.tile(values, (n_cells, 1)) if width > 1 else np.full(n_cells, values[0])
    values = _list(path, rest[:rest.index(";")], width)
    if len(values) != n_cells:
        raise AnalysisInputError(path, f"{len(values)} values for {n_cells} cells")
    return values


def read_positions(path):
    """The parcels' positions of a ``positions`` file in the v1706 form ``(x y z) celli``."""
    body = _body(path, _read(path))
    match = re.search(r"(\d+)\s*\(", body)
    if not match:
        raise AnalysisInputError(path, "no list of positions (binary? write ascii)")
    rows = re.findall(rf"\(\s*({_NUMBER})\s+({_NUMBER})\s+({_NUMBER})\s*\)\s*(\d+)", body[match.end():])
    if len(rows) != int(match.group(1)):
        raise AnalysisInputError(path, f"the list says {match.group(1)} parcels but {len(rows)} read "
                                       "'(x y z) celli' (set InfoSwitches writeLagrangianPositions 1)")
    return np.array([r[:3] for r in rows], float).reshape(-1, 3)


def read_series(path):
    """Time and value columns of a function object's .dat file (``#`` lines are comments)."""
    rows = [line.split() for line in _read(path).splitlines() if line.strip() and not line.startswith("#")]
    try:
        data = np.array([[float(r[0]), float(r[1])] for r in rows])
    except (ValueError, IndexError):
        raise AnalysisInputError(path, "rows of 'time value' expected")
    if len(data) == 0:
        raise AnalysisInputError(path, "no rows")
    return data[:, 0], data[:, 1]


def _scalar_entry(path, key):
    match = re.search(rf"^\s*{re.escape(key)}\s+(?:\[[^\]]*\]\s*)?({_NUMBER})\s*;", _body(path, _read(path)),
                      flags=re.M)
    if not match:
        raise AnalysisInputError(path, f"no entry {key}")
    return float(match.group(1))


def _time_folders(case):
    times = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        if os.path.isfile(os.path.join(case, name, "alpha.air")):
            times.append((t, name))
    return sorted(times)


class DpmFoamRun(Run):
    """A DPMFoam case as a :class:`cfddem.run.Run` (its ``path``: the case's system/controlDict):
    parcels of every write time on demand."""

    @property
    def case(self):
        return os.path.dirname(os.path.dirname(self.path))

    def particles(self, k):
        folder = os.path.join(self.case, self.snapshot_names[k], CLOUD)
        position = read_positions(os.path.join(folder, "positions"))
        n = len(position)
        velocity = _read_list(os.path.join(folder, "U"), 3)
        ids = _read_list(os.path.join(folder, "origId"), 1).astype(np.int64)
        diameter = _read_list(os.path.join(folder, "d"), 1)
        if not len(velocity) == len(ids) == len(diameter) == n:
            raise AnalysisInputError(folder, f"{n} positions, {len(velocity)} U, {len(ids)} origId, "
                                             f"{len(diameter)} d: the cloud's files disagree")
        order = np.argsort(ids, kind="stable")
        position = position[order]
        position[:, 0] -= self.x_origin
        position[:, 2] -= self.distributor_height
        return ParticleSnapshot(float(self.snapshot_time[k]), ids[order], position, velocity[order],
                                0.5 * diameter[order])

    def has_particles(self, k):
        return os.path.isfile(os.path.join(self.case, self.snapshot_names[k], CLOUD, "positions"))


def load_dpmfoam_run(case):
    """Read a DPMFoam case folder (see the module's docstring) into a :class:`DpmFoamRun`."""
    case = os.path.abspath(case)
    if not os.path.isdir(case):
        raise AnalysisInputError(case, "no such case folder")
    centres_file = os.path.join(case, "0", "C")
    if not os.path.isfile(centres_file):
        raise AnalysisInputError(centres_file, "no cell centres (run 'postProcess -func writeCellCentres "
                                               "-time 0' in the case)")
    centres = _list(centres_file, re.split(r"boundaryField", _body(centres_file, _read(centres_file)))[0], 3)
    lo, hi = centres.min(axis=0), centres.max(axis=0)
    grid0 = build_cell_grid(centres, 0.0, 0.0)
    x_origin, z_origin = grid0.x_edges[0], grid0.z_edges[0]
    grid = build_cell_grid(centres, x_origin, z_origin)

    times = _time_folders(case)
    if not times:
        raise AnalysisInputError(case, "no time folder with alpha.air (has DPMFoam run and written?)")
    voidage = np.array([grid.to_grid(read_cell_field(os.path.join(case, name, "alpha.air"), len(centres)))
                        for _, name in times])

    probe_time, probe_voidage = read_series(os.path.join(case, "postProcessing", "probeVoidage", "0", "alpha.air"))
    p_time, p_in = read_series(os.path.join(case, "postProcessing", "pInlet", "0", "surfaceFieldValue.dat"))
    p_out_time, p_out = read_series(os.path.join(case, "postProcessing", "pOutlet", "0", "surfaceFieldValue.dat"))
    rho = _scalar_entry(os.path.join(case, "constant", "transportProperties"), "rho.air")
    n = min(len(p_time), len(p_out_time), len(probe_time))
    if not (np.allclose(p_time[:n], p_out_time[:n]) and np.allclose(p_time[:n], probe_time[:n])):
        raise AnalysisInputError(case, "the probe and the two pressure series are not at the same times")

    cloud = os.path.join(case, "constant", "kinematicCloudProperties")
    parameters = {"caseName": os.path.basename(case), "solver": "DPMFoam", "hamakerConstant": 0.0,
                  "particleDensity": _scalar_entry(cloud, "rho0"), "gasDensity": rho,
                  "domainMin": [float(grid.x_edges[0] + x_origin), float(lo[1]), float(z_origin)],
                  "domainMax": [float(grid.x_edges[-1] + x_origin), float(hi[1]), float(grid.z_edges[-1] + z_origin)]}
    return DpmFoamRun(path=os.path.join(case, "system", "controlDict"), parameters=parameters,
                      distributor_height=float(z_origin), x_origin=float(x_origin),
                      width=float(grid.x_edges[-1] - grid.x_edges[0]), height=float(grid.z_edges[-1]), grid=grid,
                      series_time=p_time[:n], pressure_drop=rho * (p_in[:n] - p_out[:n]),
                      probe_voidage=probe_voidage[:n], snapshot_time=np.array([t for t, _ in times]),
                      voidage=voidage, snapshot_names=[name for _, name in times])


def main(argv=None):
    from .analyse import analyse_run
    from .reference import reference_from_analysis, write_reference
    from .solid_velocity import DEFAULT_WINDOW
    parser = argparse.ArgumentParser(prog="cfdDemFromDPMFoam",
                                     description="convert a DPMFoam run to the reference format "
                                                 "(docs/reference-format.md)")
    parser.add_argument("case", help="DPMFoam case folder")
    parser.add_argument("out", help="output folder (CSV files) or .h5 file")
    parser.add_argument("--window", type=float, default=DEFAULT_WINDOW,
                        help="A2 averaging window: the last SECONDS of the run (default 1)")
    parser.add_argument("--start", type=float, default=0.0,
                        help="ignore series and gas snapshots before this time (s), the start-up")
    args = parser.parse_args(argv)
    run = load_dpmfoam_run(args.case)
    analysis = analyse_run(run, args.window, args.start)
    out = write_reference(reference_from_analysis(analysis), args.out)
    print(f"cfdDemFromDPMFoam: {len(run.snapshot_time)} snapshots ({run.snapshot_time[0]:g} to "
          f"{run.snapshot_time[-1]:g} s), {len(run.series_time)} series rows; wrote {out}")
    return 0
