"""The disc builder's ring group: a clamped aluminium disc (a = 20 mm,
t = 0.5 mm) driven at a ring of radius b by drive=ring has its fundamental
at the closed form of a clamped circular plate, f01 = 10.2158/(2 pi a^2)
sqrt(D/(rho t)), D = E t^3/(12 (1 - nu^2)) (Leissa), within 0.5 %, for
rings at 5, 8 and 12 mm (the fundamental is the plate's, wherever the
drive), and the mechanical impedance F/u_mean has its minimum there (the
sweep's 5 Hz grid)."""
import math, os, subprocess, tempfile
from msrun import MSSPICE, Checks

E, NU, RHO, T, A = 70e9, 0.3, 2700.0, 0.5e-3, 0.02
D = E * T ** 3 / (12 * (1 - NU * NU))
F01 = 10.2158 / (2 * math.pi * A * A) * math.sqrt(D / (RHO * T))
ck = Checks()


def run(args, text):
    fd, path = tempfile.mkstemp(suffix=".cir")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    try:
        p = subprocess.run([MSSPICE, *args[:1], path, *args[1:]], capture_output=True, text=True)
    finally:
        os.unlink(path)
    if p.returncode:
        raise SystemExit("msspice failed: %s" % p.stderr)
    return p.stdout


for b in ("5m", "8m", "12m"):
    deck = """ring drive
.model p shell63 (geometry=disc a=20m ring=%s e=70g nu=0.3 rho=2700 t=0.5m nc=8 nr=12 drive=ring radiate=all zeta=0.005)
I1 0 m AC 1
YZFEA zp m 0 model=p
.ac lin 261 2.5k 3.8k
.print ac vm(m)
.meas ac fr MINAT vm(m)
.end
""" % b
    modes = run(["modes", "-n", "1"], deck).splitlines()
    f1 = float(modes[1].split(",")[1])
    ck.close("ring %s: fundamental against the clamped plate" % b, f1, F01, rtol=0.005)
    meas = run(["run", "--meas", "-", "-o", os.devnull, "--no-cache"], deck).splitlines()
    ck.close("ring %s: |Z| minimum at the fundamental" % b, float(meas[1]), f1, atol=5.0)
print("closed form f01 = %.2f Hz" % F01)
ck.done()
