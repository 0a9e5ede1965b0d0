//! The inputs a run hands to each step (`Simulation::step(&Controls)`,
//! `Simulation::observe(&Controls)`): what `command`-driven joints are told
//! to do, one entry per joint index in each vector (the servo law is
//! `dynamics::servo`). Everything else that evolves lives in `State`; the
//! Simulation keeps the setpoints of the last step (`Simulation::commanded`)
//! and hands them to the force stage (`dynamics::Loads`).

use crate::dynamics::servo::Setpoint;
use crate::model::Model;

/// Commands per joint index. A joint without an entry (an empty `Controls`,
/// `Controls::default()`) is commanded zero effort with its servo off.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Controls {
    /// Effort (effort mode) or feed-forward effort (servo modes), N·m or N.
    pub effort: Vec<f64>,
    /// Position setpoint, rad or m (position mode).
    pub position: Vec<f64>,
    /// Velocity setpoint, rad/s or m/s (velocity mode; the position
    /// setpoint's rate in position mode).
    pub velocity: Vec<f64>,
    /// Whether the joint's servo acts (false until a first command and after
    /// a stale command is zeroed: then only `effort` is applied).
    pub servo: Vec<bool>,
}

impl Controls {
    /// No commands (every joint commanded zero), without allocating.
    pub const NONE: Controls = Controls {
        effort: Vec::new(),
        position: Vec::new(),
        velocity: Vec::new(),
        servo: Vec::new(),
    };

    /// All zero with every servo off, one entry per joint of `model`.
    pub fn new(model: &Model) -> Self {
        let n = model.joints.len();
        Controls {
            effort: vec![0.0; n],
            position: vec![0.0; n],
            velocity: vec![0.0; n],
            servo: vec![false; n],
        }
    }

    /// Joint `joint`'s entries (zero, servo off, where there is none).
    pub fn setpoint(&self, joint: usize) -> Setpoint {
        let at = |v: &[f64]| v.get(joint).copied().unwrap_or(0.0);
        Setpoint {
            position: at(&self.position),
            velocity: at(&self.velocity),
            effort: at(&self.effort),
            servo: self.servo.get(joint).copied().unwrap_or(false),
        }
    }
}
