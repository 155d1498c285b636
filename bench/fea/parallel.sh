#!/bin/sh
# FEA variants in parallel: studies of distinct diaphragms, cold cache, at
# -j 1 and -j 2 (-j N solves a chunk's distinct FEA models in N worker
# processes), side by side:
#   l9    netlists/microspeaker-taguchi.cir --doe: the thesis's Taguchi L9
#         (the reference design, 9 array runs, 8 confirmation runs: 18
#         variants, 15 distinct models; the reference's and the runs' in one
#         set of workers, the confirmations' in another)
#   doe27 the same deck with a full 3x3x3 design over hd, hr and tt in
#         place of the L9 (the reference and 27 runs: 28 distinct models)
# Every round runs each (study, -j) once, the order rotating from round to
# round, each on an empty cache (MSSPICE_CACHE a fresh directory). Figures
# are medians over RUNS rounds of wall time and CPU time (user + sys of the
# run and its workers, from /usr/bin/time), and the ratio of the medians.
# The first round's outputs (--digits 17, the .meas table) and standard
# error at -j 2 are compared with -j 1's: they must be the same bytes.
#
#   sh bench/fea/parallel.sh            RUNS=N rounds (default 3)
#   KEEP=DIR sh bench/fea/parallel.sh   keep outputs and timings in DIR
#   STUDIES="l9" sh bench/fea/parallel.sh   one study
# A benchmark, not a test: it fails only if a run fails or the outputs
# differ, never on speed.
set -u
top=$(cd "$(dirname "$0")/../.." && pwd)
MSSPICE=${MSSPICE:-$top/build/msspice}
RUNS=${RUNS:-3}
STUDIES=${STUDIES:-l9 doe27}
. "$top/bench/lib.sh"
start
cd "$top"
cp netlists/microspeaker-taguchi.cir "$tmp/l9.cir"
sed 's/^\.doe taguchi L9 .*/.doe full hd=0.25m,0.5m,0.75m hr=0.2m,0.4m,0.6m tt=28u,29u,30u/' \
    netlists/microspeaker-taguchi.cir > "$tmp/doe27.cir"
grep -q '^\.doe full' "$tmp/doe27.cir" || die "no .doe line in netlists/microspeaker-taguchi.cir"

echo "msspice: $(cd "$top" && git rev-parse --short HEAD 2>/dev/null)$(cd "$top" && git diff --quiet HEAD -- 2>/dev/null || echo '+changes'); $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"
round=1
while [ $round -le "$RUNS" ]; do
    configs=""
    for s in $STUDIES; do configs="$configs $s:1 $s:2"; done
    for c in $(rotated "$round" $configs); do
        s=${c%:*}; j=${c#*:}
        rm -rf "$tmp/cache"
        MSSPICE_CACHE="$tmp/cache" $TIME -f '%e %U %S %M' -o "$tmp/t.$s-$j.$round" "$MSSPICE" run "$tmp/$s.cir" $([ $s = l9 ] && echo --doe "$tmp/$s-$j.doe") \
            -j "$j" --digits 17 --stats -o "$tmp/$s-$j.csv" --meas "$tmp/$s-$j.meas" 2> "$tmp/$s-$j.err" ||
            { cat "$tmp/$s-$j.err"; die "$s at -j $j failed"; }
        if [ $round = 1 ]; then
            cp "$tmp/$s-$j.csv" "$tmp/$s-$j.first.csv"; cp "$tmp/$s-$j.meas" "$tmp/$s-$j.first.meas"
            if [ -f "$tmp/$s-$j.doe" ]; then cp "$tmp/$s-$j.doe" "$tmp/$s-$j.first.doe"; fi
            grep -v '^msspice: seconds:' "$tmp/$s-$j.err" > "$tmp/$s-$j.first.err"
        fi
    done
    round=$((round + 1))
done
# the CPU column: user + sys
for f in "$tmp"/t.*; do awk '{print $1, $2 + $3, $4}' "$f" > "$f.x" && mv "$f.x" "$f"; done
printf '%-6s %-4s %10s %10s %9s %s\n' study j wall_s cpu_s peak_MB "FEA solves"
for s in $STUDIES; do
    for j in 1 2; do
        solves=$(sed -n 's/.* \([0-9]*\) FEA solves.*/\1/p' "$tmp/$s-$j.first.err")
        printf '%-6s %-4s %10s %10s %9s %s\n' "$s" "$j" "$(med "$s-$j" 1)" "$(med "$s-$j" 2)" \
            "$(awk -v k="$(med "$s-$j" 3)" 'BEGIN {printf "%.0f", k / 1024}')" "$solves"
    done
    w1=$(med "$s-1" 1); w2=$(med "$s-2" 1); c1=$(med "$s-1" 2); c2=$(med "$s-2" 2)
    awk -v s="$s" -v w1="$w1" -v w2="$w2" -v c1="$c1" -v c2="$c2" \
        'BEGIN {printf "%s: -j 2 is %.2fx -j 1 in wall time; CPU -j 2 / -j 1 = %.3f\n", s, w1 / w2, c2 / c1}'
    for x in csv meas err doe; do
        [ -f "$tmp/$s-1.first.$x" ] || continue
        cmp -s "$tmp/$s-1.first.$x" "$tmp/$s-2.first.$x" || die "$s: the -j 2 run's .$x differs from -j 1's"
    done
    echo "$s: -j 2's output, .meas table, --doe analysis and standard error are -j 1's bytes"
done
