"""Impulse and step responses (msspice run --impulse) of closed-form
systems, against their inverse Laplace transforms by residues at every
written sample, within 0.5 % of each response's peak:
- a series RLC low-pass (second order, Q = 0.707 at 1.59 kHz), its step
  rising to 1, the value at 0 Hz;
- a loudspeaker-like band-pass, a second-order high-pass (60 Hz) buffered
  into a second-order low-pass (3 kHz), whose step returns to 0;
- the pressure of a radiator whose flow a VCCS sets to 2 mS times a
  fourth-order low-pass voltage, at 1.5 m: p = j w rho U exp(-jkr)/(2 pi r),
  so the pressure's impulse is rho 2m/(2 pi r) times the derivative of the
  low-pass's impulse, r/c late, and its step the low-pass's impulse;
- a stepped deck writes one block a variant, each the separate run's.
The sweeps stop at 20 kHz, so that the grid (to 32 times that) and its
window are what the manual says they are, not a grid chosen for the test."""
import cmath, csv, io, math, os, subprocess, tempfile
from msrun import MSSPICE, Checks

ck = Checks()
RHO, C = 1.2, 343.0


def quad_poles(f0, q):
    w0 = 2 * math.pi * f0
    d = cmath.sqrt(1 - 4 * q * q)
    return [w0 * (-1 + d) / (2 * q), w0 * (-1 - d) / (2 * q)]


def residues(num, poles, t):
    """h(t) = sum over the simple poles p of num(p) e^{pt} / prod (p - q)."""
    if t < 0: return 0.0
    s = 0
    for i, p in enumerate(poles):
        den = 1
        for j, q in enumerate(poles):
            if j != i: den *= p - q
        s += num(p) / den * cmath.exp(p * t)
    return s.real


def run(deck, extra=()):
    d = tempfile.mkdtemp()
    path, imp = os.path.join(d, "d.cir"), os.path.join(d, "imp.csv")
    with open(path, "w") as f: f.write(deck)
    p = subprocess.run([MSSPICE, "run", path, "--digits", "15", "--impulse", imp, "-o", os.devnull, *extra],
                       capture_output=True, text=True)
    if p.returncode: raise RuntimeError(p.stderr)
    r = list(csv.reader(open(imp)))
    return r[0], [[float(x) for x in row] for row in r[1:]], p.stderr


def against(what, h, rows, col, ref):
    j = h.index(col)
    peak = max(abs(ref(r[0])) for r in rows)
    err = max(abs(r[j] - ref(r[0])) for r in rows)
    ck.true("%s: %s within 0.5 %% of its peak" % (what, col), err <= 5e-3 * peak, "(%.3g %% of %.6g)" % (100 * err / peak, peak))
    print("%s: %s error %.4f %% of the peak %.6g" % (what, col, 100 * err / peak, peak))
    return err / peak


# 1: RLC low-pass, output across C
L, Cc = 1e-3, 10e-6
R = math.sqrt(2 * L / Cc) * 1.0   # Q = sqrt(L/C)/R = 0.707
w0 = 1 / math.sqrt(L * Cc)
P1 = quad_poles(w0 / (2 * math.pi), math.sqrt(L / Cc) / R)
h, rows, err = run("""low-pass
V1 1 0 AC 1
R1 1 2 %.15g
L1 2 3 %.15g
C1 3 0 %.15g
.ac dec 20 10 20k
.print ac vdb(3) vp(3)
.end
""" % (R, L, Cc))
ck.true("low-pass: one quantity, v(3)", h == ["time", "impulse(v(3))", "step(v(3))"], str(h))
against("low-pass", h, rows, "impulse(v(3))", lambda t: residues(lambda p: w0 * w0, P1, t))
against("low-pass", h, rows, "step(v(3))", lambda t: 0 if t < 0 else 1 + residues(lambda p: w0 * w0 / p, P1, t))
ck.close("low-pass: the step's final value is v(3) at 0 Hz", rows[-1][2], 1.0, atol=1e-6)
dt = rows[1][0] - rows[0][0]
ck.close("low-pass: the written step, 4/F with F = 32 x 20 kHz up to a power of two of df = 5 Hz",
         dt, 4 / (5 * 131072), rtol=1e-9)
ck.close("low-pass: the period starts at -T/8, T = 1/df", rows[0][0], -1 / (8 * 5.0), rtol=1e-9)

# 2: band-pass: HP2 (series C, L shunt, R) buffered into LP2
f1, q1, f2, q2 = 60.0, 0.7, 3000.0, 0.8
L1 = 10e-3
C1 = 1 / ((2 * math.pi * f1) ** 2 * L1)
R1 = math.sqrt(L1 / C1) / q1
L2 = 1e-3
C2 = 1 / ((2 * math.pi * f2) ** 2 * L2)
R2 = math.sqrt(L2 / C2) / q2
P2 = quad_poles(f1, q1) + quad_poles(f2, q2)
w2 = 2 * math.pi * f2
deck = """band-pass
V1 1 0 AC 1
R1 1 2 %.15g
C1 2 3 %.15g
L1 3 0 %.15g
E1 4 0 3 0 1
R2 4 5 %.15g
L2 5 6 %.15g
C2 6 0 %.15g
.ac dec 20 10 20k
.print ac vdb(6) vp(6) vm(3)
.end
""" % (R1, C1, L1, R2, L2, C2)
h, rows, err = run(deck)
ck.true("band-pass: v(6) and v(3), once each", h == ["time", "impulse(v(6))", "step(v(6))", "impulse(v(3))", "step(v(3))"],
        str(h))
against("band-pass", h, rows, "impulse(v(6))", lambda t: residues(lambda p: p * p * w2 * w2, P2, t))
against("band-pass", h, rows, "step(v(6))", lambda t: residues(lambda p: p * w2 * w2, P2, t))
ck.close("band-pass: the step's final value, 0 at 0 Hz", rows[-1][2], 0.0, atol=1e-6)

# 3: the pressure of a radiator whose flow follows a fourth-order low-pass
fa, qa, fb, qb, GM, RR = 800.0, 0.7, 2500.0, 1.0, 2e-3, 1.5
La, Lb = 10e-3, 1e-3
Ca, Cb = 1 / ((2 * math.pi * fa) ** 2 * La), 1 / ((2 * math.pi * fb) ** 2 * Lb)
Ra, Rb = math.sqrt(La / Ca) / qa, math.sqrt(Lb / Cb) / qb
P3 = quad_poles(fa, qa) + quad_poles(fb, qb)
K = (2 * math.pi * fa) ** 2 * (2 * math.pi * fb) ** 2
TAU = RR / C
deck = """radiated pressure
.options rho=%g c=%g
V1 1 0 AC 1
R1 1 2 %.15g
L1 2 3 %.15g
C1 3 0 %.15g
E1 4 0 3 0 1
R2 4 5 %.15g
L2 5 6 %.15g
C2 6 0 %.15g
G1 0 r 6 0 %g
YRADIATOR rad r 0 a=0.05
.ac dec 20 10 20k
.print ac spl(rad, r=%g) splp(rad, r=%g)
.end
""" % (RHO, C, Ra, La, Ca, Rb, Lb, Cb, GM, RR, RR)
h, rows, err = run(deck)
col = "spl(rad,r=%g)" % RR
ck.true("pressure: spl as its pressure", h == ["time", "impulse(%s)" % col, "step(%s)" % col], str(h))
scale = RHO * GM / (2 * math.pi * RR)
against("pressure", h, rows, "impulse(%s)" % col, lambda t: scale * residues(lambda p: K * p, P3, t - TAU))
against("pressure", h, rows, "step(%s)" % col, lambda t: scale * residues(lambda p: K, P3, t - TAU))

# 4: a stepped deck: one block a variant, each its -D run's
deck = """stepped
.param rs=14
V1 1 0 AC 1
R1 1 2 {rs}
L1 2 3 1m
C1 3 0 10u
.step param rs list 10 20
.ac dec 10 10 20k
.print ac vm(3)
.end
"""
h, rows, err = run(deck)
ck.true("stepped: the stepped parameter first", h[:2] == ["rs", "time"], str(h))
blocks = {}
for r in rows: blocks.setdefault(r[0], []).append(r[1:])
ck.true("stepped: two blocks", sorted(blocks) == [10.0, 20.0], str(sorted(blocks)))
for v in (10, 20):
    h1, one, _ = run(deck.replace(".step param rs list 10 20\n", ""), ("-D", "rs=%d" % v))
    ck.true("stepped: block rs=%d is the -D run's" % v, blocks.get(float(v)) == one)
ck.done()
