"""Laminated and orthotropic films against closed forms (Reddy, Mechanics of
Laminated Composite Plates and Shells, 2004; Leissa, Vibration of Plates,
1969):
- a symmetric laminate (0.3 mm aluminium / 0.4 mm PEI / 0.3 mm aluminium)
  as a clamped disc, a = 0.1 m: its first mode against Leissa's
  lambda^2 = 10.2158 with D = sum E_k (z_k^3 - z_{k-1}^3) / (3 (1 - nu_k^2))
  and the mass sum rho_k t_k;
- an unsymmetric one (aluminium on PEI, equal Poisson's ratios): its
  membrane-bending coupling B makes it bend about its neutral surface,
  D_eff = D - B^2/A, exactly so for a clamped disc (the in-plane field
  u = -(B/A) dw/dr is compatible and vanishes at the rim); D alone would
  put the mode 60 % high;
- an orthotropic sheet, simply supported 0.2 x 0.1 m, E1 20 GPa along x,
  E2 5 GPa, nu12 0.25, G12 3 GPa: its first three modes against Navier's
  w = pi^2 sqrt((D11 (m/a)^4 + 2 (D12 + 2 D66) (m/a)^2 (n/b)^2 + D22 (n/b)^4) / rho t),
  and with its axis at theta = 90 degrees, the same with D11 and D22
  exchanged."""
import math
from msrun import Checks, run_text

ck = Checks()
LAMBDA2 = 10.2158


def modes(card, n):
    p = run_text("laminate\n.model p shell63 (%s)\n.end\n" % card, ("-n", str(n)), "modes")
    if p.returncode:
        raise SystemExit("msspice failed: %s" % p.stderr)
    return [float(l.split(",")[1]) for l in p.stdout.splitlines()[1:]]


def layers(L):
    return " ".join("t%d=%r e%d=%r nu%d=%r rho%d=%r" % (k + 1, l[0], k + 1, l[1], k + 1, l[2], k + 1, l[3])
                    for k, l in enumerate(L))


def clt(L):
    """A, B, D (the 11 terms of isotropic layers) and the mass per area."""
    t = sum(l[0] for l in L)
    z0, A, B, D, mu = -t / 2, 0.0, 0.0, 0.0, 0.0
    for tk, E, nu, rho in L:
        z1 = z0 + tk
        q = E / (1 - nu * nu)
        A += q * tk
        B += q * (z1 * z1 - z0 * z0) / 2
        D += E * (z1 ** 3 - z0 ** 3) / (3 * (1 - nu * nu))
        mu += rho * tk
        z0 = z1
    return A, B, D, mu


a = 0.1
disc = "geometry=disc a=0.1 nc=16 nr=12 "
sym = [(0.3e-3, 70e9, 0.33, 2700), (0.4e-3, 3.35e9, 0.36, 1270), (0.3e-3, 70e9, 0.33, 2700)]
_, B, D, mu = clt(sym)
f = modes(disc + layers(sym), 1)[0]
want = LAMBDA2 / (2 * math.pi * a * a) * math.sqrt(D / mu)
ck.close("symmetric laminate: clamped disc's first mode (D = sum E (z^3 - z^3)/(3 (1 - nu^2)))", f, want, rtol=0.005)
ck.true("symmetric: B = 0", abs(B) < 1e-12 * D / 1e-3)

two = [(0.5e-3, 70e9, 0.3, 2700), (0.5e-3, 3.5e9, 0.3, 1270)]
A, B, D, mu = clt(two)
f = modes(disc + layers(two), 1)[0]
want = LAMBDA2 / (2 * math.pi * a * a) * math.sqrt((D - B * B / A) / mu)
ck.close("unsymmetric laminate: about its neutral surface (D - B^2/A)", f, want, rtol=0.005)
ck.true("... and not at D alone", f < 0.7 * LAMBDA2 / (2 * math.pi * a * a) * math.sqrt(D / mu))

E1, E2, nu12, G12, t, rho = 20e9, 5e9, 0.25, 3e9, 1e-3, 1500
lx, ly = 0.2, 0.1
den = 1 - nu12 * nu12 * E2 / E1
D11, D22, D12, D66 = E1 * t ** 3 / 12 / den, E2 * t ** 3 / 12 / den, nu12 * E2 * t ** 3 / 12 / den, G12 * t ** 3 / 12
for theta, (d11, d22) in ((0, (D11, D22)), (90, (D22, D11))):
    card = ("geometry=rect lx=0.2 ly=0.1 nx=48 ny=24 e=%r ey=%r nu=%r gxy=%r rho=%r t=%r theta=%d fix=edge:123"
            % (E1, E2, nu12, G12, rho, t, theta))
    got = modes(card, 3)
    navier = sorted(math.pi / 2 * math.sqrt((d11 * (m / lx) ** 4 + 2 * (D12 + 2 * D66) * (m / lx) ** 2 * (n / ly) ** 2 +
                                         d22 * (n / ly) ** 4) / (rho * t)) for m in range(1, 6) for n in range(1, 6))
    for k in range(3):
        ck.close("orthotropic, theta %d: mode %d against Navier" % (theta, k + 1), got[k], navier[k], rtol=0.01)
ck.done()
