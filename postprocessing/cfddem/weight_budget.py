"""Where the beads' weight goes: the vertical momentum balance of the beads and the gas over
a time window (SPEC section 4). The beads feel their weight, the gas's force and the walls'
force (contacts and cohesion; DEM/material.in stores it, the coupling writes it to
postProcessing/demWallForces/<start time>/wallForces.dat); the gas carries its own weight
and the reaction of its force on the beads. Averaged over the window:

    dp A = W - F_walls,z + dP_z/dt + W_gas

with dp the pressure drop (inlet - outlet), A the cross-section, W the beads' weight, P_z
their vertical momentum. Divided by W:  dp A/W = 1 - walls + momentum rate + gas, where
`walls` is the share of the weight the walls carry (F_walls,z / W; negative where they hold
a rising bed down). A bubbling bed's dp falls short of W by what its walls carry.
"""
import io
import os

import numpy as np

from .restart_tables import restart_tables
from .run import GRAVITY, AnalysisInputError, particle_weight

WALL_FORCES_IN_CASE = os.path.join("postProcessing", "demWallForces")


def case_folder(run_path):
    """The case folder of a run file at <case>/postProcessing/cfdDem.h5 (None otherwise)."""
    post = os.path.dirname(os.path.abspath(run_path))
    return os.path.dirname(post) if os.path.basename(post) == "postProcessing" else None


def read_wall_forces(case):
    """(time, wall names, force (rows, walls, 3) in N) of a case's wallForces.dat files, one
    per start time, joined over a resumed run (restart_tables); a last row cut off while it
    was written is left out. None where the case has none (walls without store_force, or a
    run of before)."""
    parts, names = [], None
    for path, until in restart_tables(os.path.join(case, WALL_FORCES_IN_CASE), "wallForces.dat"):
        with open(path) as f:
            text = f.read()
        header = text.split("\n", 1)[0].split()
        walls = [w[:-len("(x")] for w in header[1:] if w.endswith("(x")]
        if not walls or (names is not None and walls != names):
            raise AnalysisInputError(path, f"walls {walls}, not those of the other files {names}")
        names = walls
        if not text.endswith("\n"):
            # a run cut off (or still running) leaves its last row unfinished
            text = text[:text.rfind("\n") + 1]
        try:
            rows = np.loadtxt(io.StringIO(text), comments="#", ndmin=2)
        except ValueError as error:
            raise AnalysisInputError(path, f"not a table of numbers: {error}")
        if rows.size == 0:
            continue
        if rows.shape[1] != 1 + 3 * len(walls):
            raise AnalysisInputError(path, f"{rows.shape[1]} columns for {len(walls)} walls")
        parts.append(rows[rows[:, 0] <= until])
    if not parts:
        return None
    rows = np.concatenate(parts)
    return rows[:, 0], names, rows[:, 1:].reshape(len(rows), len(names), 3)


def vertical_momentum(snapshot, density):
    """The beads' vertical momentum (N s) in a particle snapshot."""
    mass = particle_weight(2 * snapshot.radius, density) / GRAVITY
    return float(np.sum(mass * snapshot.velocity[:, 2]))


def weight_budget(run, start_time=0.0):
    """The balance above over [start_time, end] of a run; None where the run's case has no
    wall forces or the run lacks what the balance needs."""
    case = case_folder(run.path)
    walls = read_wall_forces(case) if case else None
    per_area = run.bed_weight_per_area
    rho_gas = run.parameters.get("gasDensity")
    if walls is None or per_area is None or rho_gas is None:
        return None
    low = np.asarray(run.parameters["domainMin"], float)
    high = np.asarray(run.parameters["domainMax"], float)
    area = run.cross_section
    weight = per_area * area
    density = float(run.parameters["particleDensity"])

    time, names, force = walls
    start = start_time - 1e-9            # the written times carry round-off (0.09999999)
    in_window = time >= start
    in_series = run.series_time >= start
    snapshots = [k for k in range(len(run.snapshot_time))
                 if run.snapshot_time[k] >= start and run.has_particles(k)]
    if not np.any(in_window) or not np.any(in_series) or len(snapshots) < 2:
        return None
    first, last = run.particles(snapshots[0]), run.particles(snapshots[-1])
    momentum_rate = ((vertical_momentum(last, density) - vertical_momentum(first, density))
                     / (last.time - first.time))
    bead_volume = float(np.sum(4.0 / 3.0 * np.pi * first.radius ** 3))
    gas_weight = float(rho_gas) * GRAVITY * ((high[2] - low[2]) * area - bead_volume)

    carried = {w: float(np.mean(force[in_window, i, 2]) / weight) for i, w in enumerate(names)}
    walls_total = sum(carried.values())
    pressure = float(np.mean(run.pressure_drop[in_series])) * area / weight
    expected = 1.0 - walls_total + momentum_rate / weight + gas_weight / weight
    return {"window_start": float(max(start_time, time[in_window][0])),
            "window_end": float(time[in_window][-1]),
            "pressure_drop_over_weight": pressure,
            "walls_carry": carried,
            "walls_carry_total": walls_total,
            "momentum_rate_over_weight": momentum_rate / weight,
            "gas_weight_over_weight": gas_weight / weight,
            "balance_residual": pressure - expected}


def format_budget(budget, digits=3):
    """One line of the balance above, as shares of the beads' weight W:
    'over t0-t1 s: pressure drop p = 1 - walls w (each wall) + momentum rate m + gas g +
    residual r'."""
    walls = ", ".join(f"{w} {v:+.{digits}f}" for w, v in budget["walls_carry"].items())
    return (f"over {budget['window_start']:.3g}-{budget['window_end']:.3g} s: pressure drop "
            f"{budget['pressure_drop_over_weight']:.{digits}f} W = 1 - walls "
            f"{budget['walls_carry_total']:+.{digits}f} ({walls}) + momentum rate "
            f"{budget['momentum_rate_over_weight']:+.{digits}f} + gas "
            f"{budget['gas_weight_over_weight']:.{digits}f} + residual "
            f"{budget['balance_residual']:+.{digits + 1}f}")
