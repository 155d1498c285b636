"""di() and swl() of baffled pistons off the origin (YRADIATOR model=exact
x= y=) against the closed forms of a rigid piston in an infinite baffle
(Kinsler & Frey; Beranek): the radiation resistance R = rho c S (1 -
J1(2ka)/(ka)) / S^2 per unit flow, so the power W = rho c (1 - J1(2ka)/ka)/S
|U|^2; the far field along theta off its axis |p| = w rho |U| D/(2 pi r),
D = 2 J1(ka sin theta)/(ka sin theta); so the directivity index
DI(theta) = 10 log10((ka)^2 D^2 / (1 - J1(2ka)/ka)), whatever the piston's
place (in the far field its offset is a phase only). Without r=, di() is
that far field; near a null of D a point at a finite distance, seen by an
offset piston at another angle, is not.
"""
import math
from msrun import run_deck, Checks, j1

RHO, C = 1.2, 343.0
ck = Checks()
ANG = [0, 25, 40, -55, 80]
for place in ("x=0.05", "y=-0.03", "x=0.04 y=0.02"):
    deck = """a baffled piston off the origin
.options rho=1.2 c=343
I1 0 1 ac 1
YRADIATOR w 1 0 a=0.1 model=exact %s
.ac list 100 1000 3000 8000
.print ac swl(w) %s %s
.end
""" % (place, " ".join("di(w,angle=%g)" % a for a in ANG), " ".join("di(w,angle=%g,phi=90)" % a for a in ANG))
    h, rows = run_deck(deck)
    for row in rows:
        f = row[0]
        ka = 2 * math.pi * f / C * 0.1
        r1 = 1 - j1(2 * ka) / ka
        ck.close("%s: swl at %g Hz" % (place, f), row[1], 10 * math.log10(RHO * C * r1 / (math.pi * 0.01) / 1e-12), atol=1e-5)
        for j, a in enumerate(ANG + ANG):
            x = ka * abs(math.sin(math.radians(a)))
            d = 1 if x < 1e-9 else 2 * j1(x) / x
            want = 10 * math.log10(ka * ka * d * d / r1)
            ck.close("%s: di at %g degrees (phi %d), %g Hz" % (place, a, 90 if j >= len(ANG) else 0, f), row[2 + j], want,
                     atol=1e-4)
ck.done()
