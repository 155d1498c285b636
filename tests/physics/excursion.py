"""Excursion, power and maximum SPL of a YDRIVER in a closed box against
closed forms (the Table 16 driver of netlists/closed-box.cir, 2 cm^3 box,
1 V rms; phasors are RMS, so x() is RMS and xpk() = sqrt(2) x() the peak):
- at 1 Hz the suspension and the box's air spring in series hold the
  diaphragm, Cmc = Cms Vb/(Vb + Vas), and the force is Bl V/Re, so
  x = Bl V Cmc/Re (static excursion), xpk = sqrt(2) x, the power into the
  coil pin = V^2/Re, and the voltage at which the peak excursion is xmax,
  vxmax = xmax Re/(sqrt(2) Bl Cmc), with pxmax = vxmax^2/Re;
- where the excursion limits (low frequencies, only xmax given), splmax is
  the SPL of a piston of area Sd moving xmax peak: p = rho w^2 Sd xmax /
  (sqrt(2) 2 pi r) in half space, whatever the driver;
- with pe given as well, splmax is the SPL at the drive where the coil
  dissipates pe (|i|^2 Re = pe) wherever that comes first: checked at a high
  frequency, where the excursion is tiny, against the 1 V SPL and current;
- u() of a port is the air's particle velocity, its volume velocity q()
  over pi r^2, and q() of the driver is Sd u()."""
import math
from msrun import run_deck, column, Checks

RHO, C = 1.21, 343.0
RE, BL, MMS, CMS, RMS, A = 6.17548, 0.974776, 1.25998e-4, 4.63863e-4, 0.109264, 10e-3
VB, XMAX, PE = 2e-6, 0.3e-3, 0.5
SD = math.pi * A * A
VAS = RHO * C * C * SD * SD * CMS
ck = Checks()

deck = """closed box, excursion and limits
.options rho=%g c=%g
V1 1 0 AC 1
YDRIVER d 1 0 f r re=%g bl=%g mms=%g cms=%g rms=%g a=%g xmax=%g %s
YRADIATOR front f 0 a=%g
YCAVITY box r 0 v=%g
.ac list 1 10 20k
.print ac x(d) xpk(d) pin(d) vxmax(d) pxmax(d) splmax(d, front) spl(front) im(v1)
.end
"""
h, rows = run_deck(deck % (RHO, C, RE, BL, MMS, CMS, RMS, A, XMAX, "", A, VB))
f = column(h, rows, "freq")
cmc = CMS * VB / (VB + VAS)
x0 = BL * 1.0 * cmc / RE
ck.close("x at 1 Hz is Bl V Cmc/Re", column(h, rows, "x(d)")[0], x0, rtol=1e-4)
ck.close("xpk at 1 Hz is sqrt(2) x", column(h, rows, "xpk(d)")[0], math.sqrt(2) * x0, rtol=1e-4)
ck.close("pin at 1 Hz is V^2/Re", column(h, rows, "pin(d)")[0], 1.0 / RE, rtol=1e-4)
v_x = XMAX * RE / (math.sqrt(2) * BL * cmc)
ck.close("vxmax at 1 Hz", column(h, rows, "vxmax(d)")[0], v_x, rtol=1e-4)
ck.close("pxmax at 1 Hz", column(h, rows, "pxmax(d)")[0], v_x * v_x / RE, rtol=2e-4)
for k in (0, 1):
    w = 2 * math.pi * f[k]
    p = RHO * w * w * SD * XMAX / (math.sqrt(2) * 2 * math.pi * 1.0)
    ck.close("splmax at %g Hz, excursion-limited piston" % f[k], column(h, rows, "splmax(d,front)")[k],
             20 * math.log10(p / 20e-6), atol=1e-9)

# with pe: at 20 kHz the coil heats first
h, rows = run_deck(deck % (RHO, C, RE, BL, MMS, CMS, RMS, A, XMAX, "pe=%g" % PE, A, VB))
spl, i, smax = column(h, rows, "spl(front)")[-1], column(h, rows, "im(v1)")[-1], column(h, rows, "splmax(d,front)")[-1]
ck.close("splmax at 20 kHz: thermal, |i|^2 Re = pe", smax, spl + 10 * math.log10(PE / (i * i * RE)), atol=1e-9)
ck.true("splmax at 20 kHz is below the excursion limit",
        smax < spl + 20 * math.log10(XMAX / column(h, rows, "xpk(d)")[-1]))
# a vented box: u(duct) pi r^2 = q(duct), q(d) = Sd u(d)
vent = deck.replace("YCAVITY box r 0 v=%g", "YCAVITY box r 0 v=%g\nYPORT duct r 0 r=2m l=10m")
vent = vent.replace(".print ac x(d)", ".print ac u(duct) q(duct) u(d) q(d) x(d)")
h, rows = run_deck(vent % (RHO, C, RE, BL, MMS, CMS, RMS, A, XMAX, "", A, VB))
for r in rows:
    ck.close("u(duct) pi r^2 is q(duct) at %g Hz" % r[0], r[h.index("u(duct)")] * math.pi * 2e-3 ** 2,
             r[h.index("q(duct)")], rtol=1e-12)
    ck.close("q(d) is Sd u(d) at %g Hz" % r[0], r[h.index("q(d)")], SD * r[h.index("u(d)")], rtol=1e-12)
ck.done()
