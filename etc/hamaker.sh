# shellcheck shell=bash
# Hamaker constants for the cases' Allrun scripts (bash; source it):
#   hamaker_value <option> <value> [<beads' H in J>]
# prints the value in J of <value>: a number (J, >= 0), one of the paper's names (SPEC
# section 2: SB20 0, CSB20 2.68e-19, CSB30 3.6e-19, CSB35 5.46e-19, CSB40 7.21e-19,
# CSB45 9.7e-19 J) or, when the beads' H is given (the walls' options -Hwall and -Hslot), a
# multiple of it written <factor>H (0.5H, 1H, H). Anything else: a message naming <option>
# and <value> on stderr (prefixed by $HAMAKER_CALLER, default Allrun), and status 2.
hamaker_value() {
    local option=$1 value=$2 beads=${3:-}
    local number='^[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$'
    case $value in
        SB20) echo 0 ;; CSB20) echo 2.68e-19 ;; CSB30) echo 3.6e-19 ;; CSB35) echo 5.46e-19 ;;
        CSB40) echo 7.21e-19 ;; CSB45) echo 9.7e-19 ;;
        *)
            if [[ $value =~ $number ]]; then
                echo "$value"
            elif [ -n "$beads" ] && [[ ${value%H} != "$value" ]] && { [ -z "${value%H}" ] || [[ ${value%H} =~ $number ]]; }; then
                awk -v f="${value%H}" -v H="$beads" 'BEGIN { if (f == "") f = 1; printf "%.6g\n", f * H }'
            else
                local also=""
                [ -n "$beads" ] && also=" or a multiple of the beads' H (0.5H, 1H, H)"
                echo "${HAMAKER_CALLER:-Allrun}: $option is $value; give a value in J (>= 0), SB20, CSB20, CSB30, CSB35, CSB40, CSB45$also" >&2
                return 2
            fi ;;
    esac
}
