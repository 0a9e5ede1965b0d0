"""Compiled fixed-step RK4 integration of the planar Hencky chain of
tests/data/hencky_chain.py (the same equations, written out again for
numba), for the chains too fine for scipy's solve_ivp in reasonable time:
the highest rod mode of N rods grows as N^2 (about 9e4 rad/s at N = 10 for
the flexible pendulum), so an explicit integrator needs ~N^2 steps, and
solve_ivp's Python overhead per step made N = 40 take 25 min and N = 80
hours. Used by tests/data/flexible_pendulum_reference.py and
tests/data/spin_up_reference.py.

The step is h <= safety / omega_max, omega_max the highest frequency of the
chain linearised about the straight rest state (M(0) psi'' = -K psi), far
inside RK4's stability limit h omega < 2.83. The scripts check the time
error by a run at h/2.

Root: hub angle theta(t) for a clamped root, the spin-up profile of
docs/interface.md §2 (theta = (W/T)(t^2/2 + (T/2pi)^2 (cos(2 pi t/T) - 1))
for t < T, W (t - T/2) after); a pinned root has no root spring.
"""
import numpy as np
from numba import njit

from hencky_chain import Chain


@njit(cache=True)
def _theta(t, omega, t_ramp):
    if omega == 0.0:
        return 0.0
    if t >= t_ramp:
        return omega * (t - t_ramp / 2.0)
    w = 2.0 * np.pi / t_ramp
    return omega / t_ramp * (t * t / 2.0 + (np.cos(w * t) - 1.0) / (w * w))


@njit(cache=True)
def _rhs(t, y, a, rot, k, k0, grav, omega, t_ramp):
    n = a.shape[0]
    psi = y[:n]
    dpsi = y[n:]
    mass = np.empty((n, n))
    q = np.zeros(n)
    cos = np.cos(psi)
    sin = np.sin(psi)
    for j in range(n):
        mass[j, j] = a[j, j] + rot
        for i in range(j):
            # cos(psi_j - psi_i), sin(psi_j - psi_i) from 2N evaluations
            c = a[j, i] * (cos[j] * cos[i] + sin[j] * sin[i])
            s = a[j, i] * (sin[j] * cos[i] - cos[j] * sin[i])
            mass[j, i] = c
            mass[i, j] = c
            q[j] -= s * dpsi[i] * dpsi[i]
            q[i] += s * dpsi[j] * dpsi[j]
        q[j] -= grav[j] * cos[j]
    for j in range(n - 1):
        bend = psi[j + 1] - psi[j]
        q[j] += k * bend
        q[j + 1] -= k * bend
    if k0 != 0.0:
        q[0] -= k0 * (psi[0] - _theta(t, omega, t_ramp))
    out = np.empty(2 * n)
    out[:n] = dpsi
    out[n:] = np.linalg.solve(mass, q)
    return out


@njit(cache=True)
def _rk4(y0, h, steps, every, a, rot, k, k0, grav, omega, t_ramp):
    samples = np.empty((steps // every + 1, y0.shape[0]))
    samples[0] = y0
    y = y0.copy()
    for s in range(steps):
        t = s * h
        k1 = _rhs(t, y, a, rot, k, k0, grav, omega, t_ramp)
        k2 = _rhs(t + h / 2, y + h / 2 * k1, a, rot, k, k0, grav, omega, t_ramp)
        k3 = _rhs(t + h / 2, y + h / 2 * k2, a, rot, k, k0, grav, omega, t_ramp)
        k4 = _rhs(t + h, y + h * k3, a, rot, k, k0, grav, omega, t_ramp)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if (s + 1) % every == 0:
            samples[(s + 1) // every] = y
    return samples


def highest_frequency(chain):
    """omega_max (rad/s) of the chain linearised about psi = 0 at rest:
    M(0) psi'' = -K psi (bending springs, and the root spring if clamped).
    A spinning hub's centrifugal tension raises it (by ~10 % at the spin-up
    beam's 10 rad/s), which the steps' margin to 2.83 covers."""
    n = chain.n
    mass = chain.a + chain.rot * np.eye(n)
    stiff = np.zeros((n, n))
    for j in range(n - 1):
        stiff[j:j + 2, j:j + 2] += chain.k * np.array([[1.0, -1.0], [-1.0, 1.0]])
    stiff[0, 0] += chain.k0
    w2 = np.linalg.eigvals(np.linalg.solve(mass, stiff)).real
    return np.sqrt(max(w2.max(), 0.0))


def integrate(chain, t_end, dt_sample, safety, omega=0.0, t_ramp=1.0):
    """States [psi, psi'] every dt_sample from 0 to t_end, from rest
    (psi = 0), by RK4 at h = dt_sample / ceil(dt_sample omega_max / safety)."""
    w_max = highest_frequency(chain)
    every = int(np.ceil(dt_sample * w_max / safety))
    h = dt_sample / every
    steps = int(round(t_end / dt_sample)) * every
    y0 = np.zeros(2 * chain.n)
    samples = _rk4(y0, h, steps, every, chain.a, chain.rot, chain.k, chain.k0, chain.grav,
                   omega, t_ramp)
    return samples, h, w_max
