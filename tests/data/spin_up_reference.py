#!/usr/bin/env python3
"""Independent reference for the spin-up beam (Kane, Ryan & Banerjee 1987;
config/robots/spin_up_beam.urdf, config/scenes/spin_up_beam.yaml), used by
tests/suite/effects_spin_up.rs. Writes tests/data/spin_up_reference.csv.

Model: the geometrically exact planar Hencky chain of tests/data/hencky_chain.py
(rigid rods and rotational springs, absolute rod angles as coordinates, no
linearisation: centrifugal stiffening comes from the exact kinematics, not
from a geometric stiffness matrix), unlike flexdyn's floating frame with
clamped modes and a geometric stiffness term. Beam: L = 10 m,
rho A = 3000 * 4e-4 = 1.2 kg/m, EI = 7e10 * 2e-7 = 1.4e4 N m^2, clamped at
the hub axis; the hub angle follows the spin-up profile (docs/interface.md
§2) theta = (W/T)(t^2/2 + (T/2pi)^2 (cos(2 pi t/T) - 1)) for t < T,
W (t - T/2) after, T = 15 s, W = 4, 6, 10 rad/s; 20 s, no gravity.

Output: the tip's deflection y in the hub frame (m) every 0.05 s, for
N = 10, 20 and 40 rods, and the Richardson extrapolation
y = (4 y_40 - y_20)/3 (omega = 4, 6; for omega = 10 N = 20, 40, 80 by the
compiled RK4 of tests/data/hencky_rk4.py, y = (4 y_80 - y_40)/3, error by
the 20/40 extrapolation; `--only 10` recomputes that column alone and keeps
the others as committed: ~30 min on a loaded machine; the chain converges
as 1/N^2, see hencky_chain.py);
scipy solve_ivp DOP853 at rtol = 1e-10, atol = 1e-12 (its step is held by
the stability of the stiffest rod mode, so it is far more accurate than
the tolerance: Radau at 1e-9 gives the same N = 20 history to 3e-10 m).
The script prints the change of the extrapolation against
(4 y_20 - y_10)/3 as its error estimate. One process per omega.

Run from the repository root with a venv holding numpy and scipy
(python3 -m venv .venv && .venv/bin/pip install numpy scipy numba):
    .venv/bin/python tests/data/spin_up_reference.py
It printed (numpy 2.x, scipy 1.x; ~25 min a process on a loaded machine):

    omega 4, N = 10: 86321 evaluations, 60 s
    omega 4, N = 20: 283625 evaluations, 278 s
    omega 4, N = 40: 1016333 evaluations, 1466 s
    omega 4: min -0.40010 m at 6.95 s; max |y| after the ramp 4.081 mm; N = 40 vs extrapolated 0.262 mm, extrapolations 10/20 vs 20/40 0.082 mm (after the ramp 0.0821 mm)
    omega 6: min -0.57374 m at 6.75 s; max |y| after the ramp 3.650 mm; N = 40 vs extrapolated 0.479 mm, extrapolations 10/20 vs 20/40 0.253 mm (after the ramp 0.2531 mm)
    omega 10, N = 20: RK4 h = 0.000505 s (omega_max 2961 rad/s), 111 s
    omega 10, N = 40: RK4 h = 0.000126 s (omega_max 1.194e+04 rad/s), 96 s
    omega 10, N = 80: RK4 h = 3.13e-05 s (omega_max 4.786e+04 rad/s), 1656 s
    omega 10, N = 40 at h = 6.28e-05 s vs twice that: 7.60e-09 mm
    omega 10: min -0.85786 m at 6.45 s; max |y| after the ramp 6.379 mm; N = 80 vs extrapolated 0.317 mm, extrapolations 20/40 vs 40/80 0.137 mm (after the ramp 0.1366 mm)

The minima agree with the published ANCF values (-0.4001 m at 6.95 s,
-0.5738 at 6.76, -0.8580 at 6.45; the effects issue) to 3e-4 relative. The
largest differences between the extrapolations lie after the ramp (the
whole-history maximum equals the after-ramp one), in the phase of the
residual vibration: a frequency error accumulated over 5 s.
"""
import os
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from hencky_chain import Chain  # noqa: E402
from hencky_rk4 import integrate  # noqa: E402

L, RHO_A, EI, T_RAMP, T_END = 10.0, 1.2, 1.4e4, 15.0, 20.0
TIMES = np.round(np.arange(0.0, T_END + 1e-9, 0.05), 10)


def hub(omega):
    w = 2 * np.pi / T_RAMP

    def theta(t):
        if t >= T_RAMP:
            return omega * (t - T_RAMP / 2)
        return omega / T_RAMP * (t * t / 2 + (np.cos(w * t) - 1) / w**2)

    return theta


def tip_history(n, omega, rtol=1e-10):
    chain = Chain(n, L, RHO_A, EI, clamped=True)
    theta = hub(omega)
    sol = solve_ivp(lambda t, y: chain.rhs(t, y, theta), (0.0, T_END), np.zeros(2 * n),
                    method="DOP853", rtol=rtol, atol=1e-12, t_eval=TIMES)
    assert sol.success, sol.message
    out = []
    for t, y in zip(sol.t, sol.y.T):
        tip = chain.points(y[:n])[-1]
        th = theta(t)
        out.append(-np.sin(th) * tip[0] + np.cos(th) * tip[1])  # hub-frame y
    return np.array(out), sol.nfev


def tip_history_rk4(n, omega, safety=1.5):
    """As tip_history, by the compiled RK4 of hencky_rk4.py (N = 80 in
    minutes instead of hours)."""
    chain = Chain(n, L, RHO_A, EI, clamped=True)
    samples, h, w_max = integrate(chain, T_END, 0.05, safety, omega, T_RAMP)
    theta = hub(omega)
    out = []
    for t, y in zip(TIMES, samples):
        tip = chain.points(y[:n])[-1]
        th = theta(t)
        out.append(-np.sin(th) * tip[0] + np.cos(th) * tip[1])  # hub-frame y
    return np.array(out), h, w_max


def fine_omega(omega):
    """N = 20, 40, 80 by RK4; Richardson 40/80, error by 20/40 against it."""
    hist, log = {}, []
    for n in (20, 40, 80):
        t0 = time.time()
        hist[n], h, w_max = tip_history_rk4(n, omega)
        log.append(f"omega {omega:g}, N = {n}: RK4 h = {h:.3g} s (omega_max {w_max:.4g} rad/s), "
                   f"{time.time() - t0:.0f} s")
    half, h, _ = tip_history_rk4(40, omega, 0.75)
    log.append(f"omega {omega:g}, N = 40 at h = {h:.3g} s vs twice that: "
               f"{np.abs(half - hist[40]).max() * 1e3:.2e} mm")
    best = (4 * hist[80] - hist[40]) / 3
    coarse = (4 * hist[40] - hist[20]) / 3
    after = TIMES > T_RAMP
    i_min = np.argmin(best)
    log.append(f"omega {omega:g}: min {best[i_min]:.5f} m at {TIMES[i_min]:.2f} s; "
               f"max |y| after the ramp {np.abs(best[after]).max() * 1e3:.3f} mm; "
               f"N = 80 vs extrapolated {np.abs(hist[80] - best).max() * 1e3:.3f} mm, "
               f"extrapolations 20/40 vs 40/80 {np.abs(coarse - best).max() * 1e3:.3f} mm "
               f"(after the ramp {np.abs(coarse - best)[after].max() * 1e3:.4f} mm)")
    return best, log


def one_omega(omega):
    hist, log = {}, []
    for n in (10, 20, 40):
        t0 = time.time()
        hist[n], nfev = tip_history(n, omega)
        log.append(f"omega {omega:g}, N = {n}: {nfev} evaluations, {time.time() - t0:.0f} s")
    best = (4 * hist[40] - hist[20]) / 3
    coarse = (4 * hist[20] - hist[10]) / 3
    amp = np.abs(best).max()
    i_min = np.argmin(best)
    after = np.abs(best[TIMES > T_RAMP]).max()
    log.append(f"omega {omega:g}: min {best[i_min]:.5f} m at {TIMES[i_min]:.2f} s; "
               f"max |y| after the ramp {after * 1e3:.3f} mm; "
               f"N = 40 vs extrapolated {np.abs(hist[40] - best).max() * 1e3:.3f} mm, "
               f"extrapolations 10/20 vs 20/40 {np.abs(coarse - best).max() * 1e3:.3f} mm "
               f"(after the ramp {np.abs(coarse - best)[TIMES > T_RAMP].max() * 1e3:.4f} mm)")
    return best, log


def main():
    """All three columns; with `--only 10` only omega = 10 is recomputed and
    the other columns are read back from the committed CSV."""
    from multiprocessing import Pool
    omegas = (4.0, 6.0, 10.0)
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "spin_up_reference.csv")
    only = float(sys.argv[sys.argv.index("--only") + 1]) if "--only" in sys.argv else None
    if only is None:
        with Pool(len(omegas)) as pool:
            results = pool.map(compute, omegas)
    else:
        old = np.loadtxt(path, delimiter=",", comments="#", skiprows=3)
        results = [compute(w) if w == only else (old[:, 1 + i], []) for i, w in enumerate(omegas)]
    cols, header = [TIMES], ["t"]
    for omega, (best, log) in zip(omegas, results):
        print("\n".join(log))
        cols.append(best)
        header.append(f"y_omega_{omega:g}")
    with open(path, "w") as f:
        f.write("# tests/data/spin_up_reference.py: spin-up beam tip deflection in the hub frame (m),\n")
        f.write("# Hencky chain Richardson-extrapolated, N = 20/40 (omega 4, 6), 40/80 (omega 10)\n")
        f.write(",".join(header) + "\n")
        for row in zip(*cols):
            f.write(",".join(f"{x:.9e}" if i else f"{x:.2f}" for i, x in enumerate(row)) + "\n")
    print("wrote", path)


def compute(omega):
    return fine_omega(omega) if omega == 10.0 else one_omega(omega)


if __name__ == "__main__":
    main()
