"""SPEC section 7, V4 in any geometry: inside a packed bed the gas's -eps grad p equals the
drag per unit volume of its cells (plus the gas's own weight, eps rho_f g), cell by cell.
    packedBalance.py <case> --name <label> --tolerance <rel> [--cell-rms-tolerance <rel>]
                     [--cells-per-layer 6] [--dz 0.0024]
On the collocated mesh the statement is taken where the solver takes it, at the face f above
each interior cell c (c' the cell above it), with eps_f the mean voidage of the two cells:
    gas_f = -eps_f (p_c' - p_c) / dz - eps_f rho_f g,
against the drag per unit volume of the two cells (particleDrag, written by cfdDemFoam, per
unit gas density), in two forms:
  - at the face's flow: (Ksl_c/eps_c + Ksl_c'/eps_c')/2 phi_f/|S_f| - (Ksl Us)_f, Ksl the
    sum of the cell's particles' drag coefficients per unit volume and Us their
    K-weighted velocity (both written by cfdDemFoam), phi_f/|S_f| the face's superficial
    velocity: the face balance of pEqn.H, every cell within --tolerance;
  - as the mean of the two cells' drag, (d_c + d_c')/2: every layer within --tolerance, and
    the RMS of the single cells within --cell-rms-tolerance (default 0.015). The two forms
    differ where a cell's flux changes along the column (gas crossing between columns of
    cells, into the looser cells along a wall): a cell's velocity is the mean of its bottom
    and top faces' fluxes, so its drag moves off the face's by up to 2-3 %.
Without the ddt correction of pEqn.H (the face flux's own old value instead of the cells'
interpolated old momentum) the face balance also carries (phi - interp(eps U) . S)/dt, and
the packed column's cells at the face's flow scatter by 1.6 % RMS, 4.7 % at most.
Reads the run's latest time and prints the largest deviations.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import validation  # noqa: E402

G = 9.81


def rms(ratios):
    return math.sqrt(sum((r - 1) ** 2 for r in ratios) / len(ratios))


def largest(ratios):
    return max(ratios, key=lambda r: abs(r - 1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--name", required=True)
    ap.add_argument("--tolerance", type=float, required=True)
    ap.add_argument("--cell-rms-tolerance", type=float, default=0.015)
    ap.add_argument("--cells-per-layer", type=int, default=6)
    ap.add_argument("--dz", type=float, default=0.0024)
    args = ap.parse_args()
    rho, _ = validation.transport_properties(args.case)
    t = validation.latest_time(args.case)

    def field(name, kind="scalar"):
        """The time average of the case's fieldAverage (<name>Mean) where it has one: the
        beads of a packed bed still shift, and each step's flow answers them."""
        path = os.path.join(args.case, t, name)
        if os.path.exists(path + "Mean"):
            path += "Mean"
        return validation.internal_field(path, kind=kind)

    eps, p, phi = field("voidfraction"), field("p"), field("phi")
    Ksl, Us, drag = field("Ksl"), field("Us", "vector"), field("particleDrag", "vector")
    faces = validation.internal_faces(args.case)
    n = args.cells_per_layer
    k1, k2 = validation.packed_layers(validation.layer_means(eps, n))
    at_face, of_cells, layer_ratios = [], [], []
    for k in range(k1, k2 + 1):
        gas_sum = cells_sum = 0.0
        for c in range(k * n, (k + 1) * n):
            above = c + n
            f, area = faces[(c, above)]
            eps_f = 0.5 * (eps[c] + eps[above])
            gas = -eps_f * rho * (p[above] - p[c]) / args.dz - eps_f * rho * G   # N/m^3
            cells = 0.5 * rho * (drag[c][2] + drag[above][2])                     # N/m^3
            face_drag = (0.5 * (Ksl[c] / eps[c] + Ksl[above] / eps[above]) * phi[f] / area
                         - 0.5 * (Ksl[c] * Us[c][2] + Ksl[above] * Us[above][2]))
            at_face.append(gas / (rho * face_drag))
            of_cells.append(gas / cells)
            gas_sum += gas
            cells_sum += cells
        layer_ratios.append(gas_sum / cells_sum)
    print(f"# packed-bed balance {args.name}: {len(of_cells)} cells of layers {k1}..{k2}; "
          f"-eps grad p / drag per volume, layers {' '.join(f'{r:.4f}' for r in layer_ratios)}; "
          f"at the face's flow: RMS {rms(at_face):.4f}, largest {largest(at_face) - 1:+.4f}; "
          f"mean of the cells: RMS {rms(of_cells):.4f}, largest {largest(of_cells) - 1:+.4f}")
    validation.report(f"V4_balance_layers_{args.name}", largest(layer_ratios), 1.0, args.tolerance)
    validation.report(f"V4_balance_every_cell_{args.name}", largest(at_face), 1.0, args.tolerance)
    validation.report(f"V4_balance_cells_rms_{args.name}", 1 + rms(of_cells), 1.0,
                      args.cell_rms_tolerance, rel_error=rms(of_cells))
    sys.exit(validation.exit_status())


if __name__ == "__main__":
    main()
