//! The joint servo of `command` drives in position and velocity mode
//! (docs/interface.md §2 `drives`, §4 `joint_commands`).
//!
//! Position mode is a PD law on the joint coordinate q written in cascade
//! form, so that the URDF `<limit velocity>` v_max can bound the rate it asks
//! for:
//!
//!   v* = clamp(v_ref + (k_p / k_d) e, −v_max, v_max),  e = q_ref − q
//!   τ  = clamp(k_d (v* − q̇) + τ_ff, −τ_max, τ_max)
//!
//! Unclamped this is exactly τ = k_p e + k_d (v_ref − q̇) + τ_ff. Velocity
//! mode is the inner loop alone, v* = clamp(v_ref, −v_max, v_max). τ_max is
//! the URDF `<limit effort>`. For a rotational joint e is taken in (−π, π]
//! (the setpoint reached the short way round).
//!
//! With an inertia I about the axis and no other load, the closed position
//! loop is I ë + k_d ė + k_p e = 0: critically damped for k_d = 2 √(k_p I),
//! with time constant 1/ω_n = √(I / k_p) and e(t) = e₀ (1 + ω_n t) e^(−ω_n t)
//! after a step e₀.

use crate::model::{CommandDrive, CommandMode, JointLimit};

use super::joint_coordinates::unwrap_angle;

/// What one `command` joint is told (from `sim::Controls`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Setpoint {
    /// q_ref, rad or m (position mode).
    pub position: f64,
    /// v_ref, rad/s or m/s (position mode: the setpoint's rate; velocity mode).
    pub velocity: f64,
    /// The effort (effort mode) or the feed-forward τ_ff, N·m or N.
    pub effort: f64,
    /// Whether the servo acts; when false only `effort` is applied (before
    /// the first command and after a stale one is zeroed).
    pub servo: bool,
}

/// The effort a `command` drive applies at joint coordinate `q` and rate
/// `rate`; `rotational` for revolute and continuous joints. Limits of 0 (or
/// absent) do not bound.
pub fn servo_effort(
    drive: &CommandDrive,
    limit: Option<&JointLimit>,
    rotational: bool,
    set: &Setpoint,
    q: f64,
    rate: f64,
) -> f64 {
    servo_law(drive, limit, rotational, set, q, rate).effort
}

/// The local slope of `servo_effort` at (q, rate): stiffness −∂τ/∂q and
/// damping −∂τ/∂q̇ of the branch the law is on there. Unclamped (k_p, k_d)
/// in position mode and (0, k_d) in velocity mode; (0, k_d) while the rate
/// bound v_max holds v*; (0, 0) while τ_max holds τ, in effort mode and for
/// an inactive servo. (The generalized-α iteration matrix's servo rows.)
pub fn servo_slope(
    drive: &CommandDrive,
    limit: Option<&JointLimit>,
    rotational: bool,
    set: &Setpoint,
    q: f64,
    rate: f64,
) -> (f64, f64) {
    let law = servo_law(drive, limit, rotational, set, q, rate);
    (law.stiffness, law.damping)
}

/// τ and its local slope.
struct ServoLaw {
    effort: f64,
    stiffness: f64,
    damping: f64,
}

fn servo_law(
    drive: &CommandDrive,
    limit: Option<&JointLimit>,
    rotational: bool,
    set: &Setpoint,
    q: f64,
    rate: f64,
) -> ServoLaw {
    if drive.mode == CommandMode::Effort || !set.servo {
        return ServoLaw {
            effort: set.effort,
            stiffness: 0.0,
            damping: 0.0,
        };
    }
    // (bounded value, whether the bound holds it)
    let bound = |v: f64, max: Option<f64>| match max.filter(|m| *m > 0.0) {
        Some(m) => (v.clamp(-m, m), v.abs() > m),
        None => (v, false),
    };
    let v_max = limit.map(|l| l.velocity);
    let tau_max = limit.map(|l| l.effort);
    let (wanted_rate, stiffness) = match drive.mode {
        CommandMode::Position => {
            let q = if rotational {
                unwrap_angle(set.position, q)
            } else {
                q
            };
            (
                set.velocity + drive.kp / drive.kd * (set.position - q),
                drive.kp,
            )
        }
        _ => (set.velocity, 0.0),
    };
    let (v_star, rate_bound) = bound(wanted_rate, v_max);
    let (effort, effort_bound) = bound(drive.kd * (v_star - rate) + set.effort, tau_max);
    let stiffness = if rate_bound || effort_bound {
        0.0
    } else {
        stiffness
    };
    let damping = if effort_bound { 0.0 } else { drive.kd };
    ServoLaw {
        effort,
        stiffness,
        damping,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PD: CommandDrive = CommandDrive {
        mode: CommandMode::Position,
        kp: 100.0,
        kd: 20.0,
        timeout: None,
        on_timeout: None,
    };

    fn limit(effort: f64, velocity: f64) -> JointLimit {
        JointLimit {
            lower: -10.0,
            upper: 10.0,
            effort,
            velocity,
        }
    }

    fn at(position: f64, velocity: f64, effort: f64) -> Setpoint {
        Setpoint {
            position,
            velocity,
            effort,
            servo: true,
        }
    }

    #[test]
    fn unclamped_position_mode_is_pd_plus_feed_forward() {
        let (q, rate) = (0.2, -0.3);
        let tau = servo_effort(&PD, None, true, &at(0.5, 0.1, 1.5), q, rate);
        let pd = 100.0 * (0.5 - 0.2) + 20.0 * (0.1 + 0.3) + 1.5;
        assert!((tau - pd).abs() < 1e-12, "{tau} vs {pd}");
    }

    #[test]
    fn limits_bound_effort_and_rate() {
        // Effort limit: the PD law asks for 100·1 = 100 N·m.
        let l = limit(7.0, 0.0);
        assert_eq!(
            servo_effort(&PD, Some(&l), true, &at(1.0, 0.0, 0.0), 0.0, 0.0),
            7.0
        );
        assert_eq!(
            servo_effort(&PD, Some(&l), true, &at(-1.0, 0.0, 0.0), 0.0, 0.0),
            -7.0
        );
        // Velocity limit: v* = 5 rad/s is bounded to 2 rad/s, so at rate 2
        // the servo pushes no more.
        let l = limit(0.0, 2.0);
        assert_eq!(
            servo_effort(&PD, Some(&l), true, &at(1.0, 0.0, 0.0), 0.0, 2.0),
            0.0
        );
        let vel = CommandDrive {
            mode: CommandMode::Velocity,
            kp: 0.0,
            ..PD
        };
        assert_eq!(
            servo_effort(&vel, Some(&l), false, &at(0.0, 9.0, 0.0), 0.0, 1.0),
            20.0
        );
    }

    #[test]
    fn rotational_error_goes_the_short_way() {
        // q = π − 0.1 and q_ref = −π + 0.1 are 0.2 rad apart across ±π.
        let pi = std::f64::consts::PI;
        let tau = servo_effort(&PD, None, true, &at(-pi + 0.1, 0.0, 0.0), pi - 0.1, 0.0);
        assert!((tau - 100.0 * 0.2).abs() < 1e-9, "{tau}");
        // Not for a prismatic joint.
        let tau = servo_effort(&PD, None, false, &at(-pi + 0.1, 0.0, 0.0), pi - 0.1, 0.0);
        assert!((tau - 100.0 * (0.2 - 2.0 * pi)).abs() < 1e-9, "{tau}");
    }

    #[test]
    fn an_inactive_servo_applies_only_the_effort() {
        let set = Setpoint {
            servo: false,
            ..at(1.0, 1.0, 0.25)
        };
        assert_eq!(servo_effort(&PD, None, true, &set, 0.0, 0.0), 0.25);
    }

    /// The slope against central differences of `servo_effort` on each
    /// branch: unclamped, rate-bounded, effort-bounded, velocity mode.
    #[test]
    fn slope_is_the_derivative_of_the_effort() {
        let d = 1e-6;
        let vel = CommandDrive {
            mode: CommandMode::Velocity,
            kp: 0.0,
            ..PD
        };
        let cases = [
            (PD, None, at(0.5, 0.1, 1.5), 0.2, -0.3, (100.0, 20.0)),
            (
                PD,
                Some(limit(0.0, 2.0)),
                at(1.0, 0.0, 0.0),
                0.0,
                0.5,
                (0.0, 20.0),
            ),
            (
                PD,
                Some(limit(7.0, 0.0)),
                at(1.0, 0.0, 0.0),
                0.0,
                0.0,
                (0.0, 0.0),
            ),
            (vel, None, at(0.0, 3.0, 0.0), 0.4, 1.0, (0.0, 20.0)),
        ];
        for (drive, l, set, q, rate, expected) in cases {
            let tau = |q, rate| servo_effort(&drive, l.as_ref(), true, &set, q, rate);
            let k = -(tau(q + d, rate) - tau(q - d, rate)) / (2.0 * d);
            let c = -(tau(q, rate + d) - tau(q, rate - d)) / (2.0 * d);
            let slope = servo_slope(&drive, l.as_ref(), true, &set, q, rate);
            assert_eq!(slope, expected);
            assert!((k - slope.0).abs() < 1e-6 && (c - slope.1).abs() < 1e-6);
        }
    }
}
