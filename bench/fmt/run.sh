#!/bin/sh
# Benchmark: the tables' number formatting. First ns per number of the
# formatter (bench/fmt/fmtbench.c built with this tree's util/numfmt.c, and
# with OLDREV's when given) beside snprintf's; then the 1,000 stepped
# variants of bench/step/vented-step.cir (200,000 rows of 6 numbers at 16
# digits, 26 MB) by OLD and by $MSSPICE in RUNS interleaved rounds (the
# order alternating), at 1 and 2 threads: medians of wall time, of CPU time
# (user + system, /usr/bin/time) and of their ratio within a round (new over
# old), and `perf stat -e instructions` where the machine counts them.
# The two tables must be the same bytes. A benchmark, not a test: it fails
# only if a program fails or the tables differ.
#
#   OLD=old/msspice RUNS=9 sh bench/fmt/run.sh   (OLDREV=main: main's formatter in the micro-benchmark too, MRUNS=3 its rounds)
#   without OLD: the new build alone, and MSSPICE_FMT=printf (snprintf) in OLD's place
set -u
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
MSSPICE=${MSSPICE:-$top/build/msspice}
RUNS=${RUNS:-9}
. "$top/bench/lib.sh"
need cc gcc
start new
if [ -n "${OLD:-}" ]; then   # the old side's program, and what its environment adds (env's arguments)
    [ -x "$OLD" ] || die "no msspice at $OLD"
    ms_copy "$OLD" "$tmp/o" || exit 2
    oldbin=$tmp/o/msspice oldenv= oldname="OLD ($OLD)"
else
    oldbin=$MSSPICE oldenv=MSSPICE_FMT=printf oldname="MSSPICE_FMT=printf"
fi
prog() { if [ "$1" = old ]; then echo "env $oldenv $oldbin"; else echo "env $MSSPICE"; fi; }   # paths without spaces
cd "$tmp" || exit 2
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the start"

cc -O2 -I"$top/util" -o fb-new "$here/fmtbench.c" "$top/util/numfmt.c" -lm || die "fmtbench does not build"
builds=new
if [ -n "${OLDREV:-}" ]; then
    mkdir -p oldsrc && (cd "$top" && git show "$OLDREV:util/numfmt.c") > oldsrc/numfmt.c &&
        (cd "$top" && git show "$OLDREV:util/numfmt.h") > oldsrc/numfmt.h || die "no util/numfmt.c at $OLDREV"
    cc -O2 -Ioldsrc -o fb-old "$here/fmtbench.c" oldsrc/numfmt.c -lm || die "fmtbench does not build with $OLDREV's"
    builds="old new"
fi
MRUNS=${MRUNS:-3}
echo "formatter: ns per number, $MRUNS interleaved rounds of fmtbench (each the median of 3 passes over 1e6 values);"
echo "medians over the rounds of ns, of the ratio to snprintf in the same round, and of instructions where counted:"
for r in $(seq 1 "$MRUNS"); do
    for b in $(rotated "$r" $builds); do ./fb-$b 3 | sed "s/^/$r $b /" >> micro || die "fmtbench failed"; done
done
awk '
    function med(s,   n, v, i, j, t) { n = split(s, v, " "); for (i = 2; i <= n; i++) for (j = i; j > 1 && v[j - 1] + 0 > v[j] + 0; j--) { t = v[j]; v[j] = v[j - 1]; v[j - 1] = t }
                                     return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2 }
    { k = $2 " " $3 " " $4; if (!(k in ns)) order[++nk] = k; ns[k] = ns[k] " " $5; sp[k] = sp[k] " " $6; rs[k] = rs[k] " " $5 / $6; ic[k] = ic[k] " " $7 }
    END {
        printf "  %-6s %-10s %6s %9s %12s %11s %9s\n", "build", "set", "digits", "ns", "ns snprintf", "/snprintf", "ins"
        for (i = 1; i <= nk; i++) { k = order[i]; split(k, f, " ")
            printf "  %-6s %-10s %6s %9.1f %12.1f %11.3f %9s\n", f[1], f[2], f[3], med(ns[k]), med(sp[k]), med(rs[k]), ic[k] ~ /-/ ? "-" : med(ic[k]) }
    }' micro
echo
echo "stepped run (bench/step/vented-step.cir --digits 16), old = $oldname, new = $msspice_src, $RUNS rounds:"
deck=$top/bench/step/vented-step.cir
$(prog old) run "$deck" -o old.csv --digits 16 2> /dev/null || die "old failed"
"$MSSPICE" run "$deck" -o new.csv --digits 16 2> /dev/null || die "new failed"
cmp -s old.csv new.csv || die "the two tables differ"
echo "  the tables are the same bytes ($(wc -c < new.csv) bytes)"
for r in $(seq 1 "$RUNS"); do
    for th in 1 2; do
        if [ $((r % 2)) -eq 1 ]; then order="old new"; else order="new old"; fi
        for w in $order; do
            s=$(date +%s%N)
            OMP_NUM_THREADS=$th "$TIME" -f '%U %S' -o time.out $(prog $w) run "$deck" -o t.csv --digits 16 2> /dev/null ||
                die "$w failed in round $r"
            e=$(date +%s%N)
            echo "$r $th $w $(( (e - s) / 1000 )) $(tail -n 1 time.out | awk '{print $1 + $2}')" >> rounds
        done
    done
done
awk -v load="$(cut -d' ' -f1-3 /proc/loadavg)" '
    function med(v, n,   i, j, t) { for (i = 2; i <= n; i++) for (j = i; j > 1 && v[j - 1] > v[j]; j--) { t = v[j]; v[j] = v[j - 1]; v[j - 1] = t }
                                    return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2 }
    { w[$1, $2, $3] = $4 / 1e6; c[$1, $2, $3] = $5; if ($1 > n) n = $1 }
    END {
        for (th = 1; th <= 2; th++) {
            for (r = 1; r <= n; r++) { wo[r] = w[r, th, "old"]; wn[r] = w[r, th, "new"]; co[r] = c[r, th, "old"]; cn[r] = c[r, th, "new"]
                                       rw[r] = wn[r] / wo[r]; rc[r] = cn[r] / co[r] }
            printf "  %d thread%s: wall old %.3f s  new %.3f s  new/old %.3f;  CPU old %.2f s  new %.2f s  new/old %.3f\n",
                   th, (th > 1 ? "s" : " "), med(wo, n), med(wn, n), med(rw, n), med(co, n), med(cn, n), med(rc, n)
        }
        printf "  load average at the end %s\n", load
    }' rounds
if perf stat -e instructions:u true 2>&1 | grep -q 'not supported\|not found\|denied'; then
    echo "  perf stat -e instructions: not counted on this machine"
elif command -v perf > /dev/null 2>&1; then
    for w in old new; do
        n=$(OMP_NUM_THREADS=1 perf stat -x, -e instructions:u $(prog $w) run "$deck" -o t.csv --digits 16 2>&1 >/dev/null | grep instructions | cut -d, -f1)
        echo "  instructions (1 thread, user): $w $n"
    done
fi
