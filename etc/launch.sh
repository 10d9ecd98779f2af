# shellcheck shell=bash
# Start one of the suite's programs, serially or on $np ranks (bash; sourced by the cases' Allrun).
#   launch <log> <command...>
# $np: the ranks (1: serial); $resume = 1 appends to <log> (a run going on from a checkpoint),
# anything else starts it anew. Returns the command's exit status.
# Serially, an MPI program starts as an Open MPI singleton that forks a daemon of its own. On a
# loaded machine that fork can fail before MPI_Init ("orte_ess_init failed ... Unable to start
# a daemon on the local node", seen once in a CI run beside a long run): nothing has run yet,
# so the program is started once more, and the log says so.
launch() {
    local log=$1 before status
    shift
    [ "${resume:-0}" = 1 ] || : > "$log"
    if [ "${np:-1}" -gt 1 ]; then
        mpirun -np "$np" --oversubscribe "$@" >> "$log" 2>&1
        return
    fi
    before=$(wc -l < "$log")
    "$@" >> "$log" 2>&1 && return 0
    status=$?
    # only this start's lines: an earlier part of a resumed run's log may hold an old failure
    # (grep without -q reads to the end: under pipefail an early exit would fail tail)
    tail -n +$((before + 1)) "$log" | grep "orte_ess_init failed" > /dev/null || return "$status"
    echo "launch: Open MPI could not start $1's singleton daemon (orte_ess_init failed, before MPI_Init): starting it once more" \
        | tee -a "$log" >&2
    "$@" >> "$log" 2>&1
}
