"""The lumped twin of an FEA diaphragm (msspice ts, msspice modes --lumped)
against the clamped circular plate in closed form (plate.py): a film disc
(a = 8 mm, t = 50 um PEI) driven by a ring at b = 4.5 mm. For the first
mode, W_1 and its modal mass m_1 = rho t int W_1^2 dA:
    mmd = m_1 / W_1(b)^2          (the mode's mass seen at the coil)
    kms = w_1^2 mmd
    sd  = S_1 / W_1(b)            (U = sd u_c in that mode)
    mr  = m_1 A^2 / S_1^2         (its mass at the mean velocity)
    meff_z = (rho t S_1)^2 / m_1  (what msspice modes prints)
    participation = (W_1(b)^2 / (m_1 w_1^2)) / X_cc(0)
and the static stiffnesses 1/X_cc(0), 1/X_rc(0) of the modal sums (30
modes). The mesh's error (O(h^2), 0.1 % in f_1 here) bounds the agreement:
0.5 % for the masses, stiffnesses and areas."""
import csv, io, math, os, subprocess, tempfile
from msrun import MSSPICE, Checks
from plate import ClampedPlate

ck = Checks()
deck = """disc twin
.model p shell63 (geometry=disc a=8m ring=4.5m e=3.35g nu=0.36 rho=1270 t=50u nc=16 nr=24 drive=ring radiate=all
+ zeta=0.05)
V1 1 0 AC 1
Re 1 2 8
YGYRATOR bl 2 0 m1 0 r=0.5
YZFEA2 dia m1 0 m2 0 model=p
YTRANSFORMER sd m2 0 f 0 n={area(p)}
YRADIATOR rad f 0 a=8m
.ac dec 10 100 10k
.print ac zm(v1)
.end
"""
fd, path = tempfile.mkstemp(suffix=".cir")
with os.fdopen(fd, "w") as f:
    f.write(deck)
try:
    ts = subprocess.run([MSSPICE, "ts", path],
                        capture_output=True, text=True)
    lm = subprocess.run([MSSPICE, "modes", path, "--lumped"], capture_output=True, text=True)
finally:
    os.unlink(path)
ck.true("msspice ts runs", ts.returncode == 0, ts.stderr)
ck.true("msspice modes --lumped runs", lm.returncode == 0, lm.stderr)
rows = {(r[0], r[1]): float(r[2]) for r in list(csv.reader(io.StringIO(ts.stdout)))[1:] if r[2]}
lrows = {r[1]: float(r[2]) for r in list(csv.reader(io.StringIO(lm.stdout)))[1:] if r[2]}
get = lambda k: rows[("dia", k)]

p = ClampedPlate(8e-3, 50e-6, 3.35e9, 0.36, 1270, nmodes=30)
b = 4.5e-3
W1, m1, S1, w1 = p.W(0, b), p.m[0], p.S[0], math.sqrt(p.w2[0])
X0 = p.receptance(0.0, b)
want = {
    "fs": w1 / (2 * math.pi),
    "mmd": m1 / W1 ** 2,
    "kms": w1 ** 2 * m1 / W1 ** 2,
    "sd": S1 / W1,
    "mr": m1 * p.A ** 2 / S1 ** 2,
    "meff_z": (p.mu * S1) ** 2 / m1,
    "participation": (W1 ** 2 / (m1 * w1 ** 2)) / X0[0][0].real,
    "kcoil": 1 / X0[0][0].real,
    "kmean": 1 / X0[1][0].real,
    "sd_static": p.A * X0[1][0].real / X0[0][0].real,
}
for k, v in want.items():
    ck.close("ts %s against the clamped plate" % k, get(k), v, rtol=0.005)
    ck.true("modes --lumped %s = ts's" % k, lrows.get(k) == get(k), "%r vs %r" % (lrows.get(k), get(k)))
ck.close("ts rms: 2 zeta w_1 mmd", get("rms"), 2 * 0.05 * w1 * m1 / W1 ** 2, rtol=0.005)
ck.close("ts cms = 1/kms (10 digits)", get("cms"), 1 / get("kms"), rtol=1e-9)
ck.true("the first mode is the one driven", get("mode") == 1)
ck.true("meff_z is not the mass the coil sees (%.3g against %.3g kg)" % (get("meff_z"), get("mmd")),
        abs(get("meff_z") / get("mmd") - 1) > 0.1)
print("mmd %.5g kg (plate %.5g), sd %.5g m^2 (plate %.5g), participation %.5f"
      % (get("mmd"), want["mmd"], get("sd"), want["sd"], get("participation")))
ck.done()
