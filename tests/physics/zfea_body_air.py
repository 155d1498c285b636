"""The air on a FEA diaphragm on an enclosure (YZFEA, YZFEA2 enclosure=):
its mutual terms with the body's YRADIATORs in the circuit, and
airload=rayleigh, the body's modal radiation matrix of its shapes.
Checked against references that do not go through the diaphragm's path:
- a stiff free disc and a radiator on a box, both pressure driven (so
  that the mutual terms set the velocities), against two YRADIATORs at the
  same places on an equal box (the dry disc loaded through a transformer
  by the first): the circuit's velocities and the total field, for the
  one-port, the two-port and the two-port's oneport=1, with each air load;
  the radiator alone on a box shows the mutual terms are not small;
- airload=rayleigh of the stiff disc centred on a box's front, Z = F/u less
  the dry element's, against the self term of a YRADIATOR of its area there
  (the body's uniform patch, checked against the sphere's series in
  enclosure.py) and against the exact baffled piston,
  rho c S (1 - J1(2ka)/ka + j H1(2ka)/ka) (J1, H1 written here), which a
  face 1.4 to 2.8 wavelengths wide approaches within its edges' ripple;
- reciprocity: the radiator's pressure per unit velocity of the driven
  disc equals the force on the blocked disc per unit flow of the radiator,
  with either air load;
- the same bytes on one and two threads.
The disc is free (fix=none): with airload=rayleigh a pressure that is not
uniform over it (a radiator beside it) rocks it on its tilt modes, which
the piston form's uniform pressure cannot, so the rayleigh form's
comparisons with pistons put the radiator where the pressure on the disc
is symmetric (the back face's centre behind the front's).
"""
import cmath, math, os, subprocess, tempfile
from msrun import MSSPICE, run_deck, column, Checks, j1, struve_h1

RHO, C = 1.21, 343.0
ck = Checks()
DISC = ".model p shell63 (geometry=disc a=8m e=400g nu=0.3 rho=100 t=0.5m nc=8 nr=8 radiate=all drive=all fix=none zeta=0.01)"


def cx(h, rows, i, re, im):
    return complex(column(h, rows, re)[i], column(h, rows, im)[i])


def rel(a, b):
    return abs(a - b) / abs(b)


# --- 1. a disc and a radiator on a box against two radiators ------------------------------------
BOX = "(shape=box w=0.06 h=0.08 d=0.05)"


def pair_deck(place_d, place_w, airload, outputs):
    """boxes b1..b3: the one-port, the two-port, the two-port's oneport=1, each with a radiator; b4: two
    YRADIATORs (the dry disc through a transformer); b5: the radiator alone"""
    return """disc and radiator on a box against two radiators
.options rho=1.21 c=343 validity=off
%s
.model b1 enclosure %s
.model b2 enclosure %s
.model b3 enclosure %s
.model b4 enclosure %s
.model b5 enclosure %s
V1 m1 0 AC 1
YZFEA d1 m1 0 model=p enclosure=b1 %s airload=%s
V11 g1 0 AC 1
YRADIATOR w1 g1 0 a=6m enclosure=b1 %s
V2 m2 0 AC 1
YZFEA2 d2 m2 0 0 0 model=p enclosure=b2 %s airload=%s
V12 g2 0 AC 1
YRADIATOR w2 g2 0 a=6m enclosure=b2 %s
V3 m3 0 AC 1
YZFEA2 d3 m3 0 0 0 model=p enclosure=b3 %s airload=%s oneport=1
V13 g3 0 AC 1
YRADIATOR w3 g3 0 a=6m enclosure=b3 %s
V4 m4 0 AC 1
YZFEA dry m4 f4 model=p
YTRANSFORMER sd f4 0 f 0 n={area(p)}
YRADIATOR pis f 0 a={sqrt(area(p)/pi)} enclosure=b4 %s
V14 g4 0 AC 1
YRADIATOR w4 g4 0 a=6m enclosure=b4 %s
V15 g5 0 AC 1
YRADIATOR w5 g5 0 a=6m enclosure=b5 %s
.ac lin 4 500 8k
.print ac %s
.end
""" % ((DISC,) + (BOX,) * 5 + (place_d, airload, place_w) * 3 + (place_d, place_w, place_w, outputs))


VEL = " ".join("ir(%s) ii(%s)" % (n, n) for n in ("d1", "d2", "d3", "dry", "w1", "w2", "w3", "w4", "w5"))
FLD = []
for d, w in (("d1", "w1"), ("d2", "w2"), ("d3", "w3"), ("pis", "w4")):
    FLD += ["spl(%s, %s, r=1)" % (d, w), "splp(%s, %s, r=1)" % (d, w), "spl(%s, %s, r=0.3, angle=60)" % (d, w),
            "spl(%s, %s, r=0.5, angle=150, phi=90)" % (d, w), "swl(%s, %s)" % (d, w)]


def key(s):
    return s.replace(" ", "")


def check_pair(place_d, place_w, airload, tol_v, tol_db, tol_deg, what):
    h, rows = run_deck(pair_deck(place_d, place_w, airload, VEL + " " + " ".join(FLD)), args=("--no-cache",))
    wv = wf = wp = 0.0
    mut = 1e9
    for i in range(len(rows)):
        for d, w in (("d1", "w1"), ("d2", "w2"), ("d3", "w3")):
            wv = max(wv, rel(cx(h, rows, i, "ir(%s)" % d, "ii(%s)" % d), cx(h, rows, i, "ir(dry)", "ii(dry)")),
                     rel(cx(h, rows, i, "ir(%s)" % w, "ii(%s)" % w), cx(h, rows, i, "ir(w4)", "ii(w4)")))
        mut = min(mut, rel(cx(h, rows, i, "ir(w4)", "ii(w4)"), cx(h, rows, i, "ir(w5)", "ii(w5)")))
        for n in range(3):
            for q in range(5):
                a = column(h, rows, key(FLD[5 * n + q]))[i]
                b = column(h, rows, key(FLD[15 + q]))[i]
                if q == 1:
                    wp = max(wp, abs((a - b + 180) % 360 - 180))
                else:
                    wf = max(wf, abs(a - b))
    print("%s: velocities %.2g relative, levels %.2g dB, phase %.2g deg (the radiator alone differs by %.2g)"
          % (what, wv, wf, wp, mut))
    ck.true("%s: the circuit's velocities of two radiators within %g (%.2g)" % (what, tol_v, wv), wv <= tol_v)
    ck.true("%s: spl() and swl() of both within %g dB (%.2g)" % (what, tol_db, wf), wf <= tol_db)
    ck.true("%s: splp() of both within %g deg (%.2g)" % (what, tol_deg, wp), wp <= tol_deg)
    return mut


# off the centre, the radiator above: the piston form, exact up to the solver's digits
mut = check_pair("x=0.01 y=-0.015", "y=0.02", "piston", 1e-6, 1e-5, 1e-4, "piston air load, side by side")
ck.true("the mutual terms are not small: the radiator's flow beside the disc differs from its flow alone by more "
        "than 10 %% (%.2g)" % mut, mut > 0.1)
# the rayleigh form, the radiator on the back face behind the disc: within the BEM's reciprocity
check_pair("", "face=back", "rayleigh", 1e-4, 1e-3, 0.01, "airload=rayleigh, the radiator behind")
check_pair("", "face=back", "piston", 1e-6, 1e-5, 1e-4, "piston air load, the radiator behind")


# --- 2. airload=rayleigh on a large face: the piston's self term there, the baffled piston ------
large = """a stiff disc on a large box face, airload=rayleigh
.options rho=1.21 c=343 validity=off
.model p shell63 (geometry=disc a=20m e=400g nu=0.3 rho=100 t=2m nc=8 nr=8 radiate=all drive=all fix=none zeta=0.01)
.model b1 enclosure (shape=box w=0.12 h=0.12 d=0.06)
.model b2 enclosure (shape=box w=0.12 h=0.12 d=0.06)
V1 m1 0 AC 1
YZFEA ray m1 0 model=p enclosure=b1 airload=rayleigh
V2 m2 0 AC 1
YZFEA dry m2 0 model=p
I3 0 g AC {area(p)}
YRADIATOR pis g 0 a={sqrt(area(p)/pi)} enclosure=b2
.ac lin 3 4k 8k
.print ac ir(ray) ii(ray) ir(dry) ii(dry) vr(g) vi(g) q(pis)
.end
"""
h, rows = run_deck(large, args=("--no-cache",))
for i, f in enumerate(column(h, rows, "freq")):
    S = column(h, rows, "q(pis)")[i]
    ka = 2 * math.pi * f / C * math.sqrt(S / math.pi)
    zcf = RHO * C * S * (1 - j1(2 * ka) / ka + 1j * struve_h1(2 * ka) / ka)
    za = 1 / cx(h, rows, i, "ir(ray)", "ii(ray)") - 1 / cx(h, rows, i, "ir(dry)", "ii(dry)")
    zp = S * cx(h, rows, i, "vr(g)", "vi(g)")   # S^2 times the acoustic self term
    print("%g Hz, ka %.2f: the modal matrix's load %.6f%+.6fj N s/m; the piston's self term there %.2g off; the "
          "exact baffled piston %.3g off" % (f, ka, za.real, za.imag, rel(za, zp), rel(za, zcf)))
    ck.true("%g Hz: airload=rayleigh of a stiff disc = the piston's self term on the box within 1e-6 (%.2g)"
            % (f, rel(za, zp)), rel(za, zp) <= 1e-6)
    ck.true("%g Hz: and within 6 %% of the exact baffled piston, the edges' ripple (%.3g)" % (f, rel(za, zcf)),
            rel(za, zcf) <= 0.06)

# --- 3. reciprocity ------------------------------------------------------------------------------
# The BEM's collocation makes its Z symmetric only to its accuracy (two YRADIATORs at these places: Z_12
# and Z_21 part by up to 0.5 % at 8 kHz): each direction is checked against the pistons' at the same
# places, and the two directions against each other within the BEM's own asymmetry.
for airload in ("piston", "rayleigh"):
    rec = """reciprocity of a disc and a radiator on a box
.options rho=1.21 c=343 validity=off
%s
.model b1 enclosure %s
.model b2 enclosure %s
.model b3 enclosure %s
.model b4 enclosure %s
* the disc driven at 1 m/s, the radiator at rest: its pressure
I1 0 m1 AC 1
YZFEA d1 m1 0 model=p enclosure=b1 x=0.01 y=-0.015 airload=%s
I2 0 g1 AC 0
YRADIATOR w1 g1 0 a=6m enclosure=b1 y=0.02
* the disc blocked, the radiator's flow 1 m^3/s: the force on the disc
I3 0 m2 AC 0
YZFEA d2 m2 0 model=p enclosure=b2 x=0.01 y=-0.015 airload=%s
I4 0 g2 AC 1
YRADIATOR w2 g2 0 a=6m enclosure=b2 y=0.02
* the same with a YRADIATOR of the disc's area (its flow the disc's): Z_21 S and Z_12 S
I5 0 m3 AC {area(p)}
YRADIATOR p3 m3 0 a={sqrt(area(p)/pi)} enclosure=b3 x=0.01 y=-0.015
I6 0 g3 AC 0
YRADIATOR w3 g3 0 a=6m enclosure=b3 y=0.02
I7 0 m4 AC 0
YRADIATOR p4 m4 0 a={sqrt(area(p)/pi)} enclosure=b4 x=0.01 y=-0.015
I8 0 g4 AC 1
YRADIATOR w4 g4 0 a=6m enclosure=b4 y=0.02
.ac lin 4 500 8k
.print ac vr(g1) vi(g1) vr(m2) vi(m2) vr(g3) vi(g3) vr(m4) vi(m4) q(p3)
.end
""" % ((DISC,) + (BOX,) * 4 + (airload, airload))
    h, rows = run_deck(rec, args=("--no-cache",))
    fwd = bwd = recip = bem = 0.0
    for i in range(len(rows)):
        S = column(h, rows, "q(p3)")[i]
        z21, z12 = cx(h, rows, i, "vr(g1)", "vi(g1)"), cx(h, rows, i, "vr(m2)", "vi(m2)")
        p21, p12 = cx(h, rows, i, "vr(g3)", "vi(g3)"), S * cx(h, rows, i, "vr(m4)", "vi(m4)")
        fwd, bwd = max(fwd, rel(z21, p21)), max(bwd, rel(z12, p12))
        recip, bem = max(recip, rel(z21, z12)), max(bem, rel(p21, p12))
    print("airload=%s: the radiator's pressure per unit velocity of the disc against the pistons' %.2g, the "
          "blocked disc's force per unit flow %.2g; the two directions %.2g apart (the pistons' %.2g)"
          % (airload, fwd, bwd, recip, bem))
    tol = 1e-6 if airload == "piston" else 1e-3
    ck.true("airload=%s: the disc's pressure on the radiator = the piston's within %g (%.2g)" % (airload, tol, fwd),
            fwd <= tol)
    ck.true("airload=%s: the radiator's force on the blocked disc = on the piston within %g (%.2g)"
            % (airload, tol, bwd), bwd <= tol)
    ck.true("airload=%s: reciprocity within the BEM's own asymmetry, 1 %% (%.2g; the pistons' %.2g)"
            % (airload, recip, bem), recip <= 0.01 and abs(recip - bem) <= 0.1 * bem + 1e-6)

# --- 4. one and two threads -----------------------------------------------------------------------
fd, path = tempfile.mkstemp(suffix=".cir")
with os.fdopen(fd, "w") as fh:
    fh.write(pair_deck("x=0.01", "y=0.02", "rayleigh", VEL + " " + " ".join(FLD[:5])))
outs = [subprocess.run([MSSPICE, "run", path, "--no-cache", "--digits", "16", "-j", str(nt)], capture_output=True,
                       text=True, env=dict(os.environ, OMP_NUM_THREADS=str(nt))).stdout for nt in (1, 2)]
os.unlink(path)
ck.true("a diaphragm and radiators on a box, airload=rayleigh: the same output on one and two threads",
        outs[0] == outs[1] and outs[0], outs)
ck.done()
