#!/bin/sh
# .optimize on NLopt: an analytic objective -(a-2)^2 - (b-3)^2 under
# a + b <= 4 has its optimum at (1.5, 2.5) (the projection of (2, 3) on the
# constraint): sqp and cobyla reach it, the constraint's margin is zero
# there; an equality constraint a = 2b is met; the history has one row per
# evaluation with the constraint values and feasibility; the output is the
# start and the optimum as two variants; the same bytes for 1 and 2
# threads; a stochastic method repeats itself with its seed; an optimum on
# an inequality constraint with the start near it is found (where the
# allowance was 1e-9 of the constraint's value at the start, every point on
# the constraint was judged infeasible and the start came back); Table 8's
# optimum is the point SQP converged to; bad lines are errors.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cat > "$t/q.cir" <<'EOD'
analytic optimum
.param a=0.5 b=0.5
V1 1 0 AC 1
R1 1 0 {1+a}
.ac lin 1 100 100
.print ac vm(1)
.meas ac q PARAM={-(a-2)^2 - (b-3)^2}
.optimize METHOD max q a=0.5,0,5 b=0.5,0,5
.constraint {a + b} <= 4
.end
EOD
for m in sqp cobyla; do
    sed "s/METHOD/$m/" "$t/q.cir" > "$t/m.cir"
    OMP_NUM_THREADS=1 $MSSPICE run "$t/m.cir" --meas "$t/m1.csv" --opt "$t/h1.csv" -o "$t/s1.csv" --digits 16 2> "$t/err"
    OMP_NUM_THREADS=2 $MSSPICE run "$t/m.cir" --meas "$t/m2.csv" --opt "$t/h2.csv" -o "$t/s2.csv" --digits 16 2> /dev/null
    cmp "$t/m1.csv" "$t/m2.csv" && cmp "$t/h1.csv" "$t/h2.csv" && cmp "$t/s1.csv" "$t/s2.csv"
    grep -q "note: .optimize $m: [0-9]* evaluations" "$t/err"
    python3 - "$t/m1.csv" "$t/h1.csv" "$m" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [float(r["design"]) for r in rows] == [0, 1], rows
start, opt = rows
assert float(start["a"]) == 0.5 and float(start["b"]) == 0.5
tol = 1e-6 if sys.argv[3] == "sqp" else 1e-3
a, b = float(opt["a"]), float(opt["b"])
assert abs(a - 1.5) < tol and abs(b - 2.5) < tol, (a, b)
assert float(opt["opt_c1"]) <= 4e-6 and abs(float(opt["opt_c1"])) < tol, opt["opt_c1"]
assert abs(float(opt["q"]) + 0.5) < 2 * tol
hist = list(csv.DictReader(open(sys.argv[2])))
assert list(hist[0].keys()) == ["eval", "kind", "a", "b", "objective", "c1", "feasible"], hist[0].keys()
for i, h in enumerate(hist):
    assert int(h["eval"]) == i + 1
    assert abs(float(h["c1"]) - (float(h["a"]) + float(h["b"]) - 4)) < 1e-9
    # feasible within the search's precision: xtol (1e-6) of the constraint's size, its larger side
    size = max(abs(float(h["a"]) + float(h["b"])), 4)
    assert h["feasible"] == ("1" if float(h["c1"]) <= 1e-6 * size else "0"), h
    assert abs(float(h["objective"]) + (float(h["a"]) - 2) ** 2 + (float(h["b"]) - 3) ** 2) < 1e-9
assert any(h["kind"] == "gradient" for h in hist) == (sys.argv[3] == "sqp")
print("%s: optimum (%.9f, %.9f) after %d evaluations" % (sys.argv[3], a, b, len(hist)))
PY
done
# an equality in place of the inequality: on a = 2 b the optimum is (2.8, 1.4)
sed -e "s/METHOD/sqp/" -e 's/^\.constraint .*/.constraint {a} == {2*b}/' "$t/q.cir" > "$t/eq.cir"
$MSSPICE run "$t/eq.cir" --meas "$t/eq.csv" -o /dev/null --digits 16 2> /dev/null
python3 - "$t/eq.csv" <<'PY'
import csv, sys
opt = list(csv.DictReader(open(sys.argv[1])))[1]
a, b = float(opt["a"]), float(opt["b"])
# max -(a-2)^2 - (b-3)^2 on a = 2b: d/db of -(2b-2)^2 - (b-3)^2 = 0 => 5b = 7 => b = 1.4, a = 2.8
assert abs(a - 2.8) < 1e-6 and abs(b - 1.4) < 1e-6, (a, b)
PY
# a stochastic global method: the same seed, the same bytes
sed -e "s/METHOD/isres/" -e 's/b=0.5,0,5$/b=0.5,0,5 maxeval=300 seed=7/' "$t/q.cir" > "$t/g.cir"
$MSSPICE run "$t/g.cir" --opt "$t/g1.csv" -o /dev/null 2> /dev/null
$MSSPICE run "$t/g.cir" --opt "$t/g2.csv" -o /dev/null 2> /dev/null
cmp "$t/g1.csv" "$t/g2.csv"
[ "$(wc -l < "$t/g1.csv")" -eq 301 ]
# thesis Table 8 (netlists/microspeaker-vented-opt.cir, lumped): the reported
# optimum meets the volume constraint and the bounds, and raises the SPL at 400 Hz
$MSSPICE run netlists/microspeaker-vented-opt.cir --meas "$t/t8.csv" --opt "$t/t8h.csv" -o /dev/null --digits 16 2> /dev/null
python3 - "$t/t8.csv" "$t/t8h.csv" <<'PY'
import csv, math, sys
start, opt = list(csv.DictReader(open(sys.argv[1])))
ap, lp, vb = float(opt["ap"]), float(opt["lp"]), float(opt["vb"])
assert 1e-3 <= ap <= 0.2 and 1e-3 <= lp <= 0.06 and 1e-6 <= vb <= 5e-6, (ap, lp, vb)
margin = 5e-6 - (vb + math.pi * ap * ap * lp)
# on the constraint: within xtol (1e-6) of its size, 5e-6 m^3
assert abs(margin) <= 1e-6 * 5e-6 and abs(float(opt["opt_c1"]) + margin) < 1e-15, (margin, opt["opt_c1"])
gain = float(opt["spl400"]) - float(start["spl400"])
assert gain > 3, gain
# no point of the search on the constraint (within its allowance) is better than the one reported
hist = [h for h in csv.DictReader(open(sys.argv[2])) if h["kind"] == "point"]
best = max(float(h["objective"]) for h in hist if float(h["c1"]) <= 1e-6 * 5e-6)
assert float(opt["spl400"]) >= best - 1e-6, (opt["spl400"], best)
assert abs(float(opt["spl400"]) - float(hist[-1]["objective"])) <= 1e-15 * abs(float(opt["spl400"])), "not the point SQP converged to"
print("Table 8, lumped: %+.2f dB at 400 Hz, volume margin %.3g m^3" % (gain, margin))
PY
# an optimum on an inequality constraint, the start near it: an RC low-pass's
# 1 kHz level is largest at the smallest time constant the constraint allows,
# r c = 0.1 ms, where it is 1/sqrt(1 + (2 pi 1k 0.1m)^2); the start is 0.2 %
# inside (r c = 0.1002 ms)
cat > "$t/rc.cir" <<'EOD'
RC low-pass: the largest 1 kHz level with a time constant of at least 0.1 ms, started near it
.param r=2k c=50.1n
V1 in 0 AC 1
R1 in out {r}
C1 out 0 {c}
.ac list 1k
.meas ac g FIND vm(out) AT=1k
.optimize sqp max g r=2k,100,10k c=50.1n,10n,1u
.constraint {1/(r*c)} <= 1e4
.end
EOD
$MSSPICE run "$t/rc.cir" --meas "$t/rc.csv" -o /dev/null --digits 16 2> /dev/null
python3 - "$t/rc.csv" <<'PY'
import csv, math, sys
start, opt = list(csv.DictReader(open(sys.argv[1])))
want = 1 / math.sqrt(1 + (2 * math.pi * 1e3 * 1e-4) ** 2)
r, c = float(opt["r"]), float(opt["c"])
assert abs(float(opt["g"]) / want - 1) < 1e-8, (opt["g"], want)
assert abs(1 / (r * c) / 1e4 - 1) <= 1e-6, r * c
print("RC: optimum %.10f on the constraint (r c = %.9g s), start %.10f" % (float(opt["g"]), r * c, float(start["g"])))
PY
# the FEA is solved once for the whole optimisation, not once per batch
# of evaluations (its iterations), even without the disk cache
cat > "$t/fea.cir" <<'EOD'
coarse FEA speaker in a vented box, optimised
.options validity=off vport=100
.param vb=3u ap=1.8m
.model dia shell63 (ncorr=0 nsec=2 ndome=2 nroll=4 ncoil=2 ncirc=16)
V1 1 0 AC 2
Re 1 2 7.76
YGYRATOR bl 2 0 m1 0 r=0.54
YZFEA zms m1 m2 model=dia
YTRANSFORMER sd m2 0 f b n={area(dia)}
YRADIATOR front f 0 a=6.2m
YCAVITY box b 0 v={vb}
YPORT duct b p r={ap} l=28m
YRADIATOR mouth p 0 a={ap}
.ac dec 10 100 10k
.print ac spl(front, mouth)
.meas ac s400 FIND spl(front, mouth) AT=400
.optimize sqp max s400 vb=3u,1u,5u ap=1.8m,1m,3m
.end
EOD
$MSSPICE run "$t/fea.cir" --no-cache --stats -o /dev/null 2> "$t/err"
grep -q '^msspice: [0-9]* variants, .* 1 FEA solves;' "$t/err" || { grep '^msspice' "$t/err"; exit 1; }
[ "$(grep -o '[0-9]* evaluations' "$t/err" | cut -d' ' -f1)" -gt 10 ]
# bad lines
bad() {   # $1: sed expression, $2: the message
    sed -e "s/METHOD/sqp/" -e "$1" "$t/q.cir" > "$t/bad.cir"
    st=0; $MSSPICE run "$t/bad.cir" -o /dev/null 2> "$t/err" || st=$?
    [ $st -eq 2 ] && grep -q "$2" "$t/err" || { echo "'$1': no '$2'"; cat "$t/err"; exit 1; }
}
bad 's/optimize sqp/optimize newton/' '.optimize needs a method: sqp, cobyla'
bad 's/ max q / q /' 'needs max or min, then the objective'
bad 's/a=0.5,0,5/a=0.5,0/' "variable 'a' needs START,LO,HI"
bad 's/a=0.5,0,5/a=6,0,5/' "variable 'a' needs LO < HI and its start between them"
bad 's/optimize sqp/optimize bobyqa/' 'method bobyqa takes no constraints'
bad 's/^\.constraint {a + b} <= 4/.constraint {a + b} 4/' '.constraint is written {EXPR} <= {EXPR}'
bad 's/b=0.5,0,5$/b=0.5,0,5 step=0.5/' 'step=0.5 is out of its range'
echo pass
