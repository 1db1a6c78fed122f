#!/usr/bin/env bash
# Instructions per headless frame of each `babble bench --render` case, counted by callgrind:
# the difference between two runs of exactly N1 and N2 frames, over the frames between them, so
# start-up (the adapter, the shaders' compilation, learning the snapshots) cancels out. The
# count includes the software rasterizer's work, run on the calling thread (LP_NUM_THREADS=0),
# and the shaders it compiled. Stable from run to run, unlike times.
#
#   scripts/instructions-per-frame.sh [BABBLE] [WxH]     (default: target/v2/release/babble, 1920x1080)
#
# valgrind 3.19 cannot decode some AVX instructions of the default x86-64-v3 build, so build one
# for x86-64-v2 to count with:
#   RUSTFLAGS="-C target-cpu=x86-64-v2" cargo build --release --bin babble --target-dir target/v2
set -euo pipefail
babble=${1:-target/v2/release/babble}
size=${2:-1920x1080}
count() { # case frames -> instructions
    RAYON_NUM_THREADS=1 LP_NUM_THREADS=0 valgrind --tool=callgrind --callgrind-out-file=/dev/null \
        "$babble" bench --render --size "$size" --case "$1" --frames "$2" 2>&1 >/dev/null |
        sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
printf '%-20s %10s %16s\n' case size instr/frame
for case in "height m=2" "humanoid15"; do
    a=$(count "$case" 2)
    b=$(count "$case" 12)
    printf '%-20s %10s %16.0f\n' "$case" "$size" "$(echo "($b - $a) / 10" | bc -l)"
done
