"""V4 (SPEC section 7): a packed bed's pressure gradient against Ergun at the measured
voidage, inside the bed (layers of cells two above the distributor to two below the bed
surface, away from the interface cells, whose cell-centre gradients mix bed and free gas).
    ergun.py <case> --U <superficial m/s> --name <label> --tolerance <rel>
             [--cells-per-layer 6] [--dz 0.0024] [--d 580e-6]
Reads p and voidfraction of the latest time of a run, the gas of its transportProperties.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import validation  # noqa: E402
from references import ergun_gradient  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--U", type=float, required=True)
    ap.add_argument("--name", required=True)
    ap.add_argument("--tolerance", type=float, required=True)
    ap.add_argument("--cells-per-layer", type=int, default=6)
    ap.add_argument("--dz", type=float, default=0.0024)
    ap.add_argument("--d", type=float, default=580e-6, help="bead diameter (m)")
    args = ap.parse_args()
    rho, mu = validation.transport_properties(args.case)

    t = validation.latest_time(args.case)
    eps = validation.internal_field(os.path.join(args.case, t, "voidfraction"))
    p = validation.internal_field(os.path.join(args.case, t, "p"))
    E = validation.layer_means(eps, args.cells_per_layer)
    P = [rho * v for v in validation.layer_means(p, args.cells_per_layer)]
    k1, k2 = validation.packed_layers(E)
    gradient = (P[k1] - P[k2]) / (args.dz * (k2 - k1))
    # the voidage between the two cell centres: half of each end layer
    mean_eps = (0.5 * E[k1] + sum(E[k1 + 1:k2]) + 0.5 * E[k2]) / (k2 - k1)
    reference = ergun_gradient(args.d, rho, mu, mean_eps, args.U)
    print(f"# V4 {args.name}: layers {k1}..{k2}, voidage {mean_eps:.4f}, "
          f"grad p {gradient:.1f} Pa/m, Ergun {reference:.1f} Pa/m")
    validation.report(f"V4_ergun_{args.name}", gradient, reference, args.tolerance)
    sys.exit(validation.exit_status())


if __name__ == "__main__":
    main()
