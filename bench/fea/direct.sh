#!/bin/sh
# The FEA direct method (method=direct) on a flat disc of 36,006 free DOF
# (geometry=disc a=10 mm, nc=40, nr=28: 6,161 nodes, the rim clamped),
# hysteretic eta = 0.05, the drive spread over the disc: the time and the
# memory of one frequency.
#
#   sh bench/fea/direct.sh                 RUNS=N interleaved rounds (default 5)
#   BEFORE=/path/to/msspice sh bench/...   also time another build side by side
#                                          (an older one: the figures before)
#   KEEP=DIR                               keep the decks, outputs and timings
#
# Each build runs the deck with one frequency (.ac list 1k) and with eight
# (.ac lin 8 1k 8k), with OMP_NUM_THREADS=1 and 2; the time of a frequency
# is (T8 - T1) / 7 of the medians, so the mesh, assembly and analysis drop
# out. Peak RSS (/usr/bin/time %M) is the largest process of the run: the
# direct method's solvers are child processes, each holding one factor.
# A benchmark, not a test: it fails only if a program fails.
set -u
top=$(cd "$(dirname "$0")/../.." && pwd)
MSSPICE=${MSSPICE:-$top/build/msspice}
RUNS=${RUNS:-5}
. "$top/bench/lib.sh"
start now
builds=now
if [ -n "${BEFORE:-}" ]; then
    [ -x "$BEFORE" ] || die "BEFORE=$BEFORE is not an executable"
    cp "$BEFORE" "$tmp/before" || exit 2   # likewise private
    builds="before now"
fi
deck() { # $1 = file, $2 = .ac line
    cat > "$1" << EOF
disc, 36006 free DOF, direct method
.model d shell63 (geometry=disc a=0.01 nc=40 nr=28 e=3.35e9 nu=0.36 rho=1270 t=1e-4 eta=0.05 method=direct fix=edge:123456 drive=all radiate=all)
I1 0 m AC 1
YZFEA z m 0 model=d
.ac $2
.print ac vr(m) vi(m)
.end
EOF
}
deck "$tmp/f1.cir" "list 1k"
deck "$tmp/f8.cir" "lin 8 1k 8k"
echo "machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), $(awk '/MemTotal/ {printf "%.1f GiB", $2 / 1048576}' /proc/meminfo)"
echo "BLAS:    $(ldd "$tmp/now" | awk '/libblas/ {print $3}' | xargs readlink -f)"
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) at the start; $RUNS rounds, interleaved"
i=1
while [ "$i" -le "$RUNS" ]; do
    for b in $builds; do
        for th in 1 2; do
            for n in 1 8; do
                OMP_NUM_THREADS=$th "$TIME" -f '%e %M' -o "$tmp/t.$b.$th.$n.$i" "$tmp/$b" run "$tmp/f$n.cir" --no-cache \
                    --digits 17 -o "$tmp/z.$b.$th.$n.csv" 2> "$tmp/err" || { cat "$tmp/err"; die "$b failed"; }
            done
        done
    done
    i=$((i + 1))
done
echo
echo "| build | threads | 1 frequency, s | 8 frequencies, s | per frequency, s | peak RSS, MB |"
echo "|---|---:|---:|---:|---:|---:|"
for b in $builds; do
    for th in 1 2; do
        t1=$(med "$b.$th.1" 1); t8=$(med "$b.$th.8" 1); r=$(med "$b.$th.8" 2)
        awk -v b="$b" -v th="$th" -v t1="$t1" -v t8="$t8" -v r="$r" \
            'BEGIN {printf "| %s | %d | %.2f | %.2f | %.3f | %.0f |\n", b, th, t1, t8, (t8 - t1) / 7, r / 1024}'
    done
done
# the outputs: the same with 1 and 2 threads; against the other build, the largest relative difference
cmp -s "$tmp/z.now.1.8.csv" "$tmp/z.now.2.8.csv" || die "1 and 2 threads give different outputs"
if [ -n "${BEFORE:-}" ]; then
    paste -d, "$tmp/z.before.1.8.csv" "$tmp/z.now.1.8.csv" | awk -F, 'NR > 1 {
        d = sqrt(($2 - $5)^2 + ($3 - $6)^2) / sqrt($5^2 + $6^2); if (d > m) m = d } END {
        printf "\nlargest |Z_before - Z_now| / |Z_now| over the 8 frequencies: %.2g\n", m }'
fi
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) at the end"
