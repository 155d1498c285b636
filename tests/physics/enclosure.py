"""Radiators on enclosures (.model enclosure, YRADIATOR enclosure=) against
closed forms written here, independently of field/:

- Caps on a rigid sphere (Morse & Ingard, Theoretical Acoustics 7.2;
  Rayleigh, Theory of Sound 328). A cap of half-angle alpha about the axis
  c moving with normal velocity u = U/S (S = 2 pi R^2 (1 - cos alpha), U its
  volume velocity): with the cap's indicator expanded in Legendre
  polynomials, u(mu) = u sum (2n+1)/2 I_n P_n(mu), I_n = integral of P_n
  from cos alpha to 1 = (P_{n-1} - P_{n+1})(cos alpha)/(2n+1), and the
  outgoing solution of jw rho v = -dp/dr,
      p(r, mu) = -j rho c sum u_n P_n(mu) h_n(kr)/h_n'(kR)   (h_n = j_n - j y_n),
  the mean pressure over cap i per unit flow of cap j (Funk-Hecke) is
      Z_ij = -j rho c 2 pi R^2/(S_i S_j) sum (2n+1)/2 I_n^i I_n^j P_n(c_i.c_j) h_n(kR)/h_n'(kR).
  h_n by the ratios q_n = h_n/h_{n-1} (q_0 = j; q_{n+1} = (2n+1)/x - 1/q_n,
  the forward recurrence, stable for the outgoing function), h_n'/h_n =
  1/q_n - (n+1)/x. Checked: the self and mutual impedances (the voltage
  across each radiator driven by current sources: v_i = sum_j Z_ij U_j, so
  the mutual terms in the circuit too), the pressure on and off the axis,
  in both planes, the power Re(U^H Z U) and the directivity index from the
  far field (h_n(kr) -> j^{n+1} e^{-jkr}/(kr)).
- The baffle step: a small cap on a large sphere radiates into 4 pi at low
  frequencies (jw rho U/(4 pi d), d from the centre) and into 2 pi at high
  ones (jw rho U/(2 pi r), r from the pole): 6.02 dB.
- A pulsating sphere read from a Gmsh file (mesh=, every facet in the
  radiator's physical surface), by the BEM: Z = rho c/(4 pi R^2) jkR/(1 + jkR)
  within 3 % (a 1280-facet icosphere whose volume is the sphere's).
- A box by the BEM and by the edge model: at 30 Hz, far away, a point
  source in full space (within 0.1 dB); the two models on the axis between
  400 Hz and 1 kHz within 1 dB of each other; the BEM's power from its
  impedance matrix against the pressure integrated over a sphere of 3 m
  (within 0.1 dB)."""
import cmath, math, os, tempfile
from msrun import run_deck, column, Checks, icosphere, write_msh

RHO, C = 1.2, 343.0
ck = Checks()


def legendre(mu, nmax):
    p = [1.0, mu]
    for n in range(1, nmax):
        p.append(((2 * n + 1) * mu * p[n] - n * p[n - 1]) / (n + 1))
    return p


def cap_i(alpha, nmax):
    c = math.cos(alpha)
    p = legendre(c, nmax + 1)
    return [1 - c] + [(p[n - 1] - p[n + 1]) / (2 * n + 1) for n in range(1, nmax)]


def hratios(x, nmax):
    """h_n(x)/h_n'(x) and q_n = h_n/h_{n-1}, n = 0 .. nmax-1."""
    q, hd, qn = [], [], 1j
    for n in range(nmax):
        if n > 0:
            qn = (2 * n - 1) / x - 1 / qn
        q.append(qn)
        hd.append(1 / (1 / qn - (n + 1) / x))
    return hd, q


def z_caps(R, alpha, axes, f, nmax=20000):
    k = 2 * math.pi * f / C
    hd, _ = hratios(k * R, nmax)
    S = [2 * math.pi * R * R * (1 - math.cos(a)) for a in alpha]
    I = [cap_i(a, nmax) for a in alpha]
    n = len(alpha)
    Z = [[0j] * n for _ in range(n)]
    for i in range(n):
        for j in range(n):
            g = sum(axes[i][c] * axes[j][c] for c in range(3))
            P = legendre(g, nmax)
            s = sum((2 * m + 1) / 2 * I[i][m] * I[j][m] * P[m] * hd[m] for m in range(nmax))
            Z[i][j] = -1j * RHO * C * 2 * math.pi * R * R / (S[i] * S[j]) * s
    return Z


def p_cap(R, alpha, axis, f, point, nmax=3000):
    """Pressure per unit flow at point (pole frame: the centre at (0, 0, -R))."""
    k = 2 * math.pi * f / C
    d = [point[0], point[1], point[2] + R]
    r = math.sqrt(sum(x * x for x in d))
    mu = sum(d[c] * axis[c] for c in range(3)) / r
    hdR, qR = hratios(k * R, nmax)
    _, qr = hratios(k * r, nmax)
    P, I = legendre(mu, nmax), cap_i(alpha, nmax)
    S = 2 * math.pi * R * R * (1 - math.cos(alpha))
    g, s = R / r * cmath.exp(-1j * k * (r - R)), 0j
    for m in range(nmax):
        if m > 0:
            g *= qr[m] / qR[m]
        t = (2 * m + 1) / 2 * I[m] * P[m] * hdR[m] * g
        s += t
        if m > k * r + 40 and abs(t) < 1e-17 * abs(s):
            break
    return -1j * RHO * C / S * s


def far_cap(R, alpha, axis, f, direction, nmax=3000):
    """|r p| as r -> infinity per unit flow."""
    k = 2 * math.pi * f / C
    x = k * R
    hd, q = hratios(x, nmax)
    P, I = legendre(sum(direction[c] * axis[c] for c in range(3)), nmax), cap_i(alpha, nmax)
    S = 2 * math.pi * R * R * (1 - math.cos(alpha))
    inv_h, s = 1 / (1j * cmath.exp(-1j * x) / x), 0j
    for m in range(nmax):
        if m > 0:
            inv_h /= q[m]
        t = (2 * m + 1) / 2 * I[m] * P[m] * hd[m] * inv_h * 1j ** (m + 1)
        s += t
        if m > x + 40 and abs(t) < 1e-17 * abs(s):
            break
    return abs(-1j * RHO * C / (k * S) * s)


def spl(p):
    return 20 * math.log10(abs(p) / 20e-6)


def point(r, ang, phi):
    t, p = math.radians(ang), math.radians(phi)
    return [r * math.sin(t) * math.cos(p), r * math.sin(t) * math.sin(p), r * math.cos(t)]


# ---- two caps on a sphere: a woofer at the front pole, a tweeter on the right
R, AW, AT = 0.1, 0.05, 0.02
alpha = [math.asin(AW / R), math.asin(AT / R)]
axes = [[0, 0, 1], [1, 0, 0]]
dirs = [(0, 0), (60, 0), (120, 0), (180, 0), (60, 90), (90, 180)]
prints = " ".join("spl(w, r=1.5, angle=%d, phi=%d) splp(w, r=1.5, angle=%d, phi=%d) spl(t, w, r=1.5, angle=%d, phi=%d)"
                  % (a, p, a, p, a, p) for a, p in dirs)
freqs = [100, 1000, 3000]
deck = """two caps on a sphere
.options rho=%g c=%g
.model ball enclosure (shape=sphere r=%g)
I1 0 1 ac 1
I2 0 2 ac 0
YRADIATOR w 1 0 a=%g enclosure=ball
YRADIATOR t 2 0 a=%g enclosure=ball face=right
.ac list %s
.print ac vr(1) vi(1) vr(2) vi(2) swl(w) di(w) di(w, angle=90) %s
.end
""" % (RHO, C, R, AW, AT, " ".join(map(str, freqs)), prints)
h, rows = run_deck(deck)
worst = [0, 0, 0]
for row in rows:
    f = row[0]
    Z = z_caps(R, alpha, axes, f)
    v1, v2 = complex(row[1], row[2]), complex(row[3], row[4])
    ck.close("sphere %g Hz: Z11" % f, abs(v1 - Z[0][0]), 0, atol=1e-7 * abs(Z[0][0]))
    ck.close("sphere %g Hz: Z21" % f, abs(v2 - Z[1][0]), 0, atol=1e-7 * abs(Z[0][0]))
    worst[0] = max(worst[0], abs(v1 - Z[0][0]) / abs(Z[0][0]), abs(v2 - Z[1][0]) / abs(Z[0][0]))
    w = Z[0][0].real
    ck.close("sphere %g Hz: swl" % f, row[5], 10 * math.log10(w / 1e-12), atol=1e-7)
    for c, ang in ((6, 0), (7, 90)):
        F = far_cap(R, alpha[0], axes[0], f, point(1, ang, 0))
        ck.close("sphere %g Hz: di at %d" % (f, ang), row[c], 10 * math.log10(4 * math.pi * F * F / (RHO * C * w)),
                 atol=1e-7)
    for q, (a, p) in enumerate(dirs):
        x = point(1.5, a, p)
        pw, pt = p_cap(R, alpha[0], axes[0], f, x), p_cap(R, alpha[1], axes[1], f, x)
        got = row[8 + 3 * q: 11 + 3 * q]
        ck.close("sphere %g Hz: spl(w) at %d/%d" % (f, a, p), got[0], spl(pw), atol=1e-7)
        dph = (got[1] - math.degrees(cmath.phase(pw)) + 180) % 360 - 180
        ck.close("sphere %g Hz: splp(w) at %d/%d" % (f, a, p), dph, 0, atol=1e-6)
        ck.close("sphere %g Hz: spl(t, w) at %d/%d, t at rest" % (f, a, p), got[2], spl(pw), atol=1e-7)
        worst[1] = max(worst[1], abs(got[0] - spl(pw)))
        worst[2] = max(worst[2], abs(dph))
print("caps on a sphere, kR 0.18 to 5.5: worst Z %.1e (of |Z11|), spl %.1e dB, phase %.1e deg" % tuple(worst))

# both driven: each one's voltage holds the other's flow through Z12, the fields add
h, rows = run_deck(deck.replace("I2 0 2 ac 0", "I2 0 2 ac 0.5 30"))
for row in rows:
    f = row[0]
    Z = z_caps(R, alpha, axes, f)
    u2 = 0.5 * cmath.exp(1j * math.radians(30))
    v1 = complex(row[1], row[2])
    ck.close("sphere %g Hz: v1 = Z11 + Z12 U2" % f, abs(v1 - (Z[0][0] + Z[0][1] * u2)), 0, atol=1e-7 * abs(Z[0][0]))
    w = (Z[0][0] + Z[0][1] * u2 + (Z[1][0] + Z[1][1] * u2) * u2.conjugate()).real
    for q, (a, p) in enumerate(dirs):
        x = point(1.5, a, p)
        both = p_cap(R, alpha[0], axes[0], f, x) + u2 * p_cap(R, alpha[1], axes[1], f, x)
        ck.close("sphere %g Hz: spl(t, w) at %d/%d" % (f, a, p), row[10 + 3 * q], spl(both), atol=1e-7)

# ---- a polar family: the angle and the plane stepped, {expressions} of r=, angle=, phi=
h, rows = run_deck("""polar family
.options rho=%g c=%g
.param ang=0 dist=1.5
.model ball enclosure (shape=sphere r=%g)
I1 0 1 ac 1
YRADIATOR w 1 0 a=%g enclosure=ball
.step param ang list -170 -95 -30 0 45 120 180
.ac list 300 2000
.print ac spl(w, r={dist}, angle={ang}, phi={ang/2 + 10}) lw(w, r={dist + ang/1000 + 0.5})
.end
""" % (RHO, C, R, AW))
for row in rows:
    a, f = row[0], row[1]
    pw = p_cap(R, alpha[0], axes[0], f, point(1.5, a, a / 2 + 10))
    ck.close("polar family %g Hz at %g degrees" % (f, a), row[2], spl(pw), atol=1e-7)
    rl = 1.5 + a / 1000 + 0.5
    e2 = sum(abs(p_cap(R, alpha[0], axes[0], f, point(rl, t, ph))) ** 2
             for t, ph in ((0, 0), (10, 90), (-10, 90), (10, 0), (-10, 0), (20, 0), (-20, 0), (30, 0), (-30, 0)))
    ck.close("polar family %g Hz: lw at r = %g" % (f, rl), row[3], spl(math.sqrt(e2 / 9)), atol=1e-7)

# ---- the baffle step: a 5 mm cap on a sphere of 1 m, heard 500 m from the pole
# (the dipole term of the sphere's scattering, 1.5 R/r in phase with the
# monopole, is 0.026 dB at 2 Hz there)
R2, A2, RL = 1.0, 0.005, 500.0
h, rows = run_deck("""baffle step
.options rho=%g c=%g
.model ball enclosure (shape=sphere r=%g)
I1 0 1 ac 1m
YRADIATOR w 1 0 a=%g enclosure=ball
.ac list 2 10000
.print ac spl(w, r=%g)
.end
""" % (RHO, C, R2, A2, RL))
full, half = [], []
for f, got in rows:
    w = 2 * math.pi * f
    ref = spl(1e-3 * p_cap(R2, math.asin(A2 / R2), [0, 0, 1], f, [0, 0, RL]))
    ck.close("baffle step %g Hz: series" % f, got, ref, atol=1e-6)
    full.append(got - spl(1e-3 * RHO * w / (4 * math.pi * (RL + R2))))
    half.append(got - spl(1e-3 * RHO * w / (2 * math.pi * RL)))
ck.close("baffle step: 4 pi at 2 Hz (kR = 0.037)", full[0], 0, atol=0.05)
ck.close("baffle step: 2 pi at 10 kHz (kR = 183)", half[1], 0, atol=0.1)
ck.close("baffle step: 6.02 dB", rows[1][1] - rows[0][1] - 20 * math.log10(5000) + 20 * math.log10((RL + R2) / RL), 6.02,
         atol=0.1)
print("baffle step: %.3f dB off full space at 2 Hz, %.3f dB off half space at 10 kHz" % (full[0], half[1]))

# ---- a pulsating sphere from a Gmsh file, by the BEM


v, f = icosphere(3)
vol = 0
for a, b, c in f:   # the polyhedron's volume, to give it the sphere's
    p, q, s = v[a], v[b], v[c]
    vol += (p[0] * (q[1] * s[2] - q[2] * s[1]) - p[1] * (q[0] * s[2] - q[2] * s[0]) + p[2] * (q[0] * s[1] - q[1] * s[0])) / 6
R3 = 0.1
scale = R3 * (4 * math.pi / 3 / vol) ** (1 / 3)
tmp = tempfile.mkdtemp()
write_msh(os.path.join(tmp, "ball.msh"), ["skin"], [(p[0] * scale, p[1] * scale, p[2] * scale - R3) for p in v], f)
h, rows = run_deck("""pulsating sphere, Gmsh
.options rho=%g c=%g
.model ball enclosure (mesh=%s/ball.msh)
I1 0 1 ac 1
YRADIATOR s 1 0 a=%g enclosure=ball face=skin
.ac list 100 300 546
.print ac vr(1) vi(1)
.end
""" % (RHO, C, tmp, 2 * R3))
worst = 0
for row in rows:
    kr = 2 * math.pi * row[0] / C * R3
    z = RHO * C / (4 * math.pi * R3 * R3) * 1j * kr / (1 + 1j * kr)
    e = abs(complex(row[1], row[2]) - z) / abs(z)
    worst = max(worst, e)
    ck.close("pulsating sphere (mesh) kR = %.2f: Z" % kr, e, 0, atol=0.03)
print("pulsating sphere from a Gmsh file, kR 0.18 to 1: worst |Z - Z_exact| %.2f %%" % (100 * worst))

# ---- a box: BEM and edge model
box = """box
.options rho=%g c=%g
.model cab enclosure (shape=box w=0.2 h=0.3 d=0.25)
.model cabe enclosure (shape=box w=0.2 h=0.3 d=0.25 solver=edge)
I1 0 1 ac 1m
YRADIATOR w 1 0 a=0.05 enclosure=cab y=0.05
I2 0 2 ac 1m
YRADIATOR e 2 0 a=0.05 enclosure=cabe y=0.05
.ac list 30 400 600 800 1000
.print ac spl(w, r=50) spl(w, r=2) spl(e, r=2) swl(w) swl(w, r=3)
.end
""" % (RHO, C)
h, rows = run_deck(box)
d = math.sqrt(50 ** 2 + 0.05 ** 2)
ck.close("box 30 Hz: a point source in full space", rows[0][1], spl(1e-3 * RHO * 2 * math.pi * 30 / (4 * math.pi * d)),
         atol=0.1)
worst = 0
for row in rows[1:]:
    worst = max(worst, abs(row[2] - row[3]))
    ck.close("box %g Hz: BEM against the edge model on the axis" % row[0], row[2], row[3], atol=1.0)
for row in rows:
    ck.close("box %g Hz: power from Z against the pressure over a sphere" % row[0], row[4], row[5], atol=0.1)
print("box 0.2 x 0.3 x 0.25 m, 400 Hz to 1 kHz: BEM and edge model within %.2f dB on the axis" % worst)

ck.done()
