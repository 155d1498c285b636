"""The searches of .optimize on a deck whose optimum is known in closed form:
an RC low-pass, R1 in series, C1 to ground, whose -3.0103 dB corner is
f3 = 1/(2 pi R C) (|H| = 1/sqrt(1 + (f/f3)^2)).

- One objective, (f3/1 kHz - 1)^2 + (R1/1 kOhm - 1.5)^2: its minimum 0 at
  R1 = 1.5 kOhm, C1 = 1/(2 pi 1.5k 1k) = 106.103 nF; every population
  method (de, sade, cmaes, pso) and sqp must reach it.
- Two objectives, min f3 and min R1/1k, C1 within [10n, 200n]: for any R1
  the lowest f3 is at the largest C1, so the Pareto front is C1 = 200 nF,
  f3 = 1/(2 pi R1 200n); every point of the front msspice gives must lie
  on it, spread over R1's range.
- The front, the measures and the history are the same bytes at -j 1 and
  -j 2; another seed gives another search.
"""
import csv, math, os, subprocess, tempfile
from msrun import MSSPICE, Checks

ck = Checks()
DECK = """RC corner
.param r1=2k c1=50n
V1 in 0 ac 1
R1 in out {r1}
C1 out 0 {c1}
.ac dec 50 10 100k
.meas ac f3 WHEN vdb(out)=-3.010299957 FALL=1
%s
.print ac vdb(out)
.end
"""


def run(opt, *args):
    """the designs of --meas (header, rows) and the --opt history text"""
    with tempfile.TemporaryDirectory() as d:
        deck, meas, hist = (os.path.join(d, x) for x in ("d.cir", "m.csv", "h.csv"))
        with open(deck, "w") as f:
            f.write(DECK % opt)
        p = subprocess.run([MSSPICE, "run", deck, "--meas", meas, "--opt", hist, "-o", os.devnull, "--digits", "12",
                            *args], capture_output=True, text=True)
        if p.returncode:
            raise RuntimeError(p.stderr)
        rows = [r for r in csv.reader(open(meas)) if r and not r[0].startswith("#")]
        return rows[0], [[float(x) for x in r] for r in rows[1:]], open(meas).read() + open(hist).read()


R_OPT, C_OPT = 1500.0, 1 / (2 * math.pi * 1500 * 1000)
single = ".meas ac obj PARAM={(f3/1000-1)^2 + (r1/1000-1.5)^2}\n.optimize %s min obj r1=2k,500,5k c1=50n,10n,500n %s"
for method, extra, tol in (("de", "pop=20 gen=60", 1e-4), ("sade", "pop=20 gen=60", 1e-4), ("cmaes", "pop=20 gen=60", 1e-4),
                           ("pso", "pop=20 gen=60", 5e-4), ("sqp", "", 1e-5)):
    h, rows, _ = run(single % (method, extra))
    opt = dict(zip(h, rows[1]))
    ck.close("%s: R1 at the optimum" % method, opt["r1"], R_OPT, rtol=tol)
    ck.close("%s: C1 at the optimum" % method, opt["c1"], C_OPT, rtol=tol)
    ck.close("%s: the corner measured there" % method, opt["f3"], 1000, rtol=tol)
    ck.close("%s: the corner of the design's own R1 and C1" % method, opt["f3"], 1 / (2 * math.pi * opt["r1"] * opt["c1"]),
             rtol=1e-6)

pareto = ".meas ac rk PARAM={r1/1000}\n.optimize pareto min f3 rk r1=2k,500,5k c1=50n,10n,200n pop=24 gen=40 seed=%d"
h, rows, one = run(pareto % 7, "-j", "1")
_, _, two = run(pareto % 7, "-j", "2")
ck.true("pareto: the same bytes at -j 1 and -j 2", one == two)
_, _, other = run(pareto % 8)
ck.true("pareto: another seed, another search", one != other)
front = [dict(zip(h, r)) for r in rows[1:]]
worst = max(max(abs(d["c1"] / 200e-9 - 1), abs(d["f3"] * 2 * math.pi * d["r1"] * 200e-9 - 1)) for d in front)
ck.true("pareto: every point of the front on C1 = 200n, f3 = 1/(2 pi R1 C1) (worst %.3g)" % worst, worst < 0.02)
rs = sorted(d["r1"] for d in front)
ck.true("pareto: the front spread over R1 (%d points, %.4g to %.4g)" % (len(rs), rs[0], rs[-1]),
        len(rs) >= 10 and rs[0] < 700 and rs[-1] > 4000)
ck.true("pareto: the front in order of the first objective",
        all(a["f3"] <= b["f3"] for a, b in zip(front, front[1:])))
ck.done()
