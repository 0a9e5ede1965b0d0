//! Mechanical energy: kinetic ½ vᵀ M v, gravitational −gᵀ(m R + A S_t),
//! elastic ½ Σ ω_i² p_i², springs ½ k (l − l₀)². Evaluated at the point of
//! the last `update_kinematics_and_mass` call.

use crate::model::{Effect, Model};

use super::forces::spring_potential;
use super::mass_matrix::body_kinetic_energy;
use super::{State, Workspace};

#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Energy {
    pub kinetic: f64,
    pub potential: f64,
    pub elastic: f64,
}

impl Energy {
    pub fn total(&self) -> f64 {
        self.kinetic + self.potential + self.elastic
    }
}

/// Energy of `state` (kinematics and mass matrices in `ws` must be current).
/// `potential` includes gravity and springs, only for the effects listed.
pub fn energy(model: &Model, state: &State, ws: &Workspace) -> Energy {
    let mut e = Energy::default();
    for (b, body) in model.bodies.iter().enumerate() {
        let (o, dof) = (ws.compiled.layout.v_offset[b], ws.compiled.layout.dof(b));
        let bk = &ws.bodies[b];
        e.kinetic += body_kinetic_energy(
            &ws.mass_body[b],
            &bk.rotation,
            state.v.rows(o, dof).as_slice(),
        );
        if model.effects.contains(Effect::Gravity) {
            let s_t = body_first_moment(body, bk);
            e.potential -= model
                .gravity
                .dot(&(bk.r_world * body.inertia.mass + bk.rotation * s_t));
        }
        if let Some(f) = &body.flexible {
            e.elastic += f
                .omega
                .iter()
                .zip(bk.p.iter())
                .map(|(w, p)| 0.5 * w * w * p * p)
                .sum::<f64>();
        }
    }
    if model.effects.contains(Effect::Springs) {
        for s in &model.springs {
            e.potential += spring_potential(model, &ws.bodies, s);
        }
    }
    e
}

/// S_t = S̄₀ + S̄ p: the true first moment (gravity acts on the deformed body
/// even when the mass matrix uses the undeformed inertia).
fn body_first_moment(
    body: &crate::model::Body,
    bk: &super::BodyKinematics,
) -> nalgebra::Vector3<f64> {
    match &body.flexible {
        Some(f) => f.integrals.first_moment + &f.integrals.s_bar * &bk.p,
        None => body.inertia.first_moment,
    }
}
