"""A viscoelastic film against the modal closed form with a complex modulus.

A clamped PEI-like film disc (a = 8 mm, t = 50 um) whose modulus follows
the fractional Zener model E*(f) = (E0 + Einf (j w tau)^a) / (1 + (j w tau)^a)
(Bagley & Torvik 1983; Pritz 1996), E0 2.5 GPa, Einf 4.5 GPa, tau 80 us,
a = 0.5, driven by a ring at b = 4.5 mm. Every element is of the film, so
its stiffness is kappa(f) K (kappa = E*(f)/E_ref, E_ref = Re E*(1 kHz), the
modulus the modes are computed with): each mode responds with
kappa(f) lambda_i, and the plate's closed form (plate.py) with that kappa is
    Y_ij(f) = sum_n j w g_i,n g_j,n / (m_n (w_n^2 kappa(f) - w^2)).
msspice's coil mobility Y_cc and transfer Y_rc (the two-port, a unit force
on the coil with the surface free) within 3 % in magnitude from 100 Hz to
8 kHz, three resonances damped by the film's own loss (eta 0.08 to 0.12):
at a resonance the mesh's frequency error (0.2 % here, O(h^2)) shows as
about 2/eta times itself. On a coarser mesh the direct method gives the
modal one's numbers within 0.5 % (exact both: the basis and its residual
against the factorization at every frequency).
A viscoelastic film beside an elastic coil (the microspeaker) is solved by
the direct method: with E0 = Einf (a constant, lossless modulus) it is the
elastic model with e = E0 to 1e-9, and its loss damps it."""
import cmath, math
from msrun import run_deck, Checks
from plate import ClampedPlate

ck = Checks()
E0, EINF, TAU, ORD = 2.5e9, 4.5e9, 80e-6, 0.5


def estar(f):
    s = (2j * math.pi * f * TAU) ** ORD
    return (E0 + EINF * s) / (1 + s)


EREF = estar(1000).real
deck = """viscoelastic disc
.model p shell63 (geometry=disc a=8m ring=4.5m nu=0.36 rho=1270 t=50u MESH drive=ring radiate=all
+ e0=2.5g einf=4.5g tau=80u order=0.5 METHOD)
Vc c 0 AC 1
YZFEA2 z c 0 r 0 model=p
Vr r 0 0
.ac dec 40 100 8k
.print ac i(vc) i(vr)
.end
"""
res = {}
for mesh, method in (("nc=24 nr=36", ""), ("nc=12 nr=16", ""), ("nc=12 nr=16", "method=direct")):
    h, rows = run_deck(deck.replace("METHOD", method).replace("MESH", mesh), args=("--no-cache",))
    res[mesh, method] = [(r[0], -complex(r[h.index("ir(vc)")], r[h.index("ii(vc)")]),
                    complex(r[h.index("ir(vr)")], r[h.index("ii(vr)")])) for r in rows]
plate = ClampedPlate(8e-3, 50e-6, EREF, 0.36, 1270, nmodes=30)
worst = [(0, 0), (0, 0)]
for f, ycc, yrc in res["nc=24 nr=36", ""]:
    Y = plate.mobility(f, 4.5e-3, kappa=estar(f) / EREF)
    for i, (got, want) in enumerate(((ycc, Y[0][0]), (yrc, Y[1][0]))):
        worst[i] = max(worst[i], (abs(abs(got) / abs(want) - 1), f))
ck.true("Y_cc within 3 %% of the closed form with kappa(f) (worst %.3f %% at %.0f Hz)" % (100 * worst[0][0], worst[0][1]),
        worst[0][0] <= 0.03)
ck.true("Y_rc within 3 %% of the closed form with kappa(f) (worst %.3f %% at %.0f Hz)" % (100 * worst[1][0], worst[1][1]),
        worst[1][0] <= 0.03)
dd = max(max(abs(a[1] / b[1] - 1), abs(a[2] / b[2] - 1))
         for a, b in zip(res["nc=12 nr=16", ""], res["nc=12 nr=16", "method=direct"]))
ck.true("modal and direct agree (%.2g)" % dd, dd <= 5e-3)
eta = [estar(f).imag / estar(f).real for f in (100, 1000, 10000)]
print("eta of the film: %.3f at 100 Hz, %.3f at 1 kHz, %.3f at 10 kHz" % tuple(eta))

# beside an elastic coil: the direct method, exact against the elastic model for a constant modulus
mix = """film beside a coil
.model v shell63 (ncorr=0 nsec=4 ndome=2 nroll=4 ncoil=2 e0=3.35g einf=3.35g tau=1m eta=0.05)
.model e shell63 (ncorr=0 nsec=4 ndome=2 nroll=4 ncoil=2 e=3.35g eta=0.05 method=direct)
.model l shell63 (ncorr=0 nsec=4 ndome=2 nroll=4 ncoil=2 e0=2g einf=4g tau=50u)
V1 1 0 AC 1
YZFEA2 z1 1 0 r1 0 model=v
Vr1 r1 0 0
V2 2 0 AC 1
YZFEA2 z2 2 0 r2 0 model=e
Vr2 r2 0 0
V3 3 0 AC 1
YZFEA2 z3 3 0 r3 0 model=l
Vr3 r3 0 0
.ac list 200 800 3000 12000
.print ac i(v1) i(v2) i(v3)
.end
"""
h, rows = run_deck(mix, args=("--no-cache",))
for r in rows:
    a = complex(r[h.index("ir(v1)")], r[h.index("ii(v1)")])
    b = complex(r[h.index("ir(v2)")], r[h.index("ii(v2)")])
    ck.true("constant modulus beside the coil = the elastic model @%g Hz" % r[0], abs(a / b - 1) < 1e-9, "%r %r" % (a, b))
    c = complex(r[h.index("ir(v3)")], r[h.index("ii(v3)")])
    ck.true("a lossy film dissipates (Re of its coil mobility > 0) @%g Hz" % r[0], (-c).real > 0, repr(c))
ck.done()
