//! The exact reference of a chain of N four-bar loops on its parallelogram
//! branch (IFToMM A02 generalised: N + 1 cranks of length L pinned to the
//! ground, joined by N couplers, every bar of mass m): every crank turns by
//! φ and every coupler translates with speed L φ̇, so
//! T = ½ [(N+1)/3 + N] m L² φ̇² and V = [(N+1)/2 + N] m g L sin φ, and
//!   [(N+1)/3 + N] m L² φ̈ = −[(N+1)/2 + N] m g L cos φ.

/// φ(t_end) from φ(0) = `phi0`, φ̇(0) = `rate0`, by classical RK4 at a step
/// of 1e-5 s (its error is below 1e-13 rad over 1 s: halving the step
/// changes φ(1) by less than that).
pub fn crank_angle(n: usize, l: f64, phi0: f64, rate0: f64, t_end: f64) -> f64 {
    let n = n as f64;
    let kappa = ((n + 1.0) / 2.0 + n) * 9.81 / (((n + 1.0) / 3.0 + n) * l);
    cos_pendulum_angle(kappa, phi0, rate0, t_end)
}

/// φ(t_end) of φ̈ = −κ cos φ (every one-degree-of-freedom linkage on its
/// parallelogram branch reduces to it) from φ(0) = `phi0`, φ̇(0) = `rate0`,
/// by classical RK4 at a step of about 1e-5 s.
pub fn cos_pendulum_angle(kappa: f64, phi0: f64, rate0: f64, t_end: f64) -> f64 {
    let f = |x: [f64; 2]| [x[1], -kappa * x[0].cos()];
    let steps = (t_end / 1e-5).round() as u64;
    let h = t_end / steps as f64;
    let mut x = [phi0, rate0];
    for _ in 0..steps {
        let k1 = f(x);
        let k2 = f([x[0] + h / 2.0 * k1[0], x[1] + h / 2.0 * k1[1]]);
        let k3 = f([x[0] + h / 2.0 * k2[0], x[1] + h / 2.0 * k2[1]]);
        let k4 = f([x[0] + h * k3[0], x[1] + h * k3[1]]);
        for i in 0..2 {
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    x[0]
}
