#!/usr/bin/env python3
"""Independent reference for the flexible pendulum (config/robots/
flexible_pendulum.urdf, config/scenes/flexible_pendulum.yaml), used by
tests/suite/dynamics_flexible_pendulum.rs and tests/suite/genalpha_flexible.rs.
Writes tests/data/flexible_pendulum_reference.csv.

Model: the geometrically exact planar Hencky chain of tests/data/hencky_chain.py
(rigid rods and rotational springs, absolute rod angles as coordinates, no
linearisation, no modes, no floating frame), unlike flexdyn's floating frame
with clamped modes. Beam: steel, L = 1 m, 0.02 m x 0.02 m,
rho A = 7850 * 4e-4 = 3.14 kg/m, EI = 2.1e11 * 0.02^4/12 = 2800 N m^2, the
section's rotary inertia rho I = 7850 * 0.02^4/12 kg m on every rod, pinned
at the origin (no root spring), released at rest along +x, gravity 9.81 m/s^2
along -y, 1 s.

Output every 1 ms: the tip's deflection relative to the tangent at the pin,
as flexdyn reports it (the y of the tip in the frame of the clamped modes,
whose x axis is the beam's tangent at the root node), taken here in the frame
of the first rod (the chord of the beam over 0 <= x <= l, which differs from
the tangent at the pin by w'''(0) l^2/6: O(1/N^2) like the chain itself, the
bending moment w'' vanishing at the pin); and the chord angle pin -> tip,
unwrapped. N = 5, 10, 20 rods, Richardson y = (4 y_20 - y_10)/3; the
reference's own error is estimated by its change against (4 y_10 - y_5)/3.
Integration: compiled fixed-step RK4 (tests/data/hencky_rk4.py) at
h = 0.25/omega_max; the N = 10 run is repeated at h/2 to show the time error.

Run from the repository root with a venv holding numpy, scipy and numba
(python3 -m venv .venv && .venv/bin/pip install numpy scipy numba):
    .venv/bin/python tests/data/flexible_pendulum_reference.py
It printed (numpy 2.4, numba 0.68):

    N = 5: omega_max 4518 rad/s, h = 5.263e-05 s, 2 s; peak |deflection| 0.25490 mm, chord -1.6609854 rad at 0.5 s, -3.1334785 at 1 s
    N = 10: omega_max 1.953e+04 rad/s, h = 1.266e-05 s, 5 s; peak |deflection| 0.26776 mm, chord -1.6609904 rad at 0.5 s, -3.1334725 at 1 s
    N = 20: omega_max 7.608e+04 rad/s, h = 3.279e-06 s, 44 s; peak |deflection| 0.27180 mm, chord -1.6609902 rad at 0.5 s, -3.1334725 at 1 s
    N = 10 at h/2 vs h: deflection 1.00e-08 m, chord 1.20e-09 rad
    extrapolated: peak |deflection| 0.27383 mm, chord -1.6609901 rad at 0.5 s, -3.1334725 at 1 s
    N = 20 vs extrapolated: deflection 3.37e-06 m, chord 4.47e-07 rad
    extrapolations 5/10 vs 10/20: deflection 1.56e-05 m, chord 2.81e-06 rad; |y5 - y10| / |y10 - y20| = 3.47 (deflection), 6.33 (chord)

N = 40 was not affordable on the shared machine this was written on (~30 min);
the 5/10/20 ratio 3.47 of the deflection differences says the 1/N^2 regime is
nearly reached, so the 10/20 extrapolation is better than its 1.6e-5 m bound.
"""
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from hencky_chain import Chain  # noqa: E402
from hencky_rk4 import integrate  # noqa: E402

L, RHO_A, EI, G, T_END, DT = 1.0, 7850.0 * 4e-4, 2.1e11 * 0.02**4 / 12.0, 9.81, 1.0, 1e-3
# the section's rotary inertia rho I (flexdyn's beam has it; a line mass
# without it swings 1.4e-4 rad ahead at 0.5 s)
RHO_I = 7850.0 * 0.02**4 / 12.0
SAFETY = 0.25
# N, 2N, 4N rods: Richardson on the last two, the first for the error estimate
N = (5, 10, 20)


def history(n, safety=SAFETY):
    chain = Chain(n, L, RHO_A, EI, clamped=False, gravity=G, rho_i=RHO_I)
    t0 = time.time()
    samples, h, w_max = integrate(chain, T_END, DT, safety)
    psi = samples[:, :n]
    deflection = chain.l * np.sin(psi - psi[:, :1]).sum(axis=1)
    tip = chain.l * np.stack([np.cos(psi).sum(axis=1), np.sin(psi).sum(axis=1)])
    chord = np.unwrap(np.arctan2(tip[1], tip[0]))
    log = (f"N = {n}: omega_max {w_max:.4g} rad/s, h = {h:.4g} s, {time.time() - t0:.0f} s; "
           f"peak |deflection| {np.abs(deflection).max() * 1e3:.5f} mm, "
           f"chord {chord[500]:.7f} rad at 0.5 s, {chord[1000]:.7f} at 1 s")
    return np.stack([deflection, chord]), log


def main():
    runs = {}
    for n in N:
        runs[n], log = history(n)
        print(log)
    fine, _ = history(N[1], SAFETY / 2)
    step_error = np.abs(fine - runs[N[1]]).max(axis=1)
    print(f"N = {N[1]} at h/2 vs h: deflection {step_error[0]:.2e} m, chord {step_error[1]:.2e} rad")
    best = (4 * runs[N[2]] - runs[N[1]]) / 3
    coarse = (4 * runs[N[1]] - runs[N[0]]) / 3
    err = np.abs(coarse - best).max(axis=1)
    ratio = np.abs(runs[N[0]] - runs[N[1]]).max(axis=1) / np.abs(runs[N[1]] - runs[N[2]]).max(axis=1)
    print(f"extrapolated: peak |deflection| {np.abs(best[0]).max() * 1e3:.5f} mm, "
          f"chord {best[1, 500]:.7f} rad at 0.5 s, {best[1, 1000]:.7f} at 1 s")
    print(f"N = {N[2]} vs extrapolated: deflection {np.abs(runs[N[2]] - best)[0].max():.2e} m, "
          f"chord {np.abs(runs[N[2]] - best)[1].max():.2e} rad")
    print(f"extrapolations {N[0]}/{N[1]} vs {N[1]}/{N[2]}: deflection {err[0]:.2e} m, "
          f"chord {err[1]:.2e} rad; |y{N[0]} - y{N[1]}| / |y{N[1]} - y{N[2]}| = {ratio[0]:.2f} "
          f"(deflection), {ratio[1]:.2f} (chord)")
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)),
                        "flexible_pendulum_reference.csv")
    with open(path, "w") as f:
        f.write("# tests/data/flexible_pendulum_reference.py: flexible pendulum, Hencky chain\n")
        f.write(f"# N = {N[1]}/{N[2]} Richardson-extrapolated; tip deflection relative to the tangent\n")
        f.write("# at the pin (m) and chord angle pin -> tip (rad)\n")
        f.write("t,deflection,chord\n")
        for i in range(best.shape[1]):
            f.write(f"{i * DT:.3f},{best[0, i]:.9e},{best[1, i]:.12e}\n")
    print("wrote", path)


if __name__ == "__main__":
    main()
