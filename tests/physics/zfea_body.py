"""A FEA diaphragm on an enclosure (YZFEA, YZFEA2 enclosure=): its own
velocity field radiates through the body's BEM. Checked against
references that do not go through the diaphragm's path:
- a stiff free disc driven over its whole surface is a rigid piston: on a
  box it gives what a YRADIATOR of the same area at the same place gives
  (the body's uniform patch, a path checked against the sphere's series in
  enclosure.py), on and off the axis, its power and DI, force driven (the
  air load: the piston's self term on the surface port) and beside a second
  radiator on the same box (the interference and the mutual power terms);
- on a sphere (solver=bem) it gives what a cap of the same rim radius gives
  on the same mesh, and Morse and Ingard's exact series of the cap (a
  closed form written here, Legendre polynomials and spherical Hankel
  functions) within the BEM's own error;
- a clamped disc past its first mode on a box large beside the wavelength:
  near it, on and off the axis, its level comes within 0.5 dB of its own
  Rayleigh result in an infinite baffle, as a piston's there comes to the
  exact baffled piston, rho c (q/S) (e^{-jkz} - e^{-jk sqrt(z^2 + a^2)}),
  while it differs from that piston by more than 2 dB;
- on a Gmsh mesh (a sphere's polyhedron, the disc on a physical surface
  about its pole) the series of the disc's velocity on the sphere,
  u cos(theta) on the cap (its Legendre coefficients by Simpson's rule);
- the same bytes on one and two threads.
"""
import cmath, math, os, subprocess, tempfile
from msrun import MSSPICE, run_deck, column, Checks, icosphere, write_msh

RHO, C = 1.21, 343.0
ck = Checks()
RIGID = ".model p shell63 (geometry=disc a=8m e=400g nu=0.3 rho=100 t=0.5m nc=8 nr=8 radiate=all drive=all fix=none zeta=0.01)"

# --- 1. the rigid disc on a box against the piston there ----------------------
box = """rigid disc on a box against a piston there
.options rho=1.21 c=343 validity=off
%s
.model b1 enclosure (shape=box w=0.06 h=0.08 d=0.05)
.model b2 enclosure (shape=box w=0.06 h=0.08 d=0.05)
* velocity driven: the mean velocity 1 m/s
I1 0 m1 AC 1
YZFEA dia m1 0 model=p enclosure=b1 x=0.01 y=-0.015
I2 0 f AC {area(p)}
YRADIATOR pis f 0 a={sqrt(area(p)/pi)} enclosure=b2 x=0.01 y=-0.015
* a second source on each box, the same flow
I3 0 g AC 2e-4
YRADIATOR w1 g 0 a=6m enclosure=b1 y=0.02
I4 0 h AC 2e-4
YRADIATOR w2 h 0 a=6m enclosure=b2 y=0.02
.ac lin 4 500 8k
.print ac spl(dia, r=1) spl(pis, r=1) spl(dia, r=0.3, angle=60) spl(pis, r=0.3, angle=60)
+ spl(dia, r=0.5, angle=150, phi=90) spl(pis, r=0.5, angle=150, phi=90) swl(dia) swl(pis) di(dia) di(pis)
+ di(dia, angle=45) di(pis, angle=45) spl(dia, w1, r=1, angle=30) spl(pis, w2, r=1, angle=30) swl(dia, w1) swl(pis, w2)
+ di(dia, w1) di(pis, w2)
.end
""" % RIGID
h, rows = run_deck(box, args=("--no-cache",))
worst = 0.0
for a, b in [("spl(dia,r=1)", "spl(pis,r=1)"), ("spl(dia,r=0.3,angle=60)", "spl(pis,r=0.3,angle=60)"),
             ("spl(dia,r=0.5,angle=150,phi=90)", "spl(pis,r=0.5,angle=150,phi=90)"), ("swl(dia)", "swl(pis)"),
             ("di(dia)", "di(pis)"), ("di(dia,angle=45)", "di(pis,angle=45)"),
             ("spl(dia,w1,r=1,angle=30)", "spl(pis,w2,r=1,angle=30)"), ("swl(dia,w1)", "swl(pis,w2)"),
             ("di(dia,w1)", "di(pis,w2)")]:
    for x, y in zip(column(h, rows, a), column(h, rows, b)):
        worst = max(worst, abs(x - y))
print("rigid disc on a box against the piston there: largest difference %.2g dB" % worst)
ck.true("rigid disc on a box = the piston of its area there within 0.001 dB (%.2g)" % worst, worst <= 1e-3)

# force driven: the circuit's air load is the piston's on the box
force = """rigid disc on a box, force driven
.options rho=1.21 c=343 validity=off
%s
.model b1 enclosure (shape=box w=0.06 h=0.08 d=0.05)
.model b2 enclosure (shape=box w=0.06 h=0.08 d=0.05)
V1 m1 0 AC 1
YZFEA dia m1 0 model=p enclosure=b1 x=0.01
V2 1 0 AC 1
YZFEA dry 1 m2 model=p
YTRANSFORMER sd m2 0 f 0 n={area(p)}
YRADIATOR pis f 0 a={sqrt(area(p)/pi)} enclosure=b2 x=0.01
.ac lin 4 500 8k
.print ac ir(dia) ii(dia) ir(dry) ii(dry) spl(dia, r=1) spl(pis, r=1)
.end
""" % RIGID
h, rows = run_deck(force, args=("--no-cache",))
werr = 0.0
for i in range(len(rows)):
    q1 = complex(column(h, rows, "ir(dia)")[i], column(h, rows, "ii(dia)")[i])
    q2 = complex(column(h, rows, "ir(dry)")[i], column(h, rows, "ii(dry)")[i])
    werr = max(werr, abs(q1 - q2) / abs(q2), abs(column(h, rows, "spl(dia,r=1)")[i] - column(h, rows, "spl(pis,r=1)")[i]))
print("force driven: the velocity against the dry disc loaded by the piston there: %.2g" % werr)
ck.true("force driven: the air load on the box is the piston's self term (%.2g)" % werr, werr <= 1e-5)


# --- 2. on a sphere: the cap on the same mesh, and the exact series ------------
def legendre(n, x):
    p = [1.0, x]
    for l in range(1, n):
        p.append(((2 * l + 1) * x * p[l] - l * p[l - 1]) / (l + 1))
    return p[: n + 1]


def hankel2(n, x):
    """spherical Hankel functions h_l^(2)(x), l = 0..n, and their derivatives (e^{jwt}, outgoing)"""
    h = [1j * cmath.exp(-1j * x) / x, (1j / x - 1) * cmath.exp(-1j * x) / x]
    for l in range(1, n + 1):
        h.append((2 * l + 1) / x * h[l] - h[l - 1])
    d = [-h[1]] + [h[l - 1] - (l + 1) / x * h[l] for l in range(1, n + 1)]
    return h[: n + 1], d


def cap_pressure(R, alpha, f, r, theta, nmax=60):
    """Pressure at distance r from the sphere's centre, angle theta from the cap's axis, per unit volume
    velocity of a cap of half-angle alpha moving radially with uniform velocity (Morse and Ingard 7.2)."""
    k = 2 * math.pi * f / C
    S = 2 * math.pi * R * R * (1 - math.cos(alpha))
    x0 = math.cos(alpha)
    Pa = legendre(nmax + 1, x0)
    Pt = legendre(nmax, math.cos(theta))
    hr, _ = hankel2(nmax, k * r)
    _, dR = hankel2(nmax, k * R)
    p = 0
    for l in range(nmax + 1):
        # the velocity's coefficient: (2l + 1)/2 times the integral of P_l over [cos alpha, 1]
        integ = (1 - x0) if l == 0 else (Pa[l - 1] - Pa[l + 1]) / (2 * l + 1)
        vl = (2 * l + 1) / 2 * integ / S
        p += -1j * RHO * C * vl * hr[l] / dR[l] * Pt[l]
    return p


sphere = """rigid disc on a sphere
.options rho=1.21 c=343 validity=off
%s
.model sb enclosure (shape=sphere r=0.04 solver=bem)
.model sc enclosure (shape=sphere r=0.04 solver=bem)
I1 0 m1 AC 1
YZFEA dia m1 0 model=p enclosure=sb
I2 0 f AC {area(p)}
YRADIATOR pis f 0 a={sqrt(area(p)/pi)} enclosure=sc
.ac lin 2 1k 4k
.print ac spl(dia, r=1) spl(pis, r=1) spl(dia, r=0.5, angle=90) spl(pis, r=0.5, angle=90) swl(dia) swl(pis)
+ q(dia)
.end
""" % RIGID
h, rows = run_deck(sphere, args=("--no-cache",))
same = max(abs(x - y) for a, b in [("spl(dia,r=1)", "spl(pis,r=1)"), ("spl(dia,r=0.5,angle=90)", "spl(pis,r=0.5,angle=90)"),
                                   ("swl(dia)", "swl(pis)")] for x, y in zip(column(h, rows, a), column(h, rows, b)))
print("rigid disc on a sphere's BEM against the cap of its rim radius there: %.3g dB" % same)
# the flat disc moves axially; the cap normally: their volume velocities equal, the velocity on the cap
# differs by cos(theta) >= 0.98 here
ck.true("rigid disc on a sphere = the cap on the same mesh within 0.05 dB (%.3g)" % same, same <= 0.05)
R = 0.04
worst = 0.0
for i, f in enumerate(column(h, rows, "freq")):
    q = column(h, rows, "q(dia)")[i]
    a = math.sqrt(q / math.pi)   # q = area * 1 m/s
    alpha = math.asin(a / R)
    for r, th, name in [(1 + R, 0, "spl(dia,r=1)"), (math.hypot(0.5, R), math.atan2(0.5, R), "spl(dia,r=0.5,angle=90)")]:
        want = 20 * math.log10(abs(cap_pressure(R, alpha, f, r, th) * q) / 20e-6)
        worst = max(worst, abs(column(h, rows, name)[i] - want))
print("rigid disc on a sphere's BEM against the cap's exact series: %.3g dB" % worst)
ck.true("rigid disc on a sphere = the cap's exact series within 0.3 dB (%.3g)" % worst, worst <= 0.3)

# --- 2b. on a Gmsh mesh: a sphere's polyhedron, the disc on a physical surface about its pole -------------
def disc_on_sphere(R, a, f, r, theta, n=4000):
    """Pressure per unit volume velocity of a flat rigid disc of radius a moving axially, set in a sphere of
    radius R (its rim on the sphere): the cap's normal velocity u cos(theta'), by the same series with the
    Legendre coefficients of that velocity (Simpson)."""
    k = 2 * math.pi * f / C
    x0 = math.sqrt(1 - (a / R) ** 2)
    nmax = 60
    coef = [0.0] * (nmax + 1)
    for i in range(n + 1):
        x = x0 + (1 - x0) * i / n
        w = (1 if i in (0, n) else 4 if i % 2 else 2) * (1 - x0) / (3 * n)
        P = legendre(nmax, x)
        for l in range(nmax + 1):
            coef[l] += w * x * P[l]
    q = math.pi * a * a   # per unit axial velocity
    Pt = legendre(nmax, math.cos(theta))
    hr, _ = hankel2(nmax, k * r)
    _, dR = hankel2(nmax, k * R)
    return sum(-1j * RHO * C * (2 * l + 1) / 2 * coef[l] / q * hr[l] / dR[l] * Pt[l] for l in range(nmax + 1))


RS, AD = 0.05, 0.03
v, fc = icosphere(3)
tmp = tempfile.mkdtemp()
msh = os.path.join(tmp, "ball.msh")
cosg = math.cos(math.asin(AD / RS) + 0.25)   # the physical surface: the facets about the pole, past the disc's rim
write_msh(msh, ["skin", "dia"], [(p[0] * RS, p[1] * RS, p[2] * RS - RS) for p in v], fc,
          lambda t: 2 if (v[t[0]][2] + v[t[1]][2] + v[t[2]][2]) / 3 > cosg else 1)
h, rows = run_deck("""rigid disc on a Gmsh sphere
.options rho=1.21 c=343 validity=off
* warnings: expected (the physical surface is larger than the disc's area)
.model p shell63 (geometry=disc a=30m e=400g nu=0.3 rho=100 t=2m nc=8 nr=8 radiate=all drive=all fix=none zeta=0.01)
.model ball enclosure (mesh=%s)
I1 0 m1 AC 1
YZFEA dia m1 0 model=p enclosure=ball face=dia
.ac list 500 2000
.print ac spl(dia, r=1) spl(dia, r=0.5, angle=90) q(dia)
.end
""" % msh, args=("--no-cache",))
worst = 0.0
for i, f in enumerate(column(h, rows, "freq")):
    q = column(h, rows, "q(dia)")[i]
    for r, th, name in [(1 + RS, 0, "spl(dia,r=1)"), (math.hypot(0.5, RS), math.atan2(0.5, RS), "spl(dia,r=0.5,angle=90)")]:
        want = 20 * math.log10(abs(disc_on_sphere(RS, AD, f, r, th) * q) / 20e-6)
        worst = max(worst, abs(column(h, rows, name)[i] - want))
print("rigid disc (a = 30 mm) on a 1280-facet Gmsh sphere (R = 50 mm) against the series: %.3g dB" % worst)
ck.true("rigid disc on a Gmsh sphere's physical surface = the series within 0.3 dB (%.3g)" % worst, worst <= 0.3)

# --- 3. a clamped disc on a large box: near it, its own Rayleigh result ---------------------------------
# Listening close to the diaphragm (3 cm) on a face whose edges are 6 cm away, at ka 2.2 and 2.9 (past the
# disc's first mode, 3.1 kHz), the box's edge waves are weak beside the direct field: the diaphragm's level
# approaches its Rayleigh-integral result in an infinite baffle (validated in zfea_field.py) as a piston's
# approaches the exact baffled piston's; farther away (1 m) the edges' ripple on the axis is of order 1 dB.
large = """clamped disc on a large box
.options rho=1.21 c=343 validity=off
.model p shell63 (geometry=disc a=20m e=70g nu=0.3 rho=2700 t=0.5m nc=8 nr=8 drive=all radiate=all zeta=0.01)
.model b1 enclosure (shape=box w=0.12 h=0.12 d=0.06)
.model b2 enclosure (shape=box w=0.12 h=0.12 d=0.06)
I1 0 c1 AC 1
YZFEA2 dia c1 0 0 0 model=p enclosure=b1
I2 0 c2 AC 1
YZFEA2 baf c2 0 r2 0 model=p
YTRANSFORMER sd r2 0 f 0 n={area(p)}
YRADIATOR rb f 0 a={sqrt(area(p)/pi)} model=exact
I3 0 g AC {area(p)}
YRADIATOR pis g 0 a={sqrt(area(p)/pi)} enclosure=b2
.ac lin 2 6k 8k
.print ac spl(dia, r=0.03) spl(baf, r=0.03) spl(pis, r=0.03) spl(dia, r=0.03, angle=45) spl(baf, r=0.03, angle=45)
+ spl(pis, r=0.03, angle=45) spl(baf, r=1, angle=45) spl(rb, r=1, angle=45) q(pis)
.end
"""
h, rows = run_deck(large, args=("--no-cache",))
col = lambda n: column(h, rows, n)
for i, f in enumerate(col("freq")):
    k = 2 * math.pi * f / C
    q = col("q(pis)")[i]
    a, z = math.sqrt(q / math.pi), 0.03
    piston = 20 * math.log10(abs(RHO * C / (math.pi * a * a) * q * (cmath.exp(-1j * k * z) - cmath.exp(-1j * k * math.hypot(z, a)))) / 20e-6)
    d_ax = col("spl(dia,r=0.03)")[i] - col("spl(baf,r=0.03)")[i]
    d_45 = col("spl(dia,r=0.03,angle=45)")[i] - col("spl(baf,r=0.03,angle=45)")[i]
    d_pis = col("spl(pis,r=0.03)")[i] - piston
    shape = col("spl(baf,r=1,angle=45)")[i] - col("spl(rb,r=1,angle=45)")[i]
    print("%g Hz, ka %.2f, 3 cm: the box less the baffle: diaphragm %.3f dB on the axis, %.3f dB at 45 deg; piston %.3f "
          "dB on the axis; the diaphragm less the piston of its volume velocity at 45 deg, 1 m, in the baffle: %.2f dB"
          % (f, k * a, d_ax, d_45, d_pis, shape))
    ck.true("%g Hz: the diaphragm near its centre on the large box within 0.5 dB of its Rayleigh result (%.3f, %.3f)"
            % (f, d_ax, d_45), abs(d_ax) <= 0.5 and abs(d_45) <= 0.5)
    ck.true("%g Hz: the piston there within 0.5 dB of the exact baffled piston (%.3f)" % (f, d_pis), abs(d_pis) <= 0.5)
    if f > 7e3:
        ck.true("8 kHz: the disc radiates unlike the piston of its volume velocity (%.2f dB at 45 deg)" % shape, abs(shape) > 2)
        ck.true("8 kHz: so does it on the box (%.2f dB at 45 deg, 3 cm)"
                % (col("spl(dia,r=0.03,angle=45)")[i] - col("spl(pis,r=0.03,angle=45)")[i]),
                abs(col("spl(dia,r=0.03,angle=45)")[i] - col("spl(pis,r=0.03,angle=45)")[i]) > 2)

# --- 4. one and two threads -----------------------------------------------------
fd, path = tempfile.mkstemp(suffix=".cir")
with os.fdopen(fd, "w") as fh:
    fh.write(box)
outs = [subprocess.run([MSSPICE, "run", path, "--no-cache", "--digits", "16", "-j", str(nt)], capture_output=True,
                       text=True, env=dict(os.environ, OMP_NUM_THREADS=str(nt))).stdout for nt in (1, 2)]
os.unlink(path)
ck.true("a diaphragm on a box: the same output on one and two threads", outs[0] == outs[1] and outs[0], outs)
ck.done()
