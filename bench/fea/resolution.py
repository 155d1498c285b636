"""The shell's modes against the elements a bending wavelength: a simply
supported square plate (0.02 m, a 50 um PEI film) on n x n quads, its modes
against Navier's exact f_mn = pi/2 (m^2 + n^2)/a^2 sqrt(D/(rho t)), each at
the elements its bending wavelength holds there, 2 pi (D/(rho t))^(1/4) /
sqrt(2 pi f) over the element's side. The table behind the mesh check of
msspice's shell63 models (docs/fea-validation.md): the error is about
140/N^2 % at N elements a wavelength.
Run it:  python3 bench/fea/resolution.py   (MSSPICE=build/msspice by default)"""
import math, os, subprocess, sys, tempfile

MSSPICE = os.environ.get("MSSPICE", "build/msspice")
E, NU, RHO, T, A = 3.35e9, 0.36, 1270.0, 50e-6, 0.02
D = E * T ** 3 / (12 * (1 - NU * NU))
c = math.sqrt(D / (RHO * T))
exact = sorted(math.pi / 2 * (m * m + n * n) / A ** 2 * c for m in range(1, 12) for n in range(1, 12))
print("n   elements a wavelength / error of the mode (the k-th of Navier's, k = 1, 5, 10, 20, 30)")
for n in (6, 8, 12, 16, 24):
    fd, path = tempfile.mkstemp(suffix=".cir")
    with os.fdopen(fd, "w") as f:
        f.write("ss\n.model p shell63 (geometry=rect lx=%r ly=%r nx=%d ny=%d e=%r nu=%r rho=%r t=%r fix=edge:123)\n.end\n"
                % (A, A, n, n, E, NU, RHO, T))
    p = subprocess.run([MSSPICE, "modes", path, "-n", "30"], capture_output=True, text=True)
    os.unlink(path)
    if p.returncode:
        sys.exit(p.stderr)
    got = [float(l.split(",")[1]) for l in p.stdout.splitlines()[1:]]
    h = A / n
    cells = []
    for k in (0, 4, 9, 19, 29):
        lam = 2 * math.pi * math.sqrt(c) / math.sqrt(2 * math.pi * got[k])
        cells.append("%4.1f / %+6.1f %%" % (lam / h, 100 * (got[k] / exact[k] - 1)))
    print("%-3d " % n + "   ".join(cells))
