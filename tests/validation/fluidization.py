"""V5 (SPEC section 7): the minimum fluidization velocity from a pressure-drop sweep of
cases/validation/minimumFluidization (U_g stepped up, then down; sweep.dat lists the plateaus).
    fluidization.py <case> [--cohesive <case>] [--reference 0.16] [--tolerance 0.2]
                    [--branch down|up|both]
Each plateau's bed pressure drop is the mean over its second half of rho (p_inlet - p_outlet)
less the gas column's weight per area (so that a fluidized bed gives the particles' weight per
area, W). U_mf of a branch (the usual definition): the intersection of the packed-bed branch,
a fit dp = a U + b U^2 (Ergun's form) of its low-velocity points (below the first point at
0.85 W), with W. The decreasing branch is the usual convention (the bed as it
defluidizes), but in the narrow column of the V5 case it depends on the sweep (the bed
re-packs looser the longer it has bubbled: 0.194 m/s after plateaus of 0.04 s, 0.209 m/s
after 0.06 s); the increasing branch starts from the settled bed and does not (0.1776,
0.1777), so tests/validation/run checks it (--branch up). On the increasing branch also the onset of
fluidization: the first plateau whose dp falls below 0.97 of the packed-bed fit (a cohesive
bed holds on past U_mf, dp overshooting W, or over the whole sweep). Hysteresis: dp_up -
dp_down at each velocity of both branches, over W.
Checks: U_mf of the H = 0 case (--branch: the decreasing by default) against --reference
within --tolerance (the paper's 0.16 m/s; Wen-Yu 0.155), the dp of its plateaus at U_g >=
1.25 U_mf against W within 25 % (slugging); with --cohesive: the cohesive bed leaves the packed line at a
higher velocity than the H = 0 bed (or not within the sweep). V5_JSON=<file>: the figures.
"""
import argparse
import json
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import validation  # noqa: E402

G, RHO_GAS, D, DZ = 9.81, 1.2, 580e-6, 0.0024  # SPEC sections 2 and 3, the mesh
PACKED = 0.85  # a point below this fraction of W, before the first one above it, is packed
ONSET = 0.97  # an increasing-branch point below this fraction of the packed fit is fluidized
WEN_YU = 0.155  # m/s, coupling/core's wenYuMinimumFluidization for the paper's beads


def sweep(case):
    """The plateaus of sweep.dat: (t_start, t_end, U, branch)."""
    out = []
    for line in open(os.path.join(case, "sweep.dat")):
        if line.strip() and not line.startswith("#"):
            _, t0, t1, u, branch = line.split()
            out.append((float(t0), float(t1), float(u), branch))
    return out


def fit_packed(points):
    """Least-squares dp = a U + b U^2 through the origin ((U, dp) points); a line (b = 0)
    for a single point or when the quadratic fit bends down."""
    if not points:
        return None
    s2 = sum(u ** 2 for u, _ in points)
    if len(points) >= 2:
        s3, s4 = sum(u ** 3 for u, _ in points), sum(u ** 4 for u, _ in points)
        r1, r2 = sum(u * p for u, p in points), sum(u * u * p for u, p in points)
        det = s2 * s4 - s3 * s3
        if det > 0:
            a, b = (r1 * s4 - r2 * s3) / det, (s2 * r2 - s3 * r1) / det
            if a > 0 and b >= 0:
                return a, b
    return sum(u * p for u, p in points) / s2, 0.0


def crossing(fit, weight):
    """U where a U + b U^2 = weight."""
    a, b = fit
    return weight / a if b == 0 else (-a + math.sqrt(a * a + 4 * b * weight)) / (2 * b)


def branch_umf(points, weight):
    """U_mf of one branch ((U, dp) sorted by U) and the packed points used."""
    packed = []
    for u, p in sorted(points):
        if p >= PACKED * weight:
            break
        packed.append((u, p))
    fit = fit_packed(packed)
    return (crossing(fit, weight) if fit else float("nan")), fit, packed


def settled_voidage(dump, width, thickness=0.0058, plate=DZ):
    """Voidage of a LIGGGHTS dump (id x y z radius) of the settled bed: the mean over the bed
    (to its surface, the mean top of the 50 highest beads), the bulk (one cell from the floor
    and from the surface) and per 2.4 mm cell layer, from the exact sphere-slab volumes."""
    text = open(dump).read().split("ITEM: ATOMS")[-1].strip().splitlines()[1:]
    beads = [(float(s[3]), float(s[4])) for s in (line.split() for line in text)]

    def solid(z1, z2):
        def below(z, r, h):  # the sphere's volume under height h
            x = min(max(h - (z - r), 0.0), 2 * r)
            return math.pi * x * x * (3 * r - x) / 3
        return sum(below(z, r, z2) - below(z, r, z1) for z, r in beads if z + r > z1 and z - r < z2)

    area = width * thickness
    highest = sorted(z + r for z, r in beads)[-50:]
    surface = sum(highest) / len(highest)
    layers, z = [], plate
    while z + DZ <= surface:
        layers.append(1 - solid(z, z + DZ) / (area * DZ))
        z += DZ
    bulk = 1 - solid(plate + DZ, surface - DZ) / (area * (surface - 2 * DZ - plate))
    return {"particles": len(beads), "surface_m": surface - plate,
            "mean": 1 - solid(plate, surface) / (area * (surface - plate)),
            "bulk": bulk, "cell_layers": layers}


def analyse(case):
    """The sweep's figures (a dict, fluidization.json's content)."""
    t, p_in, area = validation.patch_average(case, "inletPressure")
    _, p_out, _ = validation.patch_average(case, "outletPressure")
    log = validation.function_object_rows(case, "demCoupling", "coupling.dat")[0]
    mass = log[-1][2]
    gas = sum(r[3] for r in log) / len(log)
    weight = mass * G / area
    gas_column = RHO_GAS * G * gas / area
    plateaus = []
    for t0, t1, u, branch in sweep(case):
        half = 0.5 * (t0 + t1)
        d = [RHO_GAS * (a - b) - gas_column for ti, a, b in zip(t, p_in, p_out) if half <= ti <= t1 + 1e-9]
        if not d:
            continue  # a run cut short
        mean = sum(d) / len(d)
        std = math.sqrt(sum((x - mean) ** 2 for x in d) / len(d))
        plateaus.append({"U": u, "branch": branch, "t_start": t0, "t_end": t1, "dp": mean, "dp_std": std})
    result = {"case": os.path.abspath(case), "particles": int(log[-1][1]), "mass_kg": mass,
              "area_m2": area, "weight_per_area_Pa": weight, "gas_column_Pa": gas_column,
              "plateaus": plateaus, "packed_fraction_of_weight": PACKED, "wen_yu_m_s": WEN_YU}
    for branch in ("up", "down"):
        pts = [(p["U"], p["dp"]) for p in plateaus if p["branch"] == branch]
        umf, fit, packed = branch_umf(pts, weight)
        result[f"U_mf_{branch}"] = umf
        result[f"fit_{branch}"] = list(fit) if fit else None
        result[f"packed_points_{branch}"] = len(packed)
    up = [p for p in plateaus if p["branch"] == "up"]
    if up:
        peak = max(up, key=lambda p: p["dp"])
        result["peak_dp_over_weight"] = peak["dp"] / weight
        result["U_peak_up"] = peak["U"]
        # the onset of fluidization: the first plateau of the increasing branch whose dp has
        # left the packed-bed fit (below ONSET of it); None: the bed held over the whole sweep
        fit = result["fit_up"]
        onset = None
        if fit:
            for p in sorted(up, key=lambda p: p["U"]):
                if p["dp"] < ONSET * (fit[0] * p["U"] + fit[1] * p["U"] ** 2):
                    onset = p["U"]
                    break
        result["U_onset_up"] = onset
    # the fluidized plateaus: both branches, U_g at least 1.25 U_mf (the larger of the two)
    umf = max(u for u in (result["U_mf_up"], result["U_mf_down"], 0.0) if u == u)
    fluid = [p["dp"] for p in plateaus if umf > 0 and p["U"] >= 1.25 * umf]
    result["fluidized_plateaus"] = len(fluid)
    result["fluidized_dp_over_weight"] = sum(fluid) / len(fluid) / weight if fluid else float("nan")
    down = {p["U"]: p["dp"] for p in plateaus if p["branch"] == "down"}
    result["swept_down"] = bool(down)  # Allrun -sweep up: no decreasing branch
    result["hysteresis"] = [{"U": p["U"], "dp_up_minus_down_over_weight": (p["dp"] - down[p["U"]]) / weight}
                            for p in up if p["U"] in down]
    # the settled bed (DEM/post, in.settle) and the cell voidage of the packed bed at the
    # end of the first plateau
    width = float(re.search(r"^W\s+(\S+);", open(os.path.join(case, "system", "blockMeshDict")).read(),
                            re.M).group(1))
    dumps = [f for f in os.listdir(os.path.join(case, "DEM", "post"))] if os.path.isdir(
        os.path.join(case, "DEM", "post")) else []
    param = open(os.path.join(case, "DEM", "parameters.in")).read()
    m = re.search(r"dumpFile index (\S+)", param)
    if m and os.path.basename(m.group(1)) in dumps:
        result["settled_voidage"] = settled_voidage(os.path.join(case, "DEM", m.group(1)), width)
    first = "%g" % plateaus[0]["t_end"] if plateaus else None
    if first and os.path.isfile(os.path.join(case, first, "voidfraction")):
        eps = validation.internal_field(os.path.join(case, first, "voidfraction"))
        nx = int(round(width / DZ))
        layers = [sum(eps[k * nx:(k + 1) * nx]) / nx for k in range(len(eps) // nx)]
        bed = [e for e in layers[1:] if e < 0.6]  # above the plenum, the full bed layers
        result["cell_voidage_first_plateau"] = {"layers": layers[1:len(bed) + 1],
                                                "mean_full_layers": sum(bed[:-1]) / max(len(bed) - 1, 1)}
    return result


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case", help="the H = 0 run")
    ap.add_argument("--cohesive", help="a cohesive run of the same bed (e.g. H = 9.7e-19 J)")
    ap.add_argument("--reference", type=float, default=0.16, help="U_mf, m/s (the paper)")
    ap.add_argument("--tolerance", type=float, default=0.2)
    ap.add_argument("--branch", choices=("down", "up", "both"), default="down",
                    help="the branch(es) whose U_mf is checked (default: the decreasing, the convention)")
    args = ap.parse_args()

    cases = [("H0", args.case)] + ([("cohesive", args.cohesive)] if args.cohesive else [])
    res = {}
    for tag, case in cases:
        r = res[tag] = analyse(case)
        sv = r.get("settled_voidage", {})
        cv = r.get("cell_voidage_first_plateau", {})
        print(f"# V5 {tag} ({case}): {r['particles']} beads, W = {r['weight_per_area_Pa']:.2f} Pa "
              f"(gas column {r['gas_column_Pa']:.2f} Pa taken off the measured drop); settled voidage "
              f"mean {sv.get('mean', float('nan')):.4f} bulk {sv.get('bulk', float('nan')):.4f}, "
              f"cells {cv.get('mean_full_layers', float('nan')):.4f}")
        for p in r["plateaus"]:
            print(f"#   {p['branch']:4s} U_g {p['U']:.3f} m/s  dp {p['dp']:7.2f} Pa  dp/W {p['dp'] / r['weight_per_area_Pa']:.3f}"
                  f"  (std {p['dp_std']:.2f})")
        onset = r.get("U_onset_up")
        print(f"# V5 {tag}: U_mf increasing {r['U_mf_up']:.4f} m/s ({r['packed_points_up']} packed points), "
              + (f"decreasing {r['U_mf_down']:.4f} m/s ({r['packed_points_down']})" if r["swept_down"]
                 else "no decreasing branch (Allrun -sweep up)")
              + "; the bed leaves the packed line at "
              + (f"{onset:g} m/s" if onset else f"no velocity of the sweep (held to {max(p['U'] for p in r['plateaus']):g} m/s)")
              + f"; peak dp {r.get('peak_dp_over_weight', float('nan')):.3f} W at {r.get('U_peak_up', float('nan')):g} m/s; "
              f"dp at U_g >= 1.25 U_mf {r.get('fluidized_dp_over_weight', float('nan')):.3f} W ({r.get('fluidized_plateaus', 0)} plateaus); "
              + ("hysteresis (dp_up - dp_down)/W "
                 + " ".join(f"{h['U']:g}:{h['dp_up_minus_down_over_weight']:+.3f}" for h in r["hysteresis"])
                 if r["swept_down"] else "hysteresis not swept"))
    h0 = res["H0"]
    print(f"# V5: the paper's U_mf {args.reference} m/s, Wen-Yu {WEN_YU} m/s")
    for branch in ("down", "up"):
        name = f"V5_Umf_H0_{'decreasing' if branch == 'down' else 'increasing'}"
        if args.branch in (branch, "both"):
            validation.report(name, h0[f"U_mf_{branch}"], args.reference, args.tolerance)
        else:
            print(f"# {name} (not checked: --branch {args.branch}): {h0[f'U_mf_{branch}']:.4f} m/s, "
                  f"{abs(h0[f'U_mf_{branch}'] - args.reference) / args.reference:.3f} from {args.reference}")
    # a deep bed in a 7.2 mm column slugs: the slugs' wall friction lifts dp above W (V3
    # checks dp = W in a bubbling bed, to 5 %); here within 25 %. No plateau at U_g >= 1.25
    # U_mf (a sweep that never fluidized the bed, or no U_mf) is a failure, not a skip
    if h0["fluidized_plateaus"]:
        validation.report("V5_fluidized_dp_H0", h0["fluidized_dp_over_weight"] * h0["weight_per_area_Pa"],
                          h0["weight_per_area_Pa"], 0.25)
    else:
        print("# V5_fluidized_dp_H0: no plateau at U_g >= 1.25 U_mf to check")
        validation.report("V5_fluidized_dp_H0", float("nan"), h0["weight_per_area_Pa"], 0.25, rel_error=1.0)
    if h0["swept_down"]:
        # the decreasing branch: the bed re-packs from bubbling looser than it settled, so its
        # packed line lies lower and crosses W later; Ergun's U_mf goes as eps^3 / (1 - eps)^2,
        # 1.24 times higher at 0.41 than at the settled 0.39: U_mf down / up within 1-1.3
        ratio = h0["U_mf_down"] / h0["U_mf_up"]
        validation.report("V5_Umf_H0_decreasing_over_increasing", ratio, 1.15, 0.15 / 1.15)
        # and below U_mf the settled bed's drop is the higher: dp_up - dp_down > 0 at every
        # packed velocity swept both ways
        packed = [h["dp_up_minus_down_over_weight"] for h in h0["hysteresis"] if h["U"] < h0["U_mf_up"]]
        lowest = min(packed) if packed else float("nan")
        validation.report("V5_hysteresis_packed_H0", lowest, 0.0, 0.0,
                          rel_error=0.0 if packed and lowest > 0 else 1.0)
    if args.cohesive:
        c = res["cohesive"]
        # the cohesive bed holds on: it leaves the packed line at a higher velocity than the
        # H = 0 bed, or not at all within the sweep
        inf = float("inf")
        c_on, h_on = c["U_onset_up"] or inf, h0["U_onset_up"] or inf
        later = c_on > h_on
        validation.report("V5_cohesive_onset_up", c_on, h_on, 0.0, rel_error=0.0 if later else 1.0)
    out = os.environ.get("V5_JSON")
    if out:
        with open(out, "w") as f:
            json.dump(res, f, indent=1)
    sys.exit(validation.exit_status())


if __name__ == "__main__":
    main()
