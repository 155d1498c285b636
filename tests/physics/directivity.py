"""spl() off axis and for sources at different places, against closed forms:
- a baffled piston of radius a at the origin, seen at angle th at distance
  r, is on-axis times the directivity 2 J1(ka sin th)/(ka sin th) (Beranek;
  the same path length, so the same phase up to the sign of J1);
- a two-way system (a woofer and a tweeter 0.15 m apart on the baffle, each
  behind its own filter) at 2 m and 20 degrees: the complex sum, computed
  here from each radiator's volume velocity (printed by msspice as ir/ii)
  with its own path d = |listener - centre| and directivity, gives spl and
  splp to rounding."""
import cmath, math
from msrun import run_deck, column, Checks, j1

RHO, C = 1.21, 343.0
ck = Checks()


def directivity(ka_s):
    return 1.0 if ka_s < 1e-8 else 2 * j1(ka_s) / ka_s


# 1: one piston, on axis and at 30 and 60 degrees, 100 m
A = 0.1
deck = """piston directivity
.options rho=%g c=%g
I1 0 a AC 1m
YRADIATOR pist a 0 a=%g
.ac list 200 1k 2k 5k
.print ac spl(pist, r=100) spl(pist, r=100, angle=30) spl(pist, r=100, angle=60) splp(pist, r=100) splp(pist, r=100, angle=30)
.end
""" % (RHO, C, A)
h, rows = run_deck(deck)
for row in rows:
    f = row[0]
    k = 2 * math.pi * f / C
    for th, col in ((30, 2), (60, 3)):
        want = 20 * math.log10(abs(directivity(k * A * math.sin(math.radians(th)))))
        ck.close("piston %g Hz, %d deg: directivity" % (f, th), row[col] - row[1], want, atol=1e-9)
    # phase: the same path; equal, or half a turn apart where J1 < 0
    dph = (row[5] - row[4] + 180) % 360 - 180
    neg = directivity(k * A * math.sin(math.radians(30))) < 0
    ck.close("piston %g Hz, 30 deg: phase" % f, abs(dph), 180.0 if neg else 0.0, atol=1e-7)

# 1b: a driver's cone has the directivity of the piston of its sd: spl(d, angle=)
# of a YDRIVER equals spl(front, angle=) of the YRADIATOR of the same cone
# on its front node, and both are on-axis times 2 J1(ka sin th)/(ka sin th)
SD = 0.05
deck = """driver cone off axis
.options rho=%g c=%g
V1 in 0 AC 2.83
YDRIVER d in 0 f 0 re=5.6 le=1m bl=12 mmd=60m cms=0.4m rms=2 sd=%g
YRADIATOR front f 0 a={sqrt(%g/pi)}
.ac list 500 1k 3k
.print ac spl(d, r=10) spl(d, r=10, angle=60) spl(front, r=10, angle=60) splp(d, r=10, angle=60) splp(front, r=10, angle=60)
.end
""" % (RHO, C, SD, SD)
h, rows = run_deck(deck)
a = math.sqrt(SD / math.pi)
for row in rows:
    f = row[0]
    k = 2 * math.pi * f / C
    ck.close("driver %g Hz, 60 deg: spl(d) = spl(front)" % f, row[2], row[3], atol=1e-9)
    ck.close("driver %g Hz, 60 deg: splp(d) = splp(front)" % f, row[4], row[5], atol=1e-7)
    want = 20 * math.log10(abs(directivity(k * a * math.sin(math.radians(60)))))
    ck.close("driver %g Hz, 60 deg: piston directivity of sd" % f, row[2] - row[1], want, atol=1e-9)

# 2: a two-way system
AW, AT, XT = 0.08, 0.013, 0.15
deck = """two-way, off axis
.options rho=%g c=%g
V1 1 0 AC 2.83
Rw 1 w 4
Lw w wa 1m
YRADIATOR woof wa 0 a=%g
Ct 1 t 10u
Rt t ta 6
YRADIATOR tw ta 0 a=%g x=%g
.ac list 300 1k 3k 8k
.print ac ir(woof) ii(woof) ir(tw) ii(tw) spl(woof, tw, r=2, angle=20) splp(woof, tw, r=2, angle=20)
.end
""" % (RHO, C, AW, AT, XT)
h, rows = run_deck(deck)
r, th = 2.0, math.radians(20)
lx, lz = r * math.sin(th), r * math.cos(th)
for row in rows:
    f = row[0]
    w = 2 * math.pi * f
    k = w / C
    p = 0
    for (ur, ui, a, x) in ((row[1], row[2], AW, 0.0), (row[3], row[4], AT, XT)):
        dx = lx - x
        d = math.hypot(dx, lz)
        p += 1j * w * RHO * complex(ur, ui) * directivity(k * a * abs(dx) / d) * cmath.exp(-1j * k * d) / (2 * math.pi * d)
    ck.close("two-way %g Hz: spl" % f, row[5], 20 * math.log10(abs(p) / 20e-6), atol=1e-9)
    dph = (row[6] - math.degrees(cmath.phase(p)) + 180) % 360 - 180
    ck.close("two-way %g Hz: splp" % f, dph, 0.0, atol=1e-8)
ck.done()
