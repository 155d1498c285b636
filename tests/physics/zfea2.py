"""The FEA's three impedance forms agree with each other: with the surface
port of YZFEA2 force-free (shorted: no force on the surface), a force F on
the coil port gives F/u_c = the port=coil impedance and F/u_r = F/u_mean =
the default YZFEA impedance (thesis eq. 43), u_r the current out of r+ (the
velocity goes in at c+ and out at r+, as through the one-port); and the
coupling is reciprocal (the loads and the velocities measured are
work-conjugate): u_mean per unit coil force = u_c per unit surface force,
with the surface's force -v(r+, r-) and the coil's velocity into c+."""
import cmath
from msrun import run_deck, Checks

deck = """zfea forms
.model dia shell63 (ncorr=0 damping=hysteretic eta=0.05)
.model diac shell63 (ncorr=0 damping=hysteretic eta=0.05 port=coil)
* 2x2: unit force on the coil port, the surface port shorted by a 0 V source
Vc c 0 AC 1
YZFEA2 z2 c 0 r 0 model=dia
Vr r 0 0
* and the other way round: unit force on the surface port, the coil shorted
Vc2 c2 0 0
YZFEA2 z4 c2 0 r2 0 model=dia
Vr2 r2 0 AC 1
* 1-port forms, each driven by a unit force
V1 m 0 AC 1
YZFEA z1 m 0 model=dia
V3 k 0 AC 1
YZFEA z3 k 0 model=diac
.ac list 100 800 3000 15000
.print ac i(vc) i(vr) i(v1) i(v3) i(vc2)
.end
"""
ck = Checks()
h, rows = run_deck(deck)
for row in rows:
    f = row[0]
    ic, ir, i1, i3, ic2 = [complex(row[h.index("ir(%s)" % n)], row[h.index("ii(%s)" % n)])
                           for n in ("vc", "vr", "v1", "v3", "vc2")]
    # KCL: the current into each 0 V / force source is minus the velocity into
    # its element; Vr takes the velocity that comes out of r+
    zc2, zm2, z1, z3 = 1 / -ic, 1 / ir, 1 / -i1, 1 / -i3
    for name, got, want in (("coil", zc2, z3), ("mean", zm2, z1)):
        ck.true("%s form @%g Hz" % (name, f), abs(got - want) <= 1e-6 * abs(want), "%r vs %r" % (got, want))
    # reciprocity, Y_rc = Y_cr: i(vr) = u_r = Y_rc for F_c = 1; with v(r2) = 1 the
    # surface's force is F_r = -1, so u_c = -Y_cr and i(vc2) = -u_c = Y_cr
    ck.true("reciprocity @%g Hz" % f, abs(ic2 - ir) <= 1e-9 * abs(ir), "%r vs %r" % (ic2, ir))
ck.done()
