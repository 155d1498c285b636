#!/bin/sh
# CPU time and instruction counts of two builds on the 1,000 stepped
# variants of bench/step/vented-step.cir (200,000 points, the full CSV at 16
# digits), which a loaded machine disturbs less than wall time: RUNS
# interleaved rounds (the order alternating from round to round) at 1 and 2
# threads; medians of CPU time (user + system, /usr/bin/time, to 10 ms; and
# perf stat's task-clock, the threads' CPU time to the microsecond), of wall
# time (ns clock) and of the instructions perf stat counts (user space, all
# threads; "-" where the machine gives perf no hardware counters, as a
# virtual machine may), and the median of the ratio within a round (new
# over old). INSNS=1: also the instructions of one run of each at 1 thread
# counted by valgrind's callgrind (exact and the same from run to run,
# whatever the load; about a minute each). MSSPICE_DENSE passes through to
# both (single: the one-point dense path). A benchmark, not a test: it
# fails only if a program fails.
#
#   OLD=A/msspice sh bench/step/cpu.sh [B/msspice]    (default build/msspice; RUNS=N, default 9; INSNS=1)
set -u
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
. "$top/bench/lib.sh"
RUNS=${RUNS:-9}
OLD=${OLD:-}
NEW=${1:-$top/build/msspice}
case $RUNS in ''|*[!0-9]*|0) die "RUNS must be a positive integer (got '$RUNS')" ;; esac
[ -n "$OLD" ] && [ -x "$OLD" ] || die "OLD=path of the old msspice, please (got '$OLD')"
[ -x "$NEW" ] || die "no msspice at $NEW: run make first"
TIME=/usr/bin/time
[ -x "$TIME" ] || die "$TIME not found (apt-get install time)"
need perf linux-perf
scratch
ms_copy "$OLD" "$tmp/old" && ms_copy "$NEW" "$tmp/new" || exit 2
cp "$here/vented-step.cir" "$tmp/step.cir" || exit 2
cd "$tmp" || exit 2
echo "old: $OLD"
echo "new: $NEW"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the start; $RUNS rounds"
for r in $(seq 1 "$RUNS"); do
    if [ $((r % 2)) -eq 1 ]; then order="old new"; else order="new old"; fi
    for th in 1 2; do
        for b in $order; do
            s=$(date +%s%N)
            OMP_NUM_THREADS=$th "$TIME" -f '%U %S' -o time.out perf stat -x, -e task-clock,instructions:u -o perf.out \
                "$b/msspice" run step.cir -o out.csv --digits 16 2> err || { cat err; die "$b failed"; }
            e=$(date +%s%N)
            ins=$(awk -F, '/instructions/ {print ($1 ~ /^[0-9]+$/) ? $1 : "-"}' perf.out)
            tc=$(awk -F, '/task-clock/ {print $1 / 1000}' perf.out)
            echo "$r $th $b $(( (e - s) / 1000 )) $(tail -n 1 time.out | awk '{print $1 + $2}') $tc $ins" >> rounds
        done
    done
done
awk -v load="$(cut -d' ' -f1-3 /proc/loadavg)" '
    function med(v, n,   i, j, t) { for (i = 2; i <= n; i++) for (j = i; j > 1 && v[j - 1] > v[j]; j--) { t = v[j]; v[j] = v[j - 1]; v[j - 1] = t }
                                    return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2 }
    { w[$1, $2, $3] = $4 / 1e6; c[$1, $2, $3] = $5; k[$1, $2, $3] = $6; i[$1, $2, $3] = $7; if ($1 > n) n = $1
      if ($7 == "-") noins = 1 }
    END {
        printf "load: %s at the end\n", load
        printf "| threads | CPU old (s) | CPU new (s) | new/old | task-clock old (s) | task-clock new (s) | new/old | wall old (s) | wall new (s) | new/old | instructions old | instructions new | new/old |\n"
        printf "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n"
        for (th = 1; th <= 2; th++) {
            for (r = 1; r <= n; r++) {
                co[r] = c[r, th, "old"]; cn[r] = c[r, th, "new"]; cr[r] = co[r] > 0 ? cn[r] / co[r] : 1
                ko[r] = k[r, th, "old"]; kn[r] = k[r, th, "new"]; kr[r] = kn[r] / ko[r]
                wo[r] = w[r, th, "old"]; wn[r] = w[r, th, "new"]; wr[r] = wn[r] / wo[r]
                if (!noins) { io[r] = i[r, th, "old"]; in_[r] = i[r, th, "new"]; ir[r] = in_[r] / io[r] }
            }
            ins = noins ? "| - | - | - |" : sprintf("| %.4g | %.4g | %.3f |", med(io, n), med(in_, n), med(ir, n))
            printf "| %d | %.2f | %.2f | %.3f | %.4f | %.4f | %.3f | %.4f | %.4f | %.3f %s\n", th, med(co, n), med(cn, n),
                   med(cr, n), med(ko, n), med(kn, n), med(kr, n), med(wo, n), med(wn, n), med(wr, n), ins
        }
    }' rounds
if [ "${INSNS:-}" = 1 ]; then
    need valgrind valgrind
    for b in old new; do
        OMP_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file=cg.$b "$b/msspice" run step.cir -o /dev/null \
            --digits 16 2> cg.err || { tail -5 cg.err; die "valgrind $b failed"; }
        echo "instructions (callgrind, 1 thread, -o /dev/null): $b $(sed -n 's/^==[0-9]*== Collected : //p' cg.err)"
    done
fi
