"""Eq. 63's front on the FEA model and Table 6's optima against it.

Usage: /usr/bin/python3 bench/thesis/front63.py ALL.csv FRONT.csv [PLACED.csv]
ALL.csv and FRONT.csv: msspice run netlists/microspeaker-fea-pareto.cir
--opt ALL.csv --meas FRONT.csv (every evaluation; the start and the front).
PLACED.csv: the measures of designs to place on the front (the deck without
its .optimize line, one row a design, with its hd, hr, dd, tt and a label
column), as bench/thesis/run.sh fea-pareto writes it.

The objectives are min f0, max SPL-bar, min STD. The script checks the
front itself (no feasible evaluation dominates a front point; the history's
rank 1 is exactly the non-dominated set), prints its extent, and for each
placed design whether an evaluation dominates it and by how much: the
additive epsilon indicator over the evaluations, eps = min over evaluations
e of max over objectives k of (e_k - p_k)/range_k (each objective minimised,
range_k the front's extent), negative where some evaluation is better in
every objective by at least |eps| of the front's extent, positive where the
design is non-dominated (eps is then how far every evaluation stays from
dominating it), and how many of the front's points the design itself
dominates (a design no evaluation reached). Then eq. 63 with Table 5's weights, against the start
(Table 3's design, the reference), maximised over the front's points (f1
from FRONT.csv), beside each placed design's cost."""
import csv
import sys

from eq63 import WEIGHTS, dominates

OBJ = ("f0", "spl_mean", "spl_std")
SENSE = (1, -1, 1)            # minimised after the sign
UNIT = ("Hz", "dB", "dB")
MEAS = ("f0", "f1", "spl_mean", "spl_std")


def table(path):
    with open(path) as f:
        return [r for r in csv.DictReader(line for line in f if line.strip() and not line.startswith("#"))]


def key(r):
    return [s * float(r[k]) for s, k in zip(SENSE, OBJ)]


def cost(r, ref, w):
    """Eq. 63 as netlists/microspeaker-taguchi.cir writes it."""
    d = [(float(r[k]) - float(ref[k])) / float(ref[k]) for k in MEAS]
    return -d[0] * w[0] + d[1] * w[1] + d[2] * w[2] - d[3] * w[3]


def dims(r):
    return "%.4f | %.4f | %.4f | %.2f" % (float(r["hd"]) * 1e3, float(r["hr"]) * 1e3, float(r["dd"]) * 1e3,
                                          float(r["tt"]) * 1e6)


hist = table(sys.argv[1])
feas = [r for r in hist if r["feasible"] == "1"]
F = [key(r) for r in feas]
meas = table(sys.argv[2])
start, front = meas[0], meas[1:]
placed = table(sys.argv[3]) if len(sys.argv) > 3 else []

# the front: no feasible evaluation dominates a point of it (its own evaluation's full digits: the
# --meas file's are rounded); rank 1 is exactly the non-dominated set
VARS = ("hd", "hr", "dd", "tt")


def evaluation(r):
    x = [float(r[k]) for k in VARS]
    same = [h for h in feas if all(abs(float(h[k]) - v) <= 1e-8 * abs(v) for k, v in zip(VARS, x))]
    assert same, ("a front point is no evaluation of the history", r)
    return same[0]


for r in front:
    p = key(evaluation(r))
    assert not any(dominates(q, p) for q in F), ("a front point is dominated", r)
nondom = [not any(dominates(q, p) for q in F) for p in F]
assert [r["rank"] == "1" for r in feas] == nondom, "the history's rank 1 is not the non-dominated set"
lo = [min(key(r)[k] for r in front) for k in range(3)]
hi = [max(key(r)[k] for r in front) for k in range(3)]
span = [b - a for a, b in zip(lo, hi)]
print("evaluations %d, feasible %d, non-dominated %d; front %d points, none dominated by any evaluation" % (
    len(hist), len(feas), sum(nondom), len(front)))
for k, name in enumerate(OBJ):
    a, b = sorted((SENSE[k] * lo[k], SENSE[k] * hi[k]))
    print("  %s %.4g .. %.4g %s" % (name, a, b, UNIT[k]))
print("  f1 %.5g .. %.5g Hz" % (min(float(r["f1"]) for r in front), max(float(r["f1"]) for r in front)))


def place(r):
    """eps and the dominating count over the evaluations other than the design itself."""
    p, x = key(r), [float(r[k]) for k in VARS]
    other = [i for i, h in enumerate(feas) if any(abs(float(h[k]) - v) > 1e-8 * abs(v) for k, v in zip(VARS, x))]
    eps, best = min((max((F[i][k] - p[k]) / span[k] for k in range(3)), i) for i in other)
    ndom = sum(dominates(F[i], p) for i in other)
    q = feas[best]
    diff = ", ".join("%s %+.4g %s" % (n, float(q[n]) - float(r[n]), u) for n, u in zip(OBJ, UNIT))
    beats = sum(dominates(p, key(evaluation(f))) for f in front)
    return eps, ndom, beats, q, diff


print("\n| design | H (mm) | h (mm) | d (mm) | t (um) | f0 (Hz) | f1 (Hz) | SPL-bar (dB) | STD (dB) | "
      "dominated by | eps | nearest evaluation (its measures minus the design's) | front points it dominates |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|")
for r in [dict(start, label="start (Table 3)")] + placed:
    eps, ndom, beats, q, diff = place(r)
    print("| %s | %s | %.1f | %.0f | %.2f | %.3f | %d | %+.3f | %s | %d |" % (
        r["label"], dims(r), float(r["f0"]), float(r["f1"]), float(r["spl_mean"]), float(r["spl_std"]),
        ndom, eps, diff, beats))

print("\n| weights | best front point: H, h, d, t | f0 (Hz) | f1 (Hz) | SPL-bar (dB) | STD (dB) | cost | "
      + " | ".join("cost of %s" % r["label"] for r in placed) + " |")
print("|---|---|---:|---:|---:|---:|---:|" + "---:|" * len(placed))
for name, w in WEIGHTS.items():
    b = max(front, key=lambda r: cost(r, start, w))
    print("| %s | %s | %.1f | %.0f | %.2f | %.3f | %.4f | %s |" % (
        name, dims(b).replace(" |", ","), float(b["f0"]), float(b["f1"]), float(b["spl_mean"]), float(b["spl_std"]),
        cost(b, start, w), " | ".join("%.4f" % cost(r, start, w) for r in placed)))
