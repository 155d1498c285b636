"""Crossovers on measured drivers (YFRD + YTABLE) against an independent
nodal model written here.

A woofer and a tweeter are closed-form minimum-phase systems: each one's
impedance (a coil, Re + jw Le, and its motional resonance) and its pressure
response at 2.83 V and 1 m (products of first- and second-order sections).
The test writes them as .frd and .zma files (1/48 octave, 10 digits, in the
REW and the ARTA styles), and a second- and a fourth-order crossover
(Linkwitz-Riley, the tweeter inverted in the second order) drives them.
Here the network is solved by nodal analysis at every frequency with the
drivers' exact impedances; each driver's pressure is its exact response
times its terminal voltage over 2.83 V, carried from 1 m on its axis to the
listening point along its own path (the tweeter 15 cm above the woofer and
12 mm behind it): p = H V/2.83 (1/d) exp(-jk(d - 1)). The sum, on the axis
at 2 m and at 30 degrees horizontally and vertically, must equal msspice's
spl() and splp() within 0.01 dB and 0.1 degree."""
import cmath, math, os, tempfile
from msrun import run_deck, column, Checks

C = 343.0
ck = Checks()
tmp = tempfile.mkdtemp()


def section2(f, f0, q, kind):
    s = 1j * f / f0
    den = s * s + s / q + 1
    return s * s / den if kind == "hp" else 1 / den


def section1(f, f0, kind):
    s = 1j * f / f0
    return s / (1 + s) if kind == "hp" else 1 / (1 + s)


def driver_z(f, re, le, fs, qms, qes):
    res = re * qms / qes
    return re + 2j * math.pi * f * le + res / (1 + 1j * qms * (f / fs - fs / f))


WOOFER = dict(re=5.8, le=0.55e-3, fs=42.0, qms=3.5, qes=0.42)
TWEETER = dict(re=4.7, le=0.06e-3, fs=780.0, qms=2.2, qes=1.3)


def h_woofer(f):
    return 10 ** (88 / 20) * 20e-6 * section2(f, 55, 0.75, "hp") * section1(f, 2500, "lp") * section2(f, 5200, 1.3, "lp")


def h_tweeter(f):
    return 10 ** (91 / 20) * 20e-6 * section2(f, 950, 0.85, "hp") * section1(f, 30000, "lp")


def grid(lo, hi, per_oct):
    f, out = lo, []
    while f <= hi * (1 + 1e-9):
        out.append(f)
        f *= 2 ** (1 / per_oct)
    return out


def write(path, fs, values, style):
    with open(path, "w") as fo:
        if style == "rew":
            fo.write("* Measurement data measured by a closed form\n* Freq(Hz) SPL(dB) Phase(degrees)\n")
            for f, (m, p) in zip(fs, values):
                fo.write("%.10g %.10g %.10g\n" % (f, m, p))
        else:   # ARTA in a locale with decimal commas
            fo.write("Freq (Hz);Mag;Phase (deg)\n")
            for f, (m, p) in zip(fs, values):
                fo.write(("%.10g;%.10g;%.10g\n" % (f, m, p)).replace(".", ","))


fs = grid(10, 40000, 48)
for name, h, zp, style in (("woofer", h_woofer, WOOFER, "rew"), ("tweeter", h_tweeter, TWEETER, "arta")):
    write(os.path.join(tmp, name + ".frd"), fs,
          [(20 * math.log10(abs(h(f)) / 20e-6), math.degrees(cmath.phase(h(f)))) for f in fs], style)
    write(os.path.join(tmp, name + ".zma"), fs,
          [(abs(driver_z(f, **zp)), math.degrees(cmath.phase(driver_z(f, **zp)))) for f in fs], style)


def solve(nodes, elems, src, vsrc):
    """Nodal analysis: elems (a, b, Z) between named nodes ('0' ground,
    src the source's node at vsrc); the voltages of the other nodes."""
    idx = {n: i for i, n in enumerate(nodes)}
    n = len(nodes)
    A = [[0j] * n for _ in range(n)]
    b = [0j] * n
    for (p, q, z) in elems:
        y = 1 / z
        for u, v in ((p, q), (q, p)):
            if u in idx:
                A[idx[u]][idx[u]] += y
                if v in idx: A[idx[u]][idx[v]] -= y
                elif v == src: b[idx[u]] += y * vsrc
    for c in range(n):   # Gaussian elimination, partial pivoting
        piv = max(range(c, n), key=lambda r: abs(A[r][c]))
        A[c], A[piv] = A[piv], A[c]
        b[c], b[piv] = b[piv], b[c]
        for r in range(c + 1, n):
            m = A[r][c] / A[c][c]
            for k in range(c, n): A[r][k] -= m * A[c][k]
            b[r] -= m * b[c]
    x = [0j] * n
    for r in range(n - 1, -1, -1):
        x[r] = (b[r] - sum(A[r][k] * x[k] for k in range(r + 1, n))) / A[r][r]
    return {nd: x[idx[nd]] for nd in nodes}


# crossover values for 8 ohm at 2.2 kHz, as the textbooks give them for a resistive load (the
# drivers' own impedances make the real filters): LR2 L = R/(pi fc), C = 1/(4 pi fc R); LR4's ladder
FC, R0 = 2200.0, 8.0
LR2 = dict(L=R0 / (math.pi * FC), C=1 / (4 * math.pi * FC * R0))
LR4 = dict(L1=0.2984 * R0 / FC, C1=0.1132 / (R0 * FC), L2=0.0995 * R0 / FC, C2=0.3316 / (R0 * FC))
TX, TY, TZ = 0.0, 0.15, -0.012


def networks(f, order):
    s = 2j * math.pi * f
    zw, zt = driver_z(f, **WOOFER), driver_z(f, **TWEETER)
    if order == 2:
        v = LR2
        elems = [("in", "w", s * v["L"]), ("w", "0", 1 / (s * v["C"])), ("w", "0", zw),
                 ("in", "t", 1 / (s * v["C"])), ("t", "0", s * v["L"]), ("t", "0", zt)]
        nodes = ["w", "t"]
    else:
        v = LR4
        elems = [("in", "w1", s * v["L1"]), ("w1", "0", 1 / (s * v["C1"])), ("w1", "w", s * v["L2"]),
                 ("w", "0", 1 / (s * v["C2"])), ("w", "0", zw),
                 ("in", "t1", 1 / (s * v["C1"])), ("t1", "0", s * v["L1"]), ("t1", "t", 1 / (s * v["C2"])),
                 ("t", "0", s * v["L2"]), ("t", "0", zt)]
        nodes = ["w1", "w", "t1", "t"]
    return solve(nodes, elems, "in", 2.83)


def pressure(f, vw, vt, at):
    k = 2 * math.pi * f / C
    p = 0
    for h, v, c in ((h_woofer(f), vw, (0, 0, 0)), (h_tweeter(f), vt, (TX, TY, TZ))):
        d = math.dist(at, c)
        p += h * v / 2.83 * (1 / d) * cmath.exp(-1j * k * (d - 1))
    return p


def point(r, ang, phi):
    th, ph = math.radians(ang), math.radians(phi)
    return (r * math.sin(th) * math.cos(ph), r * math.sin(th) * math.sin(ph), r * math.cos(th))


LISTEN = [(0, 0), (30, 0), (30, 90), (-30, 90)]
for order in (2, 4):
    pol = -1 if order == 2 else 1   # LR2: the tweeter's wires reversed
    if order == 2:
        net = """Lw in w {L}
Cw w 0 {C}
Ct in t {C}
Lt t 0 {L}
""".format(**LR2)
        tnodes = ("0", "t") if pol < 0 else ("t", "0")
    else:
        net = """L1 in w1 {L1}
C1 w1 0 {C1}
L2 w1 w {L2}
C2 w 0 {C2}
C3 in t1 {C1}
L3 t1 0 {L1}
C4 t1 t {C2}
L4 t 0 {L2}
""".format(**LR4)
        tnodes = ("t", "0")
    prints = " ".join("spl(wf,tf,r=2,angle=%d,phi=%d) splp(wf,tf,r=2,angle=%d,phi=%d)" % (a, p, a, p) for a, p in LISTEN)
    deck = """two-way, order {order}
.options c={c}
V1 in 0 AC 2.83
{net}YTABLE zw w 0 file={tmp}/woofer.zma
YTABLE zt t 0 file={tmp}/tweeter.zma
YFRD wf w 0 file={tmp}/woofer.frd
YFRD tf {t1} {t2} file={tmp}/tweeter.frd x={tx} y={ty} z={tz}
.ac dec 25 20 20k
.print ac v(w) v(t) {prints}
.end
""".format(order=order, c=C, net=net, tmp=tmp, t1=tnodes[0], t2=tnodes[1], tx=TX, ty=TY, tz=TZ, prints=prints)
    h, rows = run_deck(deck)
    worst_db = worst_deg = 0
    for row in rows:
        f = row[0]
        v = networks(f, order)
        vw, vt = v["w"], pol * v["t"]
        ck.close("order %d, %g Hz: v(w)" % (order, f), abs(complex(row[1], row[2]) - v["w"]), 0, atol=1e-6 * abs(v["w"]))
        for j, (a, ph) in enumerate(LISTEN):
            p = pressure(f, vw, vt, point(2.0, a, ph))
            want_db, want_deg = 20 * math.log10(abs(p) / 20e-6), math.degrees(cmath.phase(p))
            got_db, got_deg = row[5 + 2 * j], row[6 + 2 * j]
            dd = (got_deg - want_deg + 180) % 360 - 180
            worst_db, worst_deg = max(worst_db, abs(got_db - want_db)), max(worst_deg, abs(dd))
            ck.close("order %d, %g Hz, angle %d phi %d: spl" % (order, f, a, ph), got_db, want_db, atol=0.01)
            ck.close("order %d, %g Hz, angle %d phi %d: splp" % (order, f, a, ph), dd, 0, atol=0.1)
    print("order %d: %d frequencies x %d directions, worst %.2e dB, %.2e deg" % (order, len(rows), len(LISTEN),
                                                                                  worst_db, worst_deg))
ck.done()
