#!/bin/sh
# Two msspice builds and ngspice side by side, timings only (bench/run.sh
# and bench/step/run.sh check the values): the 1,000 stepped lumped
# variants of bench/step/vented-step.cir (each build at 2 and 1 threads;
# ngspice's .control loop from bench/step/gen-spice.py, with and without
# wrdata) and the 10,000-section ladder of bench/gen-ladder.py (each build
# at 2 and 1 threads; ngspice -b). RUNS interleaved rounds (default 5), the
# order rotating from round to round; medians of wall time (ns clock), of
# CPU time (user + system) and of peak RSS (/usr/bin/time). A benchmark,
# not a test: it fails only if a program fails.
#
#   sh bench/side.sh A/msspice B/msspice      (RUNS=N, KEEP=DIR, NGSPICE=...)
set -u
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/.." && pwd)
. "$top/bench/lib.sh"
[ $# -eq 2 ] || die "usage: sh bench/side.sh A/msspice B/msspice"
RUNS=${RUNS:-5}
NGSPICE=${NGSPICE:-ngspice}
case $RUNS in ''|*[!0-9]*|0) die "RUNS must be a positive integer (got '$RUNS')" ;; esac
for b in "$1" "$2"; do [ -x "$b" ] || die "no msspice at $b"; done
command -v "$NGSPICE" >/dev/null 2>&1 || die "ngspice not found"
scratch
ms_copy "$1" "$tmp/A" && ms_copy "$2" "$tmp/B" || exit 2   # private copies: a rebuild does not change what is timed
cd "$tmp" || exit 2
cp "$here/step/vented-step.cir" step.cir || exit 2
python3 "$here/step/gen-spice.py" -d . > /dev/null || die "gen-spice.py failed"
python3 "$here/gen-ladder.py" -o ladder.cir || die "gen-ladder.py failed"
configs="A:2:step A:1:step B:2:step B:1:step ng:-:vented-spice-ngspice.cir ng:-:vented-spice-ngspice-nowrite.cir
A:2:ladder A:1:ladder B:2:ladder B:1:ladder ng:-:ladder.cir"
echo "A: $1"
echo "B: $2"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the start; $RUNS rounds"
: > times
r=1
while [ "$r" -le "$RUNS" ]; do
    for c in $(rotated "$r" $configs); do
        who=${c%%:*}; rest=${c#*:}; th=${rest%%:*}; what=${rest#*:}
        t0=$(date +%s.%N)
        if [ "$who" = ng ]; then /usr/bin/time -f '%U %S %M' -o tm "$NGSPICE" -b "$what" > /dev/null 2>&1
        else OMP_NUM_THREADS=$th /usr/bin/time -f '%U %S %M' -o tm "./$who/msspice" run "$what.cir" -o out.csv --digits 16 > /dev/null 2>&1
        fi || die "$c failed in round $r"
        t1=$(date +%s.%N)
        echo "$c $(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.4f", b - a}') $(tail -n 1 tm)" >> times
    done
    r=$((r + 1))
done
echo "load: $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the end"
python3 - times <<'PY'
import collections, statistics, sys
d = collections.defaultdict(list)
for l in open(sys.argv[1]):
    c, w, u, s, m = l.split()
    d[c].append((float(w), float(u) + float(s), int(m) / 1024))
print("| configuration | wall median (s) | min-max (s) | CPU median (s) | peak RSS (MiB) |")
print("|---|---:|---:|---:|---:|")
for c, v in d.items():
    w = [x[0] for x in v]
    print(f"| {c} | {statistics.median(w):.3f} | {min(w):.3f}-{max(w):.3f} | "
          f"{statistics.median(x[1] for x in v):.2f} | {statistics.median(x[2] for x in v):.1f} |")
PY
