#!/usr/bin/env bash
# Merges the shards in $BABBLE_PARTS into $BABBLE_OUT once every task of the array has
# succeeded (docs/cluster/submit.sh submits it with afterok); figures also get their report.
#SBATCH --job-name=babble-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
report=()
if [[ $(head -n 1 "$BABBLE_PARTS/arguments") == figure ]]; then
    report=(--report "$BABBLE_OUT/report.md")
fi
exec "${BABBLE:-babble}" merge "$BABBLE_PARTS"/shard-* --out "$BABBLE_OUT" "${report[@]}"
