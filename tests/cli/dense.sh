#!/bin/sh
# Systems of up to MS_DENSE_MAX unknowns refactor dense in KLU's pivot
# order (core/dense.h); .options acsolver=klu makes every refactorization
# KLU's. On every golden deck (run as a copy in its own directory with
# ".options acsolver=auto" or "=klu" after its title, so that the two runs
# name the same file and lines) the two give: the same exit status and
# diagnostics;
# at 17 digits (which give each double exactly), each column within 1e-12
# of the largest value the column holds (a real or imaginary part that
# cancels to near zero is measured against the phasor, not itself), and
# every value the same at the default 10 digits ("%.9e", as printed).
# MSSPICE_DENSE=envelope (each column's whole profile) gives the same
# bytes as the default (the entries the elimination can make nonzero).
# A stepped deck's statistics: the same factorizations, refactorizations
# and re-pivoted points, the dense ones counted.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d)
c=tests/golden/.dense-$$.cir; s=netlists/.dense-$$.cir   # beside the decks: their .include paths are relative
trap 'rm -rf "$t" "$c" "$s"' EXIT
with() {   # $1 = deck, $2 = auto or klu, $3 = the copy
    { head -n 1 "$1"; echo ".options acsolver=$2"; tail -n +2 "$1"; } > "$3"
}
n=0
for deck in tests/golden/*.cir; do
    for m in 0 1; do
        st=0
        with "$deck" "$([ $m = 0 ] && echo auto || echo klu)" "$c"
        "$MSSPICE" run "$c" --digits 17 -o "$t/$m.csv" 2> "$t/$m.err" || st=$?
        echo $st > "$t/$m.st"
        [ $m = 0 ] || continue
        # over each column's whole profile: the same bytes (the entries between are exact zeros)
        st=0
        MSSPICE_DENSE=envelope "$MSSPICE" run "$c" --digits 17 -o "$t/e.csv" 2> "$t/e.err" || st=$?
        [ "$st" = "$(cat "$t/0.st")" ] && cmp -s "$t/0.csv" "$t/e.csv" && cmp -s "$t/0.err" "$t/e.err" ||
            { echo "FAIL: $deck: MSSPICE_DENSE=envelope gives other bytes"; exit 1; }
    done
    cmp -s "$t/0.st" "$t/1.st" || { echo "FAIL: $deck: exit status $(cat "$t/0.st") dense, $(cat "$t/1.st") KLU"; exit 1; }
    cmp -s "$t/0.err" "$t/1.err" || { echo "FAIL: $deck: the diagnostics differ"; diff "$t/0.err" "$t/1.err" | head; exit 1; }
    python3 - "$deck" "$t/0.csv" "$t/1.csv" <<'EOP' || exit 1
import csv, sys
deck, a, b = sys.argv[1:]
ra, rb = list(csv.reader(open(a))), list(csv.reader(open(b)))
assert ra[0] == rb[0] and len(ra) == len(rb), (deck, "the tables differ in shape")
for j, name in enumerate(ra[0]):
    x = [float(r[j]) for r in ra[1:]]
    y = [float(r[j]) for r in rb[1:]]
    scale = max((abs(v) for v in y if v == v and abs(v) != float("inf")), default=0)
    for k, (u, v) in enumerate(zip(x, y)):
        same = (u != u and v != v) or u == v or abs(u - v) <= 1e-12 * scale
        assert same, "%s: %s row %d: dense %.17g, KLU %.17g (column scale %g)" % (deck, name, k + 1, u, v, scale)
        assert "%.9e" % u == "%.9e" % v, "%s: %s row %d: at 10 digits dense %.9e, KLU %.9e" % (deck, name, k + 1, u, v)
EOP
    n=$((n + 1))
done
[ "$n" -ge 90 ] || { echo "FAIL: only $n golden decks"; exit 1; }
# the counts on a stepped deck: the same pivots, the refactorizations dense
for m in 0 1; do
    with netlists/closed-box-step.cir "$([ $m = 0 ] && echo auto || echo klu)" "$s"
    "$MSSPICE" run "$s" --stats -o /dev/null 2>&1 |
        sed -n 's/^msspice: \([0-9]* variants.*re-pivoted\).*/\1/p' > "$t/stats$m"
done
d=$(sed 's/.*(\([0-9]*\) dense).*/\1/' "$t/stats0"); k=$(sed 's/.*(\([0-9]*\) dense).*/\1/' "$t/stats1")
r=$(sed 's/.*factorizations, \([0-9]*\) refactorizations.*/\1/' "$t/stats0")
[ "$k" = 0 ] && [ "$d" = "$r" ] && [ "$d" -gt 0 ] || { echo "FAIL: dense counts: $(cat "$t/stats0") / KLU: $(cat "$t/stats1")"; exit 1; }
[ "$(sed 's/ ([0-9]* dense)//' "$t/stats0")" = "$(sed 's/ ([0-9]* dense)//' "$t/stats1")" ] ||
    { echo "FAIL: the counts differ: $(cat "$t/stats0") / $(cat "$t/stats1")"; exit 1; }
echo "$n decks the same, $(cat "$t/stats0")"
echo pass
