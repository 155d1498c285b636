"""Minimum phase from a magnitude-only file (YFRD phase=minimum), the time
of flight removed from a measured phase (delay=) and an excess delay added
(excess=), and the excess group delay egd(), against closed forms.

Each driver's response is a product of first- and second-order sections,
so minimum-phase: its true phase is known. The files give the level alone
(two columns), over 10 Hz - 40 kHz for the woofer and 150 Hz - 40 kHz for
the tweeter; the phase msspice derives from them must be within 1 degree
of the true phase at r = r0 (where the path adds nothing) inside the band,
two octaves and more from its ends: 40 Hz - 10 kHz for the woofer. The
tweeter's top still steepens at 40 kHz (a first-order roll-off at 25 kHz,
72 % of its 6 dB/octave there), which the tails' constant slope does not
follow: within 1 degree to 5 kHz, and to 8 kHz with its tail given as
hslope=6. A
file whose phase carries a time of flight of 0.5 ms, read with
delay=0.5m, is the minimum-phase response again (to the file's rounding);
excess=0.2m adds exactly -w 0.2 ms to it; egd() of the minimum-phase
response is 0 and that of the delayed one 0.2 ms, inside the band."""
import cmath, math, os, tempfile
from msrun import run_deck, Checks

ck = Checks()
tmp = tempfile.mkdtemp()


def s2(f, f0, q, hp):
    s = 1j * f / f0
    return (s * s if hp else 1) / (s * s + s / q + 1)


def s1(f, f0, hp):
    s = 1j * f / f0
    return (s if hp else 1) / (1 + s)


CASES = [   # name, response, file band, checked band
    ("woofer", lambda f: 10 ** (87 / 20) * 20e-6 * s2(f, 38, 0.7, 1) * s2(f, 30, 1.1, 1) * s1(f, 3000, 0) * s2(f, 6000, 1.4, 0),
     (10, 40000), (40, 10000)),
    ("tweeter", lambda f: 10 ** (92 / 20) * 20e-6 * s2(f, 1100, 0.8, 1) * s1(f, 400, 1) * s1(f, 25000, 0),
     (150, 40000), (600, 5000)),
]
TOF, EXC = 0.5e-3, 0.2e-3

for name, h, (lo, hi), (clo, chi) in CASES:
    fs, f = [], lo
    while f <= hi * (1 + 1e-9):
        fs.append(f)
        f *= 2 ** (1 / 24)
    with open(os.path.join(tmp, name + ".frd"), "w") as fo:   # magnitude only, VituixCAD's header
        fo.write("Freq (Hz)\tSPL (dB)\n")
        for f in fs: fo.write("%.10g\t%.10g\n" % (f, 20 * math.log10(abs(h(f)) / 20e-6)))
    with open(os.path.join(tmp, name + "-tof.frd"), "w") as fo:   # measured with a time of flight
        for f in fs:
            p = h(f) * cmath.exp(-2j * math.pi * f * TOF)
            fo.write("%.10g %.10g %.10g\n" % (f, 20 * math.log10(abs(p) / 20e-6), math.degrees(cmath.phase(p))))
    deck = """minimum phase of {name}
V1 1 0 AC 2.83
R1 1 0 8
YFRD m 1 0 file={tmp}/{name}.frd phase=minimum
YFRD x 1 0 file={tmp}/{name}.frd phase=minimum excess={exc}
YFRD t 1 0 file={tmp}/{name}-tof.frd delay={tof}
YFRD s 1 0 file={tmp}/{name}.frd phase=minimum hslope=6
.ac dec 40 {lo} {top}
.print ac spl(m) splp(m) splp(x) splp(t) egd(spl(m)) egd(spl(x)) splp(s)
.end
""".format(name=name, tmp=tmp, exc=EXC, tof=TOF, lo=lo, top=fs[-1])
    hd, rows = run_deck(deck)
    worst = 0
    for row in rows:
        f = row[0]
        if not (clo <= f <= chi): continue
        true = math.degrees(cmath.phase(h(f)))
        d = (row[2] - true + 180) % 360 - 180
        worst = max(worst, abs(d))
        ck.close("%s %g Hz: minimum phase" % (name, f), d, 0, atol=1.0)
        ck.close("%s %g Hz: level" % (name, f), row[1], 20 * math.log10(abs(h(f)) / 20e-6), atol=1e-4)
        dx = (row[3] - row[2] + 360 * f * EXC + 180) % 360 - 180
        ck.close("%s %g Hz: excess delay" % (name, f), dx, 0, atol=1e-6)
        dt = (row[4] - true + 180) % 360 - 180
        ck.close("%s %g Hz: time of flight removed" % (name, f), dt, 0, atol=1e-3)
        ck.close("%s %g Hz: egd of the minimum phase" % (name, f), row[5], 0, atol=2e-6)
        ck.close("%s %g Hz: egd with excess" % (name, f), row[6], EXC, atol=2e-6)
    for row in rows:   # the top's tail at the response's asymptote, 6 dB/octave: to 8 kHz
        f = row[0]
        if name == "tweeter" and clo <= f <= 8000:
            d = (row[7] - math.degrees(cmath.phase(h(f))) + 180) % 360 - 180
            ck.close("%s %g Hz: minimum phase, hslope=6" % (name, f), d, 0, atol=1.0)
    print("%s: worst minimum-phase error %.3f degrees over %g - %g Hz" % (name, worst, clo, chi))
ck.done()
