#!/usr/bin/env bash
# Instructions per sample of each `babble bench` case, counted by callgrind: the difference
# between two runs of exactly N1 and N2 epochs, over the samples between them, so start-up
# (config, robot, warm-up) cancels out. Counts are stable from run to run, unlike times.
#
#   scripts/instructions-per-sample.sh [BABBLE]      (default: target/release/babble)
set -euo pipefail
babble=${1:-target/release/babble}
count() { # case epochs -> instructions
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$babble" bench --case "$1" \
        --epochs "$2" 2>&1 >/dev/null | sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
samples_per_epoch() { # case
    "$babble" bench --case "$1" --epochs 1 --json | sed -n 's/.*"samples_per_epoch": \([0-9]*\).*/\1/p'
}
printf '%-28s %10s %14s\n' case samples/ep instr/sample
while IFS=' ' read -r n1 n2 case; do
    a=$(count "$case" "$n1")
    b=$(count "$case" "$n2")
    s=$(samples_per_epoch "$case")
    printf '%-28s %10s %14.1f\n' "$case" "$s" "$(echo "($b - $a) / (($n2 - $n1) * $s)" | bc -l)"
done <<'CASES'
100 600 height m=2 gradient
100 600 height m=2 least-squares
50 250 position m=3 gradient
50 250 position m=3 least-squares
10 40 position m=50 gradient
10 40 position m=50 least-squares
4 14 humanoid15 gradient
4 14 humanoid15 least-squares
CASES
