"""V8, second part (SPEC section 7; issue 8 item 4): a cohesive bed of the paper's settled
height bubbles and circulates after the start-up. Against a run of cases/bubblingBed, over
t >= --from:
  - bubbles (A3, the analyses' detection, threshold 0.9): the share of the gas snapshots
    with at least one bubble in the bed is at least --min-bubbly;
  - circulation: the beads in the bed (below the height that holds 95 % of them, each
    snapshot) rise in the centre (the middle half of the width) and fall at the walls (the
    outer quarters): the time means of their vertical velocities, each with its 95 % CI
    from --blocks block means (snapshots close in time are not independent; by default 10,
    or as many as a short window's snapshots allow, 2 a block, at least 3), are above and
    below 0;
  - the mean pressure drop is the (particle + gas) weight per area within --tolerance;
    the beads' weight budget (cfddem.weight_budget: what the walls carry, the momentum
    rate) is printed beside it, to say why where it is not;
  - with --settled-height: the bed's settled height at t = 0 (cfddem.bed_height: its solid
    volume over the slot's cross-section and its core's solids fraction) is that height
    within --tolerance (the paper's bed: 0.085 m).
    cohesiveBubbling.py <case> [--from 0.3] [--tolerance 0.05] [--min-bubbly 0.5]
                               [--blocks N] [--settled-height <m>] [--tag _name]
"""
import argparse
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "..", "..", "postprocessing"))
import bed  # noqa: E402
import validation  # noqa: E402
from cfddem.bed_height import settled_height  # noqa: E402
from cfddem.bubbles import detect_frames  # noqa: E402
from cfddem.run import load_run  # noqa: E402
from cfddem.slugs import slugging  # noqa: E402
from cfddem.trends import block_mean, circulates, particle_series, velocity_across_width  # noqa: E402
from cfddem.weight_budget import format_budget, weight_budget  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--from", dest="t_from", type=float, default=0.3)
    ap.add_argument("--tolerance", type=float, default=0.05)
    ap.add_argument("--min-bubbly", type=float, default=0.5)
    ap.add_argument("--blocks", type=int, default=None)
    ap.add_argument("--settled-height", type=float, default=None)
    ap.add_argument("--tag", default="")
    args = ap.parse_args()
    run = load_run(args.case)
    if args.settled_height is not None:
        if not run.has_particles(0) or run.cross_section is None:
            validation.fail(f"{args.case}: no particle snapshot at t = 0 or no domain extent")
        settled = run.particles(0)
        height = settled_height(settled.position[:, 2], settled.radius, run.cross_section)
        print(f"# V8{args.tag} settled height {1e3 * height:.1f} mm (top bead "
              f"{1e3 * (settled.position[:, 2] + settled.radius).max():.1f} mm), "
              f"{len(settled.radius)} beads")
        validation.report(f"V8_settled_height{args.tag}", height, args.settled_height, args.tolerance)

    frames = detect_frames(run, start_time=args.t_from)
    if not frames:
        validation.fail(f"{args.case}: no gas snapshot after t = {args.t_from} s")
    bubbly = np.mean([len(f.bubbles) > 0 for f in frames])
    per_frame = np.mean([len(f.bubbles) for f in frames])

    _, _, centre, walls = particle_series(run, args.t_from)
    blocks = args.blocks if args.blocks is not None else max(3, min(10, len(centre) // 2))
    if len(centre) < 2 * blocks:
        validation.fail(f"{args.case}: {len(centre)} particle snapshots after t = {args.t_from} s;"
                        f" at least {2 * blocks} are needed for {blocks} blocks")
    if args.blocks is None and blocks < 10:
        print(f"# V8{args.tag}: {len(centre)} particle snapshots after t = {args.t_from} s, so"
              f" {blocks} blocks for the CIs, not 10")
    (up, up_ci), (down, down_ci) = block_mean(centre, blocks), block_mean(walls, blocks)

    drop, weight = bed.mean_pressure_drop(args.case, args.t_from)
    budget = weight_budget(run, args.t_from)
    if budget:
        print(f"# V8{args.tag} weight budget {format_budget(budget)}")
    print(f"# V8{args.tag} after {args.t_from} s: {len(frames)} gas snapshots, {bubbly:.2f} of them "
          f"with bubbles ({per_frame:.2f} a snapshot); beads' vertical velocity: centre "
          f"{up:+.4f} +- {up_ci:.4f} m/s, walls {down:+.4f} +- {down_ci:.4f} m/s "
          f"({len(centre)} snapshots); pressure drop {drop:.1f} Pa = {drop / weight:.3f} W "
          f"({weight:.1f} Pa)")
    # why the circulation checks pass or fail: the sign of u_z across the width, window by window
    windows = velocity_across_width(run, args.t_from)
    for start, end, means in windows:
        print(f"# V8{args.tag} beads' u_z across the width, {start:.2f}-{end:.2f} s, {len(means)} strips "
              f"wall to wall (mm/s): " + " ".join(f"{1e3 * m:+.0f}" for m in means))
    print(f"# V8{args.tag} windows with the middle strip rising and both wall strips falling: "
          f"{sum(circulates(m) for _, _, m in windows)} of {len(windows)}")
    # a bed can pass the checks while it slugs part of the time: not a check, what it does
    slugs = slugging(run, args.t_from)
    print(f"# V8{args.tag} slugs: {len(slugs['times'])} of {slugs['n_snapshots']} gas snapshots have a "
          f"slab over a void across {slugs['span']:.0%} of the width" + ("" if slugs["void_top_mean"] is None else
          f" (the void's top at {1e3 * slugs['void_top_mean']:.0f} mm on average, at most "
          f"{1e3 * slugs['void_top_max']:.0f} mm)"))
    validation.report(f"V8_bubbles{args.tag}", bubbly, args.min_bubbly, 0.0,
                      rel_error=max(0.0, 1.0 - bubbly / args.min_bubbly))
    validation.report(f"V8_rise_in_centre{args.tag}", up - up_ci, 0.0, 0.0,
                      rel_error=0.0 if up - up_ci > 0 else 1.0)
    validation.report(f"V8_fall_at_walls{args.tag}", down + down_ci, 0.0, 0.0,
                      rel_error=0.0 if down + down_ci < 0 else 1.0)
    validation.report(f"V8_pressure_drop_is_weight{args.tag}", drop, weight, args.tolerance)
    sys.exit(validation.exit_status())


if __name__ == "__main__":
    main()
