"""Each acoustic element's impedance against its closed form at a low, a mid
and a high frequency: a 1 A(=m^3/s) current source drives the element, so
v(a) is Z. The formulas are written out here independently of the C code."""
import cmath, math
from msrun import run_deck, column, Checks, j1

RHO, C = 1.21, 343.0
T = 20.0 + 273.15
ETA = 1.86e-5 * (T / 293.15) ** 0.7   # Beranek's shear viscosity of air
NU = ETA / RHO                          # kinematic viscosity of the deck's own air
ck = Checks()


def z_of(element, freqs, rho=RHO):
    deck = ("z\n.options rho=%g c=%g\nI1 0 a AC 1\n%s\n.ac list %s\n.print ac vr(a) vi(a)\n.end\n"
            % (rho, C, element, " ".join("%.17g" % f for f in freqs)))
    h, rows = run_deck(deck)
    return [complex(r[1], r[2]) for r in rows]


def check(name, element, freqs, formula, rtol=1e-9):
    for f, z in zip(freqs, z_of(element, freqs)):
        want = formula(2 * math.pi * f, f)
        ck.close("%s re @%g Hz" % (name, f), z.real, want.real, rtol=rtol, atol=1e-12 * abs(want))
        ck.close("%s im @%g Hz" % (name, f), z.imag, want.imag, rtol=rtol, atol=1e-12 * abs(want))


F = [20.0, 1000.0, 20000.0]
V = 3e-6
check("cavity", "YCAVITY c a 0 v=3e-6", F, lambda w, f: 1 / (1j * w * V / (RHO * C * C)))
check("cavity q", "YCAVITY c a 0 v=3e-6 q=20", F, lambda w, f: (1 + 1j / 20) / (1j * w * V / (RHO * C * C)))

r, l = 1.785e-3, 28e-3
S = math.pi * r * r
port = lambda k: (lambda w, f: RHO / S * math.sqrt(2 * w * NU) * (l / r + 2) + 1j * w * RHO * (l + k * r) / S)
check("port eq65-66", "YPORT p a 0 r=1.785m l=28m endcorr=0", F, port(0.0))
check("port default", "YPORT p a 0 r=1.785m l=28m", F, port(1.46))
# a deck's own density moves the kinematic viscosity: nu = eta/rho of that air
rho2 = 2 * RHO
for f, z in zip(F, z_of("YPORT p a 0 r=1.785m l=28m endcorr=0", F, rho2)):
    w = 2 * math.pi * f
    want = rho2 / S * math.sqrt(2 * w * ETA / rho2) * (l / r + 2)
    ck.close("port resistance, rho=%g, @%g Hz" % (rho2, f), z.real, want, rtol=1e-9)

# tube: Poiseuille below r sqrt(f) = 0.002, wide-tube above 0.01, linear in between
rt, lt = 0.2e-3, 5e-3
def tube(w, f):
    St, lp = math.pi * rt * rt, lt + 1.7 * rt
    r1, m1 = 8 * ETA * lt / (math.pi * rt ** 4), 4 * RHO * lp / (3 * St)
    r2, m2 = RHO / St * math.sqrt(2 * w * NU) * (lt / rt + 2), RHO * lp / St
    x = rt * math.sqrt(f)
    t = min(1.0, max(0.0, (x - 0.002) / 0.008))
    return (1 - t) * r1 + t * r2 + 1j * w * ((1 - t) * m1 + t * m2)
check("tube", "YTUBE t a 0 r=0.2m l=5m", [20.0, 400.0, 900.0, 5000.0], tube)
ck.true("tube regimes", 0.2e-3 * math.sqrt(20) < 0.002 and 0.2e-3 * math.sqrt(5000) > 0.01)

check("slit", "YSLIT s a 0 t=0.1m w=5m l=2m", F,
      lambda w, f: 12 * ETA * 2e-3 / (5e-3 * 1e-12) + 1j * w * 6 * RHO * 2e-3 / (5 * 5e-3 * 1e-4))

a, b, t, n = 0.4e-3, 2e-3, 0.3e-3, 12
check("perforate", "YPERFORATE h a 0 a=0.4m b=2m t=0.3m n=12", F,
      lambda w, f: RHO / (n * math.pi * a * a) * (math.sqrt(2 * w * NU) * (t / a + 2 * (1 - math.pi * a * a / (b * b)))
                                                  + 1j * w * (t + 1.7 * a * (1 - a / b))))
# screen: Table 1 values exactly at the tabulated meshes, interpolated between
for mesh, k in [(30, 5.67), (100, 9.10), (200, 24.6), (75, (5.88 + 9.10) / 2)]:
    check("screen %d" % mesh, "YSCREEN s a 0 mesh=%g s=1e-4" % mesh, [100.0], lambda w, f: k / 1e-4 + 0j)
check("screen r", "YSCREEN s a 0 r=5e5", [100.0], lambda w, f: 5e5 + 0j)

# radiators: Beranek's circuits (eq. 31-38, arranged as eq. 60)
ar = 6.2e-3
Sr = math.pi * ar * ar
def circuit(m1, r1, c1):
    def z(w, f):
        zc = 1 / (1j * w * c1)
        par = lambda x, y: x * y / (x + y)
        return par(1j * w * m1, RHO * C / Sr + par(r1, zc))
    return z
check("radiator baffle", "YRADIATOR r a 0 a=6.2m", F,
      circuit(8 * RHO / (3 * math.pi ** 2 * ar), 0.4410 * RHO * C / Sr, 5.94 * ar ** 3 / (RHO * C * C)))
check("radiator tube", "YRADIATOR r a 0 a=6.2m model=tube", F,
      circuit(0.6133 * RHO / (math.pi * ar), 0.5045 * RHO * C / Sr, 0.55 * math.pi ** 2 * ar ** 3 / (RHO * C * C)))
# the baffle circuit's limits: mass 8 rho/(3 pi^2 a) and R ~ rho w^2/(2 pi c) at low ka, rho c/S at high ka
zl = z_of("YRADIATOR r a 0 a=6.2m", [10.0])[0]
w = 2 * math.pi * 10
ck.close("baffle low-f mass", zl.imag / w, 8 * RHO / (3 * math.pi ** 2 * ar), rtol=1e-4)
ck.close("baffle low-f resistance", zl.real, RHO * w * w / (2 * math.pi * C), rtol=1e-3)
zh = z_of("YRADIATOR r a 0 a=6.2m", [2e6])[0]
ck.close("baffle high-f resistance", zh.real, RHO * C / Sr, rtol=1e-3)

# exact baffled piston with J1 and H1 from their power series (independent of the C code)
def h1(x):
    return math.fsum((-1) ** k * (x / 2) ** (2 * k + 2) / (math.gamma(k + 1.5) * math.gamma(k + 2.5)) for k in range(60))
def exact(w, f):
    ka = w / C * ar
    return RHO * C / Sr * (1 - j1(2 * ka) / ka + 1j * h1(2 * ka) / ka)
fx = [100.0, 2000.0, 8000.0, 16000.0, 24000.0]   # ka up to 2.7
check("radiator exact", "YRADIATOR r a 0 a=6.2m model=exact", fx, exact, rtol=1e-8)
# agreement where it should (ka << 1 and ka >> 1), the known deviation near ka = 2
zc = z_of("YRADIATOR r a 0 a=6.2m", fx + [2e6])
ze = z_of("YRADIATOR r a 0 a=6.2m model=exact", fx + [2e6])
ck.close("exact vs circuit, ka=0.011, reactance", ze[0].imag, zc[0].imag, rtol=0.01)
ck.close("exact vs circuit, ka=0.011, resistance", ze[0].real, zc[0].real, rtol=0.05)
ck.close("exact vs circuit, ka=230, resistance", ze[-1].real, zc[-1].real, rtol=0.01)
ck.true("exact resistance overshoots rho c/S near ka=2.7 (circuit does not)",
        ze[4].real > 1.05 * RHO * C / Sr and zc[4].real < RHO * C / Sr,
        "exact %g circuit %g rho c/S %g" % (ze[4].real, zc[4].real, RHO * C / Sr))

# waveguide: far end closed (U_b = 0): Z = -j Z0 cot(kl); far end open to ground: Z = j Z0 tan(kl)
Sw, lw = 1e-4, 0.1
Z0 = RHO * C / Sw
fw = [100.0, 857.5, 1500.0]
def wg(end):
    deck = ("w\n.options rho=%g c=%g\nI1 0 a AC 1\nYWAVEGUIDE w a 0 b 0 s=1e-4 l=0.1\n%s\n.ac list %s\n.print ac vr(a) vi(a)\n.end\n"
            % (RHO, C, end, " ".join(str(f) for f in fw)))
    h, rows = run_deck(deck)
    return [complex(r[1], r[2]) for r in rows]
for f, z in zip(fw, wg("R1 b 0 1e30")):
    k = 2 * math.pi * f / C
    ck.close("waveguide closed @%g" % f, z.imag, -Z0 / math.tan(k * lw), rtol=1e-6)
for f, z in zip(fw, wg("R1 b 0 1e-30")):
    k = 2 * math.pi * f / C
    ck.close("waveguide open @%g" % f, z.imag, Z0 * math.tan(k * lw), rtol=1e-6, atol=1e-6 * Z0)
ck.done()
