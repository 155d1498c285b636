"""msspice ts reproduces the derived columns of thesis Table 2 and Table 16
within 1%, from the primary parameters, with rho = 1.21 kg/m^3 and
c = 343 m/s (the values behind the tables' Vas: Vas / (Sd^2 Cms) = 1.4236e5 Pa
= rho c^2 for both tables).
Printing errors in the tables, not reproduced: Cms is printed in mm/N but its
values are in m/N (fs = 1/(2 pi sqrt(Mms Cms)) needs m/N); Table 2's
R_MT = 0.01 disagrees with Rms + Bl^2/Re = 0.104 (Table 16's R_MT = Rms +
Bl^2/Re holds); their units are N s/m, not N s/m^5."""
import csv, io, os, subprocess, tempfile
from msrun import MSSPICE, Checks

ck = Checks()


def ts(driver_line):
    fd, path = tempfile.mkstemp(suffix=".cir")
    with os.fdopen(fd, "w") as f:
        f.write("ts\n.options rho=1.21 c=343\n%s\n.end\n" % driver_line)
    try:
        out = subprocess.run([MSSPICE, "ts", path], capture_output=True, text=True, check=True).stdout
    finally:
        os.unlink(path)
    return {r["parameter"]: float(r["value"]) for r in csv.DictReader(io.StringIO(out))}


# Table 2: a, Re, Bl, Mms, Cms, Rms, Le, R'e given; the rest derived
t2 = ts("YDRIVER d 1 0 f 0 re=7.76 bl=0.54 mms=3.79e-5 cms=1.066e-3 rms=0.066 le=2.62e-5 rle=61.72 a=6.2m")
table2 = {"fs": 791.9, "qms": 2.86, "qes": 5.05, "qts": 1.83, "vas": 0.002213e-3, "res": 4.40, "mmd": 3.63e-5,
          "cas": 1.55e-11, "mas": 2598.07, "ras": 4.52e6, "cmes": 0.000131, "lces": 0.000309, "rat": 7.07e6}
for k, v in table2.items():
    ck.close("table2 " + k, t2[k], v, rtol=0.01)
ck.close("table2 rmt = rms + bl^2/re", t2["rmt"], 0.066 + 0.54 ** 2 / 7.76, rtol=1e-9)

# Table 16
t16 = ts("YDRIVER d 1 0 f 0 re=6.17548 bl=0.974776 mms=0.000125998 cms=0.000463863 rms=0.109264 "
         "le=2.88294e-5 rle=27.5663 a=10m")
table16 = {"fs": 658.33, "qms": 4.76992, "qes": 3.38726, "qts": 1.9807, "vas": 0.00651723e-3, "res": 8.69629,
           "mmd": 0.000119545, "cas": 4.57815e-11, "mas": 1276.63, "ras": 1.10707e6, "cmes": 0.000132603,
           "lces": 0.000440758, "rat": 2.66605e6, "rmt": 0.263128}
for k, v in table16.items():
    ck.close("table16 " + k, t16[k], v, rtol=0.01)
# eq. 74 with |G| = 1: the thesis quotes 0.0536 % for this driver
ck.close("table16 eta0", t16["eta0"], 0.0536e-2, rtol=0.01)
# eq. 72 and eq. 76 must agree: 1 W acoustic into half space gives p^2 = rho c / (2 pi) at 1 m,
# so SPL_1W = 10 log10(eta rho c / (2 pi (20e-6)^2)) (the thesis's 112.02 dB takes rho c = 400)
import math
ck.close("table16 spl_1w vs eq. 76", t16["spl_1w"], 10 * math.log10(t16["eta0"] * 1.21 * 343 / (2 * math.pi * 4e-10)), atol=1e-6)
# mmd given instead of mms: the same driver
t16b = ts("YDRIVER d 1 0 f 0 re=6.17548 bl=0.974776 mmd=0.000119545 cms=0.000463863 rms=0.109264 a=10m")
ck.close("mmd -> mms", t16b["mms"], 0.000125998, rtol=1e-5)
# the box system: Small's closed box (fc = fs sqrt(1 + alpha), Qtc = Qts sqrt(1 + alpha), alpha = Vas/Vb)
# and the Helmholtz tuning of a vented one (fb = c/(2 pi) sqrt(S/(Vb (l + 1.46 r)))), computed here
drv = "YDRIVER d 1 0 f r re=6.17548 bl=0.974776 mms=1.25998e-4 cms=4.63863e-4 rms=0.109264 a=10m"
sd = math.pi * 0.01 ** 2
mms, cms, rms, re_, bl = 1.25998e-4, 4.63863e-4, 0.109264, 6.17548, 0.974776
ws = 1 / math.sqrt(mms * cms)
qts = 1 / (1 / (ws * mms / rms) + 1 / (ws * mms * re_ / bl ** 2))
vas = 1.21 * 343 ** 2 * sd * sd * cms
closed = ts(drv + "\nYCAVITY box r 0 v=2u")
alpha = vas / 2e-6
ck.close("closed box alpha", closed["box_alpha"], alpha, rtol=1e-9)
ck.close("closed box fc", closed["box_fc"], ws / (2 * math.pi) * math.sqrt(1 + alpha), rtol=1e-9)
ck.close("closed box Qtc", closed["box_qtc"], qts * math.sqrt(1 + alpha), rtol=1e-9)
ck.true("closed box: no fb", "box_fb" not in closed)
vented = ts(drv + "\nYCAVITY box r 0 v=4u\nYPORT duct r 0 r=2m l=10m")
fb = 343 / (2 * math.pi) * math.sqrt(math.pi * 2e-3 ** 2 / (4e-6 * (10e-3 + 1.46 * 2e-3)))
ck.close("vented box fb", vented["box_fb"], fb, rtol=1e-9)
ck.close("vented box h", vented["box_h"], fb / (ws / (2 * math.pi)), rtol=1e-9)
ck.true("vented box: no fc", "box_fc" not in vented)
ck.true("free air: no box rows", not any(k.startswith("box_") for k in t16))
ck.done()
