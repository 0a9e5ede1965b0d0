#!/usr/bin/env python3
"""The spin-up beam (Kane, Ryan & Banerjee 1987; config/robots/spin_up_beam.urdf)
in the first-order stiffening model, for tests/suite/effects_spin_up.rs: which
part of flexdyn's difference from the geometrically exact Hencky chain
(tests/data/spin_up_reference.py) is modal truncation and which is the
model. Writes tests/data/spin_up_first_order.csv.

Model (the one docs/theory.md §7 describes, written out independently of
flexdyn's code): the lateral deflection w(x, t) of the cantilever in the
hub frame, clamped at the hub axis, axially rigid, linear in w, with the
centrifugal geometric stiffness of the undeformed beam:
  rho A (w'' + theta'' x - theta'^2 w) + EI w'''' - (N w')' = 0,
  N(x) = rho A theta'^2 (L^2 - x^2) / 2
(Kane, Ryan & Banerjee's linearised equation; the -theta'^2 w term is the
deformation inertia's centrifugal part, N w' the stiffening). Discretised by
Hermite cubic beam elements (consistent mass, N by 4-point Gauss), reduced
to the lowest NM clamped modes, and integrated by scipy DOP853 at rtol =
1e-10, atol = 1e-13. Hub profile as docs/interface.md §2: theta' =
(W/T)(t - (T/2 pi) sin(2 pi t/T)) for t < T, W after; T = 15 s, W = 10 rad/s.

Output: the tip deflection w(L) every 0.05 s over 20 s for NM = 2, 4, 6, 8
in-plane modes (flexdyn's 3-D `count` 4, 8, 12, 16 on the square section)
on 80 elements, and NM = 6 on 40 elements (the mesh's error).

Run from the repository root with a venv holding numpy and scipy:
    .venv/bin/python tests/data/spin_up_first_order.py
"""

import os

import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import eigh

L, RHO_A, EI, T_RAMP, T_END, OMEGA = 10.0, 1.2, 1.4e4, 15.0, 20.0, 10.0
TIMES = np.round(np.arange(0.0, T_END + 1e-9, 0.05), 10)
GAUSS = np.polynomial.legendre.leggauss(4)


def hermite(xi, le):
    """Shape functions, their slopes and curvatures at xi in [0, 1]."""
    n = np.array([1 - 3 * xi**2 + 2 * xi**3, le * (xi - 2 * xi**2 + xi**3), 3 * xi**2 - 2 * xi**3, le * (xi**3 - xi**2)])
    d = np.array([-6 * xi + 6 * xi**2, le * (1 - 4 * xi + 3 * xi**2), 6 * xi - 6 * xi**2, le * (3 * xi**2 - 2 * xi)]) / le
    dd = np.array([-6 + 12 * xi, le * (-4 + 6 * xi), 6 - 12 * xi, le * (6 * xi - 2)]) / le**2
    return n, d, dd


def assemble(elements):
    """M, K, K_G (per unit theta'^2), f (the theta'' load per unit theta''),
    and the tip row, clamped dofs removed."""
    le = L / elements
    n = 2 * (elements + 1)
    M, K, KG = (np.zeros((n, n)) for _ in range(3))
    f = np.zeros(n)
    for e in range(elements):
        x0 = e * le
        idx = slice(2 * e, 2 * e + 4)
        for g, w in zip(*GAUSS):
            xi = 0.5 * (g + 1)
            wl = 0.5 * w * le
            x = x0 + xi * le
            sh, d, dd = hermite(xi, le)
            M[idx, idx] += RHO_A * np.outer(sh, sh) * wl
            K[idx, idx] += EI * np.outer(dd, dd) * wl
            KG[idx, idx] += 0.5 * RHO_A * (L**2 - x**2) * np.outer(d, d) * wl
            f[idx] += -RHO_A * x * sh * wl
    keep = slice(2, n)
    tip = np.zeros(n)
    tip[-2] = 1.0
    return M[keep, keep], K[keep, keep], KG[keep, keep], f[keep], tip[keep]


def rates(t):
    if t >= T_RAMP:
        return OMEGA, 0.0
    w = 2 * np.pi / T_RAMP
    return OMEGA / T_RAMP * (t - np.sin(w * t) / w), OMEGA / T_RAMP * (1 - np.cos(w * t))


def history(modes, elements):
    M, K, KG, f, tip = assemble(elements)
    _, phi = eigh(K, M)
    phi = phi[:, :modes]  # mass-normalised
    k, kg, m, fm, tm = phi.T @ K @ phi, phi.T @ KG @ phi, phi.T @ M @ phi, phi.T @ f, tip @ phi

    def rhs(t, y):
        q, v = y[:modes], y[modes:]
        wd, wdd = rates(t)
        acc = np.linalg.solve(m, fm * wdd - (k + wd**2 * (kg - m)) @ q)
        return np.concatenate([v, acc])

    sol = solve_ivp(rhs, (0.0, T_END), np.zeros(2 * modes), method="DOP853", t_eval=TIMES, rtol=1e-10, atol=1e-13)
    assert sol.success, sol.message
    return tm @ sol.y[:modes]


def main():
    cols, header = [TIMES], ["t"]
    for modes in (2, 4, 6, 8):
        cols.append(history(modes, 80))
        header.append(f"y_modes_{modes}")
    coarse = history(6, 40)
    print(f"NM = 6: 40 vs 80 elements {np.abs(coarse - cols[3]).max() * 1e3:.2e} mm")
    for i, modes in enumerate((2, 4, 6)):
        print(f"NM = {modes} vs 8: {np.abs(cols[1 + i] - cols[4]).max() * 1e3:.3e} mm")
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "spin_up_first_order.csv")
    with open(path, "w") as fh:
        fh.write("# tests/data/spin_up_first_order.py: spin-up beam at omega = 10, first-order stiffening, tip deflection (m)\n")
        fh.write(",".join(header) + "\n")
        for row in zip(*cols):
            fh.write(",".join(f"{x:.9e}" if i else f"{x:.2f}" for i, x in enumerate(row)) + "\n")
    print("wrote", path)


if __name__ == "__main__":
    main()
