//! Generalized forces f in the velocity coordinates [Ṙ, ω̄, ṗ] of each body
//! (docs/theory.md §2–3): quadratic velocity vector, gravity, elastic and modal
//! damping forces, joint efforts and damping, spring-dampers. Each effect of
//! docs/interface.md §2.1 is its own function, called only when the scene lists it.

use nalgebra::{DVector, DVectorViewMut, Vector3};

use crate::model::{Attachment, Body, Model, SpringDamper};

use super::kinematics::{add_point_row, add_torque, frame_kinematics, BodyKinematics};
use super::mass_matrix::DeformedInertia;

/// Q_v = −h, the centrifugal, Coriolis and gyroscopic forces, from the
/// virtual work of the velocity-dependent part of the material acceleration
/// r̈ ⊃ A(ω̄~ω̄~ ū + 2 ω̄~ S ṗ) (Shabana ch. 5):
///   h_R = A(ω̄ × (ω̄ × S_t) + 2 ω̄ × S̄ ṗ),
///   h_θ = ω̄ × (Ī_θθ ω̄) + 2(ω̄ Σ_k C_kk·ṗ − N ω̄),  N_lk = C_kl·ṗ,
///   h_f = Σ_kl ω_k ω_l C_lk − |ω̄|² Σ_k C_kk + 2 Σ_kij ε_kij ω_i S_kj ṗ.
pub fn add_quadratic_velocity(
    body: &Body,
    bk: &BodyKinematics,
    inertia: &DeformedInertia,
    mut f: DVectorViewMut<f64>,
) {
    let w = bk.omega_body;
    let mut h_r_body = w.cross(&w.cross(&inertia.s_t));
    let mut h_th = w.cross(&(inertia.inertia_tensor() * w));
    if let Some(flex) = &body.flexible {
        let ig = &flex.integrals;
        let pd = &bk.pdot;
        h_r_body += 2.0 * w.cross(&(&ig.s_bar * pd));
        let mut n = nalgebra::Matrix3::zeros();
        for k in 0..3 {
            for l in 0..3 {
                n[(l, k)] = inertia.c_kl(k, l).dot(pd);
            }
        }
        let trace_c = n.trace();
        h_th += 2.0 * (w * trace_c - n * w);
        let nm = pd.len();
        let mut f_f = f.rows_mut(6, nm);
        let f_f = f_f.as_mut_slice();
        // f_f −= Σ_kl (ω_k ω_l − δ_kl |ω̄|²) C_lk.
        let w2 = w.norm_squared();
        for k in 0..3 {
            for l in 0..3 {
                let a = w[k] * w[l] - if k == l { w2 } else { 0.0 };
                for (fi, ci) in f_f.iter_mut().zip(inertia.c_kl_slice(l, k)) {
                    *fi -= a * ci;
                }
            }
        }
        // h_f ∋ 2 Σ_kij ε_kij ω_i S_kj ṗ = −2 Σ_i ω_i G_i ṗ with the constant
        // G_i = S_{i+1,i+2} − S_{i+2,i+1} (`DeformedInertia::coriolis`),
        // column by column: f_f += Σ_ib G_i[:, b] (2 ω_i ṗ_b).
        if nm > 0 {
            for (wi, g) in w.iter().zip(&inertia.coriolis) {
                for (col, pb) in g.as_slice().chunks_exact(nm).zip(pd.iter()) {
                    let a = 2.0 * wi * pb;
                    for (fi, gi) in f_f.iter_mut().zip(col) {
                        *fi += a * gi;
                    }
                }
            }
        }
    }
    let h_r = bk.rotation * h_r_body;
    for k in 0..3 {
        f[k] -= h_r[k];
        f[3 + k] -= h_th[k];
    }
}

/// Gravity (effect `gravity`): δW = ∫ρ δrᵀ g dV gives
/// [m g, S_t × (Aᵀ g), S̄ᵀ Aᵀ g].
pub fn add_gravity(
    body: &Body,
    bk: &BodyKinematics,
    inertia: &DeformedInertia,
    g: &Vector3<f64>,
    mut f: DVectorViewMut<f64>,
) {
    let g_body = bk.rotation.transpose() * g;
    let torque = inertia.s_t.cross(&g_body);
    for k in 0..3 {
        f[k] += body.inertia.mass * g[k];
        f[3 + k] += torque[k];
    }
    if let Some(flex) = &body.flexible {
        let mut fp = f.rows_mut(6, flex.omega.len());
        fp.gemv_tr(1.0, &flex.integrals.s_bar, &g_body, 1.0);
    }
}

/// Elastic forces −K p with the modal stiffness K = diag(ω²) (docs/theory.md §3–4).
pub fn add_elastic(body: &Body, bk: &BodyKinematics, mut f: DVectorViewMut<f64>) {
    if let Some(flex) = &body.flexible {
        for (i, w) in flex.omega.iter().enumerate() {
            f[6 + i] -= w * w * bk.p[i];
        }
    }
}

/// Modal damping (effect `modal_damping`): −2 ζ ω_i ṗ_i per mode.
pub fn add_modal_damping(body: &Body, bk: &BodyKinematics, mut f: DVectorViewMut<f64>) {
    let Some(flex) = &body.flexible else { return };
    let Some(zeta) = flex.modes.damping_ratio else {
        return;
    };
    for (i, w) in flex.omega.iter().enumerate() {
        f[6 + i] -= 2.0 * zeta * w * bk.pdot[i];
    }
}

/// Apply a world force `force` at an attachment point: f_b += J_Pᵀ force.
pub fn add_point_force(
    model: &Model,
    bodies: &[BodyKinematics],
    offsets: &[usize],
    att: &Attachment,
    force: &Vector3<f64>,
    f: &mut DVector<f64>,
) {
    let Some(b) = att.body else { return };
    let fk = frame_kinematics(model, bodies, att);
    let dof = 6 + bodies[b].p.len();
    add_point_row(
        model,
        &bodies[b],
        att,
        &fk,
        force,
        f.rows_mut(offsets[b], dof),
    );
}

/// Apply a world torque at an attachment frame: f_b += [0, Aᵀτ, Φ_rᵀAᵀτ].
pub fn add_frame_torque(
    model: &Model,
    bodies: &[BodyKinematics],
    offsets: &[usize],
    att: &Attachment,
    tau: &Vector3<f64>,
    f: &mut DVector<f64>,
) {
    let Some(b) = att.body else { return };
    let dof = 6 + bodies[b].p.len();
    add_torque(model, &bodies[b], att, tau, f.rows_mut(offsets[b], dof));
}

/// Spring-damper (effect `springs`): tension F = k (l − l₀) + c l̇ along
/// n = (P₂ − P₁)/l, +F n on end 1 and −F n on end 2.
pub fn add_spring(
    model: &Model,
    bodies: &[BodyKinematics],
    offsets: &[usize],
    spring: &SpringDamper,
    f: &mut DVector<f64>,
) {
    let Some(force) = spring_force(model, bodies, spring) else {
        return;
    };
    add_point_force(model, bodies, offsets, &spring.ends[0], &force, f);
    add_point_force(model, bodies, offsets, &spring.ends[1], &-force, f);
}

/// The force F n of a spring-damper on its end 1 (world; end 2 gets −F n),
/// `None` when the ends coincide and n is undefined.
pub fn spring_force(
    model: &Model,
    bodies: &[BodyKinematics],
    spring: &SpringDamper,
) -> Option<Vector3<f64>> {
    let k1 = frame_kinematics(model, bodies, &spring.ends[0]);
    let k2 = frame_kinematics(model, bodies, &spring.ends[1]);
    let d = k2.pos - k1.pos;
    let l = d.norm();
    if l <= f64::EPSILON {
        return None;
    }
    let n = d / l;
    let ldot = n.dot(&(k2.vel - k1.vel));
    let stretch = l - spring.rest_length;
    Some(n * (spring.stiffness * stretch + spring.damping * ldot))
}

/// ½ k (l − l₀)² of a spring-damper.
pub fn spring_potential(model: &Model, bodies: &[BodyKinematics], spring: &SpringDamper) -> f64 {
    let k1 = frame_kinematics(model, bodies, &spring.ends[0]);
    let k2 = frame_kinematics(model, bodies, &spring.ends[1]);
    let stretch = (k2.pos - k1.pos).norm() - spring.rest_length;
    0.5 * spring.stiffness * stretch * stretch
}
