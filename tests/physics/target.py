"""Target curves, the DEV/DEVMAX measures and .optimize against a target.

A first-order crossover on two drivers whose measured responses are flat
(90 dB at 2.83 V, 1 m, phase 0) and whose impedances are 8 ohm: the woofer
behind a series L, the tweeter behind a series C of 10 uF. The pressures
sum to V (1/(1 + s L/R) + s R C/(1 + s R C)) / 2.83 of the one response:
flat, exactly, when L = R^2 C (0.64 mH), and otherwise not. So
- DEV against a flat 90 dB target, computed here by the trapezoid over
  ln f of the deviation squared at the sweep's points, is msspice's for
  the start L and for a weighted band;
- DEVMAX is the largest deviation;
- .optimize sqp min of DEV from L = 0.2 mH reaches L = 0.64 mH (1e-4) and
  DEV ~ 0; the E12 post-step reports 0.68 mH, the nearest E12 value, and
  its DEV as computed here;
- a target from a file (a tilted curve, REW style) is interpolated as a
  natural cubic spline over ln f: at the file's points exactly."""
import cmath, math, os, subprocess, tempfile, csv, io
from msrun import MSSPICE, run_deck, Checks

ck = Checks()
tmp = tempfile.mkdtemp()
R, CT, FLAT = 8.0, 10e-6, 90.0
for name in ("w", "t"):
    with open(os.path.join(tmp, name + ".frd"), "w") as f:
        f.write("* flat\n")
        for k in range(200): f.write("%.10g %g 0\n" % (10 * 2 ** (k / 16), FLAT))
    with open(os.path.join(tmp, name + ".zma"), "w") as f:
        for k in range(200): f.write("%.10g %g 0\n" % (10 * 2 ** (k / 16), R))
with open(os.path.join(tmp, "tilt.txt"), "w") as f:
    f.write("* Freq(Hz) SPL(dB)\n")
    for k in range(40): f.write("%.10g %.10g\n" % (20 * 2 ** (k / 4), 92 - 0.5 * k / 4))


def level(f, L, c=CT):
    s = 2j * math.pi * f
    v = 1 / (1 + s * L / R) + s * R * c / (1 + s * R * c)
    return FLAT + 20 * math.log10(abs(v))


def dev(fs, L, w=lambda f: 1.0, target=lambda f: FLAT):
    num = den = 0
    for a, b in zip(fs, fs[1:]):
        du = math.log(b / a)
        da, db = level(a, L) - target(a), level(b, L) - target(b)
        num += 0.5 * (w(a) * da * da + w(b) * db * db) * du
        den += 0.5 * (w(a) + w(b)) * du
    return math.sqrt(num / den)


DECK = """first-order crossover, flat drivers
.param lw=0.2m
V1 in 0 AC 2.83
Lw in w {{lw}}
Ct in t {ct}
YTABLE zw w 0 file={tmp}/w.zma
YTABLE zt t 0 file={tmp}/t.zma
YFRD wf w 0 file={tmp}/w.frd
YFRD tf t 0 file={tmp}/t.frd
.target flat {flat}
.target tilt file={tmp}/tilt.txt
.ac dec 20 100 10k
.print ac spl(wf, tf)
.meas ac d DEV spl(wf, tf) TARGET=flat FROM=200 TO=5k
.meas ac dw DEV spl(wf, tf) TARGET=flat FROM=200 TO=5k WEIGHT={{1 + (freq > 1k)}}
.meas ac dm DEVMAX spl(wf, tf) TARGET=flat FROM=200 TO=5k
.meas ac dt DEV spl(wf, tf) TARGET=tilt FROM=200 TO=5k
{opt}.end
"""


def meas(deck, extra=()):
    d = tempfile.mkdtemp()
    p = os.path.join(d, "d.cir")
    with open(p, "w") as f: f.write(deck)
    r = subprocess.run([MSSPICE, "run", p, "--digits", "16", "--meas", "-", *extra], capture_output=True, text=True)
    if r.returncode: raise RuntimeError(r.stderr)
    rows = list(csv.DictReader(io.StringIO(r.stdout)))
    return [{k: float(v) for k, v in row.items()} for row in rows], r.stderr


h, rows = run_deck(DECK.format(ct=CT, tmp=tmp, flat=FLAT, opt=""))
fs = [r[0] for r in rows]
for r in rows:
    ck.close("level at %g Hz" % r[0], r[1], level(r[0], 0.2e-3), atol=1e-9)
band = [f for f in fs if 200 <= f <= 5000]
m, _ = meas(DECK.format(ct=CT, tmp=tmp, flat=FLAT, opt=""))
ck.close("DEV at the start", m[0]["d"], dev(band, 0.2e-3), rtol=1e-9)
ck.close("DEV, weighted", m[0]["dw"], dev(band, 0.2e-3, w=lambda f: 1 + (f > 1000)), rtol=1e-9)
ck.close("DEVMAX", m[0]["dm"], max(abs(level(f, 0.2e-3) - FLAT) for f in band), rtol=1e-9)
tilt = lambda f: 92 - 0.5 * math.log2(f / 20)   # the file's line, which its spline follows exactly
ck.close("DEV against a file's target", m[0]["dt"], dev(band, 0.2e-3, target=tilt), rtol=1e-7)

opt = ".optimize sqp min d lw=0.2m,0.1m,3m,E12\n"
m, err = meas(DECK.format(ct=CT, tmp=tmp, flat=FLAT, opt=opt))
ck.true("three designs: start, optimum, series", [r["design"] for r in m] == [0, 1, 2], str(m))
LOPT = R * R * CT
ck.close("optimum L = R^2 C", m[1]["lw"], LOPT, rtol=1e-4)
ck.close("DEV at the optimum", m[1]["d"], 0, atol=1e-3)
ck.close("E12 value of the optimum", m[2]["lw"], 0.68e-3, rtol=1e-12)
ck.close("DEV with the E12 value", m[2]["d"], dev(band, 0.68e-3), rtol=1e-9)
print("optimum L %.6g H (R^2 C = %.6g), DEV %.3g dB; E12 %.6g H, DEV %.4f dB" % (m[1]["lw"], LOPT, m[1]["d"], m[2]["lw"], m[2]["d"]))
ck.true("the post-step's note", "the nearest series values, design 2: lw = 0.00068 (E12; optimum 0.00064" in err, err)
ck.done()
