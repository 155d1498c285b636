"""The built-in rectangular and racetrack microspeakers, the coil's supports
and asymmetric drives.
- Flat (hdome=0, hroll=0), the racetrack's radiating area is the stadium's,
  (lx - ly) ly + pi ly^2 / 4, and the rounded rectangle's
  lx ly - (4 - pi) rcorner^2, within 0.1 % at 192 points round (the arcs'
  polygons);
- the thesis's support (support=guided: the coil's X and Y held) leaves the
  microspeaker no mode between its piston mode and the dome's near 11 kHz;
  support=free (the coil held by the surround alone) adds the coil's
  rocking pair, two modes of one frequency without volume velocity
  (meff_z zero), between them;
- a drive even round the coil does not move the rocking pair (no peak in
  the coil's mobility there); driveasym=0.5 (the force per length
  1 + 0.5 cos(phi) round the coil) does, with a peak within 2 % of the
  rocking frequency."""
import csv, io, math, re
from msrun import Checks, run_text

ck = Checks()


def run(cmd, text, *args):
    p = run_text(text, args, cmd)
    if p.returncode:
        raise SystemExit("msspice failed: %s" % p.stderr)
    return p.stdout, p.stderr


def modes(card, n):
    out, err = run("modes", "m\n.model d shell63 (%s)\n.end\n" % card, "-n", str(n))
    rows = [l.split(",") for l in out.splitlines()[1:]]
    return [(float(r[1]), float(r[2])) for r in rows], err


for geo, want in (("racetrack lx=15m ly=11m", (15e-3 - 11e-3) * 11e-3 + math.pi * 11e-3 ** 2 / 4),
                  ("rectspeaker lx=15m ly=11m rcorner=2.5m", 15e-3 * 11e-3 - (4 - math.pi) * 2.5e-3 ** 2)):
    _, err = modes("geometry=%s d=1.5m hdome=0 hroll=0 ncirc=192" % geo, 1)
    area = float(re.search(r"radiating area ([0-9.e+-]+) m\^2", err).group(1))
    ck.close("flat %s: its area (192 points round)" % geo.split()[0], area, want, rtol=1e-3)

guided, _ = modes("ncorr=0", 4)
free, _ = modes("ncorr=0 support=free", 4)
ck.true("guided: the piston mode, then nothing below 5 kHz", guided[0][0] < 1000 and guided[1][0] > 5000, str(guided))
fr = free[1][0]
ck.true("free: a rocking pair between the piston mode and 5 kHz (%.1f Hz)" % fr,
        free[0][0] < fr < 5000 and abs(free[2][0] / fr - 1) < 1e-6, str(free))
ck.true("free: the rocking pair moves no air (meff_z)", free[1][1] < 1e-12 * free[0][1] * 1e6 and free[2][1] < 1e-6 * free[0][1],
        str(free))
peak = {}
for asym in (0, 0.5):
    deck = ("rock\n.model d shell63 (ncorr=0 support=free driveasym=%g zeta=0.02)\nVc c 0 AC 1\n"
            "YZFEA2 z c 0 r 0 model=d\nVr r 0 0\n.ac lin 121 %g %g\n.print ac im(vc)\n.end\n" % (asym, 0.85 * fr, 1.15 * fr))
    out, _ = run("run", deck, "--no-cache")
    rows = [(float(r[0]), float(r[1])) for r in list(csv.reader(io.StringIO(out)))[1:]]
    peak[asym] = [rows[k][0] for k in range(1, len(rows) - 1) if rows[k][1] > rows[k - 1][1] and rows[k][1] > rows[k + 1][1]]
ck.true("an even drive: no peak at the rocking pair", peak[0] == [], str(peak[0]))
ck.true("driveasym=0.5: a peak within 2 %% of the rocking pair (%s against %.1f Hz)" % (peak[0.5], fr),
        len(peak[0.5]) == 1 and abs(peak[0.5][0] / fr - 1) < 0.02)
ck.done()
