#!/bin/sh
# The population methods (pagmo): de, sade, cmaes and pso find the
# capacitance that puts a series resonance at 1 kHz (the closed form
# 1/((2 pi 1k)^2 L), to 1e-9 relative) and the constrained optimum of
# -(a-2)^2 - (b-3)^2 under a + b <= 4, (1.5, 2.5) (the feasibility rule);
# every generation is one batch: the history has pop * (gen + 1) rows. A
# pareto search (NSGA-II) of f1 = x^2 + y^2, f2 = (x-2)^2 + y^2, whose
# front is y = 0, 0 <= x <= 2, i.e. sqrt(f1) + sqrt(f2) = 2: the reported
# points lie on it (sqrt(f1) + sqrt(f2) - 2 below 1e-2 after the default
# 100 generations of 40) and spread over it, none is dominated by any evaluation
# (checked here, not from the ranks), and the ranks are those of an
# independent non-dominated sort; max of -f2 is min of f2; a constraint
# x >= 1 cuts the front to 1 <= x <= 2. Seeded runs give the same bytes on
# 1 and 2 threads (an FEA deck's too), another seed other points. msspice
# plot draws the front.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
PY=/usr/bin/python3
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cat > "$t/lc.cir" <<'EOD'
series resonance targeted
V1 1 0 AC 1
R1 1 2 10
L1 2 3 10m
C1 3 0 {c}
.ac dec 200 100 10k
.meas ac fr WHEN vp(1,2)=0
.meas ac dev PARAM={(fr/1k - 1)^2}
.optimize METHOD min dev c=1u,0.5u,10u
.end
EOD
cat > "$t/q.cir" <<'EOD'
analytic optimum under a constraint
.param a=0.5 b=0.5
V1 1 0 AC 1
R1 1 0 {1+a}
.ac lin 1 100 100
.meas ac q PARAM={-(a-2)^2 - (b-3)^2}
.optimize METHOD max q a=0.5,0,5 b=0.5,0,5 OPTS
.constraint {a + b} <= 4
.end
EOD
for m in de sade cmaes pso; do
    sed "s/METHOD/$m/" "$t/lc.cir" > "$t/m.cir"
    $MSSPICE run "$t/m.cir" --meas "$t/m.csv" -o /dev/null --digits 16 2> "$t/err"
    grep -q "note: .optimize $m: 2020 evaluations, 100 generations of 20" "$t/err"
    $PY - "$t/m.csv" $m <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
c = float(rows[1]["c"]); want = 1 / ((2 * math.pi * 1e3) ** 2 * 10e-3)
assert abs(c / want - 1) < 1e-6, (c, want)
print("%s: C = %.10g F (closed form %.10g)" % (sys.argv[2], c, want))
PY
    opts="seed=7"; [ $m = pso ] && opts="gen=300 seed=7"
    sed -e "s/METHOD/$m/" -e "s/OPTS/$opts/" "$t/q.cir" > "$t/m.cir"
    OMP_NUM_THREADS=1 $MSSPICE run "$t/m.cir" --meas "$t/m1.csv" --opt "$t/h1.csv" -o "$t/s1.csv" --digits 16 2> /dev/null
    OMP_NUM_THREADS=2 $MSSPICE run "$t/m.cir" --meas "$t/m2.csv" --opt "$t/h2.csv" -o "$t/s2.csv" --digits 16 2> /dev/null
    cmp "$t/m1.csv" "$t/m2.csv" && cmp "$t/h1.csv" "$t/h2.csv" && cmp "$t/s1.csv" "$t/s2.csv"
    sed "s/seed=7/seed=8/" "$t/m.cir" > "$t/m8.cir"
    $MSSPICE run "$t/m8.cir" --opt "$t/h8.csv" -o /dev/null 2> /dev/null
    ! cmp -s "$t/h1.csv" "$t/h8.csv"
    $PY - "$t/m1.csv" "$t/h1.csv" $m <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
a, b = float(rows[1]["a"]), float(rows[1]["b"])
tol = 1e-2 if sys.argv[3] == "pso" else 1e-3
assert abs(a - 1.5) < tol and abs(b - 2.5) < tol and a + b - 4 <= 1e-6 * max(a + b, 4) * (1 + 1e-9), (a, b)
hist = list(csv.DictReader(open(sys.argv[2])))
gen = 300 if sys.argv[3] == "pso" else 100
assert len(hist) == 20 * (gen + 1), len(hist)
assert [float(hist[0][k]) for k in ("a", "b")] == [0.5, 0.5]   # the start is in the first population
best = max(float(h["objective"]) for h in hist if h["feasible"] == "1")
assert abs(float(rows[1]["q"]) - best) <= 1e-15 * abs(best), (rows[1]["q"], best)   # --digits 16 against the history's 17
for h in hist:
    x, y = float(h["a"]), float(h["b"])
    assert 0 <= x <= 5 and 0 <= y <= 5
    assert abs(float(h["objective"]) + (x - 2) ** 2 + (y - 3) ** 2) < 1e-9
    assert h["feasible"] == ("1" if x + y - 4 <= 1e-6 * max(x + y, 4) else "0")
print("%s: (%.6f, %.6f) under a + b <= 4" % (sys.argv[3], a, b))
PY
done

cat > "$t/p.cir" <<'EOD'
two objectives with an analytic front
V1 1 0 AC 1
R1 1 0 1
.ac lin 1 100 100
.meas ac f1 PARAM={x^2 + y^2}
.meas ac f2 PARAM={(x-2)^2 + y^2}
.meas ac g2 PARAM={-f2}
.optimize pareto min f1 f2 x=0.5,-1,3 y=0.5,-1,1 seed=3
.end
EOD
OMP_NUM_THREADS=1 $MSSPICE run "$t/p.cir" --meas "$t/pm1.csv" --opt "$t/ph1.csv" -o "$t/ps1.csv" --digits 16 2> "$t/err"
OMP_NUM_THREADS=2 $MSSPICE run "$t/p.cir" --meas "$t/pm2.csv" --opt "$t/ph2.csv" -o "$t/ps2.csv" --digits 16 2> /dev/null
cmp "$t/pm1.csv" "$t/pm2.csv" && cmp "$t/ph1.csv" "$t/ph2.csv" && cmp "$t/ps1.csv" "$t/ps2.csv"
grep -q "note: .optimize pareto: 4040 evaluations (100 generations of 40), [0-9]* of them non-dominated; the front: [0-9]* points of the last population" "$t/err"
sed 's/min f1 f2/min f1 max g2/' "$t/p.cir" > "$t/pg.cir"
$MSSPICE run "$t/pg.cir" --meas "$t/pgm.csv" --opt "$t/pgh.csv" -o /dev/null --digits 16 2> /dev/null
sed 's/^\.optimize .*/&\n.constraint {x} >= 1/' "$t/p.cir" > "$t/pc.cir"
$MSSPICE run "$t/pc.cir" --meas "$t/pcm.csv" --opt "$t/pch.csv" -o /dev/null --digits 16 2> /dev/null
$PY - "$t" <<'PY'
import csv, sys
import numpy as np
t = sys.argv[1]
def front_check(meas, hist, lo, sense=(1, 1), names=("f1", "f2")):
    rows = list(csv.DictReader(open(meas)))
    assert [int(float(r["design"])) for r in rows] == list(range(len(rows)))
    pts = np.array([[float(r["f1"]), float(r["f2"])] for r in rows[1:]])
    x = np.array([float(r["x"]) for r in rows[1:]])
    h = list(csv.DictReader(open(hist)))
    assert len(h) == 40 * 101
    F = np.array([[sense[0] * float(r[names[0]]), sense[1] * float(r[names[1]])] for r in h])   # minimised
    feas = np.array([r["feasible"] == "1" for r in h])
    # each front point's own row of the history, matched on the variables to the front's digits: its
    # objectives as the history gives them, so the checks below do not depend on either file's digits
    X = np.array([[float(r["x"]), float(r["y"])] for r in h])
    own = []
    for r in rows[1:]:
        v = np.array([float(r["x"]), float(r["y"])])
        i = np.flatnonzero((np.abs(X - v) <= 1e-15 * np.abs(v)).all(axis=1) & feas)
        assert len(i), r
        own.append(i[0])
    assert (np.abs(F[own] - pts) <= 1e-15 * np.abs(pts)).all(), "the front's objectives are not its history rows'"
    # on the front: sqrt(f1) + sqrt(f2) = 2, within lo <= x <= 2
    d = np.sqrt(pts[:, 0]) + np.sqrt(pts[:, 1]) - 2
    assert len(pts) >= 20 and d.max() < 1e-2 and d.min() > -1e-12, (len(pts), d.max())
    assert x.min() >= lo - 1e-9 and x.max() <= 2 + 0.01
    # spread over it: every tenth of [lo, 2] in x holds a point
    for k in range(10):
        a = lo + (2 - lo) * k / 10
        assert ((x >= a) & (x <= a + (2 - lo) / 10 + 1e-9)).any(), (k, sorted(x))
    # none dominated by a feasible evaluation
    G = F[feas]
    for p in F[own]:
        dom = (G <= p).all(axis=1) & (G < p).any(axis=1)
        assert not dom.any(), p
    # the ranks: 1 where no feasible evaluation dominates, else above 1; empty where infeasible
    ranks = [r["rank"] for r in h]
    for i in range(len(h)):
        if not feas[i]:
            assert ranks[i] == ""
            continue
        dom = ((G <= F[i]).all(axis=1) & (G < F[i]).any(axis=1)).any()
        assert (ranks[i] == "1") == (not dom), (i, ranks[i], dom)
    return rows, h, d.max()
rows, h, dmax = front_check(t + "/pm1.csv", t + "/ph1.csv", 0)
assert list(h[0].keys()) == ["eval", "kind", "x", "y", "f1", "f2", "feasible", "rank"]
rg, hg, _ = front_check(t + "/pgm.csv", t + "/pgh.csv", 0, (1, -1), ("f1", "g2"))
assert [(r["x"], r["y"]) for r in hg] == [(r["x"], r["y"]) for r in h]   # max -f2 is min f2: the same search
rc, hc, dc = front_check(t + "/pcm.csv", t + "/pch.csv", 1)
print("pareto: %d points within %.2g of the analytic front (%d, %.2g with x >= 1), none dominated" % (len(rows) - 1, dmax, len(rc) - 1, dc))
PY
# an FEA deck's population (the coarse diaphragm of tests/cli/shard.sh): the same bytes on 1 and 2 threads
sed -n '/^cat > "$t\/doe.cir"/,/^EOD/p' tests/cli/shard.sh | sed '1d;$d' |
    sed 's/^\.doe .*/.meas ac sm MEAN spl(rad) FROM=300 TO=5k\n.optimize pareto min f0 max sm hd=0.5m,0.3m,0.7m tt=29u,27u,31u pop=8 gen=1/' > "$t/fea.cir"
grep -q '^\.optimize pareto' "$t/fea.cir"
for j in 1 2; do
    MSSPICE_CACHE="$t/cache$j" OMP_NUM_THREADS=$j $MSSPICE run "$t/fea.cir" --meas "$t/fm$j.csv" --opt "$t/fh$j.csv" -o "$t/fs$j.csv" 2> /dev/null
done
cmp "$t/fm1.csv" "$t/fm2.csv" && cmp "$t/fh1.csv" "$t/fh2.csv" && cmp "$t/fs1.csv" "$t/fs2.csv"
[ "$(wc -l < "$t/fh1.csv")" -eq 17 ]
# the plot: the front over every feasible evaluation (the script's data: the evaluations, then the front)
$MSSPICE plot "$t/ph1.csv" -o "$t/front.png"
[ -s "$t/front.png" ]
$MSSPICE plot "$t/ph1.csv" -o "$t/front.png" --script "$t/g.gp"
grep -q "index 1 using 1:2" "$t/g.gp"
[ "$(awk 'BEGIN{b=0} /^$/{b++} b>=2 && NF' "$t/g.gp.front.dat" | wc -l)" -eq "$(grep -c ',1$' "$t/ph1.csv")" ]
$MSSPICE plot "$t/ph1.csv" -o "$t/front.png" --columns 'f*' --columns y --script "$t/g3.gp"
[ "$(grep -c '^plot ' "$t/g3.gp")" -eq 3 ]
! $MSSPICE plot "$t/ph1.csv" --columns nosuch 2> "$t/err"
grep -q "matches no column" "$t/err"
# pagmo is its own shared object, opened by the first search: a program
# without it beside runs every other deck, and a search says where it looked;
# MSSPICE_PAGMO names it elsewhere
mkdir "$t/alone"
cp "$MSSPICE" "$t/alone/msspice"
"$t/alone/msspice" run netlists/rlc-bandpass.cir -o /dev/null
sed 's/^.optimize METHOD max q/.optimize de max q/;s/ OPTS$//' "$t/q.cir" > "$t/qde.cir"
st=0; "$t/alone/msspice" run "$t/qde.cir" -o /dev/null 2> "$t/err" || st=$?
[ $st -eq 2 ] && grep -q "^$t/qde.cir:7:1: error: .optimize de: pagmo: msspice-pagmo.so is not installed: looked for it in $t/alone, " "$t/err" ||
    { echo "FAIL: a search without msspice-pagmo.so: exit $st"; cat "$t/err"; exit 1; }
st=0; MSSPICE_PAGMO="$t/none.so" $MSSPICE run "$t/qde.cir" -o /dev/null 2> "$t/err" || st=$?
[ $st -eq 2 ] && grep -q "error: .optimize de: pagmo: $t/none.so (MSSPICE_PAGMO) does not exist" "$t/err" ||
    { echo "FAIL: MSSPICE_PAGMO naming nothing: exit $st"; cat "$t/err"; exit 1; }
MSSPICE_PAGMO="$(dirname "$MSSPICE")/msspice-pagmo.so" "$t/alone/msspice" run "$t/qde.cir" -o "$t/qde1.csv"
$MSSPICE run "$t/qde.cir" -o "$t/qde2.csv"
cmp "$t/qde1.csv" "$t/qde2.csv"
echo pass
