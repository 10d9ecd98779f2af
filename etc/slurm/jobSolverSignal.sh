# Sourced by etc/slurm/cfdDemJob (and its test): SIGUSR1 to this job's cfdDemFoam ranks on
# this node. This job's: their environment holds CFDDEM_JOB_TOKEN=<token> (mpirun hands the
# environment on), so other runs on the node, of other jobs or none, are left alone.
#   signal_job_solver <token>
signal_job_solver() {  # (pgrep: one process for the node's list, not one per process on it)
    local pid
    for pid in $(pgrep -x cfdDemFoam); do
        # grep without -q reads to the end: with -q it exits at the token, and under
        # pipefail the SIGPIPE of tr, still writing the environment after it (a cluster's
        # modules make 100 kB), would fail the pipeline and lose the stop
        tr '\0' '\n' < "/proc/$pid/environ" 2> /dev/null | grep -xF "CFDDEM_JOB_TOKEN=$1" > /dev/null \
            && kill -USR1 "$pid" 2> /dev/null
    done
    return 0
}
