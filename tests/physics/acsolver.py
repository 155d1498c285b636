"""The AC solvers against each other and against a dense nodal solve
written here: .options acsolver=mumps (MUMPS's L D L^T on a complex
symmetric matrix, L U otherwise) and acsolver=klu on an RLC grid agree to
1e-12 and match a banded Gaussian elimination of the grid's nodal
admittances, written here, to 1e-10; a VCVS amplifier (an unsymmetric matrix) goes through MUMPS's
unsymmetric route and matches its closed form; MUMPS's results are the
same bytes on 1 and 2 threads and any blocking of the points; acsolver=auto
keeps KLU on a small deck."""
import math, os, subprocess, tempfile
from msrun import MSSPICE, Checks

ck = Checks()
N = 20                                    # grid side
RS, CN, LC = 50.0, 100e-12, 1e-6          # source resistance; node capacitance; inductor at the far corner
FREQS = [10 ** (k / 4) for k in range(0, 33)]   # 1 Hz .. 100 MHz


def rgrid(r, c):                          # a resistance that varies over the grid: no symmetry of values
    return 100.0 * (1 + ((7 * r + 3 * c) % 5) / 10)


def node(r, c):
    return "g%d_%d" % (r, c)


def deck(solver):
    lines = ["RLC grid %dx%d" % (N, N), "V1 in 0 AC 1", "Rs in %s %g" % (node(0, 0), RS)]
    for r in range(N):
        for c in range(N):
            if c + 1 < N:
                lines.append("Rh%d_%d %s %s %.17g" % (r, c, node(r, c), node(r, c + 1), rgrid(r, c)))
            if r + 1 < N:
                lines.append("Rv%d_%d %s %s %.17g" % (r, c, node(r, c), node(r + 1, c), rgrid(c, r)))
            lines.append("C%d_%d %s 0 %g" % (r, c, node(r, c), CN))
    lines.append("L1 %s 0 %g" % (node(N - 1, N - 1), LC))
    lines.append(".options acsolver=%s" % solver)
    lines.append(".ac list " + " ".join("%.17g" % f for f in FREQS))
    probes = [node(N - 1, N - 1), node(N // 2, N // 2), node(0, N - 1), node(0, 0)]
    lines.append(".print ac " + " ".join("vr(%s) vi(%s)" % (p, p) for p in probes))
    lines.append(".end")
    return "\n".join(lines) + "\n", probes


def run(text, args=(), env=None):
    fd, path = tempfile.mkstemp(suffix=".cir")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    try:
        p = subprocess.run([MSSPICE, "run", path, "--digits", "17", "--stats", *args], capture_output=True,
                           text=True, env=dict(os.environ, **(env or {})))
    finally:
        os.unlink(path)
    if p.returncode != 0:
        raise RuntimeError("msspice failed (%d): %s" % (p.returncode, p.stderr))
    return p


def values(p):
    rows = [[float(x) for x in line.split(",")] for line in p.stdout.splitlines()[1:]]
    return [[complex(row[1 + 2 * j], row[2 + 2 * j]) for j in range((len(row) - 1) // 2)] for row in rows]


def dense(probes):
    """Node voltages from Y v = i: the grid's nodal admittances, the source
    as its Norton equivalent (1 V behind RS into g0_0), by Gaussian
    elimination within the band of N (no pivoting: the real part of Y, the
    conductances, is positive definite, which bounds the growth)."""
    n = N * N
    idx = {node(r, c): r * N + c for r in range(N) for c in range(N)}
    out = []
    for f in FREQS:
        w = 2 * math.pi * f
        Y = [[0j] * n for _ in range(n)]
        def add(a, b, y):
            Y[a][a] += y
            if b is not None:
                Y[b][b] += y
                Y[a][b] -= y
                Y[b][a] -= y
        for r in range(N):
            for c in range(N):
                if c + 1 < N:
                    add(idx[node(r, c)], idx[node(r, c + 1)], 1 / rgrid(r, c))
                if r + 1 < N:
                    add(idx[node(r, c)], idx[node(r + 1, c)], 1 / rgrid(c, r))
                add(idx[node(r, c)], None, 1j * w * CN)
        add(idx[node(N - 1, N - 1)], None, 1 / (1j * w * LC))
        add(idx[node(0, 0)], None, 1 / RS)
        v = [0j] * n
        v[idx[node(0, 0)]] = 1 / RS
        for k in range(n):
            rk, top = Y[k], min(n, k + N + 1)
            for i in range(k + 1, top):
                ri = Y[i]
                m = ri[k] / rk[k]
                if m:
                    for j in range(k, top):
                        ri[j] -= m * rk[j]
                    v[i] -= m * v[k]
        for k in range(n - 1, -1, -1):
            rk = Y[k]
            acc = v[k]
            for j in range(k + 1, min(n, k + N + 1)):
                acc -= rk[j] * v[j]
            v[k] = acc / rk[k]
        out.append([v[idx[p]] for p in probes])
    return out


text_m, probes = deck("mumps")
text_k, _ = deck("klu")
pm, pk = run(text_m), run(text_k)
vm, vk, vd = values(pm), values(pk), dense(probes)
ck.true("grid: the points of acsolver=mumps", len(vm) == len(FREQS) and len(vk) == len(FREQS))
ck.true("grid: MUMPS's symmetric route", "MUMPS factored %d points as complex symmetric (L D L^T), 0 as unsymmetric"
        % len(FREQS) in pm.stderr, pm.stderr)
ck.true("grid: acsolver=klu leaves MUMPS out", "MUMPS" not in pk.stderr, pk.stderr)
worst_mk = worst_md = worst_kd = 0
for a, b, d in zip(vm, vk, vd):
    for x, y, z in zip(a, b, d):
        worst_mk = max(worst_mk, abs(x - y) / abs(y))
        worst_md = max(worst_md, abs(x - z) / abs(z))
        worst_kd = max(worst_kd, abs(y - z) / abs(z))
ck.close("grid: mumps against klu, worst relative difference", worst_mk, 0, atol=1e-12)
ck.close("grid: mumps against the dense solve", worst_md, 0, atol=1e-10)
ck.close("grid: klu against the dense solve", worst_kd, 0, atol=1e-10)

# auto on a deck of 401 unknowns: KLU (auto never takes MUMPS)
pa = run(text_m.replace("acsolver=mumps", "acsolver=auto"))
ck.true("grid: acsolver=auto keeps KLU on a small deck", "MUMPS" not in pa.stderr and pa.stdout == pk.stdout)

# the same bytes on 1 and 2 threads, whatever the blocking
for args, env in ((("-j", "2"), {}), (("-j", "2"), {"MSSPICE_BLOCK": "3"}), (("-j", "1"), {"MSSPICE_BLOCK": "7"})):
    p = run(text_m, args, env)
    ck.true("grid: mumps on %s %s: the bytes of one thread" % (" ".join(args), env), p.stdout == pm.stdout)

# an unsymmetric matrix: a VCVS (gain 10) after a divider, into an RC low-pass
R3, C3 = 100.0, 1e-6
vcvs = """VCVS amplifier
V1 in 0 AC 1
R1 in a 1k
R2 a 0 1k
E1 out 0 a 0 10
R3 out b %g
C3 b 0 %g
.options acsolver=mumps
.ac dec 5 10 100k
.print ac vr(b) vi(b)
.end
""" % (R3, C3)
pv = run(vcvs)
rows = [[float(x) for x in line.split(",")] for line in pv.stdout.splitlines()[1:]]
ck.true("vcvs: MUMPS's unsymmetric route", "0 points as complex symmetric (L D L^T), %d as unsymmetric (L U)" % len(rows)
        in pv.stderr, pv.stderr)
for f, re_, im in rows:
    want = 5 / (1 + 1j * 2 * math.pi * f * R3 * C3)
    ck.close("vcvs: v(b) at %g Hz" % f, abs(complex(re_, im) - want), 0, atol=1e-13 * abs(want))
for args, env in ((("-j", "2"), {"MSSPICE_BLOCK": "2"}),):
    ck.true("vcvs: the same bytes on 2 threads", run(vcvs, args, env).stdout == pv.stdout)

# a singular point (an undamped tank at its resonance) is reported as KLU's route reports it
tank = """undamped tank
I1 0 1 AC 1
L1 1 0 {1/(2*pi)}
C1 1 0 {1/(2*pi)}
.options acsolver=%s
.ac list 0.9 1 1.1
.print ac vm(1)
.end
"""
fd, path = tempfile.mkstemp(suffix=".cir")
os.close(fd)
try:
    out = {}
    for solver in ("klu", "mumps"):
        with open(path, "w") as f:
            f.write(tank % solver)
        out[solver] = subprocess.run([MSSPICE, "run", path], capture_output=True, text=True)
finally:
    os.unlink(path)
m, k = out["mumps"], out["klu"]
ck.true("tank: exit 1 and the singular point's error", m.returncode == 1 and "error: singular matrix at 1 Hz" in m.stderr,
        m.stderr)
ck.true("tank: the output and messages of KLU's route", m.stdout == k.stdout and m.stderr == k.stderr)
# the resonance's neighbours against the closed form |Z| = 1 / |j w C + 1 / (j w L)|
for line in m.stdout.splitlines()[1:]:
    f, v = line.split(",")
    if v != "nan":
        w = 2 * math.pi * float(f)
        ck.close("tank: vm(1) at %s Hz" % f, float(v), 1 / abs(1j * w / (2 * math.pi) + 2 * math.pi / (1j * w)), rtol=1e-9)

print("%d checks, %d failed" % (ck.n, ck.failed))
raise SystemExit(1 if ck.failed else 0)
