"""A closed-box volume sweep through the msspice module (docs/python.md).

    PYTHONPATH=PREFIX/lib/python3/dist-packages /usr/bin/python3 docs/python/box_study.py [OUT.png]

The deck is netlists/closed-box-step.cir without its .step line: each
volume is one run with vb overridden. Its .meas lines give fc, Qtc and f3;
beside them, Small's closed-box forms from the deck's own driver values
(fc = fs sqrt(1 + Vas/Vb), Qtc = Qts sqrt(1 + Vas/Vb)), which leave out
the radiation resistance and the coil inductance: the deck's header says
how far that moves fc (up 0.1-0.3 %) and Qtc (down, most in the smallest
box, where fc is highest). Writes OUT.png if matplotlib is installed.
"""
import math
import sys

import numpy as np
import msspice

text = open("netlists/closed-box-step.cir").read()
text = "\n".join(l for l in text.splitlines() if not l.lower().startswith(".step"))
deck = msspice.Deck.from_text(text, name="netlists/closed-box-step.cir")

# the driver's values, as the deck gives them (Table 16)
rho, c, a = 1.21, 343.0, 10e-3
re, bl, mms, cms, rms = 6.17548, 0.974776, 1.25998e-4, 4.63863e-4, 0.109264
sd = math.pi * a * a
vas = rho * c * c * sd * sd * cms
ws = 1 / math.sqrt(mms * cms)
qts = 1 / (1 / (ws * mms / rms) + 1 / (ws * mms * re / bl ** 2))

print("%8s %9s %9s %7s %7s %9s" % ("Vb cm^3", "fc Hz", "Small fc", "Qtc", "Small", "f3 Hz"))
curves = []
for vb in np.geomspace(0.5e-6, 8e-6, 9):
    res = deck.run(vb=vb)
    m = res.measures()
    alpha = vas / vb
    print("%8.3f %9.1f %9.1f %7.3f %7.3f %9.1f" % (vb * 1e6, m["fc"], ws / (2 * math.pi) * math.sqrt(1 + alpha),
                                                  m["qtc"], qts * math.sqrt(1 + alpha), m["f3"]))
    curves.append((vb, res.freq(), res["spl(front)"]))

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    plt = None
if plt and len(sys.argv) > 1:
    for vb, f, spl in curves:
        plt.semilogx(f, spl, label="%.2g cm^3" % (vb * 1e6))
    plt.xlabel("frequency (Hz)")
    plt.ylabel("SPL at 1 m for 1 V (dB)")
    plt.legend(title="Vb")
    plt.grid(True, which="both", alpha=0.3)
    plt.savefig(sys.argv[1], dpi=100)
    print("wrote", sys.argv[1])
elif len(sys.argv) > 1:
    print("matplotlib is not installed: no plot")
