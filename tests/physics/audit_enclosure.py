"""Radiators on enclosures as the man page places them, against references
written here without msspice's field code:

- The face frames of a box (front: x right, y up; back: x toward -x;
  right: x toward -z; left: x toward +z; top and bottom: x toward +x, y
  toward -z on the top and +z on the bottom): on a cube, a radiator at the
  same (x, y) of any face is the front's one turned by the rotation that
  takes the front's (x, y, normal) axes to that face's, about the cube's
  centre, so it must sound at the turned listening point as the front's
  does at the original one (r, angle, phi of the turned point computed
  here), within the BEM meshes' difference; on a cylinder, x= turned a
  quarter about the axis is y=, and the front turned half a turn about y
  is the back.
- A small box far below its size's wavelength: full space's monopole of
  the radiator's flow, in front and behind, and its radiation resistance
  rho c k^2/(4 pi).
- Caps on a rigid sphere on its top, right and back faces, two of them of
  opposite polarity, against Morse & Ingard's series of a cap (Theoretical
  Acoustics 7.2): u_n = U0/2 (P_{n-1} - P_{n+1})(cos a0) of the cap's
  normal velocity U0 = U/S, p = -j rho c sum u_n P_n(cos theta)
  h_n(kr)/h_n'(kR), h_n = j_n - j y_n, at listening points measured from
  the front pole (the sphere's centre at (0, 0, -R)); the voltage across a
  current-driven cap is its mean pressure, the self term by the series and
  the mutual ones by Gauss quadrature of the series over the cap.
- The same cap as the physical surface of a Gmsh sphere of planar
  triangles written here (mesh=, face=cone), solved by the BEM, against
  the series (the polyhedron's error: 0.1 dB, 3 % in the impedance).
- The edge model (solver=edge): above the baffle step on the axis within
  1 dB of the BEM; zero behind the box (inside its outline seen from
  behind), not zero beside it; the first-order step at the plane of the
  front face that msspice-netlist(5) states (about 2 dB at 100 Hz, 0.6 dB
  at 1 kHz for its 0.4 by 0.5 m front at 2 m), and smooth elsewhere.
"""
import cmath, math, os, tempfile
from msrun import run_deck, Checks

RHO, C = 1.2, 343.0
ck = Checks()


# ---- small vector helpers (the suite's python has no numpy) ------------------

def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(a):
    return math.sqrt(dot(a, a))


def add(a, b, s=1.0):
    return [x + s * y for x, y in zip(a, b)]


def scale(a, s):
    return [s * x for x in a]


def linspace(a, b, n):
    return [a + (b - a) * i / (n - 1) for i in range(n)]


def leggauss(n):
    """Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n)"""
    xs, ws = [], []
    for i in range(n):
        x = math.cos(math.pi * (i + 0.75) / (n + 0.5))
        for _ in range(100):
            p0, p1 = 1.0, x
            for k in range(2, n + 1):
                p0, p1 = p1, ((2 * k - 1) * x * p1 - (k - 1) * p0) / k
            dp = n * (x * p1 - p0) / (x * x - 1)
            dx = p1 / dp
            x -= dx
            if abs(dx) < 1e-15:
                break
        xs.append(x)
        ws.append(2 / ((1 - x * x) * dp * dp))
    return xs, ws


# ---- the sphere's series ---------------------------------------------------

def legendre(n, x):
    p = [0.0] * (n + 2)
    p[0], p[1] = 1.0, x
    for k in range(1, n + 1):
        p[k + 1] = ((2 * k + 1) * x * p[k] - k * p[k - 1]) / (k + 1)
    return p


def log_hankel(n, x):
    """log h_n(x) (outgoing, h = j - j y) for 0..n and the ratios h_n/h_{n-1}."""
    h0 = 1j * cmath.exp(-1j * x) / x
    h1 = (math.sin(x) / x**2 - math.cos(x) / x) - 1j * (-math.cos(x) / x**2 - math.sin(x) / x)
    lg = [0j] * (n + 1)
    q = [0j] * (n + 1)
    lg[0] = cmath.log(h0)
    q[1] = h1 / h0
    lg[1] = lg[0] + cmath.log(q[1])
    for k in range(1, n):
        q[k + 1] = (2 * k + 1) / x - 1 / q[k]
        lg[k + 1] = lg[k] + cmath.log(q[k + 1])
    return lg, q


def cap_coef(f, R, a, N=400):
    """A_n h_n(kR) of a cap of rim radius a per unit flow."""
    k = 2 * math.pi * f / C
    x0 = math.sqrt(1 - (a / R) ** 2)
    u0 = 1 / (2 * math.pi * R**2 * (1 - x0))
    pc = legendre(N + 1, x0)
    un = [u0 / 2 * ((1.0 if n == 0 else pc[n - 1]) - pc[n + 1]) for n in range(N + 1)]
    lg, q = log_hankel(N, k * R)
    dl = [(1 / q[n] if n else 0) - (n + 1) / (k * R) for n in range(N + 1)]
    dl[0] = -q[1]                       # h_0' = -h_1
    return [-1j * RHO * C * u / d for u, d in zip(un, dl)], lg


def cap_p(f, R, a, axis, x):
    """the pressure at x (from the centre) per unit flow of the cap about axis."""
    A, lgR = cap_coef(f, R, a)
    N = len(A) - 1
    r = norm(x)
    lg, _ = log_hankel(N, 2 * math.pi * f / C * r)
    P = legendre(N, dot(x, axis) / r)
    return sum(A[n] * cmath.exp(lg[n] - lgR[n]) * P[n] for n in range(N + 1))


def cap_mean_p(f, R, a_src, ax_src, a_rx, ax_rx, nq=40):
    """the mean pressure over cap rx per unit flow of cap src (Gauss quadrature of the series on the surface)."""
    A, _ = cap_coef(f, R, a_src)
    N = len(A) - 1
    e1 = cross(ax_rx, [0.3, 0.5, 0.7])
    e1 = scale(e1, 1 / norm(e1))
    e2 = cross(ax_rx, e1)
    t0 = math.asin(a_rx / R)
    xg, wg = leggauss(nq)
    tot = area = 0
    for x, w in zip(xg, wg):
        t, w = (x + 1) / 2 * t0, w * t0 / 2
        for j in range(2 * nq):
            ph = j * math.pi / nq
            nrm = add(scale(ax_rx, math.cos(t)), add(scale(e1, math.sin(t) * math.cos(ph)), e2, math.sin(t) * math.sin(ph)))
            dA = math.sin(t) * w
            P = legendre(N, dot(nrm, ax_src))
            tot += sum(A[n] * P[n] for n in range(N + 1)) * dA
            area += dA
    return tot / area


def spl(p):
    return 20 * math.log10(abs(p) / 2e-5)


def point(R, d, th, ph=0.0):
    """a listening point (from the front pole) as seen from the sphere's centre"""
    th, ph = math.radians(th), math.radians(ph)
    return [d * math.sin(th) * math.cos(ph), d * math.sin(th) * math.sin(ph), d * math.cos(th) + R]


# ---- 1. the face frames of a cube ---------------------------------------------

W = 0.2
CENTRE = [0, 0, -W / 2]
FACES = {"front": ((1, 0, 0), (0, 1, 0), (0, 0, 1)), "back": ((-1, 0, 0), (0, 1, 0), (0, 0, -1)),
         "right": ((0, 0, -1), (0, 1, 0), (1, 0, 0)), "left": ((0, 0, 1), (0, 1, 0), (-1, 0, 0)),
         "top": ((1, 0, 0), (0, 0, -1), (0, 1, 0)), "bottom": ((1, 0, 0), (0, 0, 1), (0, -1, 0))}
PTS = [(1, 0, 0), (1, 40, 0), (0.5, -70, 30), (2, 150, 90), (0.3, 20, -45)]
prints = []
for face, (u, v, n) in FACES.items():
    for r, a, ph in PTS:
        t, q = math.radians(a), math.radians(ph)
        P = add([r * math.sin(t) * math.cos(q), r * math.sin(t) * math.sin(q), r * math.cos(t)], CENTRE, -1)
        X = add(CENTRE, add(scale(u, P[0]), add(scale(v, P[1]), n, P[2])))   # the front's axes onto the face's
        rr = norm(X)
        prints.append("spl(%s,r=%.12g,angle=%.12g,phi=%.12g)" % (face[:2], rr, math.degrees(math.acos(X[2] / rr)),
                                                                math.degrees(math.atan2(X[1], X[0]))))
deck = "radiators on every face of a cube\n.options rho=1.2 c=343\n.model cab enclosure (shape=box w=0.2 h=0.2 d=0.2)\n"
for i, face in enumerate(FACES):
    deck += "I%d 0 %d ac 1\nYRADIATOR %s %d 0 a=0.025 enclosure=cab face=%s x=0.04 y=-0.03\n" % (i + 1, i + 1, face[:2],
                                                                                                 i + 1, face)
deck += ".ac list 200 1200\n.print ac " + " ".join(prints) + "\n.end\n"
h, rows = run_deck(deck, args=("--no-cache",))
worst = 0
for row in rows:
    v = row[1:]
    worst = max([worst] + [abs(v[i] - v[i % len(PTS)]) for i in range(len(v))])
ck.true("every face of a cube: its radiator at (x, y) in the face's own axes sounds at the turned point as the "
        "front's (largest difference %.3g dB)" % worst, worst < 0.06)


# ---- 1b. a cylinder's front and back frames -------------------------------------
# turned a quarter about its axis, a radiator at x= is one at y=; turned
# half a turn about the y axis through its middle, the front's is the back's
# (back: x toward -x)

L = 0.2


def polar(X):
    r = norm(X)
    return r, math.degrees(math.acos(X[2] / r)), math.degrees(math.atan2(X[1], X[0]))


prints = []
for r, a, ph in [(1, 0, 0), (1, 30, 0), (0.6, -60, 20), (2, 120, 45)]:
    t, q = math.radians(a), math.radians(ph)
    X = [r * math.sin(t) * math.cos(q), r * math.sin(t) * math.sin(q), r * math.cos(t)]
    for name, Y in (("f", X), ("g", [-X[1], X[0], X[2]]), ("b", [-X[0], X[1], -L - X[2]])):
        prints.append("spl(%s,r=%.12g,angle=%.12g,phi=%.12g)" % ((name,) + polar(Y)))
deck = """a cylinder's frames
.options rho=1.2 c=343
.model cy enclosure (shape=cylinder r=0.12 l=0.2)
.model cy2 enclosure (shape=cylinder r=0.12 l=0.2)
.model cy3 enclosure (shape=cylinder r=0.12 l=0.2)
I1 0 1 ac 1
YRADIATOR f 1 0 a=0.03 enclosure=cy x=0.05
I2 0 2 ac 1
YRADIATOR g 2 0 a=0.03 enclosure=cy2 y=0.05
I3 0 3 ac 1
YRADIATOR b 3 0 a=0.03 enclosure=cy3 face=back x=0.05
.ac list 300 1500
.print ac %s
.end
""" % " ".join(prints)
h, rows = run_deck(deck, args=("--no-cache",))
worst = max(abs(row[1 + i] - row[1 + i - i % 3]) for row in rows for i in range(len(row) - 1))
ck.true("a cylinder: x= turned a quarter is y=, the front turned half a turn is the back (largest difference %.3g dB)"
        % worst, worst < 0.05)


# ---- 1c. a small box's low-frequency limit: full space -------------------------
# far below its size's wavelength the body is a point: its radiator a
# monopole of its flow, p = j w rho U e^{-jkr}/(4 pi r) far off, Re Z = rho c
# k^2/(4 pi); and its step's other end, the front a baffle (+6 dB), is
# checked by the edge model against the BEM above (4.)
deck = """a small box at low frequency
.options rho=1.2 c=343
.model sm enclosure (shape=box w=0.1 h=0.1 d=0.1)
I2 0 2 ac 1
YRADIATOR s 2 0 a=0.02 enclosure=sm
.ac list 20 40
.print ac spl(s,r=30) spl(s,r=30,angle=180) vr(2) swl(s)
.end
"""
h, rows = run_deck(deck, args=("--no-cache",))
for row in rows:
    f = row[0]
    w, k = 2 * math.pi * f, 2 * math.pi * f / C
    full = 20 * math.log10(w * RHO / (4 * math.pi * 30) / 2e-5)
    ck.close("small box at %g Hz: the level in front, full space's" % f, row[1], full, atol=0.05)
    ck.close("small box at %g Hz: the level behind, full space's" % f, row[2], full, atol=0.05)
    ck.close("small box at %g Hz: Re Z, the monopole's rho c k^2/(4 pi)" % f, row[3], RHO * C * k * k / (4 * math.pi),
             rtol=2e-3)
    ck.close("small box at %g Hz: swl from it" % f, row[4], 10 * math.log10(RHO * C * k * k / (4 * math.pi) / 1e-12),
             atol=0.01)


# ---- 2. caps on the faces of a sphere -------------------------------------------

R = 0.1
deck = """caps on a sphere's faces
.options rho=1.2 c=343
.model Ball enclosure (shape=sphere r=100m)
I1 0 1 ac 1
YRADIATOR w 1 0 a=3e-2 enclosure=ball face=Right
I2 0 2 ac 1
YRADIATOR t 2 0 a=0.02 enclosure=BALL face=top
I3 3 0 ac 1
YRADIATOR b 3 0 a=0.02 enclosure=ball face=back
.ac list 300 2000
.print ac spl(w,r=1,angle=90) spl(w,r=1,angle=-90) spl(t,r=1,angle=90,phi=90) spl(t,r=1,angle=-30,phi=90)
+ spl(b,r=1,angle=180) spl(t,b,r=1,angle=45,phi=60) splp(t,b,r=1,angle=45,phi=60) vr(2) vi(2)
.end
"""
h, rows = run_deck(deck)
X, Y, Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)
for row in rows:
    f = row[0]
    want = [spl(cap_p(f, R, 0.03, X, point(R, 1, 90))), spl(cap_p(f, R, 0.03, X, point(R, 1, -90))),
            spl(cap_p(f, R, 0.02, Y, point(R, 1, 90, 90))), spl(cap_p(f, R, 0.02, Y, point(R, 1, -30, 90))),
            spl(cap_p(f, R, 0.02, (0, 0, -1), point(R, 1, 180)))]
    P = point(R, 1, 45, 60)
    p = cap_p(f, R, 0.02, Y, P) - cap_p(f, R, 0.02, (0, 0, -1), P)     # the back cap's flow reversed
    want += [spl(p), math.degrees(cmath.phase(p))]
    v2 = cap_mean_p(f, R, 0.02, Y, 0.02, Y) + cap_mean_p(f, R, 0.03, X, 0.02, Y) - cap_mean_p(f, R, 0.02, (0, 0, -1), 0.02, Y)
    names = ["right cap at 90", "right cap at -90", "top cap at 90 up", "top cap at -30 up", "back cap behind",
             "top and reversed back caps' sum", "its phase"]
    for j, nm in enumerate(names):
        ck.close("%s, %g Hz" % (nm, f), row[1 + j], want[j], atol=0.01 if j < 6 else 0.05)
    ck.close("the top cap's voltage (its self and mutual terms), real, %g Hz" % f, row[8], v2.real, rtol=2e-3)
    ck.close("the top cap's voltage, imaginary, %g Hz" % f, row[9], v2.imag, rtol=2e-3)


# ---- 3. the cap as a mesh's physical surface -------------------------------------

def write_sphere(path, R, a, ncap=3, nrest=12, nph=24):
    """a sphere of planar triangles (centre (0, 0, -R)), the cap about +z its group 1 'cone', the rest 'skin'"""
    t0 = math.asin(a / R)
    ths = linspace(0, t0, ncap + 1) + linspace(t0, math.pi, nrest + 1)[1:]
    nodes, idx = [(0, 0, R)], {}
    for i, t in enumerate(ths[1:-1], 1):
        for j in range(nph):
            q = 2 * math.pi * j / nph
            idx[i, j] = len(nodes)
            nodes.append((R * math.sin(t) * math.cos(q), R * math.sin(t) * math.sin(q), R * math.cos(t)))
    south = len(nodes)
    nodes.append((0, 0, -R))
    nr = len(ths) - 1
    tri = []
    for j in range(nph):
        j2 = (j + 1) % nph
        tri.append((1, 0, idx[1, j], idx[1, j2]))
        for i in range(1, nr - 1):
            g = 1 if i < ncap else 2
            tri += [(g, idx[i, j], idx[i + 1, j], idx[i + 1, j2]), (g, idx[i, j], idx[i + 1, j2], idx[i, j2])]
        tri.append((2, idx[nr - 1, j], south, idx[nr - 1, j2]))
    with open(path, "w") as f:
        f.write('$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n2\n2 1 "cone"\n2 2 "skin"\n$EndPhysicalNames\n')
        f.write("$Nodes\n%d\n" % len(nodes))
        for i, (x, y, z) in enumerate(nodes):
            f.write("%d %.12g %.12g %.12g\n" % (i + 1, x, y, z - R))
        f.write("$EndNodes\n$Elements\n%d\n" % len(tri))
        for i, (g, A, B, Cn) in enumerate(tri):
            c = [sum(nodes[q][i] for q in (A, B, Cn)) / 3 for i in range(3)]
            if dot(cross(add(nodes[B], nodes[A], -1), add(nodes[Cn], nodes[A], -1)), c) < 0:
                B, Cn = Cn, B               # normals out of the body
            f.write("%d 2 2 %d %d %d %d %d\n" % (i + 1, g, g, A + 1, B + 1, Cn + 1))
        f.write("$EndElements\n")


with tempfile.TemporaryDirectory() as d:
    write_sphere(os.path.join(d, "ball.msh"), R, 0.03)
    deck = """a cap as a mesh's physical surface
.options rho=1.2 c=343
.model ball enclosure (mesh=%s/ball.msh)
I1 0 1 ac 1
YRADIATOR w 1 0 a=0.03 enclosure=ball face=cone
.ac list 200 1000
.print ac vr(1) vi(1) spl(w,r=1) spl(w,r=1,angle=90) spl(w,r=1,angle=180) swl(w)
.end
""" % d
    h, rows = run_deck(deck, args=("--no-cache",))
for row in rows:
    f = row[0]
    zs = cap_mean_p(f, R, 0.03, Z, 0.03, Z)
    ck.close("mesh cap: Re Z, %g Hz" % f, row[1], zs.real, rtol=0.03)
    ck.close("mesh cap: Im Z, %g Hz" % f, row[2], zs.imag, rtol=0.03)
    for j, th in enumerate((0, 90, 180)):
        ck.close("mesh cap: spl at %g degrees, %g Hz" % (th, f), row[3 + j], spl(cap_p(f, R, 0.03, Z, point(R, 1, th))),
                 atol=0.1)
    ck.close("mesh cap: swl, %g Hz" % f, row[6], 10 * math.log10(zs.real / 1e-12), atol=0.1)


# ---- 4. the edge model ---------------------------------------------------------

ANG = [80, 85, 89.9, 90.1, 95, 100, 110, 130, 150, 170, 175]
deck = """the edge model beside and behind the box
.options rho=1.2 c=343
.model ce enclosure (shape=box w=0.4 h=0.5 d=0.3 solver=edge)
.model cb enclosure (shape=box w=0.4 h=0.5 d=0.3)
I1 0 1 ac 1
YRADIATOR e 1 0 a=0.04 enclosure=ce y=0.05
I2 0 2 ac 1
YRADIATOR b 2 0 a=0.04 enclosure=cb y=0.05
.ac list 100 1000 2000
.print ac spl(b,r=2) spl(e,r=2) %s
.end
""" % " ".join("spl(e,r=2,angle=%g)" % a for a in ANG)
h, rows = run_deck(deck, args=("--no-cache",))
for row in rows:
    f, lv = row[0], dict(zip(ANG, row[3:]))
    if f >= 1000:
        ck.true("edge model on the axis within 1 dB of the BEM above the step, %g Hz" % f, abs(row[1] - row[2]) < 1,
                "(%g, %g)" % (row[1], row[2]))
    ck.true("edge model: nothing behind the box, %g Hz" % f, lv[175] == -math.inf, "(%g)" % lv[175])
    ck.true("edge model: sound beside the box behind its front, %g Hz" % f, math.isfinite(lv[170]) and lv[170] > 100)
    step = lv[90.1] - lv[89.9]
    lo, hi = {100: (1.5, 3), 1000: (-1, -0.3), 2000: (-3, 3)}[f]
    ck.true("edge model: the first-order step at the front's plane, %g Hz (%.3g dB)" % (f, step), lo < step < hi)
    smooth = max(abs(lv[b] - lv[a]) / (b - a) for a, b in zip(ANG[4:-2], ANG[5:-1]))
    ck.true("edge model: smooth beside the box away from the step, %g Hz (%.3g dB/degree)" % (f, smooth), smooth < 0.5)
ck.done()
