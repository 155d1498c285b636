"""Measures beyond ngspice's (tests/meas holds those against ngspice 39),
against closed forms and independent computations:
- MEAN and STD (thesis eq. 64) of an RC low-pass's level over a band of a
  lin sweep, against the same sums over |H(f)| computed here;
- MAXAT and MINAT: the vertex of the parabola in frequency through the
  extreme point and its neighbours: exact on a parabola (|Z| of a YTABLE
  whose points are a parabola, on an even and an uneven sweep), the sample
  point at the band's edge, near a series RLC's f0 = 1/(2 pi sqrt(LC)) the
  same vertex computed here, and continuous as the curve moves between
  sweep points (MAX itself stays the sample maximum, as ngspice's);
- a measure used in a later one's value: the -3 dB point below the
  maximum, against the closed form of the RC's |H|;
- a PARAM reading a measure written after it;
- a measure not found: an empty cell and one warning naming the measure
  and the variant, for each variant where it fails; the others filled;
- --meas - writes the measures alone to standard output; -o still gets the
  sweep."""
import csv, io, math, os, subprocess, tempfile
from msrun import MSSPICE, Checks

ck = Checks()


def run(text, *args):
    fd, path = tempfile.mkstemp(suffix=".cir")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    try:
        p = subprocess.run([MSSPICE, "run", path, "--digits", "16", "--meas", "-", *args],
                           capture_output=True, text=True)
    finally:
        os.unlink(path)
    if p.returncode != 0:
        raise RuntimeError("msspice failed (%d): %s" % (p.returncode, p.stderr))
    rows = list(csv.reader(io.StringIO(p.stdout)))
    return rows[0], rows[1:], p.stderr


# --- MEAN and STD of vdb(out) over 300..900 Hz of a lin sweep
R, C = 1e3, 1e-6
hdr, rows, _ = run("rc\nV1 in 0 AC 1\nR1 in out %r\nC1 out 0 %r\n.ac lin 100 10 1000\n"
                   ".meas ac m MEAN vdb(out) FROM=300 TO=900\n.meas ac s STD vdb(out) FROM=300 TO=900\n"
                   ".meas ac a AVG vdb(out) FROM=300 TO=900\n.end\n" % (R, C))
f = [10 + k * 10.0 for k in range(100)]
band = [20 * math.log10(1 / abs(1 + 2j * math.pi * x * R * C)) for x in f if 300 <= x <= 900]
mean = sum(band) / len(band)
std = math.sqrt(sum((y - mean) ** 2 for y in band) / (len(band) - 1))
trap = sum(0.5 * (band[i] + band[i + 1]) * 10 for i in range(len(band) - 1)) / 600
m = dict(zip(hdr, map(float, rows[0])))
ck.close("MEAN over the band's %d points" % len(band), m["m"], mean, rtol=1e-9)
ck.close("STD (eq. 64)", m["s"], std, rtol=1e-9)
ck.close("AVG (trapezoid over frequency)", m["a"], trap, rtol=1e-9)

# --- MAXAT / MINAT at the series resonance, 1 kHz (a point of the sweep)
L = 1e-3
Cr = 1 / (L * (2 * math.pi * 1000) ** 2)
hdr, rows, _ = run("rlc\nV1 1 0 AC 1\nR1 1 2 10\nL1 2 3 %r\nC1 3 0 %r\n.ac lin 200 10 2000\n"
                   ".meas ac fi MAXAT im(v1)\n.meas ac fz MINAT zm(v1) FROM=500 TO=1500\n"
                   ".meas ac zmin MIN zm(v1)\n.end\n" % (L, Cr))
m = dict(zip(hdr, map(float, rows[0])))


def vertex(fs, ys):
    """The parabola through three points: its vertex (Lagrange, independently of msspice's Newton form)."""
    (a, b, c), (ya, yb, yc) = fs, ys
    num = ya * (b * b - c * c) + yb * (c * c - a * a) + yc * (a * a - b * b)
    den = ya * (b - c) + yb * (c - a) + yc * (a - b)
    return 0.5 * num / den


def rlc(f):
    w = 2 * math.pi * f
    return 10 + 1j * (w * L - 1 / (w * Cr))


fk = [10 + k * (1990 / 199) for k in range(200)]
k0 = min(range(200), key=lambda k: abs(rlc(fk[k])))
ck.close("MAXAT of the current: the vertex near f0", m["fi"],
         vertex(fk[k0 - 1:k0 + 2], [1 / abs(rlc(x)) for x in fk[k0 - 1:k0 + 2]]), rtol=1e-12)
ck.close("MINAT of |Z|: the vertex near f0", m["fz"],
         vertex(fk[k0 - 1:k0 + 2], [abs(rlc(x)) for x in fk[k0 - 1:k0 + 2]]), rtol=1e-12)
ck.close("... within 0.02 % of f0 itself", m["fz"], 1000, rtol=2e-4)
ck.close("MIN of |Z| = R", m["zmin"], 10, rtol=1e-9)

# --- MAXAT / MINAT exact on a parabola: |Z| of a table that is one, at its own points
d = tempfile.mkdtemp()
for label, freqs in (("even", [100 + 10 * k for k in range(11)]),
                     ("uneven", [100, 113, 121, 134, 142.5, 150.2, 161, 170, 184, 200])):
    for f0 in (147.3, 151.0):
        tab = os.path.join(d, "p.zma")
        with open(tab, "w") as fh:
            for x in freqs:
                fh.write("%r %r 0\n" % (x, 50 - 1e-3 * (x - f0) ** 2))
        with open(os.path.join(d, "q.zma"), "w") as fh:
            for x in freqs:
                fh.write("%r %r 0\n" % (x, 1 + 1e-3 * (x - f0) ** 2))
        deck = os.path.join(d, "t.cir")
        with open(deck, "w") as fh:
            fh.write("parabola\nI1 0 a AC 1\nYTABLE ta a 0 file=p.zma\nI2 0 b AC 1\nYTABLE tb b 0 file=q.zma\n"
                     ".ac list %s\n.meas ac fmax MAXAT vm(a)\n.meas ac fmin MINAT vm(b)\n.meas ac top MAX vm(a)\n"
                     ".meas ac edge MAXAT vm(a) FROM=%r\n.end\n" % (" ".join(map(repr, freqs)), freqs[5]))
        p = subprocess.run([MSSPICE, "run", deck, "--digits", "17", "--meas", "-", "-o", os.devnull],
                           capture_output=True, text=True)
        rows = list(csv.reader(io.StringIO(p.stdout)))
        m = dict(zip(rows[0], map(float, rows[1])))
        kmax = max(range(len(freqs)), key=lambda k: 50 - 1e-3 * (freqs[k] - f0) ** 2)
        ck.close("MAXAT on a parabola (%s sweep, vertex %g)" % (label, f0), m["fmax"], f0, rtol=1e-12)
        ck.close("MINAT on a parabola (%s sweep, vertex %g)" % (label, f0), m["fmin"], f0, rtol=1e-12)
        ck.close("MAX: the sample maximum (%s, %g)" % (label, f0), m["top"], 50 - 1e-3 * (freqs[kmax] - f0) ** 2,
                 rtol=1e-12)
        # from freqs[5] on, the largest value is at the band's first point: that point, not a vertex
        ck.close("MAXAT at the band's edge: the point (%s, %g)" % (label, f0), m["edge"], freqs[5], rtol=1e-12)
for name in os.listdir(d):
    os.unlink(os.path.join(d, name))
os.rmdir(d)

# --- a measure in a later measure's value: WHEN vdb = max - 3
hdr, rows, _ = run("rc\nV1 in 0 AC 1\nR1 in out %r\nC1 out 0 %r\n.ac dec 2000 10 10k\n"
                   ".meas ac f3 WHEN vdb(out)=top-3\n.meas ac ratio PARAM='f3/fc'\n.meas ac top MAX vdb(out)\n"
                   ".param fc={1/(2*pi*%r*%r)}\n.end\n" % (R, C, R, C))
m = dict(zip(hdr, map(float, rows[0])))
fc = 1 / (2 * math.pi * R * C)
top = 20 * math.log10(1 / abs(1 + 2j * math.pi * 10 * R * C))
f3 = fc * math.sqrt(10 ** (-(top - 3) / 10) - 1)
ck.close("top = |H| at the first point", m["top"], top, rtol=1e-9)
ck.close("f3 from top - 3 dB", m["f3"], f3, rtol=1e-6)
ck.close("PARAM reads a measure written after it", m["ratio"], m["f3"] / fc, rtol=1e-14)

# --- not found in one variant of three: an empty cell, one warning for it
hdr, rows, err = run("rc\n.param r=1k\nV1 in 0 AC 1\nR1 in out {r}\nC1 out 0 1u\n.ac dec 50 10 1k\n"
                     ".step param r list 100 1k 10k\n.meas ac f3 WHEN vdb(out)=-3\n.meas ac g FIND vdb(out) AT=500\n.end\n")
ck.true("header: the stepped parameter, then the measures", hdr == ["r", "f3", "g"], str(hdr))
cells = [row[1] for row in rows]
ck.true("f3 empty only where the sweep never falls 3 dB (r = 100)", cells[0] == "" and cells[1] != "" and cells[2] != "",
        str(cells))
ck.true("g found in every variant", all(row[2] != "" for row in rows), str(rows))
warn = [l for l in err.splitlines() if "warning: measure 'f3' not found" in l]
ck.true("one warning, naming the variant", len(warn) == 1 and "in variant r=100" in warn[0], err)

# --- --meas - alone on standard output; -o gets the sweep
fd, out = tempfile.mkstemp(suffix=".csv")
os.close(fd)
try:
    hdr, rows, _ = run("rc\nV1 in 0 AC 1\nR1 in out 1k\nC1 out 0 1u\n.ac dec 10 10 1k\n.print ac vdb(out)\n"
                       ".meas ac g FIND vdb(out) AT=100\n.end\n", "-o", out)
    sweep = open(out).read().splitlines()
finally:
    os.unlink(out)
ck.true("standard output: the measures only", hdr == ["g"] and len(rows) == 1, str((hdr, rows)))
ck.true("-o: the sweep", sweep[0] == "freq,vdb(out)" and len(sweep) == 22, str(sweep[:2]))
ck.done()
