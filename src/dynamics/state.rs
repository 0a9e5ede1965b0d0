//! The point of the motion: time, positions, velocities.

use nalgebra::{DVector, Quaternion, UnitQuaternion, Vector3};

use super::Layout;

/// The time and the generalized coordinates of the motion; with the
/// friction modes, the lagged loads and the integrator's history it makes
/// up the whole state of a run, `sim::State` (scratch lives in `Workspace`).
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Simulation time, s.
    pub t: f64,
    /// Generalized positions (see `Layout`).
    pub q: DVector<f64>,
    /// Generalized velocities (see `Layout`).
    pub v: DVector<f64>,
}

impl State {
    /// Every body at the world origin, unrotated, undeformed, at rest.
    pub fn zero(layout: &Layout) -> Self {
        let mut q = DVector::zeros(layout.nq);
        for &o in &layout.q_offset {
            q[o + 6] = 1.0;
        }
        State {
            t: 0.0,
            q,
            v: DVector::zeros(layout.nv),
        }
    }

    pub fn position(&self, layout: &Layout, b: usize) -> Vector3<f64> {
        let o = layout.q_offset[b];
        Vector3::new(self.q[o], self.q[o + 1], self.q[o + 2])
    }

    /// Orientation of body b (normalised: stage values of an integrator may drift off unit length).
    pub fn orientation(&self, layout: &Layout, b: usize) -> UnitQuaternion<f64> {
        let o = layout.q_offset[b] + 3;
        UnitQuaternion::from_quaternion(Quaternion::new(
            self.q[o + 3],
            self.q[o],
            self.q[o + 1],
            self.q[o + 2],
        ))
    }

    pub fn set_pose(
        &mut self,
        layout: &Layout,
        b: usize,
        r: &Vector3<f64>,
        quat: &UnitQuaternion<f64>,
    ) {
        let o = layout.q_offset[b];
        self.q.fixed_rows_mut::<3>(o).copy_from(r);
        let c = quat.coords;
        self.q.fixed_rows_mut::<4>(o + 3).copy_from(&c);
    }

    /// Renormalise every quaternion (after an integration step).
    pub fn normalize_quaternions(&mut self, layout: &Layout) {
        for &o in &layout.q_offset {
            let mut quat = self.q.fixed_rows_mut::<4>(o + 3);
            let n = quat.norm();
            quat /= n;
        }
    }

    /// q ⊕ Δ: apply a velocity-space increment Δ (ΔR world, Δθ body-frame
    /// rotation vector, Δp) to the positions: R += ΔR, quat ← quat ⊗ exp(Δθ),
    /// p += Δp. Used by the projection and the initial assembly.
    pub fn retract(&mut self, layout: &Layout, delta: &DVector<f64>) {
        for b in 0..layout.q_offset.len() {
            let (qo, vo, nm) = (layout.q_offset[b], layout.v_offset[b], layout.modes[b]);
            for k in 0..3 {
                self.q[qo + k] += delta[vo + k];
            }
            let dtheta = Vector3::new(delta[vo + 3], delta[vo + 4], delta[vo + 5]);
            let quat = self.orientation(layout, b) * UnitQuaternion::from_scaled_axis(dtheta);
            self.q.fixed_rows_mut::<4>(qo + 3).copy_from(&quat.coords);
            for k in 0..nm {
                self.q[qo + 7 + k] += delta[vo + 6 + k];
            }
        }
    }
}
