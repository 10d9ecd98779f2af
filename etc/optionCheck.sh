# shellcheck shell=bash
# Checks of the scripts' option values (bash; source it). Each prints, where the value is
# not allowed, one line naming the option, the value and what is allowed, prefixed by
# $OPTION_CALLER (default Allrun), on stderr, and returns 2; it returns 0 otherwise.
#   check_number <option> <value> <low> <high> [open]
#       a decimal number (digits, a point, an exponent: no sign, inf or nan) from <low> to
#       <high>; with open, above <low> (not equal to it). (awk compares as numbers only what
#       it has added to: mawk takes -v 1e999 for a string, greater than nothing)
#   check_whole <option> <value> <low> <high>
#       a whole number from <low> to <high>
#   check_word <option> <value> <word>...
#       one of the words
#   check_path <option> <path>
#       a path that LIGGGHTS' and OpenFOAM's inputs can carry: no blank, quote, $, ;, & or
#       backslash (a blank ends a LIGGGHTS argument, OpenFOAM's fileName drops it)

option_refused() {  # <option> <value> <what is allowed>
    echo "${OPTION_CALLER:-Allrun}: $1 is $2; $3" >&2
    return 2
}

check_number() {
    local option=$1 value=$2 low=$3 high=$4 open=${5:-} allowed
    allowed="a number from $low to $high"
    [ "$open" = open ] && allowed="a number above $low, at most $high"
    if [[ $value =~ ^[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$ ]] \
        && awk -v v="$value" -v lo="$low" -v hi="$high" -v open="$open" \
               'BEGIN { v += 0; lo += 0; hi += 0; exit !((open == "open" ? v > lo : v >= lo) && v <= hi) }'; then
        return 0
    fi
    option_refused "$option" "$value" "it must be $allowed"
}

check_whole() {
    local option=$1 value=$2 low=$3 high=$4
    if [[ $value =~ ^[0-9]+$ ]] && [ "${#value}" -le 9 ] && [ "$value" -ge "$low" ] && [ "$value" -le "$high" ]; then
        return 0
    fi
    option_refused "$option" "$value" "it must be a whole number from $low to $high"
}

check_word() {
    local option=$1 value=$2 word
    shift 2
    for word; do [ "$value" = "$word" ] && return 0; done
    option_refused "$option" "$value" "it must be one of: $*"
}

check_path() {
    local option=$1 value=$2
    if [ -n "$value" ] && [[ ! $value =~ [[:space:]\"\'\$\;\&\\] ]]; then
        return 0
    fi
    option_refused "$option" "$value" "it must be a path without blanks, quotes, \$, ;, & or backslashes (LIGGGHTS and OpenFOAM read it as a word)"
}
