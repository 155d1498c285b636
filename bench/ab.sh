#!/bin/sh
# Two builds side by side on one deck: RUNS interleaved rounds (the order
# alternating from round to round), one thread, --stats; the medians of
# wall time and of the quantities phase of each build, and the median of
# their ratio within a round (B over A), which the machine's drift affects
# least. A benchmark, not a test: it fails only if a program fails.
#
#   sh bench/ab.sh A/msspice B/msspice DECK      (RUNS=N, default 9)
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/bench/lib.sh"
[ $# -eq 3 ] || die "usage: sh bench/ab.sh A/msspice B/msspice DECK"
RUNS=${RUNS:-9}
case $RUNS in ''|*[!0-9]*|0) die "RUNS must be a positive integer (got '$RUNS')" ;; esac
scratch
ms_copy "$1" "$tmp/a" && ms_copy "$2" "$tmp/b" || exit 2   # a rebuild while it runs changes nothing
for r in $(seq 1 "$RUNS"); do
    if [ $((r % 2)) -eq 1 ]; then order="a b"; else order="b a"; fi
    for w in $order; do
        s=$(date +%s%N)
        OMP_NUM_THREADS=1 "$tmp/$w/msspice" run "$3" -o /dev/null --stats 2> "$tmp/err" || { cat "$tmp/err"; die "$w failed"; }
        e=$(date +%s%N)
        q=$(sed -n 's/.*quantities \([0-9.e+-]*\),.*/\1/p' "$tmp/err")
        echo "$r $w $(( (e - s) / 1000 )) $q" >> "$tmp/rounds"
    done
done
awk -v load="$(cut -d' ' -f1-3 /proc/loadavg)" '
    function med(v, n,   i, j, t) { for (i = 2; i <= n; i++) for (j = i; j > 1 && v[j - 1] > v[j]; j--) { t = v[j]; v[j] = v[j - 1]; v[j - 1] = t }
                                    return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2 }
    { w[$1, $2] = $3 / 1e6; q[$1, $2] = $4; if ($1 > n) n = $1 }
    END {
        for (r = 1; r <= n; r++) { wa[r] = w[r, "a"]; wb[r] = w[r, "b"]; qa[r] = q[r, "a"]; qb[r] = q[r, "b"]
                                   rw[r] = w[r, "b"] / w[r, "a"]; rq[r] = q[r, "b"] / q[r, "a"] }
        printf "rounds %d, load average at the end %s\n", n, load
        printf "wall (s):        A %.3f  B %.3f  B/A %.3f\n", med(wa, n), med(wb, n), med(rw, n)
        printf "quantities (s):  A %.4f  B %.4f  B/A %.3f\n", med(qa, n), med(qb, n), med(rq, n)
    }' "$tmp/rounds"
