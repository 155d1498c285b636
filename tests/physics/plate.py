"""The clamped circular plate in closed form, for the FEA tests: Bessel
functions, the axisymmetric modes and the modal two-port of a plate driven
by a ring force (a voice coil) and loaded by a uniform pressure.

Plate of radius a, bending stiffness D = E t^3 / (12 (1 - nu^2)), mass rho t
per area (Leissa, Vibration of Plates, 1969, sec. 2.1.1). The axisymmetric
modes of the clamped plate are
    W_n(r) = J0(l_n r/a) - c_n I0(l_n r/a),   c_n = J0(l_n)/I0(l_n),
with l_n the roots of J0(l) I1(l) + I0(l) J1(l) = 0 (w = dw/dr = 0 at
r = a), and w_n = l_n^2 / a^2 sqrt(D / (rho t)). Their integrals in closed
form (the cross term int J0 I0 r dr vanishes by the frequency equation, and
c_n I1(l_n) = -J1(l_n)):
    int W_n^2 dA = 2 pi a^2 J0(l_n)^2,   S_n = int W_n dA = 4 pi a^2 J1(l_n)/l_n.
A ring force F spread evenly round the circle r = b and a uniform pressure
p (resultant F_r = p pi a^2) excite only these modes: the generalized
forces are F W_n(b) and F_r S_n / A, A = pi a^2. The work-conjugate
velocities are the ring's mean velocity u_c = sum W_n(b) q_n' and the
area-weighted mean velocity u_r = sum (S_n/A) q_n'. With modal masses
m_n = rho t int W_n^2 dA, a complex stiffness K kappa (kappa = 1 + j eta
for a hysteretic loss, E*(f)/E for a viscoelastic film) and a viscous modal
damping ratio zeta, the mobility is
    Y_ij(w) = sum_n j w g_i,n g_j,n / (m_n (w_n^2 kappa - w^2 + 2 j zeta w_n w)),
g_c,n = W_n(b), g_r,n = S_n/A: [u_c; u_r] = Y [F_c; F_r].

Run as a script it checks itself against Leissa's lambda^2 (10.2158,
39.771, 89.104, 158.183) and the static deflections of a uniform pressure
(centre q a^4/(64 D), mean q a^4/(192 D), Timoshenko & Woinowsky-Krieger,
Theory of Plates and Shells, sec. 62)."""
import math

_N = 96
_T = [math.pi * (k + 0.5) / _N for k in range(_N)]   # midpoint rule: exact to rounding for these periodic integrands
_SIN = [math.sin(t) for t in _T]
_COS = [math.cos(t) for t in _T]


def jn(n, x):
    """J_n(x) = 1/pi int_0^pi cos(n t - x sin t) dt (Bessel's integral), n = 0, 1; |x| < 40."""
    return sum(math.cos(n * t - x * s) for t, s in zip(_T, _SIN)) / _N


def i_n(n, x):
    """I_n(x) = 1/pi int_0^pi exp(x cos t) cos(n t) dt, n = 0, 1."""
    return sum(math.exp(x * c) * math.cos(n * t) for t, c in zip(_T, _COS)) / _N


def clamped_roots(count):
    """The first count roots l of J0(l) I1(l) + I0(l) J1(l) = 0 (near n pi)."""
    f = lambda l: jn(0, l) * i_n(1, l) + i_n(0, l) * jn(1, l)
    roots = []
    for n in range(1, count + 1):
        lo, hi = n * math.pi - 0.4, n * math.pi + 0.4
        flo = f(lo)
        while hi - lo > 1e-13 * hi:
            mid = 0.5 * (lo + hi)
            fm = f(mid)
            if (fm < 0) == (flo < 0):
                lo, flo = mid, fm
            else:
                hi = mid
        roots.append(0.5 * (lo + hi))
    return roots


class ClampedPlate:
    """The axisymmetric modes of a clamped disc and its coil/surface two-port."""

    def __init__(self, a, t, E, nu, rho, nmodes=30):
        self.a, self.t = a, t
        self.D = E * t ** 3 / (12 * (1 - nu * nu))
        self.mu = rho * t
        self.A = math.pi * a * a
        self.lam = clamped_roots(nmodes)
        self.c = [jn(0, l) / i_n(0, l) for l in self.lam]
        self.w2 = [(l * l / (a * a)) ** 2 * self.D / self.mu for l in self.lam]
        self.m = [self.mu * 2 * math.pi * a * a * jn(0, l) ** 2 for l in self.lam]
        self.S = [4 * math.pi * a * a * jn(1, l) / l for l in self.lam]

    def W(self, n, r):
        l = self.lam[n]
        return jn(0, l * r / self.a) - self.c[n] * i_n(0, l * r / self.a)

    def freq(self, n):
        return math.sqrt(self.w2[n]) / (2 * math.pi)

    def receptance(self, f, b, kappa=1.0, zeta=0.0):
        """X (displacement per force) of the ports, the ring at b and the uniform
        pressure: [[X_cc, X_cr], [X_rc, X_rr]]; kappa: the complex stiffness
        factor; zeta: a viscous modal damping ratio (2 j zeta w_n w)."""
        w = 2 * math.pi * f
        X = [[0j, 0j], [0j, 0j]]
        for n in range(len(self.lam)):
            g = (self.W(n, b), self.S[n] / self.A)
            d = self.m[n] * (self.w2[n] * kappa - w * w + 2j * zeta * math.sqrt(self.w2[n]) * w)
            for i in range(2):
                for j in range(2):
                    X[i][j] += g[i] * g[j] / d
        return X

    def mobility(self, f, b, kappa=1.0, zeta=0.0):
        jw = 2j * math.pi * f
        return [[jw * x for x in row] for row in self.receptance(f, b, kappa, zeta)]


if __name__ == "__main__":
    from msrun import Checks
    ck = Checks()
    lam = clamped_roots(4)
    for got, want in zip(lam, (10.2158, 39.771, 89.104, 158.183)):
        ck.close("lambda^2 against Leissa", got * got, want, rtol=2e-5)
    ck.close("J0(2.404825557695773) = 0", jn(0, 2.404825557695773), 0.0, atol=1e-14)
    ck.close("I1(1) (Abramowitz & Stegun table 9.8)", i_n(1, 1.0), 0.565159103992485, rtol=1e-13)
    ck.close("J1(30) (Abramowitz & Stegun table 9.2: -0.11875106261662)", jn(1, 30.0), -0.11875106261662, rtol=1e-11)
    p = ClampedPlate(0.01, 1e-4, 70e9, 0.3, 2700, nmodes=30)
    # the closed-form integrals against a midpoint sum
    n, nr = 2, 20000
    h = p.a / nr
    m_sum = sum(p.W(n, (k + 0.5) * h) ** 2 * 2 * math.pi * (k + 0.5) * h * h for k in range(nr)) * p.mu
    s_sum = sum(p.W(n, (k + 0.5) * h) * 2 * math.pi * (k + 0.5) * h * h for k in range(nr))
    ck.close("modal mass: 2 pi a^2 J0(l)^2 rho t", p.m[n], m_sum, rtol=1e-6)
    ck.close("S_n: 4 pi a^2 J1(l)/l", p.S[n], s_sum, rtol=1e-6)
    # static uniform pressure q: the mean deflection q a^4/(192 D) and the centre q a^4/(64 D)
    X = p.receptance(0.0, 0.005)
    q = 1.0
    ck.close("static mean deflection", (X[1][1] * q * p.A).real, q * p.a ** 4 / (192 * p.D), rtol=1e-6)
    wc = sum(p.W(n, 0.0) * p.S[n] * q / (p.m[n] * p.w2[n]) for n in range(30))
    ck.close("static centre deflection", wc, q * p.a ** 4 / (64 * p.D), rtol=1e-4)
    ck.close("reciprocity X_cr = X_rc", X[0][1].real, X[1][0].real, rtol=1e-15)
    ck.done()
