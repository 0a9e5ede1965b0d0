//! Joint servos of `command` drives (docs/interface.md §2 `drives`, §4
//! `joint_commands`): a position step on a rigid pendulum against the
//! closed-loop solution of I θ̈ + k_d θ̇ + k_p (θ − θ_ref) = 0, the URDF effort
//! limit, and refused commands leaving the motion untouched.

use std::path::Path;
use std::sync::{Arc, Mutex};

use flexdyn::ros::{lock, CommandFields, CommandTable, Requests, RosInputs};
use flexdyn::run::Inputs;
use flexdyn::sim::{Controls, Simulation};

/// The command pendulum's inertia about the pivot, m L² / 3 (its URDF).
const INERTIA: f64 = 1.0 / 3.0;
/// Natural frequency of the servoed pendulum, rad/s.
const OMEGA_N: f64 = 20.0;
const STEP: f64 = 0.5;

/// Critically damped gains for `OMEGA_N`: k_p = I ω_n², k_d = 2 I ω_n.
fn gains() -> (f64, f64) {
    (INERTIA * OMEGA_N * OMEGA_N, 2.0 * INERTIA * OMEGA_N)
}

/// `--set` overrides: gravity along the pivot axis (no gravity torque) and
/// a position servo on the pivot.
fn servo_overrides(extra: &str) -> Vec<String> {
    let (kp, kd) = gains();
    vec![
        "gravity=[0.0, 0.0, -9.81]".into(),
        format!("drives.pivot={{command: {{mode: position, kp: {kp:?}, kd: {kd:?}{extra}}}}}"),
    ]
}

fn simulation(scene: &Path, overrides: &[String]) -> Simulation {
    let loaded = flexdyn::load::load_scene(scene, overrides).unwrap_or_else(|e| panic!("{e}"));
    let config = loaded.scene.solver.config();
    let initial = loaded.initial_conditions();
    Simulation::new(loaded.model, config, &initial).unwrap_or_else(|e| panic!("{e}"))
}

fn command_pendulum() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("config/scenes/command_pendulum.yaml")
}

/// Pivot (position, effort) every `every` steps for `steps` steps, with the
/// pivot servo told to go to `STEP`.
fn step_response(sim: &mut Simulation, steps: u64, every: u64) -> Vec<(f64, f64, f64)> {
    let mut controls = Controls::new(&sim.model);
    controls.position[0] = STEP;
    controls.servo[0] = true;
    let mut out = Vec::new();
    for n in 0..=steps {
        if n % every == 0 {
            let snap = sim.observe(&controls).unwrap();
            let pivot = &snap.joints[0];
            out.push((snap.time, pivot.position, pivot.effort));
        }
        if n < steps {
            sim.step(&controls).unwrap();
        }
    }
    out
}

#[test]
fn position_step_follows_the_critically_damped_solution() {
    let mut sim = simulation(&command_pendulum(), &servo_overrides(""));
    let tau = 1.0 / OMEGA_N;
    let h = sim.config.step;
    // Seven time constants (0.35 s).
    let steps = (7.0 * tau / h).round() as u64;
    let samples = step_response(&mut sim, steps, 10);
    let (kp, _) = gains();
    let mut worst: f64 = 0.0;
    for &(t, theta, effort) in &samples {
        // e(t) = e₀ (1 + ω_n t) e^(−ω_n t)
        let e = STEP * (1.0 + OMEGA_N * t) * (-OMEGA_N * t).exp();
        worst = worst.max((theta - (STEP - e)).abs());
        // The servo's effort is what joint_states reports; at most k_p e₀.
        assert!(
            effort.abs() <= kp * STEP * (1.0 + 1e-12),
            "effort {effort} at {t}"
        );
    }
    // RK4 with h ω_n = 2e-3: the error is far below the tolerance.
    assert!(worst < 1e-8, "deviation from the analytic response {worst}");
    let error_at = |k: f64| {
        let i = (k * tau / h / 10.0).round() as usize;
        let (t, theta, _) = samples[i];
        assert!((t - k * tau).abs() < 1e-12);
        (STEP - theta).abs() / STEP
    };
    // The critically damped error is 6 e⁻⁵ = 4.04 % at 5 time constants and
    // 8 e⁻⁷ = 0.73 % at 7: below 1 % from ω_n t = 6.64 on.
    assert!((error_at(5.0) - 6.0 * (-5.0f64).exp()).abs() < 1e-7);
    assert!(error_at(7.0) < 0.01, "{}", error_at(7.0));
}

#[test]
fn servo_effort_never_exceeds_the_urdf_limit() {
    // The command pendulum with <limit effort="20">: the PD law asks for
    // k_p e₀ = 66.7 N·m at the step, so the limit acts.
    let dir = std::env::temp_dir().join(format!("flexdyn-servo-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    let urdf = std::fs::read_to_string(repo.join("config/robots/command_pendulum.urdf")).unwrap();
    let limited = urdf.replace("effort=\"1000\"", "effort=\"20\"");
    assert_ne!(urdf, limited);
    std::fs::write(dir.join("limited.urdf"), limited).unwrap();
    let scene = std::fs::read_to_string(command_pendulum())
        .unwrap()
        .replace("../robots/command_pendulum.urdf", "limited.urdf");
    std::fs::write(dir.join("limited.yaml"), scene).unwrap();
    let mut sim = simulation(&dir.join("limited.yaml"), &servo_overrides(""));
    let samples = step_response(&mut sim, 10_000, 10);
    std::fs::remove_dir_all(&dir).unwrap();
    let peak = samples.iter().map(|s| s.2.abs()).fold(0.0, f64::max);
    assert_eq!(peak, 20.0, "the limit is reached and never passed");
    // Saturated at first, then the linear loop: settled within 1 % by 1 s.
    let (_, theta, _) = samples.last().unwrap();
    assert!((STEP - theta).abs() / STEP < 0.01, "θ(1 s) = {theta}");
}

/// Joint states (position, velocity, effort bits) of 2000 steps driven
/// through the `joint_commands` input path: a position command at the
/// first poll, and `bad` messages sent before every poll.
fn driven(bad: bool) -> Vec<[u64; 3]> {
    let overrides = servo_overrides(", timeout: 0.5");
    let mut sim = simulation(&command_pendulum(), &overrides);
    let requests = Arc::new(Mutex::new(Requests::default()));
    let mut table = CommandTable::new(&sim.model);
    let mut inputs = RosInputs::new(&sim.model, requests.clone());
    let mut controls = Controls::new(&sim.model);
    let send = |table: &mut CommandTable, n: &[&str], p: &[f64], v: &[f64], e: &[f64]| {
        let names: Vec<String> = n.iter().map(|s| s.to_string()).collect();
        let fields = CommandFields {
            names: &names,
            position: p,
            velocity: v,
            effort: e,
        };
        table.accept(fields, &mut lock(&requests));
    };
    send(&mut table, &["pivot"], &[STEP], &[], &[]);
    let mut out = Vec::new();
    for n in 0..2000 {
        if bad {
            send(&mut table, &["pivot"], &[f64::NAN], &[], &[]);
            send(&mut table, &["pivot"], &[f64::INFINITY], &[], &[]);
            send(&mut table, &["pivot"], &[0.1], &[f64::NAN], &[]);
            send(&mut table, &["nope"], &[0.1], &[], &[]);
            send(&mut table, &["pivot"], &[0.1, 0.2], &[], &[]);
            send(&mut table, &["pivot"], &[], &[], &[1.0]);
            send(&mut table, &["pivot"], &[0.1], &[], &[1e6]);
        }
        inputs.poll(sim.state.dynamics.t, &mut controls);
        if n % 10 == 0 {
            let snap = sim.observe(&controls).unwrap();
            let j = &snap.joints[0];
            out.push([j.position, j.velocity, j.effort].map(f64::to_bits));
        }
        sim.step(&controls).unwrap();
    }
    let counts = lock(&requests).commands;
    assert_eq!(counts.accepted, 1);
    assert_eq!(counts.rejected(), if bad { 7 * 2000 } else { 0 });
    out
}

#[test]
fn refused_commands_change_nothing() {
    let clean = driven(false);
    // The servo moved the joint (the command was applied).
    assert!(f64::from_bits(clean.last().unwrap()[0]) > 0.4);
    assert_eq!(driven(true), clean);
}

/// The pivot after `steps` steps of one `joint_commands` message sent at
/// t = 0 with a drive whose extra keys are `extra`: (time, θ, θ̇).
fn after_one_command(extra: &str, fields: (&[f64], &[f64], &[f64]), steps: u64) -> [f64; 3] {
    let mut sim = simulation(&command_pendulum(), &servo_overrides(extra));
    let requests = Arc::new(Mutex::new(Requests::default()));
    let mut table = CommandTable::new(&sim.model);
    let mut inputs = RosInputs::new(&sim.model, requests.clone());
    let mut controls = Controls::new(&sim.model);
    let names = vec!["pivot".to_string()];
    let (position, velocity, effort) = fields;
    let message = CommandFields {
        names: &names,
        position,
        velocity,
        effort,
    };
    table.accept(message, &mut lock(&requests));
    for _ in 0..steps {
        inputs.poll(sim.state.dynamics.t, &mut controls);
        sim.step(&controls).unwrap();
    }
    let snap = sim.observe(&controls).unwrap();
    [snap.time, snap.joints[0].position, snap.joints[0].velocity]
}

#[test]
fn a_stale_position_command_holds_its_setpoint() {
    // Feed-forward 1 N·m would hold the joint at θ_ref + 1/k_p (7.5 mrad
    // beyond); stale after 0.1 s, the hold drops it, so the joint settles
    // at θ_ref.
    let (kp, _) = gains();
    let fields: (&[f64], &[f64], &[f64]) = (&[STEP], &[0.0], &[1.0]);
    let [_, kept, _] = after_one_command("", fields, 10_000);
    assert!((kept - (STEP + 1.0 / kp)).abs() < 1e-6, "θ = {kept}");
    let [_, held, _] = after_one_command(", timeout: 0.1", fields, 10_000);
    assert!((held - STEP).abs() < 1e-6, "θ = {held}");
}

#[test]
fn a_stale_command_zeroed_leaves_the_joint_coasting() {
    // Stale at the first poll past 0.10005 s, t_s = 0.1001 s: from there
    // no effort, so θ = θ(t_s) + θ̇(t_s)(t − t_s) with the closed-loop
    // θ = θ_ref − e, e = e₀(1 + ω_n t)e^(−ω_n t), θ̇ = e₀ ω_n² t e^(−ω_n t).
    let fields: (&[f64], &[f64], &[f64]) = (&[STEP], &[], &[]);
    let [t, theta, rate] = after_one_command(", timeout: 0.10005, on_timeout: zero", fields, 3000);
    let ts = 0.1001;
    let w = OMEGA_N;
    let theta_s = STEP - STEP * (1.0 + w * ts) * (-w * ts).exp();
    let rate_s = STEP * w * w * ts * (-w * ts).exp();
    assert!((rate - rate_s).abs() < 1e-8, "θ̇ = {rate} vs {rate_s}");
    let expected = theta_s + rate_s * (t - ts);
    assert!((theta - expected).abs() < 1e-8, "θ = {theta} vs {expected}");
}

/// The step-size advisor counts the servo (`dynamics::frequency`,
/// `sim::divergence::stability_estimate`): a critically damped servo with
/// ω_n = 60 rad/s on the rigid pendulum (no modes at all) is a double real
/// root s = −ω_n of I s² + k_d s + k_p, I = m L²/3 from the URDF, so the
/// estimate is ω_n itself. rk4 at h = 2.9/ω_n is warned about, at
/// 2.7/ω_n not; and the warning is right: rk4's amplification
/// R(z) = 1 + z + z²/2 + z³/6 + z⁴/24 is 1.187 at z = −2.9 (the servo
/// error grows) and 0.879 at z = −2.7 (it decays). A 1 mrad step keeps the
/// loop linear through the discrete transient (at most ≈ 11 e₀ at 2.7 by
/// the same recursion; the URDF effort limit binds at k_p e = 1000 N·m,
/// e ≈ 0.83 rad).
#[test]
fn a_stiff_servo_past_the_rk4_limit_gets_the_step_warning() {
    let w = 60.0_f64;
    let (kp, kd) = (INERTIA * w * w, 2.0 * INERTIA * w);
    let e0 = 1e-3;
    let servo = |hw: f64| {
        vec![
            "gravity=[0.0, 0.0, -9.81]".to_string(),
            format!("drives.pivot={{command: {{mode: position, kp: {kp:?}, kd: {kd:?}}}}}"),
            format!("solver.step={:?}", hw / w),
        ]
    };
    for (hw, warned) in [(2.9, true), (2.7, false)] {
        let mut sim = simulation(&command_pendulum(), &servo(hw));
        let omega = sim.highest_frequency().expect("the servo has a frequency");
        assert!((omega - w).abs() < 1e-6 * w, "ω_max = {omega} vs {w}");
        let e = sim.stability_estimate().expect("rk4 has a limit");
        assert_eq!(e.exceeded, warned, "{}", e.message);
        assert!(e.message.contains("joint servos"), "{}", e.message);
        // Steps 100 to 200: the linear recursion gives |e| ≈ n·0.879ⁿ e₀
        // < 1e-6 e₀ when stable; unstable, the error has left e₀ far behind.
        let mut controls = Controls::new(&sim.model);
        controls.position[0] = e0;
        controls.servo[0] = true;
        let mut late: f64 = 0.0;
        for n in 0..200 {
            sim.step(&controls).unwrap();
            if n >= 100 {
                let theta = sim.observe(&controls).unwrap().joints[0].position;
                late = late.max((e0 - theta).abs());
            }
        }
        assert_eq!(late > e0, warned, "late error {late:e} at h ω = {hw}");
    }
}

/// On a flexible link the servo's damper sees far less than the rigid
/// inertia: with the strip's one clamped mode φ₁ free, the rigid rotation θ
/// and the modal coordinate p have the mass matrix ∫ρA [x, φ₁]ᵀ[x, φ₁] dx
/// (the velocity of station x is θ̇ x + ṗ φ₁(x)), so the joint sees the
/// Schur complement I_eff = I − c²/m, I = ρA L³/3, c = ∫ρA x φ₁, m = ∫ρA φ₁²
/// (2.93 % of I, from the Euler–Bernoulli cantilever mode
/// φ₁ = cosh βx − cos βx − σ(sinh βx − sin βx), βL = 1.8751). A velocity
/// servo (k_p = 0) has the real root s = −k_d / I_eff: the estimate must be
/// that, to 1 % (the 12-element modes against the continuous one, and the
/// section's rotary inertia ρ I_z L = 2.8e-6 kg m², 0.2 % of I_eff).
#[test]
fn a_servo_damper_on_a_flexible_link_sees_the_inertia_the_mode_leaves() {
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/servo_strip.yaml");
    let kd = 309.0;
    let sim = simulation(
        &scene,
        &[format!(
            "drives.hub={{command: {{mode: velocity, kd: {kd:?}}}}}"
        )],
    );
    let (rho_a, l) = (7850.0 * 0.0075 * 0.02, 0.5_f64);
    let beta = 1.875104068711961 / l;
    let sigma = ((beta * l).sinh() - (beta * l).sin()) / ((beta * l).cosh() + (beta * l).cos());
    let phi = |x: f64| {
        (beta * x).cosh() - (beta * x).cos() - sigma * ((beta * x).sinh() - (beta * x).sin())
    };
    // Simpson's rule on 2000 intervals.
    let n = 2000;
    let simpson = |f: &dyn Fn(f64) -> f64| {
        let h = l / n as f64;
        let s: f64 = (0..=n)
            .map(|i| {
                let w = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                w * f(i as f64 * h)
            })
            .sum();
        s * h / 3.0
    };
    let c = rho_a * simpson(&|x| x * phi(x));
    let m = rho_a * simpson(&|x| phi(x) * phi(x));
    let inertia = rho_a * l.powi(3) / 3.0;
    let i_eff = inertia - c * c / m;
    assert!(
        (i_eff / inertia - 0.0293).abs() < 5e-4,
        "{}",
        i_eff / inertia
    );
    let omega = sim.highest_frequency().expect("a servo");
    let expected = kd / i_eff;
    assert!(
        (omega - expected).abs() < 0.01 * expected,
        "ω_max = {omega:.6e} 1/s, k_d / I_eff = {expected:.6e} 1/s"
    );
}

/// The positions of `joints` every `every` s up to `t_end` under
/// `overrides`, the joints' position servos holding 0 from t = 0; and the
/// integrator's counters. `Err` with the message if a step fails.
fn servo_hold(
    scene: &Path,
    overrides: &[String],
    joints: &[&str],
    (every, t_end): (f64, f64),
) -> Result<(Vec<Vec<f64>>, flexdyn::integrate::IntegratorCounters), String> {
    let mut sim = simulation(scene, overrides);
    let mut controls = Controls::new(&sim.model);
    let index: Vec<usize> = joints
        .iter()
        .map(|name| {
            (sim.model.joints.iter().position(|j| j.name == *name))
                .unwrap_or_else(|| panic!("no joint {name}"))
        })
        .collect();
    for &ji in &index {
        controls.servo[ji] = true;
    }
    let h = sim.config.step;
    let per_sample = (every / h).round() as u64;
    let samples = (t_end / every).round() as u64;
    let mut out = Vec::new();
    for _ in 0..samples {
        for _ in 0..per_sample {
            sim.step(&controls).map_err(|d| d.message)?;
        }
        let snap = sim.observe(&controls).unwrap();
        out.push(index.iter().map(|&ji| snap.joints[ji].position).collect());
    }
    Ok((out, sim.integrator_counters()))
}

/// Largest difference over samples and joints, relative to the largest
/// reference value.
fn trajectory_error(q: &[Vec<f64>], reference: &[Vec<f64>]) -> f64 {
    let scale = reference
        .iter()
        .flatten()
        .fold(0.0_f64, |m, x| m.max(x.abs()));
    let diff = (q.iter().flatten().zip(reference.iter().flatten()))
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    diff / scale
}

/// A generalized-α servo hold at step `h` against `reference`: the relative
/// trajectory error and the Newton iterations per step (printed with the
/// factorisations and rejections).
fn genalpha_error(
    scene: &Path,
    overrides: &[String],
    joints: &[&str],
    span: (f64, f64),
    reference: &[Vec<f64>],
    h: f64,
) -> (f64, f64) {
    let (q, c) =
        servo_hold(scene, overrides, joints, span).unwrap_or_else(|m| panic!("h = {h}: {m}"));
    let e = trajectory_error(&q, reference);
    let per_step = c.newton_iterations as f64 / c.accepted as f64;
    eprintln!(
        "generalized_alpha h = {h:e} s: relative error {e:.3e}, {per_step:.2} Newton iterations per step, {} factorisations, {} rejected",
        c.factorizations, c.rejected
    );
    (e, per_step)
}

fn with_integrator(integrator: &str, h: f64) -> Vec<String> {
    vec![
        "gravity=[0.0, -9.81, 0.0]".into(),
        format!("solver.integrator={integrator}"),
        format!("solver.step={h:?}"),
    ]
}

/// The flexible two-link arm held horizontal by its two position servos
/// (config/scenes/two_link_arm_servo.yaml: the elbow servo acts between the
/// two links, the shoulder servo to the ground) against gravity in the arm's
/// plane, released at rest: the links sag and vibrate while the servos
/// take up the load (3.9 and 1.2 N·m, below the 20 N·m limit). Without the
/// servo rows in the iteration matrix Newton diverged in the first step at
/// every h from 1e-3 to 1e-4 s (k_d γ′/β′ ≈ 100 times the elbow's effective
/// inertia). Reference: rk4 at 5e-6 s (rk4 at 1e-5 s agrees to 7e-13).
/// Measured (`cargo test --release --test suite servo::generalized_alpha
/// -- --nocapture`): largest deviation over 20 samples, relative to the
/// largest angle, 1.3e-4 at h = 1e-3 s and 4.3e-5 at 5e-4 s (second order:
/// the servo and the first bending modes resolved), 2.85 Newton iterations
/// per step. Bounds: 3e-4 at 1e-3 s (2.3× the measurement), a ratio of at
/// least 2.5 on halving h, at most 4 iterations per step.
#[test]
fn generalized_alpha_converges_with_a_servo_between_two_bodies() {
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("config/scenes/two_link_arm_servo.yaml");
    let joints = ["shoulder", "elbow"];
    let span = (0.01, 0.2);
    let (reference, _) = servo_hold(&scene, &with_integrator("rk4", 5e-6), &joints, span).unwrap();
    let run = |h: f64| {
        let overrides = with_integrator("generalized_alpha", h);
        genalpha_error(&scene, &overrides, &joints, span, &reference, h)
    };
    let (coarse, per_step) = run(1e-3);
    let (fine, _) = run(5e-4);
    assert!(coarse < 3e-4, "relative error {coarse:.3e} at h = 1e-3 s");
    assert!(
        coarse / fine > 2.5,
        "errors {coarse:.3e} → {fine:.3e} on halving h"
    );
    assert!(per_step <= 4.0, "{per_step} Newton iterations per step");
}

/// The steel strip of tests/data/servo_strip.yaml on its hub servo (to the
/// ground, k_p = 486800 N·m/rad, k_d = 309 N·m·s/rad) held at 0 against
/// gravity in its plane, released at rest. Without the servo row Newton
/// diverged in the first step at every h from 1e-3 to 1e-4 s (the h the
/// limitation was seen at). Reference: rk4 at 5e-6 s (rk4 at 1e-5 s gives
/// the same samples to the last digit). Measured: relative error 7.6e-5 at
/// h = 1e-4 s, 4.7e-4 at 2.5e-4 s (ratio 6.2, second order: 6.25), 1.84
/// Newton iterations per step. Bounds: 2e-4 at 1e-4 s (2.6× the
/// measurement), a ratio of at least 4, at most 3 iterations per step.
#[test]
fn generalized_alpha_converges_with_a_servo_to_the_ground() {
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/servo_strip.yaml");
    let joints = ["hub"];
    let span = (0.005, 0.05);
    let overrides = |integrator: &str, h: f64| {
        let mut o = with_integrator(integrator, h);
        o.push("effects=[elasticity, modal_damping, gravity]".into());
        o
    };
    let (reference, _) = servo_hold(&scene, &overrides("rk4", 5e-6), &joints, span).unwrap();
    let run = |h: f64| {
        let overrides = overrides("generalized_alpha", h);
        genalpha_error(&scene, &overrides, &joints, span, &reference, h)
    };
    let (fine, per_step) = run(1e-4);
    let (coarse, _) = run(2.5e-4);
    assert!(fine < 2e-4, "relative error {fine:.3e} at h = 1e-4 s");
    assert!(
        coarse / fine > 4.0,
        "errors {coarse:.3e} → {fine:.3e} from h = 2.5e-4 to 1e-4 s"
    );
    assert!(per_step <= 3.0, "{per_step} Newton iterations per step");
}
