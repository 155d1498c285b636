"""Shared helpers of the physics tests: run msspice on a deck given as text
or as a file, and read the CSV it prints."""
import csv, io, os, subprocess, sys, tempfile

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
