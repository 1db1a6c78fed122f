#!/usr/bin/env bash
# One shard of a babble sweep or figures, as a task of the job array docs/cluster/submit.sh
# submits: task I of N runs `babble … --shard I/N --out $BABBLE_PARTS/shard-I`.
#SBATCH --job-name=babble-shard
set -euo pipefail
mapfile -t arguments <"$BABBLE_PARTS/arguments"
# babble's trials run on every core it sees; a shard keeps to the cores it was given. The
# numbers do not depend on the thread count.
export RAYON_NUM_THREADS="${SLURM_CPUS_PER_TASK:-1}"
exec "${BABBLE:-babble}" "${arguments[@]}" \
    --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
    --out "$BABBLE_PARTS/shard-$SLURM_ARRAY_TASK_ID"
