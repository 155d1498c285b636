"""A FEA diaphragm's own sound field (spl(), splp(), swl(), di() of YZFEA
and YZFEA2) against closed forms written here:
- a stiff free disc driven over its whole surface moves as a rigid piston:
  on its axis the exact baffled-piston pressure
  p = rho c (q/S) (e^{-jkz} - e^{-jk sqrt(z^2 + a^2)}) near and far, off the
  axis at 50 m the far field j w rho q e^{-jkr}/(2 pi r) 2 J1(ka s)/(ka s),
  its power Re(Z) |q|^2 with Re Z = rho c/S (1 - J1(2ka)/ka) and its
  directivity index 10 log10((ka)^3/(ka - J1(2ka))), a the radius of the
  mesh's area S, q its volume velocity in the circuit;
- with a piston (YRADIATOR) of the same volume velocity at the same place,
  the two interfere: +6.02 dB in spl() and swl();
- a clamped disc at its first mode radiates that mode's far field: the
  shape W(r) = J0(lam r/a) - J0(lam)/I0(lam) I0(lam r/a), lam = 3.1962
  (Leissa), F(theta) = integral of W(r) J0(k r sin theta) r dr (Simpson
  here), its level off the axis re the axis;
- swl() from the far field equals the sphere integral at a finite radius.
"""
import cmath, math
from msrun import MSSPICE, run_deck, run_text, column, Checks, j1, struve_h1

RHO, C = 1.21, 343.0
ck = Checks()


def jn(n, x):
    s, term, k = 0.0, (x / 2) ** n / math.factorial(n), 0
    while abs(term) > 1e-18 * max(1.0, abs(s)) or k < 5:
        s += term
        k += 1
        term *= -(x / 2) ** 2 / (k * (k + n))
    return s


def i0(x):
    s, term, k = 0.0, 1.0, 0
    while abs(term) > 1e-18 * max(1.0, abs(s)) or k < 5:
        s += term
        k += 1
        term *= (x / 2) ** 2 / (k * k)
    return s


def spl(p):
    return 20 * math.log10(abs(p) / 20e-6)


# --- 1. the rigid piston ---------------------------------------------------
rigid = """rigid disc
.options rho=1.21 c=343 validity=off
.model p shell63 (geometry=disc a=8m e=400g nu=0.3 rho=100 t=0.5m nc=8 nr=8 radiate=all drive=all fix=none zeta=0.01)
I1 0 m1 AC 1
YZFEA2 dia m1 0 m2 0 model=p
YTRANSFORMER sd m2 0 f 0 n={area(p)}
YRADIATOR front f 0 a={sqrt(area(p)/pi)}
I2 0 n1 AC 1
YZFEA one n1 0 model=p
.ac lin 8 500 20k
.print ac q(dia) q(front) spl(dia, r=1) splp(dia, r=1) spl(dia, r=0.02) splp(dia, r=0.02) spl(dia, r=50, angle=40)
+ spl(dia, r=50, angle=75, phi=90) swl(dia) di(dia) di(dia, angle=60) spl(dia, front, r=1) swl(dia, front) swl(dia, r=2)
+ q(one) spl(one, r=1) splp(one, r=1)
.end
"""
h, rows = run_deck(rigid, args=("--no-cache",))
# the radiating area, as area() gives it (the mesh's polygon), and its radius
S = run_deck(""".options rho=1.21 c=343
.model p shell63 (geometry=disc a=8m e=400g nu=0.3 rho=100 t=0.5m nc=8 nr=8 radiate=all drive=all fix=none zeta=0.01)
V1 1 0 AC {area(p)}
R1 1 0 1
.ac lin 1 1k 1k
.print ac vm(1)
.end
""")[1][0][1]
a = math.sqrt(S / math.pi)
col = lambda n: column(h, rows, n)
worst = {}
def track(key, d):
    worst[key] = max(worst.get(key, 0.0), abs(d))
for i, f in enumerate(col("freq")):
    w = 2 * math.pi * f
    k = w / C
    q = col("q(front)")[i]   # the surface's volume velocity in the circuit: the piston's flow
    track("q", col("q(dia)")[i] / q - 1)
    for z, nm in ((1.0, "1"), (0.02, "0.02")):
        p = RHO * C * q / S * (cmath.exp(-1j * k * z) - cmath.exp(-1j * k * math.sqrt(z * z + a * a)))
        track("axis " + nm, col("spl(dia,r=%s)" % nm)[i] - spl(p))
    for ang, nm in ((40, "spl(dia,r=50,angle=40)"), (75, "spl(dia,r=50,angle=75,phi=90)")):
        x = k * a * math.sin(math.radians(ang))
        p = w * RHO * q / (2 * math.pi * 50) * 2 * j1(x) / x
        track("off axis", col(nm)[i] - spl(p))
    ka = k * a
    P = RHO * C / S * (1 - j1(2 * ka) / ka) * q * q
    track("swl", col("swl(dia)")[i] - 10 * math.log10(P / 1e-12))
    track("swl r=2", col("swl(dia,r=2)")[i] - col("swl(dia)")[i])
    track("di", col("di(dia)")[i] - 10 * math.log10(ka ** 3 / (ka - j1(2 * ka))))
    x = ka * math.sin(math.radians(60))
    track("di 60", col("di(dia,angle=60)")[i] - 10 * math.log10(ka ** 3 / (ka - j1(2 * ka)) * (2 * j1(x) / x) ** 2))
    # a piston of the same flow at the same place: their pressures add
    p1 = RHO * C * q / S * (cmath.exp(-1j * k) - cmath.exp(-1j * k * math.sqrt(1 + a * a)))
    pf = 1j * w * RHO * q * cmath.exp(-1j * k) / (2 * math.pi)
    track("interference", col("spl(dia,front,r=1)")[i] - spl(p1 + pf))
    track("swl interference", col("swl(dia,front)")[i] - col("swl(dia)")[i] - 10 * math.log10(4))
    track("one-port", col("spl(one,r=1)")[i] - col("spl(dia,r=1)")[i])
    track("one-port phase", col("splp(one,r=1)")[i] - col("splp(dia,r=1)")[i])
tol = {"q": 1e-9, "axis 1": 0.001, "axis 0.02": 0.001, "off axis": 0.001, "swl": 0.001, "swl r=2": 0.001,
       "di": 0.001, "di 60": 0.001, "interference": 0.001, "swl interference": 0.001, "one-port": 1e-5,
       "one-port phase": 1e-4}
print("rigid disc, worst differences (dB, or ratio for q):", ", ".join("%s %.2g" % (k, v) for k, v in worst.items()))
for key in tol:
    ck.true("rigid disc: %s within %g (%.3g)" % (key, tol[key], worst.get(key, float("nan"))),
            worst.get(key, float("inf")) <= tol[key])

# --- 2. the clamped plate's first mode ---------------------------------------
A = 0.05
plate = """clamped plate
.options rho=1.21 c=343 validity=off
.model p shell63 (geometry=disc a=50m e=70g nu=0.3 rho=2700 t=3m nc=16 nr=16 drive=all radiate=all zeta=0.002)
I1 0 m AC 1
YZFEA dia m 0 model=p
.ac lin 1 {f01} {f01}
.print ac spl(dia, r=50) spl(dia, r=50, angle=30) spl(dia, r=50, angle=60) spl(dia, r=50, angle=85) q(dia)
.end
"""
modes = run_text(plate.replace("{f01}", "3000"), cmd="modes", args=("-n", "1"))
f01 = float(modes.stdout.splitlines()[1].split(",")[1])
h, rows = run_deck(plate.replace("{f01}", repr(f01)), args=("--no-cache",))
k = 2 * math.pi * f01 / C
LAM = 3.19622
def W(r):
    return jn(0, LAM * r / A) - jn(0, LAM) / i0(LAM) * i0(LAM * r / A)
def F(th):
    n = 400
    hh = A / n
    s = 0.0
    for j in range(n + 1):
        r = j * hh
        wgt = 1 if j in (0, n) else (4 if j % 2 else 2)
        s += wgt * W(r) * jn(0, k * r * math.sin(th)) * r
    return s * hh / 3
F0 = F(0)
# far on the axis a baffled surface's pressure is j w rho q/(2 pi r), q its volume velocity, whatever its shape:
# the field's own volume velocity against the circuit's (the FEA's u_mean times the area)
qc = column(h, rows, "q(dia)")[0]
ck.close("clamped plate at its first mode: axis level at 50 m against the circuit's volume velocity",
         column(h, rows, "spl(dia,r=50)")[0], spl(2 * math.pi * f01 * RHO * qc / (2 * math.pi * 50)), atol=0.01)
for ang in (30, 60, 85):
    want = 20 * math.log10(abs(F(math.radians(ang)) / F0))
    got = column(h, rows, "spl(dia,r=50,angle=%d)" % ang)[0] - column(h, rows, "spl(dia,r=50)")[0]
    x = k * A * math.sin(math.radians(ang))
    piston = 20 * math.log10(abs(2 * j1(x) / x))
    print("clamped plate, %d deg: %.4f dB, closed form %.4f dB, piston %.4f dB" % (ang, got, want, piston))
    ck.close("clamped plate's first mode at %.1f Hz, %d deg re the axis (the piston's: %.2f dB)" % (f01, ang, piston),
             got, want, atol=0.01)
    ck.true("the mode's pattern differs from the piston's at %d deg" % ang, abs(want - piston) > 0.5, (want, piston))

# --- 3. the Rayleigh air load of a rigid disc: the piston's radiation impedance ----------
air = """rigid disc, air load
.options rho=1.21 c=343 validity=off
.model p shell63 (geometry=disc a=8m e=400g nu=0.3 rho=100 t=0.5m nc=8 nr=8 radiate=all drive=all fix=none zeta=0.01)
I1 0 m1 AC 1
YZFEA2 wet m1 0 m2 0 model=p airload=rayleigh
V0 m2 0 0
I2 0 n1 AC 1
YZFEA2 dry n1 0 n2 0 model=p airload=piston
V2 n2 0 0
I3 0 k1 AC 1
YZFEA one k1 0 model=p airload=rayleigh
.ac lin 4 2k 20k
.print ac v(m1) v(n1) v(k1)
.end
"""
h, rows = run_deck(air, args=("--no-cache",))
worst = 0.0
for i, f in enumerate(column(h, rows, "freq")):
    k = 2 * math.pi * f / C
    ka = k * a
    zcf = RHO * C * S * (1 - j1(2 * ka) / ka + 1j * struve_h1(2 * ka) / ka)
    zw = complex(column(h, rows, "vr(m1)")[i], column(h, rows, "vi(m1)")[i])
    zd = complex(column(h, rows, "vr(n1)")[i], column(h, rows, "vi(n1)")[i])
    z1 = complex(column(h, rows, "vr(k1)")[i], column(h, rows, "vi(k1)")[i])
    worst = max(worst, abs((zw - zd) - zcf) / abs(zcf))
    ck.close("YZFEA airload=rayleigh = YZFEA2's at %g Hz" % f, abs(z1 - zw) / abs(zw), 0, atol=1e-6)
# the frequencies of the air load on the threads: the same bytes on one and two
import os, subprocess, tempfile
fd, path = tempfile.mkstemp(suffix=".cir")
with os.fdopen(fd, "w") as fh:
    fh.write(air)
outs = [subprocess.run([MSSPICE, "run", path, "--no-cache", "--digits", "16"], capture_output=True, text=True,
                       env=dict(os.environ, OMP_NUM_THREADS=str(nt))).stdout for nt in (1, 2)]
os.unlink(path)
ck.true("airload=rayleigh: the same output on one and two threads", outs[0] == outs[1] and outs[0], outs)
print("rigid disc, airload=rayleigh: Z less the dry Z against the piston's radiation impedance: %.2g" % worst)
ck.true("rigid disc: the Rayleigh air load is the piston's radiation impedance within 0.1 %% (%.2g)" % worst,
        worst <= 1e-3)

# --- 4. misuse ---------------------------------------------------------------
full = rigid.replace(".options rho=1.21", ".options space=full rho=1.21")
p = run_text(full, args=("--no-cache", "-o", "/dev/null"))
ck.true("space=full with a diaphragm's own field is an error", p.returncode != 0 and "infinite baffle" in p.stderr,
        p.stderr[-300:])
ck.done()
