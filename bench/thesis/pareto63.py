"""Table 5's weighted optima of eq. 63 on a pareto search's history.

Usage: /usr/bin/python3 bench/thesis/pareto63.py ALL.csv
(ALL.csv: msspice run netlists/microspeaker-pareto.cir --opt ALL.csv).
Eq. 63 as netlists/microspeaker-taguchi.cir writes it: each measure
relative to the reference design (the deck's own, the history's first row),
cost = -w1 df0 + w2 df1 + w3 dSPL - w4 dSTD, maximised. For each of Table 5's
four weight sets the best feasible evaluation, its measures and its rank in
the search's own non-dominated sort, and a rank recomputed here (a maximum
of a positively weighted sum is never dominated: rank 1 both ways), then
the front's extent (rank 1) in each measure."""
import csv
import sys

from eq63 import WEIGHTS, dominates

rows = [r for r in csv.DictReader(open(sys.argv[1]))]
keys = ("f0", "f1", "spl_mean", "spl_std")
ref = [float(rows[0][k]) for k in keys]
feas = [r for r in rows if r["feasible"] == "1"]
val = [[float(r[k]) for k in keys] for r in feas]
sense = (-1, 1, 1, -1)   # f0 and STD are minimised


def dominated(v):
    g = [-s * x for s, x in zip(sense, v)]
    return any(dominates([-s * x for s, x in zip(sense, w)], g) for w in val)


print("| weights | Mmd (mg) | Cms (mm/N) | V (cm^3) | f0 (Hz) | f1 (Hz) | SPL-bar (dB) | STD (dB) | cost | rank |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
r0 = rows[0]
print("| reference (the deck) | %.2f | %.3f | %.3f | %.1f | %.0f | %.2f | %.3f | 0 | %s |" % (
    float(r0["mmd"]) * 1e6, float(r0["cms"]) * 1e3, float(r0["vbc"]) * 1e6, *ref, r0["rank"]))
for name, w in WEIGHTS.items():
    cost = [sum(s * wi * (x - x0) / x0 for s, wi, x, x0 in zip(sense, w, v, ref)) for v in val]
    i = max(range(len(val)), key=lambda k: cost[k])
    r = feas[i]
    assert r["rank"] == "1" and not dominated(val[i]), r
    print("| %s | %.2f | %.3f | %.3f | %.1f | %.0f | %.2f | %.3f | %.4f | %s |" % (
        name, float(r["mmd"]) * 1e6, float(r["cms"]) * 1e3, float(r["vbc"]) * 1e6, *val[i], cost[i], r["rank"]))
front = [v for r, v in zip(feas, val) if r["rank"] == "1"]
print("\nfront: %d of %d feasible evaluations (of %d); extent:" % (len(front), len(feas), len(rows)))
for k, name in enumerate(keys):
    print("  %s %.4g .. %.4g" % (name, min(v[k] for v in front), max(v[k] for v in front)))
