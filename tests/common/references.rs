//! The committed reference histories of tests/data (written by the Python
//! scripts beside them, from models independent of flexdyn).

/// Rows of a reference CSV: `#` comment lines, a header, then numbers.
fn rows(text: &str) -> (Vec<&str>, Vec<Vec<f64>>) {
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header = lines.next().expect("header").split(',').collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().expect("number")).collect())
        .collect();
    (header, rows)
}

/// tests/data/spin_up_reference.csv, column `omega`: (t, tip deflection in
/// the hub frame, m) every 0.05 s over 20 s (Hencky chain, Richardson).
pub fn spin_up(omega: f64) -> Vec<(f64, f64)> {
    let (header, rows) = rows(include_str!("../data/spin_up_reference.csv"));
    let col = header
        .iter()
        .position(|h| *h == format!("y_omega_{omega}"))
        .unwrap_or_else(|| panic!("no column for omega = {omega}: {header:?}"));
    rows.iter().map(|v| (v[0], v[col])).collect()
}

/// One sample of tests/data/flexible_pendulum_reference.csv.
#[derive(Debug, Clone, Copy)]
pub struct PendulumSample {
    pub t: f64,
    /// Tip deflection relative to the tangent at the pin, m.
    pub deflection: f64,
    /// Chord angle pin → tip, unwrapped, rad.
    pub chord: f64,
}

/// tests/data/flexible_pendulum_reference.csv: the flexible pendulum every
/// 1 ms over 1 s (Hencky chain N = 20/40, Richardson).
pub fn flexible_pendulum() -> Vec<PendulumSample> {
    let (header, rows) = rows(include_str!("../data/flexible_pendulum_reference.csv"));
    assert_eq!(header, ["t", "deflection", "chord"]);
    rows.iter()
        .map(|v| PendulumSample {
            t: v[0],
            deflection: v[1],
            chord: v[2],
        })
        .collect()
}
