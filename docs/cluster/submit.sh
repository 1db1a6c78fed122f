#!/usr/bin/env bash
# Runs a babble sweep or figures as N shards of a Slurm job array, then merges them in a job
# that starts once every shard has succeeded (and is cancelled if one fails).
#
#   docs/cluster/submit.sh N OUT figure all
#   docs/cluster/submit.sh N OUT sweep --preset fig8-position --param range_rad --values 0.1,0.5
#
# Everything after OUT is the babble command without --shard and --out. The shards go to
# OUT.shards/shard-I (their logs to OUT.shards/logs), the merged files to OUT, and for figures
# the report to OUT/report.md. Environment: BABBLE, the babble binary (default: babble on
# PATH); SBATCH_ARGS, options every job gets (--partition, --time, --account, ...); CPUS, cores
# per shard (default 2).
set -euo pipefail

if [[ $# -lt 3 || ! $1 =~ ^[1-9][0-9]*$ ]]; then
    echo "usage: $0 N OUT figure|sweep ARGUMENTS... (N: the number of shards, at least 1)" >&2
    exit 2
fi
shards=$1
out=$2
shift 2
case $1 in
figure | sweep) ;;
*)
    echo "$0: the command is figure or sweep, got '$1'" >&2
    exit 2
    ;;
esac
here=$(cd "$(dirname "$0")" && pwd)
parts="$out.shards"
mkdir -p "$parts/logs"
# The command's arguments, one per line: the jobs read them back whatever they hold.
printf '%s\n' "$@" >"$parts/arguments"
# shellcheck disable=SC2086 # SBATCH_ARGS is a list of options
array=$(sbatch --parsable ${SBATCH_ARGS:-} --array=1-"$shards" --cpus-per-task="${CPUS:-2}" \
    --output="$parts/logs/shard-%a.out" --export=ALL,BABBLE_PARTS="$parts" \
    "$here/shard.sbatch")
array=${array%%;*}
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_ARGS:-} --dependency=afterok:"$array" \
    --kill-on-invalid-dep=yes --output="$parts/logs/merge.out" \
    --export=ALL,BABBLE_PARTS="$parts",BABBLE_OUT="$out" "$here/merge.sbatch")
echo "shards: job array $array ($shards tasks), merge: job ${merge%%;*}, output: $out"
