#!/usr/bin/env python3
"""Independent reference for Simeon's flexible slider-crank (B. Simeon,
"Modelling a flexible slider crank mechanism by a mixed system of DAEs and
PDEs", Math. Modelling of Systems 2, 1-18, 1996; the IVP Test Set's `crank`
problem, whose parameters these are), used by
tests/suite/slider_crank_flexible.rs. Writes tests/data/slider_crank_reference.csv.

Mechanism (planar, no gravity): crank O -> A, rigid, L1 = 0.15 m, angle
theta = OMEGA t prescribed, OMEGA = 150 rad/s; connecting rod A -> B, a
uniform Euler-Bernoulli beam with axial stretch, L2 = 0.30 m, 8 x 8 mm,
E = 2.0e11 Pa, rho = 7870 kg/m^3 (rho A = 0.50368 kg/m, EA = 1.28e7 N,
EI = 68.2667 N m^2, no rotary inertia of the sections, as flexdyn's beam
element); sliding block B of mass M3 = 0.075552 kg on the x axis; pins at A
and B. Start at dead centre (theta = 0, rod along +x, B at x = 0.45 m) with
the rod undeformed and at rest relative to its chord: phi' = -(L1/L2) OMEGA,
x' = 0.

Model, unlike flexdyn's (a tangent frame at A with clamped FE modes): the
rod's floating frame is its chord frame (origin A, x axis through B), the
displacement of the material point xi in [0, L2] in that frame is
  u(xi) = a_1 xi / L2 + sum_k a_(k+1) sin(k pi xi / L2),  k = 1..NA-1  (axial, u(0) = 0)
  w(xi) = sum_k b_k sin(k pi xi / L2),                     k = 1..NB    (lateral, w(0) = w(L2) = 0)
(Ritz functions that only satisfy the essential conditions of the chord
frame; both families are complete, and the linear axial function makes the
end load of the block exact, so u(L2) = a_1 converges as fast as the
sines do for the smooth inertia loads). Coordinates p = (phi, a, b, x), phi the
chord angle, x the block position; constraints
  g1 = L1 sin(theta) + (L2 + u(L2)) sin(phi) = 0,
  g2 = x - L1 cos(theta) - (L2 + u(L2)) cos(phi) = 0.
Equations of motion by d'Alembert on the exact planar kinematics of the
floating frame, r(xi) = A(t) + R(phi) s(xi), s = (xi + u, w):
  M(p) p'' = -int rho A L^T (-phi'^2 s + 2 phi' J S q' + R^T A'') dxi - dU/dq - G^T lambda,
with L = [J s, S] the velocity map, J the 90 degree rotation, S the Ritz
functions, and the strain energy of the von Karman strain (axial strain
eps = u' + w'^2/2, exact to second order in the rotation of the section):
  U = 1/2 int EA eps^2 + EI w''^2 dxi,
  dU/da_i = int N du_i dxi,  dU/db_i = int (N w' dw_i + EI w'' ddw_i) dxi,  N = EA eps,
so that the axial force N(x, t), whatever its source (inertia, the block,
the axial vibration), stiffens the bending (int N w' dw_i) and the bending
shortens the chord (u(L2) = ell - L2 carries -1/2 int w'^2 at zero axial
force). Integrals by 100-point Gauss-Legendre quadrature (the integrands
are trigonometric polynomials of at most 32 half-waves; the linear-strain
history on 100 and on 200 points agrees to 1.3e-13). The index-1
form [M G^T; G 0][p''; lambda] = [f; gamma] is integrated by scipy's DOP853
at rtol = 1e-10, atol = 1e-13; the position residual max |g| at the end is
printed.

Output, every 0.5 ms to t = 0.1 s (the test set's interval): the block's
displacement s = x - 0.45 m (flexdyn's slider joint), the chord angle phi,
the lateral deflection at midspan relative to the chord w(L2/2), and the
axial stretch u(L2), for (NA, NB) = (4, 8). The script prints the largest
change of each column against (3, 6) and (2, 4) as its convergence
estimate; `--linear` integrates the linear strain eps = u' instead (the
model before issue 15) and prints its difference from the CSV.

It printed (numpy 2.x, scipy 1.17, on a loaded machine):

    von Karman NA =  4, NB =  8: 535181 evaluations, 146 s, residual at t = 0.1 s 6.6e-15
    von Karman NA =  3, NB =  6: 377369 evaluations, 94 s, residual at t = 0.1 s 1.1e-14
    max |(NA, NB) = (3, 6) - (4, 8)|: slider_m 6.34e-06, chord_angle_rad 1.06e-05, midspan_m 4.51e-06, axial_end_m 5.64e-06
    von Karman NA =  2, NB =  4: 220781 evaluations, 46 s, residual at t = 0.1 s 6.8e-15
    max |(NA, NB) = (2, 4) - (4, 8)|: slider_m 4.20e-05, chord_angle_rad 6.60e-05, midspan_m 6.86e-04, axial_end_m 3.70e-05

and, against the linear strain's (4, 8) columns (the former CSV): slider
5.3e-5 m, chord angle 8.0e-5 rad, midspan 2.53e-4 m (peak 1.98 mm linear,
1.86 mm von Karman; at 4 ms 1.823 against 1.635 mm), axial stretch 5.0e-5 m:
the stiffening is 14 % of the deflection.

Run from the repository root with a venv holding numpy and scipy
(python3 -m venv .venv && .venv/bin/pip install numpy scipy):
    .venv/bin/python tests/data/slider_crank_reference.py
"""

import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

L1, L2 = 0.15, 0.30
B_SEC = H_SEC = 0.008
E, RHO = 2.0e11, 7870.0
OMEGA = 150.0
M3 = 0.075552
AREA = B_SEC * H_SEC
RHOA = RHO * AREA
EA = E * AREA
EI = E * B_SEC * H_SEC**3 / 12.0
T_END = 0.1
SAMPLES = np.linspace(0.0, T_END, 201)
J = np.array([[0.0, -1.0], [1.0, 0.0]])


class Rod:
    """Ritz functions, their quadrature and the constant matrices."""

    def __init__(self, na, nb, nonlinear=True, points=100):
        self.na, self.nb = na, nb
        self.nonlinear = nonlinear
        x, w = np.polynomial.legendre.leggauss(points)
        self.xi = 0.5 * L2 * (x + 1.0)
        self.w = 0.5 * L2 * w
        # axial: xi / L2 (exact for an end load) and sin(k pi xi / L2)
        ka = np.arange(1, na) * np.pi / L2
        kb = np.arange(1, nb + 1) * np.pi / L2
        self.U = np.hstack([self.xi[:, None] / L2, np.sin(np.outer(self.xi, ka))])  # (g, na)
        self.W = np.sin(np.outer(self.xi, kb))  # (g, nb)
        du = np.hstack([np.full((len(self.xi), 1), 1.0 / L2), np.cos(np.outer(self.xi, ka)) * ka])
        ddw = -np.sin(np.outer(self.xi, kb)) * kb**2
        self.du = du  # u' per axial function (g, na)
        self.dw = np.cos(np.outer(self.xi, kb)) * kb  # w' per lateral function (g, nb)
        self.u_end = np.concatenate([[1.0], np.zeros(na - 1)])
        self.w_mid = np.sin(kb * L2 / 2.0)
        nq = na + nb
        self.nq = nq
        self.K = np.zeros((nq, nq))
        self.K[:na, :na] = EA * np.einsum("g,gi,gj->ij", self.w, du, du)
        self.K[na:, na:] = EI * np.einsum("g,gi,gj->ij", self.w, ddw, ddw)
        # S(xi): 2 x nq per point
        g = len(self.xi)
        self.S = np.zeros((g, 2, nq))
        self.S[:, 0, :na] = self.U
        self.S[:, 1, na:] = self.W

    def n(self):
        # p = (phi, a, b, x)
        return 2 + self.nq

    def rhs(self, t, y):
        n = self.n()
        p, v = y[:n], y[n:]
        phi, q, x = p[0], p[1 : 1 + self.nq], p[-1]
        phid, qd, xd = v[0], v[1 : 1 + self.nq], v[-1]
        theta, thetad = OMEGA * t, OMEGA
        a = q[: self.na]
        ad = qd[: self.na]
        # s(xi) and s'(xi) in the chord frame
        s = np.stack([self.xi + self.U @ a, self.W @ q[self.na :]], axis=1)  # (g, 2)
        sq = np.einsum("gij,j->gi", self.S, qd)  # S q'
        # L = [J s, S]: (g, 2, 1 + nq)
        Lm = np.concatenate([(s @ J.T)[:, :, None], self.S], axis=2)
        M = np.zeros((n, n))
        M[:-1, :-1] = RHOA * np.einsum("g,gik,gil->kl", self.w, Lm, Lm)
        M[-1, -1] = M3
        # -phi'^2 s + 2 phi' J S q' + R^T A''  (A'' = -OMEGA^2 L1 (cos, sin) theta)
        c, sn = np.cos(phi), np.sin(phi)
        acc_a = -(thetad**2) * L1 * np.array([np.cos(theta), np.sin(theta)])
        acc_a_body = np.array([c * acc_a[0] + sn * acc_a[1], -sn * acc_a[0] + c * acc_a[1]])
        a_rel = -(phid**2) * s + 2.0 * phid * (sq @ J.T) + acc_a_body
        f = np.zeros(n)
        f[:-1] = -RHOA * np.einsum("g,gik,gi->k", self.w, Lm, a_rel)
        # elastic forces: -dU/dq with U = 1/2 int EA eps^2 + EI w''^2 dxi,
        # eps = u' + w'^2/2 (von Karman): -int N (du_i, w' dw_i), N = EA eps
        f[1 + self.na : -1] -= self.K[self.na :, self.na :] @ q[self.na :]
        du = self.du @ a
        dw = self.dw @ q[self.na :]
        axial = EA * (du + 0.5 * dw * dw) if self.nonlinear else EA * du
        f[1 : 1 + self.na] -= np.einsum("g,g,gi->i", self.w, axial, self.du)
        if self.nonlinear:
            f[1 + self.na : -1] -= np.einsum("g,g,g,gi->i", self.w, axial, dw, self.dw)
        # constraints
        ell = L2 + self.u_end @ a
        elld = self.u_end @ ad
        G = np.zeros((2, n))
        G[0, 0] = ell * c
        G[0, 1 : 1 + self.na] = sn * self.u_end
        G[1, 0] = ell * sn
        G[1, 1 : 1 + self.na] = -c * self.u_end
        G[1, -1] = 1.0
        gamma = np.array(
            [
                -(-L1 * np.sin(theta) * thetad**2 + 2.0 * elld * c * phid - ell * sn * phid**2),
                -(L1 * np.cos(theta) * thetad**2 + 2.0 * elld * sn * phid + ell * c * phid**2),
            ]
        )
        kkt = np.zeros((n + 2, n + 2))
        kkt[:n, :n] = M
        kkt[:n, n:] = G.T
        kkt[n:, :n] = G
        sol = np.linalg.solve(kkt, np.concatenate([f, gamma]))
        return np.concatenate([v, sol[:n]])

    def residual(self, t, y):
        p = y[: self.n()]
        phi, a, x = p[0], p[1 : 1 + self.na], p[-1]
        theta = OMEGA * t
        ell = L2 + self.u_end @ a
        return max(
            abs(L1 * np.sin(theta) + ell * np.sin(phi)),
            abs(x - L1 * np.cos(theta) - ell * np.cos(phi)),
        )

    def initial(self):
        n = self.n()
        y = np.zeros(2 * n)
        y[n - 1] = L1 + L2
        y[n] = -(L1 / L2) * OMEGA
        return y

    def columns(self, sol):
        n = self.n()
        p = sol.y[:n]
        a = p[1 : 1 + self.na]
        b = p[1 + self.na : 1 + self.nq]
        return np.stack(
            [p[-1] - (L1 + L2), p[0], self.w_mid @ b, self.u_end @ a], axis=1
        )


def solve(na, nb, nonlinear=True):
    rod = Rod(na, nb, nonlinear)
    start = time.process_time()
    sol = solve_ivp(
        rod.rhs,
        (0.0, T_END),
        rod.initial(),
        method="DOP853",
        t_eval=SAMPLES,
        rtol=1e-10,
        atol=1e-13,
    )
    if not sol.success:
        sys.exit(f"NA = {na}, NB = {nb}: {sol.message}")
    res = rod.residual(T_END, sol.y[:, -1])
    print(
        f"{'von Karman' if nonlinear else 'linear'} NA = {na:2d}, NB = {nb:2d}: {sol.nfev} evaluations, "
        f"{time.process_time() - start:.0f} s, residual at t = 0.1 s {res:.1e}",
        flush=True,
    )
    return rod.columns(sol)


def main():
    """The converged model first (the CSV), then the coarser ones for the
    convergence estimate. `--linear`: the linear strain instead, against the
    CSV, for the size of the stiffening."""
    names = ["slider_m", "chord_angle_rad", "midspan_m", "axial_end_m"]
    fine_k = (4, 8)
    out = Path(__file__).resolve().parent / "slider_crank_reference.csv"

    def report(label, other, fine):
        diff = np.abs(other - fine).max(axis=0)
        print(f"max |{label} - {fine_k}|: " + ", ".join(f"{n} {d:.2e}" for n, d in zip(names, diff)), flush=True)

    if "--linear" in sys.argv[1:]:
        fine = np.loadtxt(out, delimiter=",", comments="#", skiprows=2)[:, 1:]
        report(f"linear strain {fine_k}", solve(*fine_k, nonlinear=False), fine)
        return
    fine = solve(*fine_k)
    with out.open("w") as fh:
        fh.write(
            "# tests/data/slider_crank_reference.py: chord-frame Ritz model, von Karman strain, "
            f"NA = {fine_k[0]} axial, NB = {fine_k[1]} lateral functions\n"
        )
        fh.write("t_s," + ",".join(names) + "\n")
        for t, row in zip(SAMPLES, fine):
            fh.write(f"{t:.4f}," + ",".join(f"{v:.12e}" for v in row) + "\n")
    print(f"wrote {out}", flush=True)
    for k in [(3, 6), (2, 4)]:
        report(f"(NA, NB) = {k}", solve(*k), fine)


if __name__ == "__main__":
    main()
