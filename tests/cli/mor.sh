#!/bin/sh
# The reduced-basis AC sweep (.options acsolver=mor) on generated RC grids
# (bench/gen-rcgrid.py): per point and column within 1e-12 of the sparse LU
# (acsolver=klu) and of an independent dense solve of the grid's nodal
# equations (numpy, refined with a long-double residual); the same bytes on
# 1 and 2 threads and at any block size; a deck whose sharp resonances
# the basis cannot follow, where points are solved directly (counted in
# --stats) with the same agreement; auto on a small grid is KLU byte for
# byte and on a large one the basis; a deck printing gd() stays on KLU;
# and a 30x30 grid against ngspice's own raw output to 1e-9.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
PY=/usr/bin/python3
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
fail=0
no() { echo "FAIL: $*"; fail=1; }

with() {   # $1 deck, $2 solver, $3 out: the deck with .options acsolver=$2
    sed "s/^\.ac /.options acsolver=$2\n.ac /" "$1" > "$3"
}
agree() {   # $1 $2 CSVs, $3 rtol: every value of every point
    $PY - "$1" "$2" "$3" <<'PY'
import csv, sys
a, b = ([[float(x) for x in r] for r in list(csv.reader(open(p)))[1:]] for p in sys.argv[1:3])
tol = float(sys.argv[3])
assert len(a) == len(b) and len(a) > 0, "point counts differ"
worst = max(abs(x - y) / max(abs(x), abs(y)) for ra, rb in zip(a, b) for x, y in zip(ra, rb) if x or y)
print("  largest relative difference %.3g" % worst)
sys.exit(worst > tol)
PY
}

python3 bench/gen-rcgrid.py -n 20 -o "$t/g20.cir"
for s in klu mor; do
    with "$t/g20.cir" $s "$t/g20-$s.cir"
    "$MSSPICE" run "$t/g20-$s.cir" --digits 17 -o "$t/g20-$s.csv" --stats 2> "$t/g20-$s.err"
done
echo "20x20 grid, mor against klu:"
agree "$t/g20-mor.csv" "$t/g20-klu.csv" 1e-12 || no "mor and klu differ by more than 1e-12"
grep -q 'reduced basis: 200 points certified, 0 solved directly' "$t/g20-mor.err" ||
    no "mor did not certify every point: $(grep 'reduced basis' "$t/g20-mor.err")"
grep -q 'reduced basis' "$t/g20-klu.err" && no "klu used the reduced basis"
echo "20x20 grid against a dense solve (every 5th point):"
$PY - 20 "$t/g20-mor.csv" "$t/g20-klu.csv" <<'PY' || no "a solver differs from the dense solve by more than 1e-12"
import csv, sys
import numpy as np
N = int(sys.argv[1]); R, C, RS = 100.0, 100e-12, 50.0   # bench/gen-rcgrid.py's values
n = N * N
G = np.zeros((n, n))
for r in range(N):
    for c in range(N):
        for r2, c2 in ((r, c + 1), (r + 1, c)):
            if r2 < N and c2 < N:
                a, b = r * N + c, r2 * N + c2
                G[a, a] += 1 / R; G[b, b] += 1 / R; G[a, b] -= 1 / R; G[b, a] -= 1 / R
G[0, 0] += 1 / RS                      # the source's 1 V through RS into g0_0
rhs = np.zeros(n, complex); rhs[0] = 1 / RS
m = N // 2
outs = [(N - 1) * N + N - 1, m * N + m, N - 1, 0]   # the .print columns: far corner, middle, g0_last, g0_0
runs = [np.array([[float(x) for x in r] for r in list(csv.reader(open(p)))[1:]]) for p in sys.argv[2:]]
bad = 0
for i, run in enumerate(runs):
    worst = 0
    for k in range(0, len(run), 5):
        Y = G + 2j * np.pi * run[k, 0] * C * np.eye(n)
        x = np.linalg.solve(Y, rhs)
        for _ in range(2):   # refinement, the residual in long double
            res = rhs.astype(np.clongdouble) - Y.astype(np.clongdouble) @ x.astype(np.clongdouble)
            x = x + np.linalg.solve(Y, res.astype(complex))
        ref = np.abs(x[outs])
        worst = max(worst, np.max(np.abs(run[k, 1:] - ref) / ref))
    print("  %s: largest relative difference %.3g" % (("mor", "klu")[i], worst))
    bad = bad or bool(worst > 1e-12)
sys.exit(1 if bad else 0)
PY

echo "determinism (threads 1 and 2, blocks 1, 7, 32):"
for th in 1 2; do
    for b in 1 7 32; do
        OMP_NUM_THREADS=$th MSSPICE_BLOCK=$b "$MSSPICE" run "$t/g20-mor.cir" --digits 17 -o "$t/d.csv" 2>/dev/null
        cmp -s "$t/d.csv" "$t/g20-mor.csv" || no "threads $th, block $b: output differs"
    done
done

# six series LC branches of Q ~ 1e3 to 1e5 on the grid, resonating between
# the sweep's points: the basis of a segment's middle point misses them
{
    sed '/^\.ac/,$d' "$t/g20.cir"
    for i in 1 2 3 4 5 6; do
        $PY -c "
import math
f = 1.03 * 10 ** (0.7 * $i); L = 1e-3; C = 1 / ((2 * math.pi * f) ** 2 * L)
print('Lt$i g$((i * 3))_$((i * 2)) t$i %g' % L); print('Ct$i t$i 0 %.6g' % C)"
    done
    sed -n '/^\.ac/,$p' "$t/g20.cir"
} > "$t/lc.cir"
for s in klu mor; do
    with "$t/lc.cir" $s "$t/lc-$s.cir"
    "$MSSPICE" run "$t/lc-$s.cir" --digits 17 -o "$t/lc-$s.csv" --stats 2> "$t/lc-$s.err"
done
echo "grid with resonances, mor against klu:"
agree "$t/lc-mor.csv" "$t/lc-klu.csv" 1e-12 || no "mor and klu differ by more than 1e-12 on the resonances"
nd=$(sed -n 's/.*certified, \([0-9]*\) solved directly.*/\1/p' "$t/lc-mor.err")
echo "  $(grep 'reduced basis' "$t/lc-mor.err")"
[ "${nd:-0}" -gt 0 ] || no "no point fell back to a direct solve on the resonances"
OMP_NUM_THREADS=2 MSSPICE_BLOCK=3 "$MSSPICE" run "$t/lc-mor.cir" --digits 17 -o "$t/d.csv" 2>/dev/null
cmp -s "$t/d.csv" "$t/lc-mor.csv" || no "resonances: 2 threads, block 3 differ"

echo "auto:"
with "$t/g20.cir" auto "$t/g20-auto.cir"
"$MSSPICE" run "$t/g20-auto.cir" --digits 17 -o "$t/g20-auto.csv" --stats 2> "$t/g20-auto.err"
cmp -s "$t/g20-auto.csv" "$t/g20-klu.csv" || no "auto on a 401-unknown grid is not klu's output"
grep -q 'reduced basis' "$t/g20-auto.err" && no "auto took the reduced basis on a small grid"
python3 bench/gen-rcgrid.py -n 50 -o "$t/g50.cir"
"$MSSPICE" run "$t/g50.cir" -o "$t/g50.csv" --stats 2> "$t/g50.err"
grep -q 'reduced basis: 200 points certified' "$t/g50.err" || no "auto did not take the basis on a 50x50 grid"

echo "gd() stays on the direct solve (auto's on a small deck):"
printf 'gd\nV1 1 0 AC 1\nR1 1 2 1k\nC1 2 0 1u\n.options acsolver=mor\n.ac dec 40 1 100k\n.print ac gd(v(2))\n.end\n' > "$t/gd.cir"
"$MSSPICE" run "$t/gd.cir" -o "$t/gd-mor.csv" --stats 2> "$t/gd.err"
grep -q 'reduced basis' "$t/gd.err" && no "a deck printing gd() took the reduced basis"
sed 's/acsolver=mor/acsolver=auto/' "$t/gd.cir" > "$t/gd-auto.cir"
"$MSSPICE" run "$t/gd-auto.cir" -o "$t/gd-auto.csv"
cmp -s "$t/gd-mor.csv" "$t/gd-auto.csv" || no "gd deck: mor and auto outputs differ"

if command -v "${NGSPICE:-ngspice}" >/dev/null 2>&1; then
    echo "30x30 grid against ngspice:"
    python3 bench/gen-rcgrid.py -n 30 -o "$t/g30.cir"
    python3 tests/golden/make-refs.py "$t/g30.cir" > "$t/refs.out" 2>&1 || { cat "$t/refs.out"; no "make-refs failed"; }
    with "$t/g30.cir" mor "$t/g30-mor.cir"
    "$MSSPICE" run "$t/g30-mor.cir" --digits 16 -o "$t/g30-mor.csv" --stats 2> "$t/g30.err"
    grep -q 'reduced basis: 200 points certified' "$t/g30.err" || no "30x30: not every point certified"
    "$MSSPICE" diff "$t/g30-mor.csv" "$t/g30.ref.csv" --rtol 1e-9 --atol 1e-15 || no "30x30 grid: mor and ngspice differ"
else
    no "ngspice not found (apt-get install ngspice): the comparison with it did not run"
fi
exit $fail
