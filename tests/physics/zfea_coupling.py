"""The FEA diaphragm in the circuit against closed forms.

1. A film disc (a = 8 mm, t = 50 um PEI, clamped) driven by a voice coil at
   b = 4.5 mm, its face in a 1 cm^3 box, Re 8 ohm, Bl 0.5 T m: msspice's
   two-port (YZFEA2 dia m1 0 m2 0, the manual's wiring) against the
   clamped-plate modal two-port of plate.py (ring force and uniform
   pressure, 30 axisymmetric modes, modal damping zeta = 0.1) closed into
   the same circuit,
       Zin = Re + Bl^2 (Y_cc - Y_cr Y_rc Z_L / (1 + Y_rr Z_L)),
       Z_L = A^2 / (j w C_box),
   within 3 % in |Zin| from 100 Hz to 6.8 kHz. The one-port (YZFEA) is far
   off there, and says so: its warning gives the static stiffnesses at the
   coil and at the mean velocity, which the closed form gives as
   1/X_cc(0) and 1/X_rc(0).
2. The rigid-piston limits. A free, very stiff disc (fix=none; first
   flexural mode near 130 kHz) on a lumped suspension, in a vented box:
   the two-port's SPL (magnitude and phase, the vent's flow summed with the
   front's) is the lumped piston's (mass = the disc's, the same suspension
   and Sd), so the natural wiring has the right acoustic polarity. And a
   clamped disc driven by a uniform pressure on its face (drive=all, the
   radiating set itself): the one-port is exact there, and the two forms
   agree to rounding, without a warning."""
import csv, io, math, re
from msrun import Checks, run_text
from plate import ClampedPlate

ck = Checks()


def run(text, *args):
    p = run_text(text, ("--digits", "16", "--no-cache", *args))
    if p.returncode:
        raise SystemExit("msspice failed: %s" % p.stderr)
    table = list(csv.reader(io.StringIO(p.stdout)))
    return [dict(zip(table[0], map(float, l))) for l in table[1:]], p.stderr


RHO, C = 1.21, 343.0
A, T, E, NU, RF, B = 8e-3, 50e-6, 3.35e9, 0.36, 1270.0, 4.5e-3
RE, BL, ZETA, VB = 8.0, 0.5, 0.1, 1e-6
card = ("geometry=disc a=8m ring=4.5m e=3.35g nu=0.36 rho=1270 t=50u nc=16 nr=24 drive=ring radiate=all "
        "zeta=%g" % ZETA)
deck = """coil-driven disc in a 1 cm^3 box
.options rho=1.21 c=343
.model p shell63 (%s)
V1 1 0 AC 1
Re 1 2 8
YGYRATOR bl 2 0 m1 0 r=0.5
YZFEA2 dia m1 0 m2 0 model=p
YTRANSFORMER sd m2 0 b 0 n={area(p)}
Cb b 0 {1u/(1.21*343*343)}
V2 11 0 AC 1
Re2 11 12 8
YGYRATOR bl2 12 0 n1 0 r=0.5
YZFEA one n1 n2 model=p
YTRANSFORMER sd2 n2 0 b2 0 n={area(p)}
Cb2 b2 0 {1u/(1.21*343*343)}
.ac lin 68 100 6.8k
.print ac zr(v1) zi(v1) zr(v2) zi(v2)
.end
""" % card
rows, err = run(deck)
plate = ClampedPlate(A, T, E, NU, RF, nmodes=30)
cb = VB / (RHO * C * C)
worst2, worst1 = (0, 0), (0, 0)
for r in rows:
    f = r["freq"]
    w = 2 * math.pi * f
    Y = plate.mobility(f, B, zeta=ZETA)
    zl = plate.A ** 2 / (1j * w * cb)
    zin = RE + BL * BL * (Y[0][0] - Y[0][1] * Y[1][0] * zl / (1 + Y[1][1] * zl))
    z2 = complex(r["zr(v1)"], r["zi(v1)"])
    z1 = complex(r["zr(v2)"], r["zi(v2)"])
    worst2 = max(worst2, (abs(abs(z2) / abs(zin) - 1), f))
    worst1 = max(worst1, (abs(abs(z1) / abs(zin) - 1), f))
ck.true("two-port within 3 %% of the closed form in |Zin| (worst %.2f %% at %g Hz)" % (100 * worst2[0], worst2[1]),
        worst2[0] <= 0.03)
ck.true("the one-port is far off (worst %.0f %% at %g Hz)" % (100 * worst1[0], worst1[1]), worst1[0] > 0.5)
print("two-port: worst %.2f %% at %g Hz; one-port: worst %.0f %% at %g Hz" % (100 * worst2[0], worst2[1],
                                                                          100 * worst1[0], worst1[1]))
X0 = plate.receptance(0.0, B)
kc, km = 1 / X0[0][0].real, 1 / X0[1][0].real
warn = [l for l in err.splitlines() if "YZFEA 'one': a one-port has one velocity" in l]
ck.true("the one-port warns, once", len(warn) == 1, err)
if warn:
    m = re.search(r"static stiffness ([0-9.e+-]+) N/m at the coil, ([0-9.e+-]+) N/m at the mean velocity", warn[0])
    ck.close("warning: stiffness at the coil against 1/X_cc(0)", float(m.group(1)), kc, rtol=0.01)
    ck.close("warning: stiffness at the mean velocity against 1/X_rc(0)", float(m.group(2)), km, rtol=0.01)
ck.true("the two-port does not warn", "YZFEA2 'dia'" not in err, err)

# 2a. a rigid piston (free, stiff) on a lumped suspension in a vented box, against the lumped piston
rigid = """rigid piston
.options rho=1.21 c=343 validity=off vport=0
.model p shell63 (geometry=disc a=8m ring=4.5m e=400g nu=0.3 rho=100 t=0.5m nc=8 nr=8 drive=ring radiate=all
+ fix=none zeta=0.01)
.param m0={100*0.5m*area(p)}
V1 1 0 AC 1
Re 1 2 8
YGYRATOR bl 2 0 m0 0 r=0.5
Rms m0 ma 0.05
Cms ma m1 1m
YZFEA2 dia m1 0 m2 0 model=p
YTRANSFORMER sd m2 0 f b n={area(p)}
YRADIATOR front f 0 a=8m
YCAVITY box b 0 v=4u
YPORT duct b pp r=1.5m l=10m endcorr=0
YRADIATOR mouth pp 0 a=1.5m
V2 11 0 AC 1
Re2 11 12 8
YGYRATOR bl2 12 0 n0 0 r=0.5
Rms2 n0 na 0.05
Cms2 na nb 1m
Lm2 nb n1 {m0}
YTRANSFORMER sd2 n1 0 f2 b2 n={area(p)}
YRADIATOR front2 f2 0 a=8m
YCAVITY box2 b2 0 v=4u
YPORT duct2 b2 p2 r=1.5m l=10m endcorr=0
YRADIATOR mouth2 p2 0 a=1.5m
.ac dec 20 20 10k
.print ac spl(front, mouth, r=0.05) spl(front2, mouth2, r=0.05) splp(front, mouth, r=0.05) splp(front2, mouth2, r=0.05)
+ zm(v1) zm(v2)
.end
"""
rows, err = run(rigid)
dspl = max(abs(r["spl(front,mouth,r=0.05)"] - r["spl(front2,mouth2,r=0.05)"]) for r in rows)
dph = max(abs(r["splp(front,mouth,r=0.05)"] - r["splp(front2,mouth2,r=0.05)"]) for r in rows)
dz = max(abs(r["zm(v1)"] / r["zm(v2)"] - 1) for r in rows)
ck.true("rigid piston: two-port SPL = the lumped piston's (within 0.005 dB: %.2g)" % dspl, dspl <= 0.005)
ck.true("rigid piston: SPL phase = the lumped piston's (within 0.05 deg: %.2g)" % dph, dph <= 0.05)
ck.true("rigid piston: |Zin| = the lumped piston's (within 1e-4: %.2g)" % dz, dz <= 1e-4)
ck.true("fix=none: no warning", "warning" not in err, err)

# 2b. a drive spread over the radiating set itself: the one-port is exact, the two forms agree
same = """uniform pressure drive
.options rho=1.21 c=343 validity=off
.model p shell63 (geometry=disc a=8m e=3.35g nu=0.36 rho=1270 t=50u nc=12 nr=12 zeta=0.1)
V1 1 0 AC 1
Re 1 2 8
YGYRATOR bl 2 0 m1 0 r=0.5
YZFEA2 dia m1 0 m2 0 model=p
YTRANSFORMER sd m2 0 f b n={area(p)}
YRADIATOR front f 0 a=8m
Cb b 0 {1u/(1.21*343*343)}
V2 11 0 AC 1
Re2 11 12 8
YGYRATOR bl2 12 0 n1 0 r=0.5
YZFEA one n1 n2 model=p
YTRANSFORMER sd2 n2 0 f2 b2 n={area(p)}
YRADIATOR front2 f2 0 a=8m
Cb2 b2 0 {1u/(1.21*343*343)}
.ac dec 10 100 10k
.print ac zm(v1) zm(v2) spl(front, r=0.05) spl(front2, r=0.05) splp(front, r=0.05) splp(front2, r=0.05)
.end
"""
rows, err = run(same)
dz = max(abs(r["zm(v1)"] / r["zm(v2)"] - 1) for r in rows)
dspl = max(abs(r["spl(front,r=0.05)"] - r["spl(front2,r=0.05)"]) for r in rows)
dph = max(abs(r["splp(front,r=0.05)"] - r["splp(front2,r=0.05)"]) for r in rows)
ck.true("drive=radiate: one-port = two-port in |Zin| (%.2g)" % dz, dz <= 1e-9)
ck.true("drive=radiate: one-port = two-port in SPL (%.2g dB, %.2g deg)" % (dspl, dph), dspl <= 1e-8 and dph <= 1e-6)
ck.true("drive=radiate: no one-port warning", "warning" not in err, err)
ck.done()
