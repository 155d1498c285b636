"""Two FEA diaphragms on one enclosure (YZFEA, YZFEA2 enclosure=), coupled
to each other through the body's field in the circuit, as radiators on one
body are. Checked against references that do not go through the
diaphragms' path:
- two stiff free discs side by side on a box, force driven (so that each
  one's pressure on the other sets the velocities), against two YRADIATORs
  of their areas at the same places on an equal box, each loading a dry
  disc through a transformer: the circuit's velocities and the total field
  (spl, splp, swl, di, lw of the pair), for one-ports, two-ports, a two-port's
  oneport=1 and a mixed pair, airload=piston; one disc undriven (its
  velocity all the other's pressure), and a radiator beside both;
- airload=rayleigh where the pressure on each disc is symmetric (one at
  the front's centre, one at the back's: no rocking), against the same;
- reciprocity: the force on a blocked disc per unit velocity of the other
  against the other way round (two discs of different radii), each against
  two YRADIATORs there, with either air load;
- no warning for the pair, and the same bytes on one and two threads.
"""
import os, subprocess, tempfile
from msrun import MSSPICE, run_deck, run_text, column, Checks

ck = Checks()
DISCS = """.model p shell63 (geometry=disc a=8m e=400g nu=0.3 rho=100 t=0.5m nc=8 nr=8 radiate=all drive=all fix=none zeta=0.01)
.model q shell63 (geometry=disc a=6m e=400g nu=0.3 rho=100 t=0.5m nc=8 nr=8 radiate=all drive=all fix=none zeta=0.01)"""
BOX = "(shape=box w=0.06 h=0.08 d=0.05)"


def cx(h, rows, i, name):
    return complex(column(h, rows, "ir(%s)" % name)[i], column(h, rows, "ii(%s)" % name)[i])


def cv(h, rows, i, node):
    return complex(column(h, rows, "vr(%s)" % node)[i], column(h, rows, "vi(%s)" % node)[i])


def rel(a, b):
    return abs(a - b) / abs(b)


def key(s):
    return s.replace(" ", "")


# --- 1. two discs on a box against two radiators through transformers -------------------------------
def element(kind, name, node, place, airload):
    if kind == "one":
        return "YZFEA %s %s 0 model=p enclosure=bd %s airload=%s" % (name, node, place, airload)
    return "YZFEA2 %s %s 0 0 0 model=p enclosure=bd %s airload=%s%s" % (
        name, node, place, airload, " oneport=1" if kind == "op" else "")


def pair_deck(kinds, places, airload, drive2, radiator, outputs):
    """the pair on box bd; the reference on box br: each disc dry, loaded through a transformer by a
    YRADIATOR of its area at its place (the one-port's force is its terminals' voltage, the two-port's
    with the surface port on ground the same: one reference serves both)"""
    rad = ""
    if radiator:
        rad = "V9 g9 0 AC 1\nYRADIATOR w %s 0 a=6m enclosure=bd %s\nV10 g10 0 AC 1\nYRADIATOR wr g10 0 a=6m " \
              "enclosure=br %s\n" % ("g9", radiator, radiator)
    return """two discs on a box against two radiators
.options rho=1.21 c=343 validity=off
%s
.model bd enclosure %s
.model br enclosure %s
V1 m1 0 AC 1
%s
V2 m2 0 AC %s
%s
V3 n1 0 AC 1
YZFEA dry1 n1 f1 model=p
YTRANSFORMER t1 f1 0 a1 0 n={area(p)}
YRADIATOR p1 a1 0 a={sqrt(area(p)/pi)} enclosure=br %s
V4 n2 0 AC %s
YZFEA dry2 n2 f2 model=p
YTRANSFORMER t2 f2 0 a2 0 n={area(p)}
YRADIATOR p2 a2 0 a={sqrt(area(p)/pi)} enclosure=br %s
%s.ac lin 4 500 8k
.print ac %s
.end
""" % (DISCS, BOX, BOX, element(kinds[0], "d1", "m1", places[0], airload[0]), drive2,
       element(kinds[1], "d2", "m2", places[1], airload[1]), places[0], drive2, places[1], rad, outputs)


def check_pair(kinds, places, airload, drive2, radiator, tol_v, tol_db, tol_deg, what):
    airload = airload if isinstance(airload, tuple) else (airload, airload)
    names = ["d1", "d2", "dry1", "dry2"] + (["w", "wr"] if radiator else [])
    vel = " ".join("ir(%s) ii(%s)" % (n, n) for n in names)
    src = "d1, d2, w" if radiator else "d1, d2"
    ref = "p1, p2, wr" if radiator else "p1, p2"
    fld = []
    for s in (src, ref):
        fld += ["spl(%s, r=1)" % s, "splp(%s, r=1)" % s, "spl(%s, r=0.3, angle=60)" % s,
                "spl(%s, r=0.5, angle=150, phi=90)" % s, "swl(%s)" % s, "di(%s)" % s, "di(%s, angle=45)" % s,
                "lw(%s, r=0.5)" % s]
    nq = len(fld) // 2
    h, rows = run_deck(pair_deck(kinds, places, airload, drive2, radiator, vel + " " + " ".join(fld)),
                       args=("--no-cache",))
    wv = wf = wp = 0.0
    for i in range(len(rows)):
        for a, b in (("d1", "dry1"), ("d2", "dry2")) + ((("w", "wr"),) if radiator else ()):
            wv = max(wv, rel(cx(h, rows, i, a), cx(h, rows, i, b)))
        for q in range(nq):
            a, b = column(h, rows, key(fld[q]))[i], column(h, rows, key(fld[nq + q]))[i]
            if q == 1:
                wp = max(wp, abs((a - b + 180) % 360 - 180))
            else:
                wf = max(wf, abs(a - b))
    print("%s: velocities %.2g relative, levels (spl, swl, di, lw) %.2g dB, phase %.2g deg" % (what, wv, wf, wp))
    ck.true("%s: the circuit's velocities of the radiators' within %g (%.2g)" % (what, tol_v, wv), wv <= tol_v)
    ck.true("%s: spl(), swl(), di() and lw() of the pair within %g dB (%.2g)" % (what, tol_db, wf), wf <= tol_db)
    ck.true("%s: splp() within %g deg (%.2g)" % (what, tol_deg, wp), wp <= tol_deg)
    return h, rows


SIDE = ("x=-0.015 y=-0.01", "x=0.014 y=0.012")
check_pair(("one", "one"), SIDE, "piston", "0.5 30", "", 1e-6, 1e-5, 1e-4, "one-ports side by side, piston")
check_pair(("two", "two"), SIDE, "piston", "0.5 30", "", 1e-6, 1e-5, 1e-4, "two-ports side by side, piston")
check_pair(("op", "one"), SIDE, "piston", "0.5 30", "", 1e-6, 1e-5, 1e-4, "oneport=1 and a one-port, piston")
check_pair(("two", "one"), SIDE, "piston", "0.5 30", "y=0.03 face=back", 1e-6, 1e-5, 1e-4,
           "a two-port, a one-port and a radiator, piston")
# the second disc undriven: it moves by the first one's pressure alone
h, rows = check_pair(("one", "two"), SIDE, "piston", "0", "", 1e-6, 1e-5, 1e-4,
                     "the second disc undriven, piston")
ratio = min(abs(cx(h, rows, i, "d2")) / abs(cx(h, rows, i, "d1")) for i in range(len(rows)))
print("the undriven disc's velocity over the driven one's: at least %.2g" % ratio)
ck.true("the undriven disc moves: its velocity at least 1e-3 of the driven one's (%.2g)" % ratio, ratio > 1e-3)
# airload=rayleigh with no rocking: the front's centre and the back's
FB = ("", "face=back")
check_pair(("one", "two"), FB, "rayleigh", "0.5 30", "", 1e-4, 1e-3, 0.01, "front and back, airload=rayleigh")
check_pair(("one", "two"), FB, "piston", "0.5 30", "", 1e-6, 1e-5, 1e-4, "front and back, piston")
check_pair(("one", "two"), FB, ("piston", "rayleigh"), "0.5 30", "", 1e-4, 1e-3, 0.01,
           "front and back, one of each air load")

# --- 2. reciprocity ----------------------------------------------------------------------------------
# The BEM's collocation makes Z symmetric only to its accuracy: each direction is checked against two
# YRADIATORs at the same places, the two directions against each other within the pistons' asymmetry.
for airload in ("piston", "rayleigh"):
    rec = """reciprocity of two discs on a box
.options rho=1.21 c=343 validity=off
%s
.model b1 enclosure %s
.model b2 enclosure %s
.model b3 enclosure %s
.model b4 enclosure %s
* disc p driven at 1 m/s, disc q blocked: the force on q
I1 0 m1 AC 1
YZFEA d1 m1 0 model=p enclosure=b1 x=0.01 y=-0.015 airload=%s
I2 0 g1 AC 0
YZFEA e1 g1 0 model=q enclosure=b1 y=0.02 airload=%s
* q driven, p blocked: the force on p
I3 0 m2 AC 0
YZFEA d2 m2 0 model=p enclosure=b2 x=0.01 y=-0.015 airload=%s
I4 0 g2 AC 1
YZFEA e2 g2 0 model=q enclosure=b2 y=0.02 airload=%s
* the same with YRADIATORs of their areas (the flows the discs'): Z_21 S_p S_q and Z_12 S_p S_q
I5 0 m3 AC {area(p)}
YRADIATOR p3 m3 0 a={sqrt(area(p)/pi)} enclosure=b3 x=0.01 y=-0.015
I6 0 g3 AC 0
YRADIATOR q3 g3 0 a={sqrt(area(q)/pi)} enclosure=b3 y=0.02
I7 0 m4 AC 0
YRADIATOR p4 m4 0 a={sqrt(area(p)/pi)} enclosure=b4 x=0.01 y=-0.015
I8 0 g4 AC {area(q)}
YRADIATOR q4 g4 0 a={sqrt(area(q)/pi)} enclosure=b4 y=0.02
.ac lin 4 500 8k
.print ac vr(g1) vi(g1) vr(m2) vi(m2) vr(g3) vi(g3) vr(m4) vi(m4) q(p3) q(q4)
.end
""" % ((DISCS,) + (BOX,) * 4 + (airload,) * 4)
    h, rows = run_deck(rec, args=("--no-cache",))
    fwd = bwd = recip = bem = 0.0
    for i in range(len(rows)):
        sp, sq = column(h, rows, "q(p3)")[i], column(h, rows, "q(q4)")[i]
        z21, z12 = cv(h, rows, i, "g1"), cv(h, rows, i, "m2")
        p21, p12 = sq * cv(h, rows, i, "g3"), sp * cv(h, rows, i, "m4")
        fwd, bwd = max(fwd, rel(z21, p21)), max(bwd, rel(z12, p12))
        recip, bem = max(recip, rel(z21, z12)), max(bem, rel(p21, p12))
    print("airload=%s: the force on blocked q per unit velocity of p against the pistons' %.2g, on blocked p per "
          "unit velocity of q %.2g; the two directions %.2g apart (the pistons' %.2g)"
          % (airload, fwd, bwd, recip, bem))
    tol = 1e-6 if airload == "piston" else 2e-3
    ck.true("airload=%s: p's force on blocked q = the pistons' within %g (%.2g)" % (airload, tol, fwd), fwd <= tol)
    ck.true("airload=%s: q's force on blocked p = the pistons' within %g (%.2g)" % (airload, tol, bwd), bwd <= tol)
    ck.true("airload=%s: reciprocity within the BEM's own asymmetry, 1 %% (%.2g; the pistons' %.2g)"
            % (airload, recip, bem), recip <= 0.01 and abs(recip - bem) <= 0.1 * bem + 1e-6)

# --- 3. no warning; one and two threads ---------------------------------------------------------------
deck = pair_deck(("one", "two"), SIDE, ("rayleigh", "rayleigh"), "0.5 30", "y=0.03 face=back",
                 "ir(d1) ii(d1) ir(d2) ii(d2) ir(w) ii(w) spl(d1, d2, w, r=1) swl(d1, d2, w)")
p = run_text(deck, args=("--no-cache",))
ck.true("two diaphragms on one box: no warning (%r)" % p.stderr, p.returncode == 0 and p.stderr == "")
fd, path = tempfile.mkstemp(suffix=".cir")
with os.fdopen(fd, "w") as fh:
    fh.write(deck)
outs = [subprocess.run([MSSPICE, "run", path, "--no-cache", "--digits", "16", "-j", str(nt)], capture_output=True,
                       text=True, env=dict(os.environ, OMP_NUM_THREADS=str(nt))).stdout for nt in (1, 2)]
os.unlink(path)
ck.true("two diaphragms and a radiator on a box, airload=rayleigh: the same output on one and two threads",
        outs[0] == outs[1] and outs[0], outs)
ck.done()
