//! The N-four-bar of `bench --scaling` (IFToMM A02 generalised to N loops,
//! `flexdyn::bench::n_four_bar`) against its exact one-degree-of-freedom
//! reduction, and the size of its Schur-complement factorisation (linear in
//! N with the fill-reducing order of `dynamics::ordering`).

use std::path::PathBuf;

use flexdyn::bench::n_four_bar;
use flexdyn::dynamics::Workspace;
use flexdyn::load::{self, Loaded};
use flexdyn::sim::{Controls, Simulation};

fn scene_dir(test: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("flexdyn-n-four-bar-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temporary directory");
    dir
}

/// The N-four-bar with `n` loops written into `dir` and loaded as a user would.
fn load_n_four_bar(dir: &std::path::Path, n: usize, set: &[&str]) -> Loaded {
    let urdf = format!("n_four_bar_{n}.urdf");
    std::fs::write(dir.join(&urdf), n_four_bar::urdf(n)).expect("write the URDF");
    let scene = dir.join(format!("n_four_bar_{n}.yaml"));
    std::fs::write(&scene, n_four_bar::scene(&urdf, n, 1.0)).expect("write the scene");
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    load::load_scene(&scene, &set).unwrap_or_else(|e| panic!("{e}"))
}

/// φ(t) of the exact 1-DOF reduction (m = 1 kg, L = 1 m), φ(0) = π/2,
/// φ̇(0) = −1 rad/s.
fn exact_crank_angle(n: usize, t_end: f64) -> f64 {
    crate::common::four_bar_chain::crank_angle(n, 1.0, std::f64::consts::FRAC_PI_2, -1.0, t_end)
}

/// The crank angles at 1 s (rk4 + projection at the scene's 1e-3 s) and
/// the dependent equations dropped where the run first found some.
fn crank_angles_at_one_second(n: usize) -> (Vec<f64>, Option<usize>) {
    let dir = scene_dir(&format!("angles-{n}"));
    let loaded = load_n_four_bar(&dir, n, &[]);
    let config = loaded.scene.solver.config();
    let initial = loaded.initial_conditions();
    let mut sim = Simulation::new(loaded.model, config, &initial).unwrap_or_else(|e| panic!("{e}"));
    for _ in 0..1000 {
        sim.step(&Controls::NONE)
            .unwrap_or_else(|d| panic!("{}", d.message));
    }
    let snap = sim.observe(&Controls::NONE).expect("observable");
    assert!((snap.time - 1.0).abs() < 1e-12, "t = {}", snap.time);
    let angles = (0..=n)
        .map(|i| {
            let name = format!("crank{i}");
            let j = snap
                .joints
                .iter()
                .find(|j| j.name == name)
                .expect("crank joint");
            std::f64::consts::FRAC_PI_2 + j.position
        })
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    (angles, sim.stats.rank_deficiency.map(|r| r.dependent))
}

/// Every crank follows the exact reduction. The crank passes the
/// horizontal (singular, N + 1 instantaneous degrees of freedom) before
/// 1 s. Measured at 1 s with rk4 + projection at h = 1e-3 s: 1.6e-11 rad
/// (N = 1), 1.6e-11 (N = 4), 1.5e-11 (N = 16, 32, 64); held to 1e-10.
#[test]
fn n_four_bar_follows_the_exact_one_degree_of_freedom_reduction() {
    for n in [1, 4, 16] {
        let exact = exact_crank_angle(n, 1.0);
        assert!(
            exact < 0.0,
            "the reference passes the horizontal: φ(1) = {exact}"
        );
        let (angles, dependent) = crank_angles_at_one_second(n);
        for (i, phi) in angles.iter().enumerate() {
            assert!(
                (phi - exact).abs() < 1e-10,
                "N = {n}, crank {i}: φ(1 s) = {phi:.15} vs exact {exact:.15} ({:.2e})",
                phi - exact
            );
        }
        // A planar loop in 3-D has 3 redundant equations: all are dropped.
        assert_eq!(dependent, Some(3 * n), "N = {n}: dependent equations");
    }
}

/// Stored entries of the envelope of S = G M⁻¹ Gᵀ: per loop a constant
/// (the model's own order, loop joints last, gives O(N²)).
#[test]
fn n_four_bar_schur_envelope_grows_linearly() {
    let dir = scene_dir("envelope");
    let entries: Vec<usize> = [8, 16, 32, 64]
        .iter()
        .map(|&n| {
            Workspace::for_model(&load_n_four_bar(&dir, n, &[]).model)
                .schur
                .stored_entries()
        })
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    for w in entries.windows(2) {
        let ratio = w[1] as f64 / w[0] as f64;
        assert!(
            ratio < 2.1,
            "entries {entries:?}: doubling N multiplies them by {ratio:.2}"
        );
    }
}
