# shellcheck shell=bash
# Sourced by tests/validation/run: its runs side by side, as many ranks at once as there are
# cores. Ranks beyond the cores run several times slower, so a run starts only when its
# ranks' cores are free; a 2-rank run waits for a moment when both are (measured: a 2-rank
# run given priority left a core idle for as long as the 1-rank run it waited on, up to a V5
# sweep, so any run that fits goes first). Each group of runs (job) writes its output apart
# and prints it whole when it ends.
#   side_by_side_init <logs folder> <cores>
#       empties the logs folder, counts no core taken, and stops every job with the script
#       on SIGINT or SIGTERM
#   take_cores <ranks> / give_cores <ranks>
#       waits until as many cores are free (at most all of them) and takes them / gives
#       back what take_cores took; the count is <logs>/cores.used, under flock
#   job <name> <command...>
#       the command in the background, its output in <logs>/<name>.log, printed whole when
#       it ends, headed "== <name>: <s> s, <n> failed check(s), ended <s> s into the
#       validations"; <logs>/<name>.failed holds 1 if the command failed, else 0
#   first_then_side_by_side <job prefix> <function> <args>...
#       a run of <function> per <args> (a colon-separated list of its arguments): the first
#       settles the bed the others share, then they go side by side, a job each
#   timed <seconds> <command...>
#       the command under coreutils' timeout (its own process group, killed whole when the
#       time is up, SIGKILL 30 s after SIGTERM); its status, 124 when it timed out; the
#       script's SIGINT or SIGTERM reaches it too (its pid is in <logs>/timed.pids)
#   expect_checks <job> <n>  the job must print n VALIDATION lines (count_checks checks)
#   count_checks             one line per job whose log has not its expected count of
#                            VALIDATION lines; their number is its status
#   succeeded <job>...       whether those jobs (ended) had no failure
#   failures                 the failures of every job, summed

side_by_side_init() {
    logs=$1 cores=$2
    rm -rf "$logs" && mkdir -p "$logs" && echo 0 > "$logs/cores.used"
    # the runs in the background with the script, and the timed ones in their own groups
    trap 'trap - INT TERM; kill $(cat "$logs/timed.pids" 2> /dev/null) 2> /dev/null; kill 0' INT TERM
}

timed() {
    local limit=$1 pid rc
    shift
    timeout --kill-after=30 "$limit" "$@" &
    pid=$!
    (flock 9 && echo "$pid" >> "$logs/timed.pids") 9> "$logs/cores.lock"
    wait "$pid"
    rc=$?
    return $rc
}

expect_checks() {
    echo "$1 $2" >> "$logs/expected.checks"
}

count_checks() {
    local name n found missing=0
    while read -r name n; do
        found=$(grep -c '^VALIDATION ' "$logs/$name.log" 2> /dev/null)
        if [ "${found:-0}" -ne "$n" ]; then
            echo "tests/validation/run: $name printed ${found:-0} VALIDATION line(s) of its $n"
            missing=$((missing + 1))
        fi
    done < <(cat "$logs/expected.checks" 2> /dev/null)
    return $missing
}

take_cores() {
    local n=$(($1 < cores ? $1 : cores))
    until (
        flock 9
        used=$(< "$logs/cores.used")
        (( used + n <= cores )) || exit 1
        echo $((used + n)) > "$logs/cores.used"
    ) 9> "$logs/cores.lock"; do
        sleep 2
    done
}

give_cores() {
    local n=$(($1 < cores ? $1 : cores))
    (flock 9 && echo $(($(< "$logs/cores.used") - n)) > "$logs/cores.used") 9> "$logs/cores.lock"
}

job() {
    local name=$1
    shift
    (
        failed=0 began=$SECONDS
        "$@" > "$logs/$name.log" 2>&1 || failed=$((failed + 1))
        echo "$failed" > "$logs/$name.failed"
        {
            flock 9
            echo "== $name: $((SECONDS - began)) s, $failed failed check(s), ended $SECONDS s into the validations"
            cat "$logs/$name.log"
        } 9> "$logs/print.lock"
    ) &
}

first_then_side_by_side() {
    local prefix=$1 fn=$2 run args
    shift 2
    IFS=: read -ra args <<< "$1"
    "$fn" "${args[@]}"
    shift
    for run; do
        IFS=: read -ra args <<< "$run"
        job "${prefix}_${run//:/_}" "$fn" "${args[@]}"
    done
    wait
}

succeeded() {
    local name
    for name; do [ "$(cat "$logs/$name.failed" 2>/dev/null)" = 0 ] || return 1; done
}

failures() {
    cat "$logs"/*.failed 2> /dev/null | awk '{ n += $1 } END { print n + 0 }'
}
