#!/usr/bin/env bash
# The window's frame rate as a share of an empty window's: `babble gui` and
# examples/empty_window.rs (the same eframe options, drawing nothing), each on an X server of
# its own size under Xvfb, both repainting as fast as they can. Runs alternate (an empty window,
# then every preset and learner mode, then an empty window again, ROUNDS times) so a drift in
# the machine's load falls on both; each babble run is divided by the mean of the empty runs
# before and after it. A run lasts SECONDS and its rate is the last `stats:` line it prints (its
# second 10 s window: start-up and the first frames left out).
#
#   cargo build --release --bin babble --example empty_window
#   scripts/frame-rate-ratio.sh [--sizes 1280x800,1920x1080] [--presets P,Q] [--modes max,idle]
#                               [--rounds 3] [--seconds 21] [--fps 60]
#
# BABBLE names the babble binary (default target/release/babble); several, separated by commas,
# compares builds side by side in one run: each round runs every one of them in turn, and each
# line's preset is labelled with its binary's name (PRESET@NAME).
#
# Learner modes: `max` learns flat out (`--speed max`, the learner keeps a core busy); `idle`
# learns one epoch a second (`--speed 1`), so the window draws as while learning but the learner
# hardly uses the CPU. (A paused window draws only on input, so paused has no frame rate.)
# `--fps` is babble's frame clock (`babble gui --fps`) and the empty window's (EMPTY_WINDOW_FPS):
# at 60, the window's default and this script's, it asks whether babble keeps the pace an empty
# window keeps; at 1000 it does not limit either window, which measures what a frame costs.
#
# Both windows get the same Mesa settings: WGPU_BACKEND (default vulkan: lavapipe without a GPU)
# and LP_NUM_THREADS (default what `babble gui` picks itself: the cores less two, at least 0).
# The driver each window actually loaded is read from its memory map and printed. The window is
# resized to the screen's size after it maps (babble opens at 1280×800; no window manager does
# it under Xvfb), by xdotool if installed, else python3 with libX11.
#
# Prints, per size, the empty window's rate and one line per preset and mode: the medians of
# the empty window's and babble's frames/s, of their ratio and the ratio's range over the rounds;
# then the CPU each frame took over the same 10 s (ms per frame: the window's threads, the
# learner's left out, for the empty window and babble), their ratio ("cpu": what the frame rate
# ratio would be if each window had a core to itself, and much steadier under load than frames/s)
# and the X server's CPU per babble frame. Every run's figures are kept in OUT (default: a new
# directory under /tmp), one line per run in runs.tsv.
set -euo pipefail

sizes=1280x800,1920x1080
presets=fig7-height,fig8-position,fig10-humanoid
modes=max,idle
rounds=3
seconds=21
fps=60
out=
while [ $# -gt 0 ]; do
    case $1 in
        --sizes) sizes=$2; shift 2 ;;
        --presets) presets=$2; shift 2 ;;
        --modes) modes=$2; shift 2 ;;
        --rounds) rounds=$2; shift 2 ;;
        --seconds) seconds=$2; shift 2 ;;
        --fps) fps=$2; shift 2 ;;
        --out) out=$2; shift 2 ;;
        -h | --help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
        *) echo "unknown option $1 (see --help)" >&2; exit 2 ;;
    esac
done

IFS=, read -r -a babbles <<<"${BABBLE:-target/release/babble}"
empty=${EMPTY_WINDOW:-target/release/examples/empty_window}
for program in "${babbles[@]}" "$empty"; do
    if [ ! -x "$program" ]; then
        echo "$program is missing: cargo build --release --bin babble --example empty_window" >&2
        exit 2
    fi
done
command -v Xvfb >/dev/null || { echo "Xvfb is missing (apt-get install xvfb)" >&2; exit 2; }

cores=$(nproc)
export WGPU_BACKEND=${WGPU_BACKEND:-vulkan}
export LP_NUM_THREADS=${LP_NUM_THREADS:-$((cores > 2 ? cores - 2 : 0))}
out=${out:-$(mktemp -d /tmp/frame-rate-ratio.XXXXXX)}
mkdir -p "$out"
runs=$out/runs.tsv
printf 'size\tround\twindow\tpreset\tmode\tframes_per_s\tepochs_per_s\twindow_ms_per_frame\tlearner_ms_per_frame\txvfb_ms_per_frame\tdriver\tload_1min\n' >"$runs"

echo "# $(lscpu | sed -n 's/^Model name: *//p'), $cores cores; WGPU_BACKEND=$WGPU_BACKEND" \
    "LP_NUM_THREADS=$LP_NUM_THREADS; babble --fps $fps; ${seconds} s runs, $rounds rounds;" \
    "runs in $runs"

xvfb_pid=
stop_server() {
    if [ -n "$xvfb_pid" ]; then
        kill "$xvfb_pid" 2>/dev/null || true
        wait "$xvfb_pid" 2>/dev/null || true
        xvfb_pid=
    fi
}
trap stop_server EXIT

start_server() { # WxH: starts Xvfb on a free display and exports DISPLAY
    local fd_file=$out/display
    : >"$fd_file"
    Xvfb -displayfd 3 -screen 0 "${1}x24" -nolisten tcp 3>"$fd_file" 2>"$out/xvfb.log" &
    xvfb_pid=$!
    for _ in $(seq 100); do
        [ -s "$fd_file" ] && break
        sleep 0.1
    done
    [ -s "$fd_file" ] || { echo "Xvfb did not start (see $out/xvfb.log)" >&2; exit 1; }
    export DISPLAY=:$(tr -d '\n' <"$fd_file")
}

resize_windows() { # W H: every top-level window on the display to W×H at the origin
    if command -v xdotool >/dev/null; then
        for id in $(xdotool search --onlyvisible --name . 2>/dev/null); do
            xdotool windowmove "$id" 0 0 windowsize "$id" "$1" "$2" 2>/dev/null || true
        done
        return
    fi
    python3 - "$1" "$2" <<'PY'
import ctypes, ctypes.util, sys
x = ctypes.cdll.LoadLibrary(ctypes.util.find_library("X11") or "libX11.so.6")
x.XOpenDisplay.restype = ctypes.c_void_p
x.XDefaultRootWindow.argtypes = [ctypes.c_void_p]
x.XDefaultRootWindow.restype = ctypes.c_ulong
x.XQueryTree.argtypes = [ctypes.c_void_p, ctypes.c_ulong] + [ctypes.c_void_p] * 3 + [ctypes.c_void_p]
x.XMoveResizeWindow.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_int,
                                ctypes.c_uint, ctypes.c_uint]
x.XFlush.argtypes = [ctypes.c_void_p]
d = x.XOpenDisplay(None)
if not d:
    sys.exit("cannot open the display")
root, parent = ctypes.c_ulong(), ctypes.c_ulong()
children, n = ctypes.POINTER(ctypes.c_ulong)(), ctypes.c_uint()
x.XQueryTree(d, x.XDefaultRootWindow(d), ctypes.byref(root), ctypes.byref(parent),
             ctypes.byref(children), ctypes.byref(n))
for i in range(n.value):
    x.XMoveResizeWindow(d, children[i], 0, 0, int(sys.argv[1]), int(sys.argv[2]))
x.XFlush(d)
PY
}

driver_of() { # PID: the Mesa driver in its memory map
    local maps=/proc/$1/maps
    if grep -q libvulkan_lvp "$maps" 2>/dev/null; then
        echo lavapipe
    elif grep -q -E 'swrast_dri|libgallium' "$maps" 2>/dev/null; then
        echo llvmpipe-gl
    else
        echo unknown
    fi
}

last_rates() { # LOG: "frames/s epochs/s" of its last stats line
    sed -n 's/^stats: \([0-9.]*\) frames\/s, \([0-9]*\) epochs\/s.*/\1 \2/p' "$1" | tail -n 1
}

cpu_ticks() { # PID: "window learner" CPU ticks, the learner's threads apart from the rest
    local task comm stat
    local -a f
    local window=0 learner=0
    for task in /proc/"$1"/task/*; do
        comm=$(cat "$task/comm" 2>/dev/null) || continue
        stat=$(cat "$task/stat" 2>/dev/null) || continue
        read -r -a f <<<"${stat##*) }"
        case $comm in
            babble-learner*) learner=$((learner + f[11] + f[12])) ;;
            *) window=$((window + f[11] + f[12])) ;;
        esac
    done
    echo "$window $learner"
}

process_ticks() { # PID: its CPU ticks, all threads
    local stat
    local -a f
    stat=$(cat /proc/"$1"/stat)
    read -r -a f <<<"${stat##*) }"
    echo $((f[11] + f[12]))
}

sleep_until() { # START S: sleeps until S seconds after START (date +%s.%N)
    sleep "$(awk -v start="$1" -v s="$2" -v now="$(date +%s.%N)" \
        'BEGIN { d = start + s - now; print (d > 0 ? d : 0) }')"
}

run_window() { # size round window preset mode [babble]: one run, appended to runs.tsv
    local size=$1 round=$2 window=$3 preset=$4 mode=$5 babble=${6:-} log pid driver=unknown
    local rates speed label=$4
    local started last a b xa xb per_frame
    if [ "${#babbles[@]}" -gt 1 ] && [ -n "$babble" ]; then
        label=$preset@$(basename "$babble")
    fi
    log=$out/$size-$round-$window-$label-$mode.log
    started=$(date +%s.%N)
    if [ "$window" = empty ]; then
        EMPTY_WINDOW_FPS=$fps "$empty" "$seconds" 2>"$log" &
    else
        speed=max
        [ "$mode" = idle ] && speed=1
        BABBLE_STATS=1 "$babble" gui --preset "$preset" --speed "$speed" --fps "$fps" \
            --screenshot "$out/$size-$round-$label-$mode.png" --exit-after-seconds "$seconds" \
            2>"$log" &
    fi
    pid=$!
    sleep 2
    resize_windows "${size%x*}" "${size#*x}"
    driver=$(driver_of "$pid")
    # CPU over the last 10 s report window, the one whose rate is kept.
    last=$(awk -v s="$seconds" 'BEGIN { n = int((s - 0.5) / 10); print (n - 1) * 10 }')
    sleep_until "$started" "$last.4"
    a=$(cpu_ticks "$pid") xa=$(process_ticks "$xvfb_pid")
    sleep_until "$started" "$((last + 9)).9"
    b=$(cpu_ticks "$pid") xb=$(process_ticks "$xvfb_pid")
    wait "$pid" || { echo "$window $preset $mode failed (see $log)" >&2; exit 1; }
    rates=$(last_rates "$log")
    [ -n "$rates" ] || { echo "$window $preset $mode printed no stats (see $log)" >&2; exit 1; }
    # CPU ms per frame over those 9.5 s: the window's threads, the learner's, the X server's.
    per_frame=$(awk -v a="$a" -v b="$b" -v xa="$xa" -v xb="$xb" -v hz="$(getconf CLK_TCK)" \
        -v fps="${rates%% *}" 'BEGIN {
            split(a, p, " "); split(b, q, " "); frames = fps * 9.5
            ms = 1000 / hz / frames
            printf "%.2f\t%.2f\t%.2f", (q[1] - p[1]) * ms, (q[2] - p[2]) * ms, (xb - xa) * ms }')
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$size" "$round" "$window" "$label" \
        "$mode" ${rates} "$per_frame" "$driver" "$(cut -d' ' -f1 /proc/loadavg)" >>"$runs"
}

IFS=, read -r -a size_list <<<"$sizes"
IFS=, read -r -a preset_list <<<"$presets"
IFS=, read -r -a mode_list <<<"$modes"
for size in "${size_list[@]}"; do
    start_server "$size"
    run_window "$size" 0 empty - -
    for round in $(seq "$rounds"); do
        for preset in "${preset_list[@]}"; do
            for mode in "${mode_list[@]}"; do
                for babble in "${babbles[@]}"; do
                    run_window "$size" "$round" babble "$preset" "$mode" "$babble"
                done
            done
        done
        run_window "$size" "$round" empty - -
    done
    stop_server
    # Each babble run over the mean of the empty runs before (round - 1) and after (round).
    awk -F'\t' -v size="$size" '
        function median(list,   n, a, i, j, t) {
            n = split(list, a, " ")
            for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
            return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
        }
        $1 != size { next }
        $3 == "empty" { empty[$2] = $6; empty_ms[$2] = $8; empties = empties " " $6; drivers["empty " $11] = 1; next }
        { key = $4 " " $5; if (!(key in seen)) { seen[key] = 1; order[++keys] = key }
          fps[key, $2] = $6; ms[key, $2] = $8; xvfb[key, $2] = $10
          rounds_of[key] = rounds_of[key] " " $2; drivers["babble " $11] = 1 }
        END {
            used = ""; for (d in drivers) used = used ", " d
            printf "%s: empty window %.1f frames/s (median of%s); drivers: %s\n", size, median(empties), empties, substr(used, 3)
            printf "%-26s %-4s %7s %7s %6s %11s %9s %9s %6s %8s\n", "preset", "mode", "empty", "babble", "ratio", "range", "empty ms", "babble ms", "cpu", "Xvfb ms"
            for (k = 1; k <= keys; k++) {
                key = order[k]; n = split(rounds_of[key], r, " "); f = ""; q = ""; lo = 1e9; hi = 0; e = ""; em = ""; bm = ""; c = ""; x = ""
                for (i = 1; i <= n; i++) {
                    base = (empty[r[i] - 1] + empty[r[i]]) / 2; ratio = fps[key, r[i]] / base
                    base_ms = (empty_ms[r[i] - 1] + empty_ms[r[i]]) / 2
                    f = f " " fps[key, r[i]]; q = q " " ratio; e = e " " base
                    em = em " " base_ms; bm = bm " " ms[key, r[i]]; c = c " " base_ms / ms[key, r[i]]; x = x " " xvfb[key, r[i]]
                    if (ratio < lo) lo = ratio; if (ratio > hi) hi = ratio
                }
                split(key, pm, " ")
                printf "%-26s %-4s %7.1f %7.1f %6.2f %5.2f–%.2f %9.2f %9.2f %6.2f %8.2f\n", pm[1], pm[2], median(e), median(f), median(q), lo, hi, median(em), median(bm), median(c), median(x)
            }
        }' "$runs"
    echo "# load after $size: $(cut -d' ' -f1-3 /proc/loadavg)"
done
