"""The wall-adhesion map, ``cfdDemWallMap``: how the slot faces' Hamaker constant carries a
cohesive bed (issue: walls of their own kinds).

A map folder holds runs (sub-folders, at any depth, with ``postProcessing/cfdDem.h5``) of one
bed at one U_g for several bead H and slot-face H_slot. For each run, after the start-up
(t >= --from):
- the mean bed pressure drop over the bed's weight per area (1: the gas carries the bed;
  above 1: the walls hold part of it while the gas pushes it up);
- the mean particle speed over the snapshots (a plug: about 1e-3 m/s and below);
- the friction-capacity estimate: the beads within the cut-off distance of a slot face in
  the first snapshot (the settled bed), each pulled onto the face by the particle-wall force
  at h_min, F_w = H_slot R / (6 h_min^2) (SPEC section 2), and held by friction mu F_w
  (mu: each run's slot-face friction, Allrun -muSlot, unless --friction gives one for all):
      capacity / weight = mu N_face F_w / (N m g),
  the most the two faces can carry, so a bed with capacity / weight above about 1 can stay
  a plug (the gas then pushes with up to its weight plus the capacity).
Writes ``wallmap.json`` (the table) and ``wallmap.png`` (pressure drop / weight and the
capacity estimate, and the mean speed, against H_slot / H, one line per bead H).

    cfdDemWallMap <map folder> [--from S] [--friction MU] [--plug-speed M_PER_S] [--out DIR]
"""
import argparse
import json
import os

import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .run import (AnalysisInputError, GRAVITY, MIN_SEPARATION, RUN_FILE_IN_CASE,  # noqa: E402
                  bond_number, load_run, particle_weight)

CUTOFF_FRACTION = 0.05  # of the weight: SPEC section 2's default cut-off
DEFAULT_FRICTION = 0.3  # Table 2: the beads' sliding friction, on walls as on beads


def find_runs(folder):
    """The case folders under ``folder`` that hold a run file, sorted."""
    if not os.path.isdir(folder):
        raise AnalysisInputError(folder, "no such map folder")
    found = []
    for root, dirs, _ in os.walk(folder):
        dirs.sort()
        if os.path.isfile(os.path.join(root, RUN_FILE_IN_CASE)):
            found.append(root)
    if not found:
        raise AnalysisInputError(folder, f"no run ({RUN_FILE_IN_CASE}) in any sub-folder")
    return found


def friction_capacity(y, radius, density, slot_min, slot_max, hamaker_slot, friction):
    """(beads at a slot face, capacity / weight) of the estimate above, for bead centres y (m)
    between the faces at slot_min and slot_max."""
    radius = np.asarray(radius, float)
    bead_weight = particle_weight(2 * radius, density)
    weight = float(np.sum(bead_weight))
    if hamaker_slot <= 0:
        return 0, 0.0
    force = hamaker_slot * radius / (6 * MIN_SEPARATION ** 2)   # at h_min, each bead
    cutoff = np.sqrt(hamaker_slot * radius / (6 * CUTOFF_FRACTION * bead_weight))
    gap = np.minimum(np.asarray(y) - slot_min, slot_max - np.asarray(y)) - radius
    at_face = gap <= cutoff
    return int(np.count_nonzero(at_face)), float(friction * np.sum(force[at_face]) / weight)


def summarise(case, t_from, friction=None):
    """One run's row of the map; friction None: the run's own slot-face friction (its HDF5
    frictionSlot, Allrun -muSlot), SPEC's 0.3 for a file written before it was kept."""
    run = load_run(case)
    if friction is None:
        friction = DEFAULT_FRICTION if run.friction_slot is None else run.friction_slot
    h, h_slot = run.hamaker_constant, run.hamaker_slot
    if h is None or h_slot is None:
        raise AnalysisInputError(run.path, "has no hamakerConstant or hamakerSlot parameter "
                                           "(written before the walls had their own H?)")
    density = float(run.parameters["particleDensity"])
    snapshots = [k for k in range(len(run.snapshot_time)) if run.has_particles(k)]
    if not snapshots:
        raise AnalysisInputError(run.path, "has no particle snapshots")
    first = run.particles(snapshots[0])
    domain_min = np.asarray(run.parameters["domainMin"], float)
    domain_max = np.asarray(run.parameters["domainMax"], float)
    area = run.cross_section
    weight_per_area = float(np.sum(particle_weight(2 * first.radius, density))) / area
    late = run.series_time >= t_from
    if not np.any(late):
        raise AnalysisInputError(run.path, f"has no pressure-drop samples after t = {t_from} s")
    late_snapshots = [k for k in snapshots if run.snapshot_time[k] >= t_from]
    if not late_snapshots:
        raise AnalysisInputError(run.path, f"has no particle snapshots after t = {t_from} s")
    speeds = [float(np.mean(np.linalg.norm(run.particles(k).velocity, axis=1))) for k in late_snapshots]
    n_face, capacity = friction_capacity(first.position[:, 1], first.radius, density,
                                         domain_min[1], domain_max[1], h_slot, friction)
    diameter = float(run.parameters.get("particleDiameter", 2 * np.mean(first.radius)))
    return {
        "case": os.path.relpath(case),
        "hamaker_constant": h,
        "hamaker_slot": h_slot,
        "hamaker_wall": run.hamaker_wall,
        "slot_over_bead": h_slot / h if h > 0 else None,
        "bond_number": float(bond_number(h, diameter, density)),
        "superficial_velocity": run.superficial_velocity,
        "pressure_drop_over_weight": float(np.mean(run.pressure_drop[late])) / weight_per_area,
        "mean_particle_speed": float(np.mean(speeds)),
        "beads_at_slot_faces": n_face,
        "beads": int(len(first.radius)),
        "friction_slot": friction,
        "friction_capacity_over_weight": capacity,
        "averaged_from": t_from,
    }


def plot(rows, plug_speed, path):
    fig, (ax_dp, ax_speed) = plt.subplots(1, 2, figsize=(11, 4.2))
    for h in sorted({r["hamaker_constant"] for r in rows}):
        line = sorted((r for r in rows if r["hamaker_constant"] == h and r["slot_over_bead"] is not None),
                      key=lambda r: r["slot_over_bead"])
        if not line:
            continue
        x = [r["slot_over_bead"] for r in line]
        label = f"H = {h:.3g} J (Bo {line[0]['bond_number']:.0f})"
        drawn = ax_dp.plot(x, [r["pressure_drop_over_weight"] for r in line], "o-", label=label)
        colour = drawn[0].get_color()
        ax_dp.plot(x, [1 + r["friction_capacity_over_weight"] for r in line], "--", color=colour,
                   label=f"1 + friction capacity, H = {h:.3g} J")
        ax_speed.semilogy(x, [max(r["mean_particle_speed"], 1e-5) for r in line], "o-", color=colour,
                          label=label)
        plugs = [r for r in line if r["mean_particle_speed"] < plug_speed]
        if plugs:
            ax_speed.axvline(plugs[0]["slot_over_bead"], color=colour, ls=":", lw=1)
    ax_dp.axhline(1.0, color="k", lw=0.8)
    ax_dp.set_xlabel("H_slot / H")
    ax_dp.set_ylabel("pressure drop / weight")
    ax_dp.set_ylim(bottom=0)
    ax_dp.legend(fontsize=7)
    ax_speed.axhline(plug_speed, color="grey", ls=":", lw=1)
    ax_speed.set_xlabel("H_slot / H")
    ax_speed.set_ylabel("mean particle speed (m/s)")
    ax_speed.legend(fontsize=7, title=f"dotted: plug (< {plug_speed:g} m/s)", title_fontsize=7)
    fig.suptitle("Wall-adhesion map: slot faces' Hamaker constant against the beads'")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="cfdDemWallMap", description=__doc__.split("\n\n")[0])
    ap.add_argument("folder", help="the map folder (runs in sub-folders)")
    ap.add_argument("--from", dest="t_from", type=float, default=0.1,
                    help="start of the averages, after the start-up (s, default 0.1)")
    ap.add_argument("--friction", type=float,
                    help="the slot faces' friction for every run (default: each run's own, "
                         f"its Allrun -muSlot; {DEFAULT_FRICTION} in older files)")
    ap.add_argument("--plug-speed", type=float, default=0.01,
                    help="mean speed below which a bed is a plug (m/s, default 0.01)")
    ap.add_argument("--out", help="output folder (default: the map folder)")
    args = ap.parse_args(argv)
    rows = [summarise(case, args.t_from, args.friction) for case in find_runs(args.folder)]
    for r in rows:
        r["plug"] = r["mean_particle_speed"] < args.plug_speed
    out = args.out or args.folder
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "wallmap.json"), "w") as f:
        json.dump({"friction": args.friction, "plug_speed": args.plug_speed, "runs": rows}, f, indent=2)
    plot(rows, args.plug_speed, os.path.join(out, "wallmap.png"))
    print(f"{'H (J)':>9} {'H_slot/H':>8} {'dp/W':>6} {'1+cap/W':>8} {'speed m/s':>10} plug  case")
    for r in sorted(rows, key=lambda r: (r["hamaker_constant"], r["hamaker_slot"])):
        ratio = "-" if r["slot_over_bead"] is None else f"{r['slot_over_bead']:.3g}"
        print(f"{r['hamaker_constant']:9.3g} {ratio:>8} {r['pressure_drop_over_weight']:6.3f} "
              f"{1 + r['friction_capacity_over_weight']:8.3f} {r['mean_particle_speed']:10.4g} "
              f"{'yes ' if r['plug'] else 'no  '}  {r['case']}")
    print(f"cfdDemWallMap: {os.path.join(out, 'wallmap.png')}, {os.path.join(out, 'wallmap.json')}")
    return 0
