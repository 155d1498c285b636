#!/usr/bin/env python3
"""Write bench/step/vented-step.cir's circuit in plain SPICE elements.

The circuit is netlists/microspeaker-vented.cir (a microspeaker in a vented
box, two instances "orig" and "opt") with the Y devices written out in R, L,
C, E, F, H and V elements, in the impedance analogy (force and pressure are
voltages, velocity and volume velocity are currents):

  YDRIVER    Re + (Le || Rle); gyrator Bl as two H sources (back-EMF Bl u,
             force Bl i); Mmd, Cms, Rms in series; Sd as an ideal transformer
             (E: force Sd (p_front - p_rear); F: volume velocity Sd u out of
             the rear node into the front node)
  YRADIATOR  (model=baffle) j w M1 || (R2 + (R1 || 1/(j w C1))),
             M1 = 8 rho/(3 pi^2 a), R1 = 0.4410 rho c/(pi a^2),
             R2 = rho c/(pi a^2), C1 = 5.94 a^3/(rho c^2)
  YCAVITY    C = V/(rho c^2)
  YPORT      (endcorr=0) mass rho l/(pi r^2) in series with the viscous
             resistance rho/(pi r^2) sqrt(2 w nu) (l/r + 2), which grows as
             sqrt(f) in msspice; a SPICE resistor cannot, so it is CONSTANT
             here, its value at 400 Hz
with rho = 1.21, c = 343 (the deck's .options) and nu = eta / rho, eta =
1.86e-5 Pa s (core/medium.c's shear viscosity at 20 C: msspice's kinematic
viscosity follows the deck's rho). A 0 V source in
front of each radiator carries the radiated volume velocity, for the SPL.

Writes, into DIR (default: this script's folder):
  vented-spice-step.cir             for msspice: the same .param/.step lines as
                                    vented-step.cir (1,000 box volumes of "orig")
  vented-spice-ngspice.cir          for ngspice 39: a .control loop that sets
                                    the box capacitance with `alter`, runs
                                    `ac lin 200 20 20k` and appends |Z| and SPL
                                    of both instances to WRDATA with `wrdata`
                                    (16 significant digits), 1,000 times
  vented-spice-ngspice-nowrite.cir  the same loop without the wrdata line

Usage: python3 bench/step/gen-spice.py [-d DIR] [--wrdata FILE]
       (FILE, default vented-ngspice.txt, is relative to ngspice's working folder)
"""
import argparse
import math
import os

RHO, C0 = 1.21, 343.0
NU = 1.86e-5 / RHO                         # m^2/s, as core/medium.c gives at this rho
RHOC2 = RHO * C0 * C0                      # 142355.29 Pa
RHOC2_EXPR = "(1.21*343*343)"              # the same, as written in the decks
F_PORT = 400.0                             # Hz at which the port resistance is taken
SPL_R = 0.05                               # m, on-axis distance of spl()

DRIVER = dict(re=7.76, le=2.62e-5, rle=61.72, bl=0.54, mmd=3.63e-5, cms=1.066e-3, rms=0.066, a=6.2e-3)
INSTANCES = [("orig", dict(ap=1.785e-3, lp=28e-3, vb=3e-6)),     # vb: stepped
             ("opt", dict(ap=2.2e-3, lp=36e-3, vb=4.47e-6))]
STEP = ".step param vb 1e-6 10.99e-6 0.01e-6"                  # 1,000 values, as in vented-step.cir
N_VARIANTS, VB0, DVB = 1000, "1e-6", "0.01e-6"                 # the same values for ngspice's loop
SWEEP = "ac lin 200 20 20k"


def num(x):
    return repr(float(x))


def radiator(pre, node, a):
    """Lines of a baffled-piston radiation impedance from node to ground."""
    z0 = RHO * C0 / (math.pi * a * a)
    return [f"L{pre}m1 {node} 0 {num(8 * RHO / (3 * math.pi ** 2 * a))}",
            f"R{pre}r2 {node} {pre}n {num(z0)}",
            f"R{pre}r1 {pre}n 0 {num(0.4410 * z0)}",
            f"C{pre}c1 {pre}n 0 {num(5.94 * a ** 3 / RHOC2)}"]


def subckt(name, p, cbox):
    """One vented box with its driver; cbox is the box capacitance as written."""
    d, sd = DRIVER, math.pi * DRIVER["a"] ** 2
    S = math.pi * p["ap"] ** 2
    rport = RHO / S * math.sqrt(2 * 2 * math.pi * F_PORT * NU) * (p["lp"] / p["ap"] + 2)
    lines = [f".subckt vented_{name} e",
             "* YDRIVER: electrical side",
             f"Rre e e1 {num(d['re'])}", f"Lle e1 e2 {num(d['le'])}", f"Rrle e1 e2 {num(d['rle'])}",
             "Vi e2 e3 0", f"Hemf e3 0 Vu {num(d['bl'])}",
             "* gyrator Bl: force Bl i drives the mechanical loop; Vu carries the velocity u",
             f"Hforce m1 0 Vi {num(d['bl'])}", "Vu m1 m2 0",
             f"Lmmd m2 m3 {num(d['mmd'])}", f"Ccms m3 m4 {num(d['cms'])}", f"Rrms m4 m5 {num(d['rms'])}",
             "* transformer Sd to the front (f) and rear (b) acoustic nodes",
             f"Esd m5 0 f b {num(sd)}", f"Fsd b f Vu {num(sd)}",
             "* front radiator (the diaphragm), through Vfront",
             "Vfront f fr 0", *radiator("front", "fr", d["a"]),
             "* box (YCAVITY)", f"Cbox b 0 {cbox}",
             f"* port (YPORT endcorr=0): mass, and its resistance CONSTANT at its {F_PORT:g} Hz value",
             f"Lport b q {num(RHO * p['lp'] / S)}", f"Rport q p {num(rport)}",
             "* port mouth radiator, through Vmouth",
             "Vmouth p pr 0", *radiator("mouth", "pr", p["ap"]),
             f".ends vented_{name}"]
    return "\n".join(lines) + "\n"


def circuit(stepped_cbox):
    s = ""
    for name, p in INSTANCES:
        cbox = stepped_cbox if name == "orig" else num(p["vb"] / RHOC2)
        s += subckt(name, p, cbox)
    for k, (name, p) in enumerate(INSTANCES):
        s += f"V{k + 1} {k + 1} 0 AC 2\nX{name} {k + 1} vented_{name}\n"
    return s


HEAD = """{title}
* Written by bench/step/gen-spice.py: netlists/microspeaker-vented.cir in plain
* SPICE elements (R, L, C, E, F, H, V). The port resistance is CONSTANT (its
* value at {f:g} Hz; msspice's YPORT varies it as sqrt(f)). rho={rho}, c={c},
* nu={nu}. Box volume of "orig": vb = 1 to 10.99 cm^3, 1,000 values.
"""


def msspice_deck():
    title = "Microspeaker vented box in SPICE elements, box of orig stepped (msspice)"
    s = HEAD.format(title=title, f=F_PORT, rho=RHO, c=f"{C0:g}", nu=NU)
    s += "* Run it:  msspice run vented-spice-step.cir -o out.csv\n"
    s += f".options rho={RHO} c={C0:g}\n.param vb=3e-6\n"
    s += circuit(f"{{vb/{RHOC2_EXPR}}}")
    s += f"{STEP}\n.{SWEEP}\n"
    s += (f".print ac zm(v1) spl(xorig.vfront, xorig.vmouth, r={SPL_R}) "
          f"zm(v2) spl(xopt.vfront, xopt.vmouth, r={SPL_R})\n.end\n")
    return s


def ngspice_deck(wrdata):
    title = "Microspeaker vented box in SPICE elements, box of orig looped (ngspice)"
    s = HEAD.format(title=title, f=F_PORT, rho=RHO, c=f"{C0:g}", nu=NU)
    s += "* Run it:  ngspice -b vented-spice-ngspice.cir\n"
    s += circuit(num(INSTANCES[0][1]["vb"] / RHOC2))
    # |Z| and SPL as msspice's zm() and spl(): p = j w rho U exp(-jkr)/(2 pi r), re 20 uPa
    spl = f"db(2*pi*frequency*{RHO}*(i(v.x{{0}}.vfront)+i(v.x{{0}}.vmouth))/(2*pi*{SPL_R}*20e-6))"
    s += ("* the loop: vb as vented-step.cir's .step line gives it; destroy all frees each run's plot\n"
          "* (the counter k lives in the const plot and survives)\n.control\n")
    if wrdata:
        s += "set wr_singlescale\nset wr_vecnames\nset appendwrite\nset numdgt=15\n"
        s += f"shell rm -f {wrdata}\n"
    s += (f"let k = 0\nwhile k < {N_VARIANTS}\n"
          f"  let vb = {VB0} + k*{DVB}\n"
          f"  alter c.xorig.cbox = vb/{RHOC2_EXPR}\n"
          f"  {SWEEP}\n"
          "  let zm1 = mag(v(1)/i(v1))\n  let zm2 = mag(v(2)/i(v2))\n"
          f"  let spl1 = {spl.format('orig')}\n  let spl2 = {spl.format('opt')}\n")
    if wrdata:
        s += f"  wrdata {wrdata} zm1 spl1 zm2 spl2\n"
    s += "  destroy all\n  let k = k + 1\nend\nquit\n.endc\n.end\n"
    return s


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-d", default=os.path.dirname(os.path.abspath(__file__)), help="output folder")
    ap.add_argument("--wrdata", default="vented-ngspice.txt", help="ngspice's output file")
    a = ap.parse_args()
    for name, text in [("vented-spice-step.cir", msspice_deck()),
                       ("vented-spice-ngspice.cir", ngspice_deck(a.wrdata)),
                       ("vented-spice-ngspice-nowrite.cir", ngspice_deck(None))]:
        with open(os.path.join(a.d, name), "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
