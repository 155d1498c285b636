"""Shared helpers of the physics tests: run msspice on a deck given as text
or as a file, read the CSV it prints, check figures, and the closed forms and
geometry that several tests use."""
import csv, io, math, os, subprocess, sys, tempfile

MSSPICE = os.environ.get("MSSPICE", "build/msspice")


def run_deck(text=None, path=None, args=()):
    """Returns (header, rows) with rows as lists of floats."""
    tmp = None
    if text is not None:
        fd, tmp = tempfile.mkstemp(suffix=".cir")
        with os.fdopen(fd, "w") as f:
            f.write(text)
        path = tmp
    try:
        p = subprocess.run([MSSPICE, "run", path, "--digits", "16", *args],
                           capture_output=True, text=True)
    finally:
        if tmp:
            os.unlink(tmp)
    if p.returncode != 0:
        raise RuntimeError("msspice failed (%d): %s" % (p.returncode, p.stderr))
    r = list(csv.reader(io.StringIO(p.stdout)))
    return r[0], [[float(x) for x in row] for row in r[1:]]


def run_text(text, args=(), cmd="run"):
    """msspice CMD on a deck given as text: the CompletedProcess (stdout, stderr, returncode)."""
    fd, path = tempfile.mkstemp(suffix=".cir")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    try:
        return subprocess.run([MSSPICE, cmd, path, *args], capture_output=True, text=True)
    finally:
        os.unlink(path)


def column(header, rows, name):
    j = header.index(name)
    return [row[j] for row in rows]


def rk4(deriv, t, t1, p, u, n):
    """n classical Runge-Kutta steps of the pair (p, u)' = deriv(t, p, u) from t to t1."""
    h = (t1 - t) / n
    for _ in range(n):
        a1, b1 = deriv(t, p, u)
        a2, b2 = deriv(t + h / 2, p + h / 2 * a1, u + h / 2 * b1)
        a3, b3 = deriv(t + h / 2, p + h / 2 * a2, u + h / 2 * b2)
        a4, b4 = deriv(t + h, p + h * a3, u + h * b3)
        p += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
        u += h / 6 * (b1 + 2 * b2 + 2 * b3 + b4)
        t += h
    return p, u


class Checks:
    """Counts checks; prints each failure; exit status says if any failed."""

    def __init__(self):
        self.n = 0
        self.failed = 0

    def close(self, what, got, want, rtol=None, atol=None):
        self.n += 1
        tol = (atol or 0) + (rtol or 0) * abs(want)
        ok = abs(got - want) <= tol
        if not ok:
            self.failed += 1
            print("FAIL %s: got %.12g, want %.12g (tol %.3g)" % (what, got, want, tol))
        return ok

    def true(self, what, cond, detail=""):
        self.n += 1
        if not cond:
            self.failed += 1
            print("FAIL %s %s" % (what, detail))
        return cond

    def done(self):
        print("%d checks, %d failed" % (self.n, self.failed))
        sys.exit(1 if self.failed else 0)


def j1(x):
    """Bessel J1 by its power series (to x of about 25)."""
    s, term, k = 0.0, x / 2, 0
    while abs(term) > 1e-18 * max(1.0, abs(s)) or k < 5:
        s += term
        k += 1
        term *= -(x / 2) ** 2 / (k * (k + 1))
    return s


def struve_h1(x):
    """Struve H1 by its power series (the baffled piston's reactance)."""
    s, k = 0.0, 0
    while True:
        t = (-1) ** k * (x / 2) ** (2 * k + 2) / (math.gamma(k + 1.5) * math.gamma(k + 2.5))
        s += t
        k += 1
        if abs(t) < 1e-17 * max(1.0, abs(s)) and k > 3:
            return s


def icosphere(levels):
    """The unit sphere's polyhedron: an icosahedron's faces split in four levels times, the new vertices
    pushed out to the sphere. Returns (vertices, faces), faces as index triples, outward by the right hand."""
    t = (1 + 5 ** 0.5) / 2
    v = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
         [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]]
    v = [[c / math.sqrt(sum(x * x for x in p)) for c in p] for p in v]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
         (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
         (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        mid, nf = {}, []

        def m(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                p = [(v[a][c] + v[b][c]) / 2 for c in range(3)]
                n = math.sqrt(sum(x * x for x in p))
                v.append([x / n for x in p])
                mid[key] = len(v) - 1
            return mid[key]
        for a, b, c in f:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    return v, f


def write_msh(path, names, v, f, group=lambda face: 1):
    """A Gmsh 2.2 ASCII file of triangles: names[k] is physical surface k + 1, v the nodes' coordinates,
    f the triangles (0-based node triples), group(triangle) the physical surface each belongs to."""
    with open(path, "w") as out:
        out.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n%d\n" % len(names))
        for k, name in enumerate(names):
            out.write("2 %d \"%s\"\n" % (k + 1, name))
        out.write("$EndPhysicalNames\n$Nodes\n%d\n" % len(v))
        for i, p in enumerate(v):
            out.write("%d %.15g %.15g %.15g\n" % (i + 1, p[0], p[1], p[2]))
        out.write("$EndNodes\n$Elements\n%d\n" % len(f))
        for i, t in enumerate(f):
            g = group(t)
            out.write("%d 2 2 %d %d %d %d %d\n" % (i + 1, g, g, t[0] + 1, t[1] + 1, t[2] + 1))
        out.write("$EndElements\n")
