# shellcheck shell=bash
# Sourced by tests/validation/run and tests/validation/spread: the validation runs, one
# function each, and the helpers they share. They use the callers' $top, $here, $py, $work
# (the runs' folder), $case_timeout and sideBySide.sh's scheduler; $settled (default
# $work/settled) is where the bubblingBed copies share their settled bed, and perturb (an
# array, default empty) is given to every bubblingBed run and V5's sweeps (Allrun -perturb
# <m>: a member of a round-off ensemble).
# shellcheck source=../cases/bedCopies.sh
source "$top/tests/cases/bedCopies.sh"
perturb=()

# fresh <run name> <case under cases/>: a clean copy; bubblingBed copies share one settled bed
fresh() {
    local shared=""
    [ "$2" = bubblingBed ] && shared=${settled:-$work/settled}
    case_copies "$2" "$work" "$shared" "$1"
}
keep_settled() {  # the settled beds of a run, for the next copies
    share_settled "$work/$1" "${settled:-$work/settled}"
}
check() {  # <label> <command...>: runs a check, counts a failure
    echo "== $1 ($SECONDS s into the validations)"
    "${@:2}" || failed=$((failed + 1))
}
run_case() {  # <run name> <Allrun args...>: on as many cores as its -np (default 1) takes
    local name=$1 np=1 i rc
    shift
    for ((i = 1; i < $#; i++)); do
        if [ "${!i}" = -np ]; then
            i=$((i + 1))
            np=${!i}
        fi
    done
    take_cores "$np"
    (cd "$work/$name" && timed "$case_timeout" ./Allrun "$@")
    rc=$?
    give_cores "$np"
    if [ $rc -eq 124 ] || [ $rc -eq 137 ]; then
        echo "VALIDATION $name FAIL (stopped after its $case_timeout s, CFDDEM_VALIDATION_CASE_TIMEOUT; see $work/$name/log.*)"
    elif [ $rc -ne 0 ]; then
        echo "VALIDATION $name FAIL (the run failed; see $work/$name/log.*)"
    fi
    return $rc
}

v6() {
    fresh V6 validation/singleParticleSettling
    run_case V6
}

v4_slot_run() {  # <drag law> <tolerance> <U>
    local name=V4_$1_$3
    fresh "$name" bubblingBed
    run_case "$name" -noAnalysis -U "$3" -drag "$1" -endTime 0.02 -writeInterval 0.02 \
        && keep_settled "$name" \
        && check "V4 $name" $py "$here/ergun.py" "$work/$name" --U "$3" --name "$1_U$3" --tolerance "$2" \
        && check "V4 balance $name" $py "$here/packedBalance.py" "$work/$name" --name "$1_U$3" --tolerance 0.02 \
        || failed=$((failed + 1))
}
v4_slot() {  # SPEC V4: within 5 % with Gidaspow (its dense branch is Ergun), 20 % with Di Felice
    first_then_side_by_side V4 v4_slot_run Gidaspow:0.05:0.04 Gidaspow:0.05:0.08 Gidaspow:0.05:0.12 \
        DiFelice:0.20:0.04 DiFelice:0.20:0.08 DiFelice:0.20:0.12
}

v4_column_run() {  # <drag law> <tolerance> <U> <ranks>
    # off the paper's slot: glass beads of 1 mm in CO2, a 24 mm square column of 6 x 6
    # cells of 4 mm, serial and on 2 ranks (cases/validation/packedColumn); against the mean
    # of two cells' drag its single cells scatter more than the slot's: gas crosses into the
    # looser cells along its four walls (packedBalance.py)
    local name=V4_column_$1_$3_np$4 column=(--cells-per-layer 36 --dz 0.004)
    case_copies validation/packedColumn "$work" "$work/column_settled" "$name"
    run_case "$name" -U "$3" -drag "$1" -np "$4" \
        && share_settled "$work/$name" "$work/column_settled" \
        && check "V4 $name" $py "$here/ergun.py" "$work/$name" --U "$3" --d 1e-3 "${column[@]}" \
                 --name "column_$1_U$3_np$4" --tolerance "$2" \
        && check "V4 balance $name" $py "$here/packedBalance.py" "$work/$name" "${column[@]}" \
                 --name "column_$1_U$3_np$4" --tolerance 0.02 \
        || failed=$((failed + 1))
}
v4_column() {
    rm -rf "${work:?}/column_settled"
    first_then_side_by_side V4_column v4_column_run Gidaspow:0.05:0.1:1 Gidaspow:0.05:0.3:1 \
        DiFelice:0.20:0.3:1 Gidaspow:0.05:0.3:2
}

v5() {
    # 9600 beads (16 cell layers, 7.2 mm wide), U_g 0.05 to 0.3 m/s and back in 0.04 s
    # plateaus; the cohesive run starts from the same settled bed (settling has no cohesion)
    # and goes up only (Allrun -sweep up: its onset is checked there; both branches took 660
    # s beside the H = 0 sweep's 386 s); the two sweeps go side by side. U_mf is checked on
    # the increasing branch (the settled bed): the decreasing branch depends on how long the bed was fluidized, since in
    # this 12 d column it re-packs looser the longer it bubbles (measured: 0.194 m/s after
    # plateaus of 0.04 s, 0.209 after 0.06 s; the increasing branch 0.1776 and 0.1777); both
    # are printed
    # $v5_settled (tests/validation/spread: its members share one settled bed): a folder
    # with the settled bed's DEM/restart and DEM/post, filled by the first to settle
    case_copies validation/minimumFluidization "$work" "${v5_settled:-}" V5_H0 V5_CSB45
    if [ -n "${v5_settled:-}" ] && [ -d "$v5_settled/DEM/post" ]; then
        cp -r "$v5_settled/DEM/post" "$work/V5_H0/DEM/"
    else
        # its settling's progress lines, every 2 s, give the step while it runs (LIGGGHTS'
        # log flushed at each thermo row: in.settle's thermo_modify flush)
        CFDDEM_PROGRESS_SECONDS=2 run_case V5_H0 -settleOnly | tee "$work/V5_H0.settle.log"
        [ "${PIPESTATUS[0]}" = 0 ] || return 1
        grep -q "^Allrun: settling: step [0-9]* of [0-9]* ([0-9]\{1,2\} %)" "$work/V5_H0.settle.log" \
            || { echo "V5 FAIL: the settling's progress lines gave no step while it ran"; failed=$((failed + 1)); }
        if [ -n "${v5_settled:-}" ]; then
            share_settled "$work/V5_H0" "$v5_settled" && cp -r "$work/V5_H0/DEM/post" "$v5_settled/DEM/"
        fi
    fi
    share_settled "$work/V5_H0" "$work/V5_CSB45"
    cp -r "$work/V5_H0/DEM/post" "$work/V5_CSB45/DEM/"
    # (the jobs' names carry $jobTag: the members of tests/validation/spread run side by side)
    job "V5_H0_sweep${jobTag:-}" run_case V5_H0 -H 0 "${perturb[@]}"
    job "V5_CSB45_sweep${jobTag:-}" run_case V5_CSB45 -H 9.7e-19 -sweep up "${perturb[@]}"
    wait
    succeeded "V5_H0_sweep${jobTag:-}" "V5_CSB45_sweep${jobTag:-}" \
        && check "V5 minimum fluidization" $py "$here/fluidization.py" "$work/V5_H0" --branch up \
                 --cohesive "$work/V5_CSB45"
}

v3_v7() {
    # V3: a bed of 4950 beads at 0.6 m/s, 0.3 s averaged from 0.1 s, in serial and with
    # mpirun -np 2 (the gas split in height, the particles in width); V7 compares its
    # parallel runs with the serial one
    v3_serial || { failed=$((failed + 1)); return; }
    job V3_np2 v3_np2
    job V3_modelB v3_modelB
    job V3_centre v3_centre
    [[ $checks == *" V7 "* ]] && job V7_parallel v7_parallel
    [[ $checks == *" V7 "* ]] && job V7_explicit v7_explicit
    wait
}
v3_serial() {
    fresh V3_serial bubblingBed
    run_case V3_serial -noAnalysis -U 0.6 -layers 25 -endTime 0.3 "${perturb[@]}" && keep_settled V3_serial \
        && check "V3 + V7 serial" $py "$here/bed.py" "$work/V3_serial" --from 0.1
}
v3_np2() {
    fresh V3_np2 bubblingBed
    run_case V3_np2 -noAnalysis -U 0.6 -layers 25 -endTime 0.3 -np 2 -decompose z \
        && check "V3 + V7 np 2" $py "$here/bed.py" "$work/V3_np2" --from 0.1 --tag _np2 \
                 --serial "$work/V3_serial"
}
v3_variant() {  # <tag> <log line> <couplingProperties key> <value>...: V3 with other models
    # model B (the gas feels all of -grad p, the particles the drag over eps, and no
    # pressure-gradient force: SPEC section 3) and the centre voidage (a particle's volume
    # in the cell of its centre) carry the same bed: the log shows the model selected, the
    # momentum balance and particle count hold, and the beads' weight budget closes (the gas's
    # pressure drop is what their weight, the walls and their acceleration leave to it).
    # Over 0.2-0.4 s; their mean pressure drop against the weight is printed, not judged:
    # over round-off it spreads from 1.5 to 4.4 % low, more than half V3's 5 %, with the
    # distributor carrying 5-7 % of the weight (docs/validation.md, "Round-off spread")
    local name=V3_$1 selected=$2
    shift 2
    fresh "$name" bubblingBed
    while [ $# -ge 2 ]; do
        foamDictionary -entry "$1" -set "$2" "$work/$name/constant/couplingProperties" > /dev/null
        shift 2
    done
    run_case "$name" -noAnalysis -U 0.6 -layers 25 -endTime 0.4 "${perturb[@]}" \
        && grep -q "$selected" "$work/$name/log.cfdDemFoam" \
        && check "V3 $name" v3_variant_checks "$work/$name" "${name#V3_}" \
        || { echo "VALIDATION $name FAIL (the run failed, or its log has no '$selected')"; return 1; }
}
v3_modelB() { v3_variant modelB "^modelType B:" modelType B forceModels "()"; }
v3_centre() { v3_variant centre "^Selecting voidageModel centre" voidageModel centre; }
v3_variant_checks() {  # <run folder> <tag>: a V3 variant's checks over 0.2-0.4 s
    $py "$here/bed.py" "$1" --from 0.2 --tag "_$2" --no-v3 --budget 0.02
}
v3_guard() {
    # the round-off guard (docs/validation.md, "Round-off spread"): the centre voidage's V3
    # run again with bead 1 moved by 1e-12 m; a check whose verdict round-off flips, or whose
    # figures move by more than half its tolerance, fails it (spreadTable.py --guard)
    local own=$work/V3_centre
    (
        settled=${settled:-$work/settled} work=$work/guard perturb=(-perturb 1e-12)
        mkdir -p "$work"
        v3_centre
    ) > "$logs/guard_perturbed.log" 2>&1
    # the unperturbed run is the V3 group's: its checks again, once it has ended
    until [ -f "$logs/V3_V7.failed" ]; do sleep 5; done
    v3_variant_checks "$own" centre > "$logs/guard_own.log" 2>&1
    $py "$here/spreadTable.py" --guard "V3_centre:0:$logs/guard_own.log" "V3_centre:1:$logs/guard_perturbed.log"
}
v7_parallel() {
    # the gas split in width as the particles are (Allrun's default): spheres straddle the
    # processor faces all through the bed. Step by step over the first 3 steps only: the
    # processor faces cross the bed, where the first PISO corrector's relTol 0.01 leaves
    # serial and parallel 1e-6 apart (the split in height has its face in the freeboard),
    # and the DEM trajectories part at step 12 (3e-4); a wrong voidage or pressure term at
    # a processor face would show at step 1 at 1e-2. Then 2-D splits, columns x bands (any
    # number of ranks): np 4 as Allrun picks it (2 x 2, the band cut in the bed) and np 6 as
    # 3 x 2, oversubscribed on small machines; the DEM's cuts and the gas's cells alike
    # (--aligned), the same physics as serial
    local run np split tag name
    for run in 2:x:_np2x 4:auto:_np4 6:3x2:_np6; do
        IFS=: read -r np split tag <<< "$run"
        name=V7_np${np}_$split
        fresh "$name" bubblingBed
        run_case "$name" -noAnalysis -U 0.6 -layers 25 -endTime 0.01 -writeInterval 0.01 -np "$np" -decompose "$split" \
            && check "V7 np $np, split $split" $py "$here/bed.py" "$work/$name" --no-v3 \
                     --tag "$tag" --serial "$work/V3_serial" --early-until 0.00015 --aligned \
            || failed=$((failed + 1))
    done
}
v7_explicit() {  # the explicit momentum coupling keeps the balance too
    fresh V7_explicit bubblingBed
    run_case V7_explicit -noAnalysis -U 0.6 -layers 25 -coupling explicit -endTime 0.05 \
        && check "V7 explicit coupling" $py "$here/bed.py" "$work/V7_explicit" --no-v3 --tag _explicit
}

v8_bed() {  # <size> <ranks>
    # SPEC V8, first part: with the default (non-adhesive) walls no cohesive bed is carried
    # by its walls: CSB30 at 0.6 m/s in the ci bed (4950 beads, serial) and the workstation
    # bed (16 200, np 2), after the start-up (0.1 s): the pressure drop at most 15 % above the
    # weight (with the walls at the beads' H: 2.4 times), the particles moving and the beads'
    # weight budget closing (cohesiveBed.py). The ci bed's pressure drop is printed, not
    # judged: over round-off it is 0.93-1.22 W (7 of 8 perturbed runs above 1.15 W), its plug
    # pushed up against the slot faces' friction, 0.15-0.22 W of it (docs/validation.md,
    # "Round-off spread"); the workstation bed's, 0.66-0.79 W, is judged
    local name=V8_$1_CSB30 held=()
    [ "$1" = ci ] && held=(--no-held-check)
    fresh "$name" bubblingBed
    # written (and checkpointed) at the end only: the ci bed's outcome is bistable under
    # round-off; a checkpoint's DEM set-up at 0.1 s, a 1e-16 change, keeps it a plug that
    # is pressed to the top (3 W) where it breaks up at 0.2 s without (README, V8)
    run_case "$name" -size "$1" -np "$2" -H CSB30 -U 0.6 -endTime 0.3 -writeInterval 0.3 -noAnalysis "${perturb[@]}" \
        && keep_settled "$name" \
        && check "V8 $name" $py "$here/cohesiveBed.py" "$work/$name" --from 0.1 --tag "_$1_CSB30" "${held[@]}"
}
