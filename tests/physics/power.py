"""The listening window lw(), the sound power level swl() and the
directivity index di(), against closed forms:
- a rigid piston in an infinite baffle driven by a flow U (a current
  source into YRADIATOR): its power is rho c |U|^2 R1(2ka)/(pi a^2) with
  R1(x) = 1 - 2 J1(x)/x (Rayleigh; the far-field integral of its
  directivity), and its directivity index 10 log10((ka)^2 / R1(2ka)) (3 dB
  as ka -> 0);
- a point source in full space (.options space=full): 0 dB;
- a YFRD with one file at the origin radiates alike in every direction:
  swl = spl + 10 log10(4 pi r^2 (20 uPa)^2 / (rho c 1 pW)), di = 0;
- lw() is the mean of the squared pressures at the nine CTA-2034 points,
  computed here from msspice's own spl() at those points;
- two YFRDs 0.2 m apart, in phase, fields of point sources: their power is
  2 (1 + sin(kd)/(kd)) times one's (4 times at low frequencies, twice well
  above): the interference the sum over the sphere must hold, in the far
  field (swl() without r=)."""
import math, os, tempfile
from msrun import run_deck, Checks, j1

RHO, C = 1.2, 343.0
ck = Checks()


A, U = 0.05, 1e-3
h, rows = run_deck("""piston
.options rho=%g c=%g
I1 0 a AC %g
YRADIATOR p a 0 a=%g model=exact
.ac list 100 500 1k 2k 4k 8k
.print ac swl(p, r=100) di(p, r=100) spl(p, r=100)
.end
""" % (RHO, C, U, A))
worst = [0, 0]
for row in rows:
    f = row[0]
    k = 2 * math.pi * f / C
    r1 = 1 - j1(2 * k * A) / (k * A)
    w = RHO * C * U * U * r1 / (math.pi * A * A)
    ck.close("piston %g Hz: swl" % f, row[1], 10 * math.log10(w / 1e-12), atol=0.01)
    ck.close("piston %g Hz: di" % f, row[2], 10 * math.log10((k * A) ** 2 / r1), atol=0.01)
    worst = [max(worst[0], abs(row[1] - 10 * math.log10(w / 1e-12))), max(worst[1], abs(row[2] - 10 * math.log10((k * A) ** 2 / r1)))]
print("baffled piston, ka 0.09 to 7.3: worst swl %.2e dB, di %.2e dB" % tuple(worst))

h, rows = run_deck("""point source, full space
.options rho=%g c=%g space=full
I1 0 a AC 1m
R1 a 0 1
.ac list 100 1k 10k
.print ac di(r1, r=10) di(r1, r=10, angle=150)
.end
""" % (RHO, C))
for row in rows:
    ck.close("point %g Hz: di" % row[0], row[1], 0.0, atol=1e-4)
    ck.close("point %g Hz: di behind" % row[0], row[2], 0.0, atol=1e-4)

tmp = tempfile.mkdtemp()
with open(os.path.join(tmp, "flat.frd"), "w") as f:
    for k in range(120): f.write("%.10g %.10g %.10g\n" % (10 * 2 ** (k / 10), 85 + 3 * math.sin(k / 7), -k))
dirs = [(0, 0), (10, 90), (10, -90), (10, 0), (-10, 0), (20, 0), (-20, 0), (30, 0), (-30, 0)]
prints = " ".join("spl(w, r=2, angle=%d, phi=%d)" % d for d in dirs)
h, rows = run_deck("""one file
.options rho=%g c=%g
V1 1 0 AC 2.83
R1 1 0 8
YFRD w 1 0 file=%s/flat.frd
YFRD w2 1 0 file=%s/flat.frd y=0.2
.ac list 20 50 200 1k 5k 15k
.print ac swl(w, r=2) di(w, r=2) spl(w, r=2) lw(w, r=2) lw(w, w2, r=2) swl(w, w2) %s swl(w)
.end
""" % (RHO, C, tmp, tmp, prints))
for row in rows:
    f = row[0]
    ck.close("YFRD %g Hz: swl" % f, row[1], row[3] + 10 * math.log10(4 * math.pi * 4 * 4e-10 / (RHO * C * 1e-12)), atol=1e-6)
    ck.close("YFRD %g Hz: di" % f, row[2], 0.0, atol=1e-6)
    mean = sum(10 ** (x / 10) for x in row[7:16]) / 9
    ck.close("YFRD %g Hz: lw" % f, row[4], 10 * math.log10(mean), atol=1e-9)
    kd = 2 * math.pi * f / C * 0.2
    ck.close("two YFRDs %g Hz: power" % f, row[6] - row[16], 10 * math.log10(2 * (1 + math.sin(kd) / kd)), atol=1e-3)
    ck.close("YFRD %g Hz: the far field's power is the power through r = 2" % f, row[16], row[1], atol=1e-6)
    print("two point sources 0.2 m apart, %g Hz: %.5f dB over one, exact %.5f" % (f, row[6] - row[16],
                                                                                  10 * math.log10(2 * (1 + math.sin(kd) / kd))))
ck.done()
