"""V8, first part (SPEC section 7): with the default (non-adhesive) walls a cohesive bed is
not carried by its walls. Against a run of cases/bubblingBed after the start-up (t >= --from):
  - the mean pressure drop is at most (1 + --tolerance) times (particle + gas) weight / area:
    walls that hold the bed let the gas push it with more than its weight (with the walls at
    the beads' H, CSB30 at 0.6 m/s: 2.4 times);
  - the particles move: their mean speed over the snapshots is above --min-speed (a bed held
    as a packed plug: about 1e-3 m/s and below).
The pressure drop may fall below the weight: a shallow cohesive bed lifts as a slug and the
distributor catches it when it falls back (printed, not checked). Where the pressure drop
is not the weight, the beads' weight budget says why (cfddem.weight_budget: dp A = W -
what the walls carry + the rate of the beads' vertical momentum + the gas's weight); it
must close within --budget of W.
--no-held-check: the pressure drop and the walls' share printed, not judged: where round-off
decides whether the bed's plug is still rising against its walls' friction at the window's
end, the mean pressure drop over 0.2 s flips across the tolerance (the ci bed: 0.93-1.22 W
over 8 perturbed runs, docs/validation.md, "Round-off spread").
    cohesiveBed.py <case> [--from 0.1] [--tolerance 0.15] [--min-speed 0.02] [--budget 0.02]
                   [--tag _name] [--no-held-check]
"""
import argparse
import os
import sys

import h5py
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "..", "..", "postprocessing"))
import bed  # noqa: E402
import validation  # noqa: E402
from cfddem.weight_budget import format_budget  # noqa: E402


def mean_speed(case, t_from):
    path = os.path.join(case, "postProcessing", "cfdDem.h5")
    if not os.path.isfile(path):
        validation.fail(f"{case}: no {path}")
    with h5py.File(path, "r") as f:
        times = f["snapshots/time"][()]
        # the snapshots with particles (particleSnapshotInterval may leave some gas-only)
        speeds = [np.linalg.norm(f[f"snapshots/{k:06d}/particles/velocity"][()], axis=1).mean()
                  for k in range(len(times)) if times[k] >= t_from and f"snapshots/{k:06d}/particles" in f]
    if not speeds:
        validation.fail(f"{case}: no particle snapshot after t = {t_from} s")
    return float(np.mean(speeds))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--from", dest="t_from", type=float, default=0.1)
    ap.add_argument("--tolerance", type=float, default=0.15)
    ap.add_argument("--min-speed", type=float, default=0.02)
    ap.add_argument("--budget", type=float, default=0.02)
    ap.add_argument("--tag", default="")
    ap.add_argument("--no-held-check", action="store_true",
                    help="print the pressure drop against the weight, do not judge it")
    args = ap.parse_args()
    drop, weight = bed.mean_pressure_drop(args.case, args.t_from)
    budget = bed.run_weight_budget(args.case, args.t_from)
    print(f"# V8{args.tag} weight budget {format_budget(budget, digits=4)}")
    speed = mean_speed(args.case, args.t_from)
    print(f"# V8{args.tag}: after {args.t_from} s the pressure drop is {drop:.1f} Pa = "
          f"{drop / weight:.3f} times the weight per area ({weight:.1f} Pa); mean particle speed "
          f"{speed:.4f} m/s")
    if not args.no_held_check:
        excess = validation.largest([0.0, drop / weight - 1.0])
        validation.report(f"V8_not_held_by_walls{args.tag}", drop, weight, args.tolerance, rel_error=excess)
    shortfall = validation.largest([0.0, 1.0 - speed / args.min_speed])
    validation.report(f"V8_particles_move{args.tag}", speed, args.min_speed, 0.0, rel_error=shortfall)
    bed.report_budget_closes(f"V8_weight_budget_closes{args.tag}", budget, args.budget)
    sys.exit(validation.exit_status())


if __name__ == "__main__":
    main()
