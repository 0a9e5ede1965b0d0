"""Planar Hencky chain: the independent, geometrically exact reference model
of a slender Euler-Bernoulli beam used by tests/data/spin_up_reference.py and
tests/data/flexible_pendulum_reference.py.

The beam of length L, mass per length rho_a and bending stiffness EI is cut
into N rigid uniform rods of length l = L/N (mass m = rho_a l, inertia
m l^2/12 about the centre) joined by rotational springs k = EI/l at the
interior joints x = l, 2l, ..., (N-1) l; a clamped root (a hub whose angle
theta(t) is prescribed) adds a spring 2 EI/l between the hub and the first
rod, a pinned root none. With those end springs the static tip deflection of
a cantilever under a tip load is P L^3/(3 EI) (1 + 1/(2 N^2)): the model
converges as 1/N^2, and the scripts extrapolate N and 2N (Richardson).

Nothing here is linearised: the rods' absolute angles psi_k are the
coordinates, so large rotations, the centrifugal (geometric) stiffening of a
spinning beam and the coupling of the swing with the bending all come from
the exact kinematics. The rods are axially rigid (the beams of these tests
stretch by < 2e-4 of their length). Lagrange's equations:

  sum_k M_jk psi_k'' + sum_k l^2 a_jk sin(psi_j - psi_k) psi_k'^2 = Q_j,
  M_jk = l^2 a_jk cos(psi_j - psi_k) + delta_jk m l^2/12,
  a_jk = m (N - 1 - max(j, k) + 1/2) (j != k),  a_kk = m (N - 1 - k + 1/4),

with Q_j = -dV/dpsi_j from the springs and from gravity g along -y,
V_g = m g sum_n y_n (the rods' centres).
"""
import numpy as np


class Chain:
    def __init__(self, n, length, rho_a, ei, clamped, gravity=0.0, rho_i=0.0):
        """rho_i: the section's rotary inertia per length (rho I, kg m),
        added to each rod's m l^2/12 (a Rayleigh beam); 0 for a line mass."""
        self.n, self.l = n, length / n
        m = rho_a * self.l
        idx = np.arange(n)
        big = np.maximum.outer(idx, idx)
        a = m * (n - 1 - big + 0.5)
        a[idx, idx] = m * (n - 1 - idx + 0.25)
        self.a = self.l**2 * a
        self.rot = m * self.l**2 / 12.0 + rho_i * self.l
        self.k = ei / self.l
        self.k0 = 2.0 * ei / self.l if clamped else 0.0
        # d V_g / d psi_j = m g l (N - j - 1/2) cos psi_j
        self.grav = m * gravity * self.l * (n - idx - 0.5)

    def rhs(self, t, y, hub=None):
        """y = [psi, psi']; hub(t) -> theta (clamped root only)."""
        n = self.n
        psi, dpsi = y[:n], y[n:]
        d = psi[:, None] - psi[None, :]
        mass = self.a * np.cos(d)
        mass[np.diag_indices(n)] += self.rot
        q = -self.a * np.sin(d) @ (dpsi**2)
        q -= self.grav * np.cos(psi)
        bend = np.diff(psi)  # relative rotations at the interior joints
        q[:-1] += self.k * bend
        q[1:] -= self.k * bend
        if self.k0:
            q[0] -= self.k0 * (psi[0] - hub(t))
        return np.concatenate([dpsi, np.linalg.solve(mass, q)])

    def points(self, psi):
        """Joint positions from the root (0) to the tip (N), world frame."""
        seg = self.l * np.stack([np.cos(psi), np.sin(psi)], axis=-1)
        return np.concatenate([np.zeros((1, 2)), np.cumsum(seg, axis=0)])

    def energy(self, y, hub_angle=0.0):
        n = self.n
        psi, dpsi = y[:n], y[n:]
        mass = self.a * np.cos(psi[:, None] - psi[None, :])
        mass[np.diag_indices(n)] += self.rot
        v = 0.5 * self.k * np.sum(np.diff(psi) ** 2)
        v += 0.5 * self.k0 * (psi[0] - hub_angle) ** 2
        # gravity: m g sum_n y_n, y_n = sum_{j<n} l sin psi_j + l/2 sin psi_n
        v += np.sum(self.grav * np.sin(psi))
        return 0.5 * dpsi @ mass @ dpsi + v
