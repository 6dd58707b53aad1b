#!/bin/bash
# One ensemble of `fvk-sce simulate` as a Slurm job array (docs/cluster.md walks through it).
#
# Array task K runs the runs K*RUNS_PER_TASK ... (K+1)*RUNS_PER_TASK - 1 of one seed
# (--first-run/--runs) into $OUT/part-K.json, checkpointed as it goes. Run without an array
# task id (the collecting job), the script merges the TASKS parts into $OUT/all.json, which is
# then the checkpoint of one `simulate --runs TASKS*RUNS_PER_TASK` bit for bit, with its
# statistics in $OUT/all.stats.json (tests/cluster.rs checks both for 1, 2 and 3 tasks).
#
#   jid=$(sbatch --parsable docs/slurm/simulate.sbatch)                  # the array
#   sbatch --dependency=afterok:$jid --time=00:10:00 \
#          --wrap "bash docs/slurm/simulate.sbatch"                      # the merge
#
# A task that failed or hit its time limit: `sbatch --array=K docs/slurm/simulate.sbatch`
# continues part-K.json from its last checkpoint; then submit the merge again.
#
# Resources (set these for your cluster; the partition/account lines are site-specific):
#SBATCH --job-name=fvk-simulate
#SBATCH --array=0-3
#SBATCH --cpus-per-task=2
#SBATCH --mem=1G
#SBATCH --time=01:00:00
#SBATCH --output=fvk-simulate-%A_%a.out
##SBATCH --partition=standard
##SBATCH --account=myproject

set -euo pipefail

# What to run. Edit here, or set them in the environment (sbatch passes it on).
FVK_SCE=${FVK_SCE:-fvk-sce}          # the binary, e.g. $HOME/fvk-sce/target/release/fvk-sce
OUT=${OUT:-runs}                     # a directory every node sees
TASKS=${TASKS:-4}                    # array tasks: keep the --array line above at 0-(TASKS-1)
RUNS_PER_TASK=${RUNS_PER_TASK:-2}    # runs of one task (they run in parallel, one per core)
SIM_ARGS=${SIM_ARGS:---g 0.1 --n 20 --dt 4e-6 --steps 1e6 --integrator exp-lm --seed 1}
# Checkpoint every ... steps (the work a killed task loses at most); default steps/20.
EVERY=${EVERY:-}

# One thread per core Slurm gave the task (the runs of a task share them).
export RAYON_NUM_THREADS=${RAYON_NUM_THREADS:-${SLURM_CPUS_PER_TASK:-2}}
mkdir -p "$OUT"

if [[ -n "${SLURM_ARRAY_TASK_ID:-}" ]]; then
    k=$SLURM_ARRAY_TASK_ID
    if (( k >= TASKS )); then
        echo "array task $k, but TASKS=$TASKS: the --array line must be 0-$((TASKS - 1))" >&2
        exit 2
    fi
    part="$OUT/part-$k.json"
    extra=()
    # A resubmitted task continues its own checkpoint (same configuration, else refused).
    if [[ -f "$part" ]]; then extra+=(--resume "$part"); fi
    if [[ -n "$EVERY" ]]; then extra+=(--checkpoint-every "$EVERY"); fi
    # shellcheck disable=SC2086  # SIM_ARGS is a list of flags
    "$FVK_SCE" simulate $SIM_ARGS --runs "$RUNS_PER_TASK" --first-run $((k * RUNS_PER_TASK)) \
        --out "$part" ${extra[@]+"${extra[@]}"}
else
    parts=()
    for ((k = 0; k < TASKS; k++)); do
        if [[ ! -f "$OUT/part-$k.json" ]]; then
            echo "$OUT/part-$k.json is missing: resubmit array task $k first" >&2
            exit 2
        fi
        parts+=("$OUT/part-$k.json")
    done
    "$FVK_SCE" merge "${parts[@]}" --out "$OUT/all.json" --json > "$OUT/all.stats.json"
    echo "merged $TASKS parts ($((TASKS * RUNS_PER_TASK)) runs) into $OUT/all.json; statistics in $OUT/all.stats.json"
fi
