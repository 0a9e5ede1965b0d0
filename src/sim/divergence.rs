//! Loud failure: non-finite states, runaway residuals, exploding motion of
//! any body (rigid or flexible) and steps beyond the explicit stability
//! limit are reported with the time, the quantity and the likely cause.

use crate::dynamics::servo::Setpoint;
use crate::dynamics::{Layout, State};
use crate::integrate::Method;
use crate::model::{JointKind, Model};

/// A constraint residual this large (m or rad) means the solution has left
/// the constraint manifold for good.
const RESIDUAL_LIMIT: f64 = 1e-1;

/// A link whose origin moves faster than this (m/s, thirty times the speed
/// of sound) or turns faster than `ANGULAR_RATE_LIMIT` (rad/s, about a
/// million revolutions per minute) is no longer simulating a mechanism: its
/// motion is exploding (an unbounded input, a step past the stability
/// limit). Far above any scene of the suite or config/scenes.
const SPEED_LIMIT: f64 = 1e4;
const ANGULAR_RATE_LIMIT: f64 = 1e5;

/// The explicit stability limit of the stiffest mode against the chosen step.
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityEstimate {
    /// h_max = limit / ω_max, s.
    pub max_step: f64,
    pub exceeded: bool,
    pub message: String,
}

/// For fixed-step explicit methods: h_max = (h ω)_limit / ω_max, with ω_max
/// the larger of the jointed system's highest natural frequency at the start
/// (`system_omega`, `dynamics::frequency`: joint servos' stiffness and
/// damping included) and every link's own highest mode. `None` when the
/// model has neither modes nor servos, or the method controls its own step.
///
/// The limit is the one along the imaginary axis (undamped modes). A
/// critically damped or overdamped servo has a real root instead, where
/// rk4's region ends at 2.785 (Hairer & Wanner, Solving ODEs II, §IV.2),
/// 1.5 % inside 2√2: steps in that sliver are not warned about.
pub fn stability_estimate(
    model: &Model,
    method: Method,
    step: f64,
    system_omega: Option<f64>,
) -> Option<StabilityEstimate> {
    let mut stiffest: Option<(f64, &str, usize)> = None;
    for body in &model.bodies {
        let Some(f) = &body.flexible else { continue };
        for (i, w) in f.omega.iter().enumerate() {
            if stiffest.is_none_or(|(wm, _, _)| *w > wm) {
                stiffest = Some((*w, &body.name, i + 1));
            }
        }
    }
    let limit = method.stability_limit()?;
    let w = match (system_omega, stiffest) {
        (Some(ws), Some((wl, _, _))) => ws.max(wl),
        (Some(ws), None) => ws,
        (None, Some((wl, _, _))) => wl,
        (None, None) => return None,
    };
    let max_step = limit / w;
    let hz = |w: f64| w / (2.0 * std::f64::consts::PI);
    let system = system_omega.map_or(String::new(), |ws| {
        format!(
            "highest natural frequency of the jointed system at the start {:.1} Hz",
            hz(ws)
        )
    });
    let detail = match stiffest {
        Some((w_link, link, mode)) => {
            let sep = if system.is_empty() { "" } else { "; " };
            format!(
                "{system}{sep}highest link mode: link '{link}' mode {mode}, {:.1} Hz",
                hz(w_link)
            )
        }
        None => format!("{system}, from the joint servos' gains"),
    };
    Some(StabilityEstimate {
        max_step,
        exceeded: step > max_step,
        message: format!(
            "step {:.3e} s is {} the explicit stability limit ≈ {:.3}/ω_max = {:.3e} s of {} \
             ({detail}); use a smaller step or an implicit integrator",
            step,
            if step > max_step { "above" } else { "below" },
            limit,
            max_step,
            method.as_str(),
        ),
    })
}

/// NaN/Inf anywhere in the state, or a beam deflected beyond its own length.
pub fn check_state(model: &Model, state: &State, layout: &Layout) -> Option<String> {
    if let Some(i) = state.q.iter().position(|x| !x.is_finite()) {
        return Some(format!("position coordinate {i} is not finite"));
    }
    if let Some(i) = state.v.iter().position(|x| !x.is_finite()) {
        return Some(format!("velocity coordinate {i} is not finite"));
    }
    for (b, body) in model.bodies.iter().enumerate() {
        let Some(f) = &body.flexible else { continue };
        let p = state.q.rows(layout.q_offset[b] + 7, layout.modes[b]);
        let tip = (&f.node_translation[f.tip_node()] * p).norm();
        if tip > f.beam.length {
            return Some(format!(
                "the tip deflection of link '{}' ({:.3e} m) exceeds the beam length {} m",
                body.name, tip, f.beam.length
            ));
        }
    }
    None
}

/// A link moving or turning beyond `SPEED_LIMIT` / `ANGULAR_RATE_LIMIT`
/// (v = (ṙ, ω̄, ṗ) per body, see `dynamics::Layout`).
pub fn check_motion(model: &Model, state: &State, layout: &Layout) -> Option<String> {
    for (b, body) in model.bodies.iter().enumerate() {
        let o = layout.v_offset[b];
        let speed = state.v.fixed_rows::<3>(o).norm();
        if speed > SPEED_LIMIT {
            return Some(format!(
                "the speed of link '{}' is {speed:.3e} m/s (beyond {SPEED_LIMIT:e} m/s: the motion is exploding)",
                body.name
            ));
        }
        let rate = state.v.fixed_rows::<3>(o + 3).norm();
        if rate > ANGULAR_RATE_LIMIT {
            return Some(format!(
                "the angular velocity of link '{}' is {rate:.3e} rad/s (beyond {ANGULAR_RATE_LIMIT:e} rad/s: the motion is exploding)",
                body.name
            ));
        }
    }
    None
}

/// A mechanical energy that is no longer a number.
pub fn check_energy(energy: f64) -> Option<String> {
    (!energy.is_finite()).then(|| format!("the mechanical energy is not finite ({energy})"))
}

/// The likely cause of a divergence other than a step past the stability
/// limit of the modes: the largest commanded effort if any joint is
/// commanded (with the URDF `<limit effort>` it exceeds), else the step.
pub fn likely_cause(model: &Model, commanded: &[Setpoint], step: f64) -> String {
    let largest = commanded
        .iter()
        .map(|s| &s.effort)
        .enumerate()
        .filter(|(_, e)| **e != 0.0)
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
    if let Some((ji, &effort)) = largest {
        let joint = &model.joints[ji];
        let unit = match joint.kind {
            JointKind::Prismatic => "N",
            _ => "N·m",
        };
        let limit = match &joint.limit {
            Some(l) if effort.abs() > l.effort => {
                format!(", beyond its URDF effort limit {} {unit}", l.effort)
            }
            _ => String::new(),
        };
        return format!(
            "the effort command of {effort:.3e} {unit} on joint '{}'{limit}",
            joint.name
        );
    }
    format!(
        "solver.step = {step:e} s too large for this motion, or an unbounded input; \
         use a smaller step or an implicit integrator"
    )
}

pub fn check_residuals(position_residual: f64) -> Option<String> {
    (position_residual > RESIDUAL_LIMIT).then(|| {
        format!("constraint residual {position_residual:.3e} exceeds {RESIDUAL_LIMIT} (the solution left the constraint manifold)")
    })
}
