# shellcheck shell=bash
# copy_case_input <case folder> <destination folder>: a case's input only, for a run of its
# own (Allstudy's runs, etc/slurm/cfdDemJob's): no time folders, processor folders, logs,
# outputs, checkpoints, settled beds or mesh of an earlier run of the case.
copy_case_input() {
    (cd "$1" && tar cf - --exclude='./[1-9]*' --exclude='./0.*' --exclude=./processor\* --exclude=./postProcessing \
        --exclude=./DEM/restart --exclude=./DEM/post --exclude='./log.*' --exclude=./study --exclude=./checkpoints --exclude=./Allrun.options \
        --exclude='./*.png' --exclude='./*.json' --exclude=./constant/polyMesh .) | (cd "$2" && tar xf -)
}
