#!/bin/sh
# Eq. 63's front on the FEA model (netlists/microspeaker-fea-pareto.cir) on a
# coarse diaphragm and a short search: the reported front is non-dominated by
# every feasible evaluation (checked here by its own sort, with the history's
# full digits), the history's rank 1 is the non-dominated set, each front
# point's measures are those of the deck run alone at that design (-D, no
# search), and bench/thesis/front63.py, which places designs against the
# front, accepts the result and places a design that a front point dominates
# as dominated (eps < 0) and the front points themselves as non-dominated.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
PY=/usr/bin/python3
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
export MSSPICE_CACHE="$t/cache"
coarse() {
    sed -e 's/ncorr=0)/ncorr=0 nsec=2 ndome=2 nroll=4 ncoil=2 ncirc=16)/' -e 's/^\.ac lin 2009 20 20k/.ac lin 400 20 20k/' \
        -e 's/^\.options rho=1.21 c=343$/.options rho=1.21 c=343 validity=off/' "$@"
}
coarse -e 's/pop=32 gen=10/pop=8 gen=3/' netlists/microspeaker-fea-pareto.cir > "$t/p.cir"
grep -q 'pop=8 gen=3$' "$t/p.cir" && grep -q 'nsec=2' "$t/p.cir"
$MSSPICE run "$t/p.cir" -j 2 --opt "$t/all.csv" --meas "$t/front.csv" -o /dev/null --digits 16 2> "$t/err"
grep -q 'note: .optimize pareto: 32 evaluations (3 generations of 8)' "$t/err"
coarse -e '/^\.optimize/d' -e '/^\.constraint/d' netlists/microspeaker-fea-pareto.cir > "$t/one.cir"
# the front's first and last points run alone
for d in 3 $(wc -l < "$t/front.csv"); do
    set -- $(awk -F, -v n=$d 'NR == n {print $2, $3, $4, $5}' "$t/front.csv")
    $MSSPICE run "$t/one.cir" -D hd=$1 -D hr=$2 -D dd=$3 -D tt=$4 --meas "$t/one$d.csv" -o /dev/null --digits 16 2> /dev/null
done
$PY - "$t" <<'PY'
import csv, sys
import numpy as np
t = sys.argv[1]
h = list(csv.DictReader(open(t + "/all.csv")))
front = list(csv.DictReader(open(t + "/front.csv")))
assert len(h) == 32 and len(front) >= 2
feas = [r for r in h if r["feasible"] == "1"]
F = np.array([[float(r["f0"]), -float(r["spl_mean"]), float(r["spl_std"])] for r in feas])   # minimised
X = np.array([[float(r[k]) for k in ("hd", "hr", "dd", "tt")] for r in feas])
dom = lambda p: ((F <= p).all(axis=1) & (F < p).any(axis=1))
for r in front[1:]:
    x = np.array([float(r[k]) for k in ("hd", "hr", "dd", "tt")])
    same = np.flatnonzero((np.abs(X - x) <= 1e-12 * np.abs(x)).all(axis=1))
    assert len(same), r
    assert not dom(F[same[0]]).any(), ("dominated", r)
for i, r in enumerate(feas):
    assert (r["rank"] == "1") == (not dom(F[i]).any()), (i, r["rank"])
# the deck alone at a front point gives the search's measures
for d in (3, len(front) + 1):
    one = list(csv.DictReader(open("%s/one%d.csv" % (t, d))))[0]
    r = front[d - 2]
    for k in ("f0", "f1", "spl_mean", "spl_std"):
        assert abs(float(one[k]) - float(r[k])) <= 1e-9 * abs(float(r[k])), (k, one[k], r[k])   # the variables at 16 digits
# a design a front point dominates: another design with the first point's measures 10 Hz and 0.1 dB worse
r = front[1]
with open(t + "/placed.csv", "w") as f:
    f.write("label,hd,hr,dd,tt,f0,f1,spl_mean,spl_std\n")
    f.write("worse,%.16g,%s,%s,%s,%.16g,%s,%.16g,%.16g\n" % (float(r["hd"]) * 1.001, r["hr"], r["dd"], r["tt"], float(r["f0"]) + 10,
            r["f1"], float(r["spl_mean"]) - 0.1, float(r["spl_std"]) + 0.1))
print("FEA front: %d points, none dominated by any of %d evaluations" % (len(front) - 1, len(feas)))
PY
$PY bench/thesis/front63.py "$t/all.csv" "$t/front.csv" "$t/placed.csv" > "$t/out"
grep -q 'none dominated by any evaluation' "$t/out"
grep '^| worse ' "$t/out" | awk -F'|' '{exit !($11 + 0 >= 1 && $12 + 0 < 0)}'
echo pass
