"""SPEC section 7, V4 in any geometry: inside a packed bed the gas's -eps grad p equals the
drag per unit volume of its cells (plus the gas's own weight, eps rho_f g), cell by cell.
    packedBalance.py <case> --name <label> --tolerance <rel> [--cell-rms-tolerance <rel>]
                     [--cells-per-layer 6] [--dz 0.0024]
On the collocated mesh the statement is taken where the solver takes it, at the face above
each interior cell c (c' the cell above it):
    -eps_f (p_c' - p_c) / dz - eps_f rho_f g  =  (d_c + d_c') / 2,
eps_f the mean voidage of the two cells and d the drag per unit volume the cells' particles
get (particleDrag, written by cfdDemFoam, per unit gas density). Reads the run's latest time;
checks every interior layer (validation.packed_layers) against --tolerance and the RMS of the
single cells' deviations against --cell-rms-tolerance (default 0.03), and prints the largest.
Single cells scatter by their flow: a cell's velocity is the mean of its faces' fluxes, so
gas crossing between neighbouring columns of cells (into the looser cells along a wall)
moves a cell's drag from the mean of its faces by a few per cent.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import validation  # noqa: E402

G = 9.81


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--name", required=True)
    ap.add_argument("--tolerance", type=float, required=True)
    ap.add_argument("--cell-rms-tolerance", type=float, default=0.03)
    ap.add_argument("--cells-per-layer", type=int, default=6)
    ap.add_argument("--dz", type=float, default=0.0024)
    args = ap.parse_args()
    rho, _ = validation.transport_properties(args.case)
    t = validation.latest_time(args.case)
    eps = validation.internal_field(os.path.join(args.case, t, "voidfraction"))
    p = validation.internal_field(os.path.join(args.case, t, "p"))
    drag = validation.internal_field(os.path.join(args.case, t, "particleDrag"), kind="vector")
    n = args.cells_per_layer
    k1, k2 = validation.packed_layers(validation.layer_means(eps, n))
    ratios, layer_ratios = [], []
    for k in range(k1, k2 + 1):
        gas_sum = particles_sum = 0.0
        for c in range(k * n, (k + 1) * n):
            eps_f = 0.5 * (eps[c] + eps[c + n])
            gas = -eps_f * rho * (p[c + n] - p[c]) / args.dz - eps_f * rho * G   # N/m^3
            particles = 0.5 * rho * (drag[c][2] + drag[c + n][2])                # N/m^3
            ratios.append(gas / particles)
            gas_sum += gas
            particles_sum += particles
        layer_ratios.append(gas_sum / particles_sum)
    rms = math.sqrt(sum((r - 1) ** 2 for r in ratios) / len(ratios))
    worst = max(ratios, key=lambda r: abs(r - 1))
    print(f"# packed-bed balance {args.name}: {len(ratios)} cells of layers {k1}..{k2}; "
          f"-eps grad p / drag per volume, layers {' '.join(f'{r:.4f}' for r in layer_ratios)}; "
          f"cells RMS deviation {rms:.4f}, largest {worst - 1:+.4f}")
    worst_layer = max(layer_ratios, key=lambda r: abs(r - 1))
    validation.report(f"V4_balance_layers_{args.name}", worst_layer, 1.0, args.tolerance)
    validation.report(f"V4_balance_cells_rms_{args.name}", 1 + rms, 1.0, args.cell_rms_tolerance,
                      rel_error=rms)
    sys.exit(validation.exit_status())


if __name__ == "__main__":
    main()
