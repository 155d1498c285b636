"""The measurements of netlists/two-way-frd.cir, made from a physical model:
each driver a rigid cap on a rigid sphere (the exact series of Rayleigh and
Morse & Ingard: p = -j rho c sum u_n P_n(cos t) h_n(kr)/h_n'(ka), u_n the
cap velocity's Legendre coefficients, h_n the outgoing spherical Hankel
functions), the cap's velocity from a moving-coil driver in a sealed
chamber (Thiele-Small, the air load in the moving mass):
  u = Bl V / ((Re + jw Le) Zm + Bl^2),  Zm = Rms + jw Mms + (1/Cms + Sd^2/Cab)/(jw),
  Z = Re + jw Le + Bl^2/Zm.
Written as a measurement program exports them: 2.83 V, 1 m from the cap's
centre, 10 Hz to 24 kHz at 1/24 octave, the time of flight of the 1 m
removed (t = 0 at the measurement distance, as REW and ARTA export), the
horizontal polar set every 10 degrees from 0 to 180 (the model is
axisymmetric: the vertical set would be the same), named as VituixCAD
names them for the woofer ("woofer hor 30.frd") and as ARTA does for the
tweeter ("tweeter_030.frd"); the impedances as .zma, REW's style.
Run it from this folder: python3 make-data.py (the shipped files are its output)."""
import cmath, math

RHO, C = 1.2, 343.0
R_SPHERE = 0.15   # the enclosure, m


def legendre(nmax, x):
    p = [1.0, x]
    for n in range(1, nmax):
        p.append(((2 * n + 1) * x * p[n] - n * p[n - 1]) / (n + 1))
    return p


def hankel2(nmax, x):
    """h_n^(2)(x) = j_n - j y_n, n = 0 .. nmax, by the upward recurrence (stable: y_n dominates)."""
    j0, y0 = math.sin(x) / x, -math.cos(x) / x
    j1, y1 = math.sin(x) / x ** 2 - math.cos(x) / x, -math.cos(x) / x ** 2 - math.sin(x) / x
    h = [complex(j0, -y0), complex(j1, -y1)]
    for n in range(1, nmax):
        h.append((2 * n + 1) / x * h[n] - h[n - 1])
    return h


def cap_pressure(f, u0, sd, points):
    """Pressure at points (r, t: from the sphere's centre and its pole) of a cap of area sd moving at u0."""
    k = 2 * math.pi * f / C
    ca = 1 - sd / (2 * math.pi * R_SPHERE ** 2)   # cos of the cap's half angle
    alpha = math.acos(ca)
    nmax = int(max(40, 1.5 * k * R_SPHERE + 40, 4 / alpha))
    pa = legendre(nmax + 1, ca)
    un = [u0 * (1 - ca) / 2] + [u0 / 2 * (pa[n - 1] - pa[n + 1]) for n in range(1, nmax + 1)]
    ha = hankel2(nmax + 1, k * R_SPHERE)
    dha = [-ha[1]] + [ha[n - 1] - (n + 1) / (k * R_SPHERE) * ha[n] for n in range(1, nmax + 1)]
    out = []
    for r, t in points:
        hr = hankel2(nmax + 1, k * r)
        pt = legendre(nmax + 1, math.cos(t))
        out.append(-1j * RHO * C * sum(un[n] * hr[n] / dha[n] * pt[n] for n in range(nmax + 1)))
    return out


def driver(f, d):
    w = 2 * math.pi * f
    cab = d["vb"] / (RHO * C * C)
    zm = d["rms"] + 1j * w * d["mms"] + (1 / d["cms"] + d["sd"] ** 2 / cab) / (1j * w)
    ze = d["re"] + 1j * w * d["le"]
    return d["bl"] * 2.83 / (ze * zm + d["bl"] ** 2), ze + d["bl"] ** 2 / zm


WOOFER = dict(re=5.6, le=0.45e-3, bl=6.8, mms=15.8e-3, cms=0.95e-3, rms=1.05, sd=math.pi * 0.065 ** 2, vb=11e-3)
TWEETER = dict(re=4.7, le=0.05e-3, bl=3.2, mms=0.42e-3, cms=0.16e-3, rms=0.6, sd=math.pi * 0.013 ** 2, vb=8e-6)
ANGLES = list(range(0, 181, 10))
FREQS = [10 * 2 ** (k / 24) for k in range(int(24 * math.log2(24000 / 10)) + 1)]


def measure(name, d, fname):
    # the measurement points: 1 m from the cap's centre (the pole), at each angle about it
    pts = []
    for a in ANGLES:
        t = math.radians(a)
        x, z = math.sin(t), R_SPHERE + math.cos(t)
        pts.append((math.hypot(x, z), math.atan2(x, z)))
    rows = {a: [] for a in ANGLES}
    zrows = []
    for f in FREQS:
        u0, z = driver(f, d)
        ps = cap_pressure(f, u0, d["sd"], pts)
        k = 2 * math.pi * f / C
        for a, p in zip(ANGLES, ps):
            p *= cmath.exp(1j * k * 1.0)   # the time of flight of the 1 m removed
            rows[a].append((f, 20 * math.log10(abs(p) / 20e-6), math.degrees(cmath.phase(p))))
        zrows.append((f, abs(z), math.degrees(cmath.phase(z))))
    for a in ANGLES:
        with open(fname(a), "w") as fo:
            fo.write("* %s, %d degrees, 2.83 V at 1 m (a cap on a sphere of %g m: make-data.py)\n" % (name, a, R_SPHERE))
            fo.write("* Freq(Hz) SPL(dB) Phase(degrees)\n")
            for f, m, ph in rows[a]: fo.write("%.3f %.3f %.2f\n" % (f, m, ph))
    with open(name + ".zma", "w") as fo:
        fo.write("* %s impedance (make-data.py)\n* Freq(Hz) Impedance(Ohm) Phase(degrees)\n" % name)
        for f, m, ph in zrows: fo.write("%.3f %.4f %.3f\n" % (f, m, ph))


measure("woofer", WOOFER, lambda a: "woofer hor %d.frd" % a)
measure("tweeter", TWEETER, lambda a: "tweeter_%03d.frd" % a)
