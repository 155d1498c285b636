#!/usr/bin/env python3
"""Analytic reference for 044-laplace.cir.

ngspice 39 rejects E/G LAPLACE sources (it reads the braces as a parameter
expression: "Undefined parameter [v]"), so make-refs.py cannot produce this
reference; make-refs.py skips the deck because of its "* reference:" line.
This script evaluates the deck's transfer functions at s = j*2*pi*f on
ngspice's '.ac dec 5 10 100k' grid and writes 044-laplace.ref.csv in the
corpus format (header freq,vr(o1),vi(o1),...; '%.15e'; '\\n' line ends).

The circuit (keep in step with the deck):
    V1 in 0 AC 1;  R1 in a 1k;  C1 a 0 100n       ->  v(a) = 1/(1 + s*R1*C1)
    E1 o1 0 LAPLACE {v(in)} {1/(1+s/w0)}
    E2 o2 0 LAPLACE {v(a)} = {wn/q*s/(s*s+wn/q*s+wn*wn)}
    G1 0 o3 LAPLACE {v(in,a)} {gm*w0/(s+w0)};  R3 o3 0 2k
        G1's current flows from node 0 through the source into o3, so
        v(o3) = R3 * gm*w0/(s+w0) * (v(in) - v(a)).
The H(s) evaluation was cross-checked against ngspice 39's XSPICE s_xfer
code model (same coefficients) to 1e-15.

Usage: python3 tests/golden/044-laplace-ref.py      (standard library only)
"""

import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))

W0, WN, Q, GM = 6283.185307179586, 1e4, 5.0, 1e-3
R1, C1, R3 = 1e3, 100e-9, 2e3


def sweep_dec(n, fstart, fstop):
    """ngspice's '.ac dec': floor(n*log10(fstop/fstart)) steps, points by
    repeated multiplication."""
    steps = int(math.floor(n * math.log10(fstop / fstart) + 1e-9))
    ratio = (fstop / fstart) ** (1.0 / steps)
    f, out = fstart, []
    for _ in range(steps + 1):
        out.append(f)
        f *= ratio
    return out


def solve(f):
    s = 2j * math.pi * f
    vin = 1.0
    va = vin / (1.0 + s * R1 * C1)
    o1 = vin / (1.0 + s / W0)
    o2 = va * (WN / Q * s) / (s * s + WN / Q * s + WN * WN)
    o3 = R3 * GM * W0 / (s + W0) * (vin - va)
    return [o1, o2, o3]


def main():
    header = ["freq", "vr(o1)", "vi(o1)", "vr(o2)", "vi(o2)", "vr(o3)", "vi(o3)"]
    rows = []
    for f in sweep_dec(5, 10.0, 100e3):
        vals = [f]
        for z in solve(f):
            m = abs(z)
            assert 1e-9 < m < 1e9 and abs(z.real) > 1e-4 * m and abs(z.imag) > 1e-4 * m, \
                "fragile value at %g Hz" % f
            vals += [z.real, z.imag]
        rows.append(",".join("%.15e" % v for v in vals))
    ref = os.path.join(HERE, "044-laplace.ref.csv")
    with open(ref + ".tmp", "w", newline="\n") as fh:
        fh.write(",".join(header) + "\n" + "\n".join(rows) + "\n")
    os.replace(ref + ".tmp", ref)
    print("%s: %d points, %d columns" % (os.path.relpath(ref), len(rows), len(header) - 1))


if __name__ == "__main__":
    main()
