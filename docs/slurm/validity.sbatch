#!/bin/bash
# The validity sweep (`fvk-sce validity`) as a Slurm job array (docs/cluster.md walks through it).
#
# Array task K of M runs the cells K, K+M, K+2M, ... of the grid (`--shard K/M`) into the
# cache under $OUT/cache, one checkpointed file per cell. Run without an array task id (the
# collecting job), the script prints the sweep's status and runs the plain sweep, which reads
# every cell from the cache and writes the map ($OUT/validity.json, .csv, the two figures):
# the same files, bit for bit, as one process sweeping the whole grid (tests/cluster.rs checks
# it for 1, 2 and 3 tasks).
#
#   jid=$(sbatch --parsable docs/slurm/validity.sbatch)                  # the array
#   sbatch --dependency=afterok:$jid --cpus-per-task=2 --time=00:30:00 \
#          --wrap "bash docs/slurm/validity.sbatch"                      # the map
#
# How far it is, at any time (nothing is run):  bash docs/slurm/validity.sbatch status
# A task that failed or hit its time limit: resubmit it with the original number of tasks,
#   sbatch --array=K --export=ALL,SHARDS=M docs/slurm/validity.sbatch
# (its finished cells are read from the cache, a cell it was in continues from its last saved
# chunk). Resubmitting the whole array is also safe: finished shards end in seconds.
#
# Resources (set these for your cluster; the partition/account lines are site-specific):
#SBATCH --job-name=fvk-validity
#SBATCH --array=0-7
#SBATCH --cpus-per-task=2
#SBATCH --mem=1G
#SBATCH --time=02:00:00
#SBATCH --output=fvk-validity-%A_%a.out
##SBATCH --partition=standard
##SBATCH --account=myproject

set -euo pipefail

# What to run. Edit here, or set them in the environment (sbatch passes it on).
FVK_SCE=${FVK_SCE:-fvk-sce}          # the binary, e.g. $HOME/fvk-sce/target/release/fvk-sce
OUT=${OUT:-validity}                 # a directory every node sees
GRID=${GRID:---g 0,0.01,0.1,0.3,1,3,10 --n 4,8,12,16 --modes square,disk --budget 36 --runs 4}
# The number of shards M: the array's size (set SHARDS when resubmitting single tasks).
SHARDS=${SHARDS:-${SLURM_ARRAY_TASK_COUNT:-}}

export RAYON_NUM_THREADS=${RAYON_NUM_THREADS:-${SLURM_CPUS_PER_TASK:-2}}

# shellcheck disable=SC2086  # GRID is a list of flags
if [[ "${1:-}" == status ]]; then
    "$FVK_SCE" validity $GRID --out "$OUT" --status
elif [[ -n "${SLURM_ARRAY_TASK_ID:-}" ]]; then
    k=$SLURM_ARRAY_TASK_ID
    if [[ -z "$SHARDS" ]] || (( k >= SHARDS )); then
        echo "array task $k of ${SHARDS:-?} tasks: the array must be 0-(M-1); when resubmitting" \
             "single tasks, set SHARDS=M (the original count), see docs/cluster.md" >&2
        exit 2
    fi
    "$FVK_SCE" validity $GRID --out "$OUT" --shard "$k/$SHARDS"
else
    "$FVK_SCE" validity $GRID --out "$OUT" --status
    "$FVK_SCE" validity $GRID --out "$OUT"
fi
