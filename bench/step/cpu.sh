#!/bin/sh
# Two msspice builds on the 1,000 stepped variants of vented-step.cir, CPU
# time only (the time the machine's load disturbs least): RUNS interleaved
# rounds (default 11), each running OLD and NEW once at each thread count,
# the order alternating; medians of CPU time (user + system, from perf
# stat's task-clock, in ms; /usr/bin/time's 10 ms steps where perf is
# missing) and of wall time. Then the instructions of one run of each at
# one thread: perf stat's count where the CPU gives one, else callgrind's
# (valgrind; CALLGRIND=0 skips it: about 20 s a build). Checks first that
# both builds give the same bytes at 17 digits. A benchmark, not a test: it
# fails only if a program fails.
#
#   OLD=/path/to/old/msspice RUNS=11 sh bench/step/cpu.sh   (NEW= default build/msspice; THREADS="1 2"; KEEP=DIR)
set -u
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
. "$top/bench/lib.sh"
need python3 python3
RUNS=${RUNS:-11}
THREADS=${THREADS:-1 2}
NEW=${NEW:-$top/build/msspice}
[ -n "${OLD:-}" ] || die "usage: OLD=/path/to/old/msspice [NEW=...] [RUNS=N] sh bench/step/cpu.sh"
case $RUNS in ''|*[!0-9]*|0) die "RUNS must be a positive integer (got '$RUNS')" ;; esac
for b in "$OLD" "$NEW"; do [ -x "$b" ] || die "no msspice at $b"; done
scratch
ms_copy "$OLD" "$tmp/old" && ms_copy "$NEW" "$tmp/new" || exit 2
cd "$tmp" || exit 2
cp "$here/vented-step.cir" step.cir || exit 2
perf=0
perf stat -x, -e task-clock true > /dev/null 2> pc && grep -q task-clock pc && perf=1
echo "OLD: $OLD"
echo "NEW: $NEW"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the start; $RUNS rounds; threads $THREADS"
for w in old new; do
    "$w/msspice" run step.cir -o "$w.csv" --digits 17 -j 1 2> /dev/null || die "$w failed"
done
cmp -s old.csv new.csv && echo "output: the same bytes at 17 digits" || echo "output: DIFFERENT at 17 digits"
: > times
r=1
while [ "$r" -le "$RUNS" ]; do
    order="old new"; [ $((r % 2)) -eq 0 ] && order="new old"
    for th in $THREADS; do
        for w in $order; do
            t0=$(date +%s.%N)
            if [ $perf = 1 ]; then
                OMP_NUM_THREADS=$th perf stat -x, -e task-clock -o pc "$w/msspice" run step.cir -o timed.csv \
                    --digits 16 -j "$th" > /dev/null 2>&1 || die "$w failed"
                cpu=$(awk -F, '/task-clock/ {printf "%.4f", $1 / 1000}' pc)
            else
                OMP_NUM_THREADS=$th /usr/bin/time -f '%U %S' -o tm "$w/msspice" run step.cir -o timed.csv \
                    --digits 16 -j "$th" > /dev/null 2>&1 || die "$w failed"
                cpu=$(awk '{printf "%.2f", $1 + $2}' tm)
            fi
            t1=$(date +%s.%N)
            echo "$w $th $cpu $(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.4f", b - a}')" >> times
        done
    done
    r=$((r + 1))
done
echo "load: $(cut -d' ' -f1-3 /proc/loadavg) at the end"
echo
python3 - times "$THREADS" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
print("| build | threads | CPU median (s) | CPU min-max (s) | wall median (s) |")
print("|---|---|---:|---:|---:|")
for th in sys.argv[2].split():
    for w in ("old", "new"):
        c = [float(r[2]) for r in rows if r[0] == w and r[1] == th]
        x = [float(r[3]) for r in rows if r[0] == w and r[1] == th]
        print(f"| {w} | {th} | {statistics.median(c):.3f} | {min(c):.3f}-{max(c):.3f} | {statistics.median(x):.3f} |")
PY
echo
if perf stat -x, -e instructions true 2> pi > /dev/null && grep -q '^[0-9]' pi; then
    for w in old new; do
        OMP_NUM_THREADS=1 perf stat -x, -e instructions -o pi "$w/msspice" run step.cir -o timed.csv --digits 16 -j 1 \
            > /dev/null 2>&1
        echo "instructions, $w, 1 thread (perf stat): $(awk -F, '/instructions/ {print $1}' pi)"
    done
elif [ "${CALLGRIND:-1}" != 0 ] && command -v valgrind > /dev/null 2>&1; then
    for w in old new; do
        OMP_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file=cg.$w "$w/msspice" run step.cir -o timed.csv \
            --digits 16 -j 1 > /dev/null 2> cg.err || die "callgrind of $w failed"
        echo "instructions, $w, 1 thread (callgrind; perf stat counts none on this CPU): $(sed -n 's/.*refs: *//p' cg.err)"
    done
fi
exit 0
