# shellcheck shell=bash
# Sourced by the case tests and tests/validation/run (which set $top, the project's root):
# the clean copies of a case that a test runs in, and the settled beds they share, since
# settling the ci bed again costs each copy half a minute of a core.
#   case_copies <case under cases/> <work folder> <settled case|""> <run>...
#       a clean copy (Allclean -all) in <work folder>/<run> for each <run>, given the
#       settled case's beds (its DEM/restart: the ci run's of the ciRun fixture, or a
#       run of the same test) where it has them
#   share_settled <case folder> <case folder>...
#       the first case's settled beds, copied to the others' DEM/restart where they have
#       none of that name: each file under a temporary name first, then renamed, so that a
#       copy made at the same time (the validations run side by side) never sees half a file

case_copies() {
    local source=$1 work=$2 settled=$3 run
    shift 3
    for run; do
        rm -rf "${work:?}/$run"
        cp -r "$top/cases/$source" "$work/$run"
        (cd "$work/$run" && ./Allclean -all)
        if [ -n "$settled" ] && [ -d "$settled/DEM/restart" ]; then
            share_settled "$settled" "$work/$run"
        fi
    done
}

share_settled() {
    local from=$1/DEM/restart to file name
    shift
    for to; do
        mkdir -p "$to/DEM/restart"
        # a bed's companions (<bed>.restart.bedTop) before the bed that Allrun looks for
        for file in "$from"/*.restart.* "$from"/*.restart; do
            name=${file##*/}
            if [ -f "$file" ] && [ ! -e "$to/DEM/restart/$name" ]; then
                cp "$file" "$to/DEM/restart/.$name.$BASHPID" && mv "$to/DEM/restart/.$name.$BASHPID" "$to/DEM/restart/$name"
            fi
        done
    done
}
