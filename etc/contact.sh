# shellcheck shell=bash
# The contact-scale readings of SPEC section 2 for the cases' Allrun scripts (bash; source it):
#   -kn <N/m>               the normal stiffness (default Table 2's 1000; k_t, the dashpots
#                           and the DEM step follow it in DEM/material.in)
#   -frictionLimit contact|net   the Coulomb limit from the contact (spring + dashpot) force
#                           (default, Table 1's reading) or from the net normal force,
#                           contact force minus the van der Waals pull
#   -kReal <N/m>|off        stiffness-consistent cohesion: the van der Waals force scaled by
#                           sqrt(k_n / k_real) (Kobayashi et al. 2013); off by default
# contact_check <option> <value>: status 2 and a message naming the option and the value on
# stderr (prefixed by $CONTACT_CALLER, default Allrun) when the value is not one of those.
# contact_parameters <kn> <frictionLimit> <kReal>: DEM/parameters.in's lines for them.
# contact_summary <H in J> <kn> <frictionLimit> <kReal>: one line for the run's output, with
# the van der Waals force at contact of two of the paper's beads (F_max) and its Bond number
# F_max / (m g), scaled when -kReal is given.
contact_check() {
    local option=$1 value=$2 number='^[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$'
    local caller=${CONTACT_CALLER:-Allrun}
    case $option in
        -kn)
            if [[ $value =~ $number ]] && awk -v k="$value" 'BEGIN { exit !(k > 0) }'; then return 0; fi
            echo "$caller: -kn is $value; it must be a stiffness in N/m > 0 (the paper's 1000)" >&2 ;;
        -frictionLimit)
            case $value in contact|net) return 0 ;; esac
            echo "$caller: -frictionLimit is $value; it must be contact (mu x the contact force, the default) or net (mu x the contact force minus the van der Waals pull)" >&2 ;;
        -kReal)
            if [ "$value" = off ] || { [[ $value =~ $number ]] && awk -v k="$value" 'BEGIN { exit !(k > 0) }'; }; then return 0; fi
            echo "$caller: -kReal is $value; it must be the real contact stiffness in N/m > 0, or off" >&2 ;;
        *)
            echo "$caller: contact_check: unknown option $option" >&2 ;;
    esac
    return 2
}

contact_parameters() {
    local kn=$1 frictionLimit=$2 kReal=$3 reduce=off
    [ "$frictionLimit" = net ] && reduce=on
    [ "$kReal" = off ] && kReal=0
    printf 'variable kn index %s\nvariable tangentialReduce index %s\nvariable kReal index %s\n' "$kn" "$reduce" "$kReal"
}

contact_summary() {
    local H=$1 kn=$2 frictionLimit=$3 kReal=$4
    # F_max = H R* / (6 h_min^2), R* = d/4, m g = rho pi d^3 / 6 g (d 580 um, rho 1556, h_min 0.4 nm)
    awk -v H="$H" -v kn="$kn" -v fl="$frictionLimit" -v kr="$kReal" 'BEGIN {
        d = 580e-6; mg = 1556 * 3.14159265358979 * d^3 / 6 * 9.81; F = H * d / 4 / (6 * (0.4e-9)^2)
        # DEM steps per CFD step: ceil(10 sqrt(k_n / 1000)), as DEM/material.in
        y = 10 * sqrt(kn / 1000) - 1e-9; n = int(y) + (y > int(y))
        line = sprintf("contact k_n %g N/m, k_t %g N/m, DEM step %.4g s, friction limit from the %s force", kn, 0.2857 * kn,
                       5e-5 / n, fl == "net" ? "net normal" : "contact")
        if (kr == "off" || kr == "")
            line = line sprintf("; cohesion F_max %.4g N, Bo %.4g", F, F / mg)
        else {
            s = sqrt(kn / kr)
            line = line sprintf("; stiffness-consistent cohesion, k_real %g N/m: F_max %.4g N -> %.4g N (x sqrt(k_n/k_real) = %.4g), Bo %.4g -> %.4g",
                                kr, F, F * s, s, F / mg, F * s / mg)
        }
        print line
    }'
}
