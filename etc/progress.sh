# shellcheck shell=bash
# Progress of a long step started in the background (bash; sourced by the cases' scripts).
#   follow_progress <pid> <log> <total> <label> [foam]
# While <pid> runs, every ${CFDDEM_PROGRESS_SECONDS:-20} s it prints
#   <label>: step <s> of <total> (<x> %), <wall> s, ETA hh:mm:ss
# from the last LIGGGHTS thermo row of <log> (its first column is the step), or with foam
# from the last 'Time = <t>' line of an OpenFOAM solver's log (<total>: its endTime), as the coupled
# run's "Progress:" lines do, and once more when it ends well; returns <pid>'s exit status.
#   step_failed <label> <log>
# A step that failed: says so on stderr with the last lines of its log (where the solver's
# error is: a CI log or a cluster job's output then shows the cause), and exits 1.
follow_progress() {
    local pid=$1 log=$2 total=$3 label=$4 kind=${5:-thermo} start=$SECONDS last=$SECONDS status=0
    report() {  # how far the log has got against the total, with the ETA
        local step
        if [ "$kind" = foam ]; then
            step=$(awk '$1 == "Time" && $2 == "=" { s = $3 } END { print s + 0 }' "$log" 2> /dev/null || echo 0)
        else
            step=$(awk '$1 ~ /^[0-9]+$/ && $2 ~ /^[0-9]+$/ { s = $1 } END { print s + 0 }' "$log" 2> /dev/null || echo 0)
        fi
        awk -v s="$step" -v n="$total" -v w=$((SECONDS - start)) -v label="$label" -v kind="$kind" 'BEGIN {
            if (s <= 0 || n <= 0) { printf "%s: starting, %d s\n", label, w; exit }
            eta = w * (n - s) / s
            printf (kind == "foam" ? "%s: t = %g s of %g s" : "%s: step %d of %d"), label, s, n
            printf " (%.0f %%), %d s, ETA %02d:%02d:%02d\n", 100 * s / n, w, eta / 3600, (eta % 3600) / 60, eta % 60 }'
    }
    while kill -0 "$pid" 2> /dev/null; do
        sleep 1
        [ $((SECONDS - last)) -ge "${CFDDEM_PROGRESS_SECONDS:-20}" ] || continue
        last=$SECONDS
        report
    done
    wait "$pid" || status=$?
    [ "$status" = 0 ] && report
    return "$status"
}

step_failed() {
    echo "$1 failed; the last lines of $2:" >&2
    tail -n 25 "$2" 2> /dev/null | sed 's/^/    /' >&2
    exit 1
}
