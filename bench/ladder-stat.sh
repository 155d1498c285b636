#!/bin/sh
# The 10,000-section ladder of bench/gen-ladder.py in the counts that load
# disturbs least: page faults and task-clock (perf stat), CPU time (user +
# system) and peak RSS (/usr/bin/time), of two msspice builds at 1 and 2
# threads and of ngspice -b. RUNS interleaved rounds (default 5), medians.
# bench/side.sh gives wall times beside these; a benchmark, not a test.
#
#   OLD=A/msspice sh bench/ladder-stat.sh      (NEW=build/msspice, RUNS=N, NGSPICE=...)
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/bench/lib.sh"
RUNS=${RUNS:-5}
NEW=${NEW:-$top/build/msspice}
NGSPICE=${NGSPICE:-ngspice}
case $RUNS in ''|*[!0-9]*|0) die "RUNS must be a positive integer (got '$RUNS')" ;; esac
[ -n "${OLD:-}" ] || die "usage: OLD=A/msspice sh bench/ladder-stat.sh"
for b in "$OLD" "$NEW"; do [ -x "$b" ] || die "no msspice at $b"; done
command -v perf >/dev/null 2>&1 || die "perf not found"
command -v "$NGSPICE" >/dev/null 2>&1 || die "ngspice not found"
scratch
cp "$OLD" "$tmp/old" && cp "$NEW" "$tmp/new" || exit 2
cd "$tmp" || exit 2
python3 "$top/bench/gen-ladder.py" -o ladder.cir || die "gen-ladder.py failed"
echo "old: $OLD"
echo "new: $NEW"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the start; $RUNS rounds"
r=1
while [ "$r" -le "$RUNS" ]; do
    for c in old:1 new:1 old:2 new:2 ng:-; do
        who=${c%:*}; th=${c#*:}
        if [ "$who" = ng ]; then
            perf stat -x, -e page-faults,task-clock -o ps /usr/bin/time -f '%U %S %M' -o tm \
                "$NGSPICE" -b ladder.cir > /dev/null 2>&1
        else
            OMP_NUM_THREADS=$th perf stat -x, -e page-faults,task-clock -o ps /usr/bin/time -f '%U %S %M' -o tm \
                "./$who" run ladder.cir -o out.csv --digits 16 > /dev/null 2>&1
        fi || die "$c failed in round $r"
        # one line a run: page faults, task-clock (ms), CPU (s), peak RSS (MiB)
        echo "$(grep -E ',page-faults|,task-clock' ps | cut -d, -f1 | tr '\n' ' ')$(tail -n 1 tm)" |
            awk '{printf "%s %s %.2f %.1f\n", $1, $2, $3 + $4, $5 / 1024}' > "t.$who$th.$r"
    done
    r=$((r + 1))
done
echo "load: $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the end"
echo "| configuration | page faults | task-clock (ms) | CPU (s) | peak RSS (MiB) |"
echo "|---|---:|---:|---:|---:|"
for c in old1 new1 old2 new2 ng-; do
    echo "| $c | $(med "$c" 1) | $(med "$c" 2) | $(med "$c" 3) | $(med "$c" 4) |"
done
