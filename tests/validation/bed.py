"""V3 and V7 (SPEC section 7) from a run of cases/bubblingBed (or any case with the
inletPressure/outletPressure function objects and the coupling log):
  V3  time-averaged bed pressure drop = (particle weight + gas weight) / cross-section
  V7  momentum balance between the phases, particle count constant
With --serial <case>: the same physics with mpirun -np N as in serial (the pressure drop
step by step while the bed is packed, and V3's mean within V3's tolerance).
    bed.py <case> [--from <t>] [--serial <case>] [--tag <name>] [--no-v3] [--aligned]
           [--check <name> --tolerance <rel>] [--budget <rel>]
--aligned: every particle centre in its own rank's cells (Allrun -decompose auto, x, PxxPz).
--check/--tolerance name the pressure-drop check and set its tolerance (default V3, 5 %):
V8 uses them for cohesive beds, which must not hang on their walls.
--budget: the beads' weight budget over the window (cfddem.weight_budget: dp A = W - what the
walls carry + the rate of the beads' vertical momentum + the gas's weight) must close within
this share of W (V3_weight_budget_closes): a quantity round-off does not flip, where the mean
pressure drop of a heaving bed over 0.2 s does (docs/validation.md, "Round-off spread").
"""
import argparse
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "postprocessing"))
import validation  # noqa: E402
from cfddem.run import load_run  # noqa: E402
from cfddem.weight_budget import format_budget, weight_budget  # noqa: E402

G = 9.81


def coupling_log(case):
    return validation.function_object_rows(case, "demCoupling", "coupling.dat")[0]


def beads(case):
    """From the run's HDF5 file, not the solver's log: the particle count of every snapshot
    with particles, and the beads' mass and volume, sum of rho_p (4/3) pi r^3 over the last
    snapshot's beads; and the domain's volume."""
    import h5py
    import numpy as np
    with h5py.File(os.path.join(case, "postProcessing", "cfdDem.h5"), "r") as f:
        p = f["parameters"].attrs
        keys = sorted(k for k in f["snapshots"] if k.isdigit() and "particles" in f["snapshots"][k])
        counts = [len(f[f"snapshots/{k}/particles/id"]) for k in keys]
        radius = f[f"snapshots/{keys[-1]}/particles/radius"][()].astype(float)
        volume = float(np.sum(4.0 / 3.0 * np.pi * radius ** 3))
        domain = float(np.prod(np.asarray(p["domainMax"], float) - np.asarray(p["domainMin"], float)))
        return counts, float(p["particleDensity"]) * volume, volume, domain


def mean_pressure_drop(case, t_from):
    """Mean of rho (p_inlet - p_outlet) over t >= t_from, and the V3 reference: the beads' and
    the gas's weight over the cross-section, the gas filling the domain less the beads."""
    rho_gas, _ = validation.transport_properties(case)
    t, p_in, area = validation.patch_average(case, "inletPressure")
    _, p_out, _ = validation.patch_average(case, "outletPressure")
    drops = [rho_gas * (a - b) for ti, a, b in zip(t, p_in, p_out) if ti >= t_from]
    if not drops:
        validation.fail(f"{case}: no pressure samples after t = {t_from}")
    _, mass, solid_volume, domain_volume = beads(case)
    reference = (mass * G + rho_gas * G * (domain_volume - solid_volume)) / area
    return sum(drops) / len(drops), reference


def run_weight_budget(case, t_from):
    """The beads' weight budget of a run over t >= t_from (cfddem.weight_budget); a failure
    where the run has no wall forces."""
    budget = weight_budget(load_run(case), t_from)
    if budget is None:
        validation.fail(f"{case}: no wall forces (postProcessing/demWallForces) for the weight budget")
    return budget


def report_budget_closes(name, budget, tolerance):
    """The check that the budget's residual is within tolerance of the weight (V3's, V8's)."""
    validation.report(name, budget["pressure_drop_over_weight"],
                      budget["pressure_drop_over_weight"] - budget["balance_residual"], tolerance,
                      rel_error=abs(budget["balance_residual"]))


def weight_budget_closes(case, t_from, tolerance, tag):
    """V3_weight_budget_closes: the budget's residual over t >= t_from, with the budget and the
    mean pressure drop printed."""
    budget = run_weight_budget(case, t_from)
    drop, reference = mean_pressure_drop(case, t_from)
    print(f"# V3{tag}: mean pressure drop {drop:.2f} Pa, {drop / reference:.4f} of the beads' and gas's "
          f"weight per area; weight budget {format_budget(budget, digits=4)}")
    report_budget_closes(f"V3_weight_budget_closes{tag}", budget, tolerance)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--from", dest="t_from", type=float, default=None,
                    help="start of the averaging window (default: half the run)")
    ap.add_argument("--serial", help="a serial run of the same case, for V7's parallel check")
    ap.add_argument("--tag", default="", help="suffix of the VALIDATION names")
    ap.add_argument("--no-v3", action="store_true", help="V7's checks only, not V3's")
    ap.add_argument("--early-until", type=float, default=0.0006,
                    help="end (s) of the step-by-step comparison with --serial (default 12 steps)")
    ap.add_argument("--check", default="V3_pressure_drop", help="name of the pressure-drop check")
    ap.add_argument("--tolerance", type=float, default=0.05, help="of the pressure-drop check")
    ap.add_argument("--budget", type=float, default=None,
                    help="check that the weight budget closes within this share of the weight")
    ap.add_argument("--aligned", action="store_true",
                    help="the DEM's and the gas's decompositions cut alike: no particle centre "
                         "outside its rank's cells (log.cfdDemFoam's Balance line)")
    args = ap.parse_args()

    log = coupling_log(args.case)
    t_end = log[-1][0]
    t_from = args.t_from if args.t_from is not None else 0.5 * t_end
    tag = args.tag
    if not args.no_v3:
        drop, reference = mean_pressure_drop(args.case, t_from)
        validation.report(f"{args.check}{tag}", drop, reference, args.tolerance)
    if args.budget is not None:
        weight_budget_closes(args.case, t_from, args.budget, tag)

    # Momentum, recomputed from the impulses the log sums at every step
    worst = validation.largest(validation.momentum_imbalance(r) for r in log)
    given = log[-1][10:13]
    print(f"# V7: drag impulse given to the particles {given} N s; worst relative imbalance {worst:.3g}")
    validation.report(f"V7_momentum_balance{tag}", worst, 0.0, 1e-8, rel_error=worst)
    counts, mass = beads(args.case)[:2]   # every particle snapshot of the HDF5 file
    # ... and it balances momentum that is there: the beads' upward drag impulse over the run
    # against their weight m g over the same time. A fluidized bed's weight is carried by the
    # gas: by the drag alone with model B, by the drag (about eps of it) and the pressure-
    # gradient force (1 - eps) with model A; the packed start's drag is above it, a lifted bed
    # falling back below it (model A, the ci bed at 0.6 m/s: 1.2 over 0.01 s, 0.62 over
    # 0.05 s). Within a factor 3 either way, so that no drag, drag pointing down, or drag off
    # by an order of magnitude fails.
    carried = (log[-1][12] - log[0][12]) / (mass * G * (t_end - log[0][0]))
    print(f"# V7: the beads' drag impulse over their weight x time: {carried:.3g}")
    validation.report(f"V7_drag_carries_bed{tag}", carried, 1.0, math.log(3.0),
                      rel_error=abs(math.log(carried)) if carried > 0 else math.inf)
    lost = max(abs(c - counts[0]) for c in counts)
    validation.report(f"V7_particle_count{tag}", counts[-1], counts[0], 0.0, rel_error=lost / counts[0])

    if args.aligned:
        # at the start every particle centre lies in its own rank's cells (the DEM's cuts are
        # the gas's cell faces); later, between LIGGGHTS' neighbour list builds (where atoms
        # change rank), a few drift across a cut by up to half the skin
        log_lines = open(os.path.join(args.case, "log.cfdDemFoam")).read()
        start = re.search(r"^Decomposition: .*?; (\d+) of (\d+) particle centres outside", log_lines, re.M)
        balance = re.findall(r"^Balance: .*; ([0-9.]+) % of the particle centres outside.*$", log_lines, re.M)
        if not start or not balance:
            validation.fail(f"{args.case}/log.cfdDemFoam has no Decomposition or Balance line (not a parallel run?)")
        print("# V7: " + re.search(r"^Balance: .*$", log_lines, re.M).group(0))
        off = int(start.group(1))
        validation.report(f"V7_decomposition_aligned_at_start{tag}", off, 0.0, 0.0, rel_error=off)
        during = float(balance[-1]) / 100
        validation.report(f"V7_decomposition_aligned_during{tag}", during, 0.0, 0.01, rel_error=during)

    if args.serial:
        # the same physics: the pressure drop step by step over the first steps (--early-until),
        # before granular chaos amplifies round-off (the parallel DIC preconditioner differs
        # from the serial one at relTol 0.01: about 1e-6 seen), then V3's mean, within V3's
        # tolerance
        t_a, p_a, _ = validation.patch_average(args.case, "inletPressure")
        t_b, p_b, _ = validation.patch_average(args.serial, "inletPressure")
        early = [abs(a - b) / abs(b) for ta, a, tb, b in zip(t_a, p_a, t_b, p_b)
                 if abs(ta - tb) < 1e-12 and ta <= args.early_until + 1e-12]
        if not early:
            validation.fail(f"no common pressure samples before t = {args.early_until} s")
        validation.report(f"V7_parallel_early_pressure_drop{tag}", max(early), 0.0, 1e-5, rel_error=max(early))
        # the gas volume of the first step: the same particles, whichever ranks share their
        # volume (spheres across processor faces, the divided voidage's visitors)
        serial_log = coupling_log(args.serial)
        volume, serial_volume = log[0][3], serial_log[0][3]
        validation.report(f"V7_parallel_gas_volume{tag}", volume, serial_volume, 1e-12)
        if not args.no_v3:
            drop, _ = mean_pressure_drop(args.case, t_from)
            serial_drop, _ = mean_pressure_drop(args.serial, t_from)
            validation.report(f"V7_parallel_pressure_drop{tag}", drop, serial_drop, 0.05)
    sys.exit(validation.exit_status())


if __name__ == "__main__":
    main()
