//! The hard cases of docs/theory.md: a linkage through its singular
//! configuration, redundant constraints (Bricard) and a stiff, strongly
//! coupled DAE (Andrews' squeezer), each against an independent reference.

use crate::common;
use flexdyn::sim::Controls;

use crate::common::andrews::{
    JOINTS as ANDREWS_JOINTS, REFERENCE as ANDREWS_REF, Y0 as ANDREWS_Y0,
};
use common::scenes::{simulation, simulation_at};
use nalgebra::Vector3;

/// The seven angles at t = 0.03 s: joint coordinates plus the URDF (initial)
/// values; the two continuous joints are unwrapped every 10 steps (the
/// crank turns 2.5 times in 0.03 s, under 0.1 rad per 10 steps of 1e-5 s).
fn andrews(h: f64) -> [f64; 7] {
    let step = format!("solver.step={h}");
    let mut sim = simulation("andrews_squeezer", &[&step]);
    let n = (0.03 / h).round() as u64;
    let mut snap = sim.observe(&Controls::NONE).expect("observable");
    for k in 1..=n {
        sim.step(&Controls::NONE)
            .unwrap_or_else(|d| panic!("{}", d.message));
        if k % 10 == 0 || k == n {
            snap = sim.observe(&Controls::NONE).expect("observable");
        }
    }
    assert!((snap.time - 0.03).abs() < 1e-12);
    let mut out = [0.0; 7];
    for (i, name) in ANDREWS_JOINTS.iter().enumerate() {
        let j = snap.joints.iter().find(|j| j.name == *name).expect("joint");
        out[i] = ANDREWS_Y0[i] + j.position;
    }
    out
}

/// Published reference (IVP Test Set), checked beforehand against an
/// independent Python RK4 of the test set's 7-angle index-1 formulation
/// (h = 1e-5 s: agreement 3e-8). flexdyn at h = 1e-5 s: largest relative
/// error 7.5e-11 (Θ), unchanged at h = 5e-6 s (the error is at its floor).
/// The issue asks for 1e-6; held to 1e-8.
#[test]
fn andrews_squeezer_matches_the_ivp_test_set_at_30_ms() {
    let y = andrews(1e-5);
    for i in 0..7 {
        let rel = (y[i] - ANDREWS_REF[i]).abs() / ANDREWS_REF[i].abs();
        assert!(
            rel < 1e-8,
            "{}: {:.15e} vs {:.15e} (relative error {rel:.3e})",
            ANDREWS_JOINTS[i],
            y[i],
            ANDREWS_REF[i]
        );
    }
}

/// Parallelogram linkage (config/scenes/parallelogram.yaml) on its
/// parallelogram branch: one coordinate θ (crank angle from +x), rocker
/// angle = θ, coupler translating, so
///   J θ̈ = −g a (m₁/2 + m₃/2 + m₂) cos θ,  J = (m₁ + m₃) a²/3 + m₂ a²,
/// with a = 0.1 m, m₁ = m₃ = 0.1 kg, m₂ = 0.3 kg; θ(0) = π/2, θ̇(0) = 4 rad/s.
/// Integrated here with RK4 at h = 1e-5 s (error < 1e-10 rad).
fn parallelogram_reference(t_end: f64) -> f64 {
    let (a, m1, m2, m3, g) = (0.1, 0.1, 0.3, 0.1, 9.81);
    let j = (m1 + m3) * a * a / 3.0 + m2 * a * a;
    let k = g * a * (m1 / 2.0 + m3 / 2.0 + m2) / j;
    common::four_bar_chain::cos_pendulum_angle(k, std::f64::consts::FRAC_PI_2, 4.0, t_end)
}

/// The crank turns 3.4 times in 2 s, so the linkage passes the collinear
/// configuration (θ = 0, π: the change point where the antiparallelogram
/// branch crosses and the Jacobian loses one more rank) 7 times.
/// Measured with rk4 + projection at h = 2.5e-5 s: crank angle within 2e-13
/// rad of the reference at 2 s, energy drift 3e-14 J, rocker = crank.
/// Larger steps are not held to this: when a step ends very close to the
/// change point (h = 1e-4 s: 1.4e-4 rad from collinear at t = 0.9565 s), the
/// projection corrects along the nearly singular direction and the energy
/// jumps once (4.3e-5 J of 0.42 J), which leaves a phase error of 5.6e-3 rad
/// at 2 s (6.5e-5 rad at h = 5e-5 s). Without stabilisation the drift is
/// amplified at the change point and the run leaves the manifold.
#[test]
fn parallelogram_turns_through_its_change_points() {
    let mut sim = simulation("parallelogram", &["solver.step=2.5e-5"]);
    let mut branch: f64 = 0.0;
    let mut collinear_passes = 0;
    let mut prev_sin = 1.0_f64;
    let mut snap = sim.observe(&Controls::NONE).expect("observable");
    for k in 1..=80_000 {
        sim.step(&Controls::NONE)
            .unwrap_or_else(|d| panic!("{}", d.message));
        if k % 40 == 0 {
            snap = sim.observe(&Controls::NONE).expect("observable");
            let crank = std::f64::consts::FRAC_PI_2 + snap.joints[0].position;
            let rocker = std::f64::consts::FRAC_PI_2 + snap.joints[2].position;
            branch = branch.max((rocker - crank).abs());
            if crank.sin() * prev_sin < 0.0 {
                collinear_passes += 1;
            }
            prev_sin = crank.sin();
        }
    }
    assert!(collinear_passes >= 6, "{collinear_passes} collinear passes");
    let crank = std::f64::consts::FRAC_PI_2 + snap.joints[0].position;
    let reference = parallelogram_reference(2.0);
    assert!(
        (crank - reference).abs() < 1e-9,
        "crank angle at 2 s {crank:.9} vs {reference:.9}"
    );
    assert!(
        branch < 1e-9,
        "rocker left the parallelogram branch by {branch:.3e} rad"
    );
    let drift = sim.stats.energy_max_drift / sim.stats.energy_initial.abs();
    assert!(drift < 1e-10, "relative energy drift {drift:.3e}");
    assert!(sim.stats.residual_position_max < 1e-10);
}

/// Max energy drift, initial energy and max loop residual of the Bricard
/// mechanism over `t_end` with rk4 at step h.
fn bricard(h: f64, t_end: f64) -> (f64, f64, f64) {
    let set = format!("solver.step={h}");
    let mut sim = simulation("bricard", &[&set]);
    for _ in 0..(t_end / h).round() as u64 {
        sim.step(&Controls::NONE)
            .unwrap_or_else(|d| panic!("{}", d.message));
    }
    assert!(
        sim.ws.schur.dropped >= 1,
        "the redundant equation was not detected"
    );
    (
        sim.stats.energy_max_drift,
        sim.stats.energy_initial,
        sim.stats.residual_position_max,
    )
}

/// Bricard's mechanism (IFToMM benchmark A04, config/scenes/bricard.yaml):
/// the benchmark's own criterion, conservation of the total energy
/// (29.43 J), plus loop closure; the trajectory itself is checked against
/// the independent reference by the two tests below. Released from rest in
/// the cube configuration, the linkage moves on its symmetric branch
/// (j2 = −j0, j4 = j0, j5 = j3 = −j1) and passes through the flat (triangle)
/// configuration, j1 = −π/2 and j0 = −π/6 or 7π/6, at t ≈ 0.894 s and
/// 1.855 s, with the largest speeds and constraint forces of the motion.
/// The mechanism's closure Jacobian keeps its rank there (rank 4 of 5 in
/// the relative coordinates of tests/data/bricard_reference.py, smallest
/// nonzero singular value 1.126 at the flat configuration, 1.18 at the
/// start); but with one fixed equation dropped as the redundant one, the 4
/// left can be exactly dependent there (in the script's closure, dropping
/// the x or z position row or the first axis row does that), which is how a
/// pivoted elimination sees a second, near rank loss. Measured max drift
/// over 2.5 s: 6.9 J at h = 1e-3 s, 0.59 J at 5e-4 s, 0.049 J at 2.5e-4 s
/// (ratios 11.6, 12.1: the error is integration error of order ≈ 3.6, not a
/// loss of the redundant constraint).
#[test]
fn bricard_energy_converges_at_the_integrator_order() {
    let (e1, _, r1) = bricard(5e-4, 2.5);
    let (e2, _, r2) = bricard(2.5e-4, 2.5);
    let ratio = e1 / e2;
    assert!(
        ratio > 2f64.powf(3.3),
        "drift {e1:.3e} J at 5e-4 s, {e2:.3e} J at 2.5e-4 s (ratio {ratio:.1})"
    );
    assert!(r1.max(r2) < 1e-10, "loop residual {:.3e}", r1.max(r2));
}

/// One reference sample: time (s), [j0, j1, j2, j5, j4, j3] (rad, unwrapped
/// from 0), V3 = rod3's tip (the loop-joint point) and V2 = rod3's origin
/// (the j2 point), world frame, m.
struct BricardSample {
    t: f64,
    q: [f64; 6],
    v3: [f64; 3],
    v2: [f64; 3],
}

/// Printed by tests/data/bricard_reference.py (relative joint coordinates of
/// the tree cut at j3, the cut joint's 5 closure equations with their
/// redundancy removed by an SVD null space, scipy DOP853 at rtol = atol =
/// 1e-13 with coordinate projection; differs from its rtol = 1e-12 run by
/// ≤ 5e-13 rad up to 5 s and 2e-11 rad at 10 s), run as
/// `/tmp/bricard-venv/bin/python tests/data/bricard_reference.py` with a
/// venv holding numpy 2.4 and scipy 1.17 (see the script's header).
const BRICARD_REF: [BricardSample; 6] = [
    BricardSample {
        t: 0.5,
        q: [
            -0.231713728478,
            -0.302705882775,
            0.231713728478,
            0.302705882775,
            -0.231713728478,
            0.302705882775,
        ],
        v3: [0.973274273859, 0.735328786628, 1.229645787778],
        v2: [1.263411374167, 0.954533349675, 0.298104150187],
    },
    BricardSample {
        t: 1.0,
        q: [
            -0.457253358960,
            -2.230027836568,
            0.457253358960,
            2.230027836568,
            -0.457253358960,
            2.230027836568,
        ],
        v3: [0.897268482158, -0.342095597994, 1.441485300916],
        v2: [1.606526173135, -0.612509569678, 0.790463172484],
    },
    BricardSample {
        t: 2.0,
        q: [
            3.596496285188,
            -0.900642129276,
            -3.596496285188,
            0.900642129276,
            3.596496285188,
            0.900642129276,
        ],
        v3: [-0.898303374288, 0.348207559408, 1.439375747786],
        v2: [-1.602326996630, 0.621106843010, 0.783725902064],
    },
    BricardSample {
        t: 2.5,
        q: [
            3.201700207858,
            -0.063954149574,
            -3.201700207858,
            0.063954149574,
            3.201700207858,
            0.063954149574,
        ],
        v3: [-0.998194084777, 0.938007071550, 1.060071366861],
        v2: [-1.061989229378, 0.997955630331, 0.063910561657],
    },
    BricardSample {
        t: 5.0,
        q: [
            -0.230215176326,
            -0.300136573717,
            0.230215176326,
            0.300136573717,
            -0.230215176326,
            0.300136573717,
        ],
        v3: [0.973617317099, 0.737309937254, 1.228187028213],
        v2: [1.261467936779, 0.955296119923, 0.295650677761],
    },
    BricardSample {
        t: 10.0,
        q: [
            -0.462010631883,
            -2.207203513481,
            0.462010631883,
            2.207203513481,
            -0.462010631883,
            2.207203513481,
        ],
        v3: [0.895158070700, -0.329396903110, 1.445748840111],
        v2: [1.615076585278, -0.594309812858, 0.804236188157],
    },
];

const BRICARD_JOINTS: [&str; 6] = ["j0", "j1", "j2", "j5", "j4", "j3"];

/// Largest |angle error| (rad) and |point error| (m) against BRICARD_REF at
/// every reference time up to `t_end`, as (t, angle, point) per time; `every` = steps
/// between observations (continuous joints are unwrapped at each, so the
/// fastest joint, 14.3 rad/s, must turn < π between them).
fn bricard_errors(overrides: &[&str], t_end: f64, every: u64) -> Vec<(f64, f64, f64)> {
    let sim = simulation("bricard", overrides);
    errors_against(sim, &BRICARD_REF, t_end, every)
}

/// `bricard_errors` for any Bricard simulation and reference table.
fn errors_against(
    mut sim: flexdyn::sim::Simulation,
    reference: &[BricardSample],
    t_end: f64,
    every: u64,
) -> Vec<(f64, f64, f64)> {
    let h = sim.config.step;
    let mut out = Vec::new();
    let mut k = 0u64;
    for BricardSample { t, q, v3, v2 } in reference.iter().filter(|r| r.t <= t_end + 1e-9) {
        let n = (t / h).round() as u64;
        let mut snap = sim.observe(&Controls::NONE).expect("observable");
        while k < n {
            sim.step(&Controls::NONE)
                .unwrap_or_else(|d| panic!("{}", d.message));
            k += 1;
            if k.is_multiple_of(every) || k == n {
                snap = sim.observe(&Controls::NONE).expect("observable");
            }
        }
        assert!((snap.time - t).abs() < 1e-9, "time {} vs {t}", snap.time);
        let mut e_q: f64 = 0.0;
        for (name, reference) in BRICARD_JOINTS.iter().zip(q) {
            let j = snap.joints.iter().find(|j| j.name == *name).expect("joint");
            e_q = e_q.max((j.position - reference).abs());
        }
        let rod3 = snap.links.iter().find(|l| l.name == "rod3").expect("rod3");
        let p3 = rod3.position + rod3.orientation * Vector3::z();
        let e_p = (p3 - Vector3::from(*v3))
            .amax()
            .max((rod3.position - Vector3::from(*v2)).amax());
        out.push((*t, e_q, e_p));
    }
    out
}

/// flexdyn's rk4 at h = 2.5e-5 s (the solver of config/scenes/bricard.yaml
/// at a fine step) through both flat (triangle) passages, t = 0.894 s and
/// 1.855 s, and the rest point at 2.75 s, against the independent
/// reference. Measured largest errors (angles, rad / points, m):
///   h = 5e-5     2.2e-6 / 1.7e-6   (at 2 s)
///   h = 2.5e-5   2.0e-7 / 1.6e-7
///   h = 1.25e-5  1.1e-8 / 8.3e-9
/// (ratios 11 and 19: RK4's fourth order reached from above, so the
/// difference is integration error of flexdyn, not a modelling difference;
/// the reference's own error is 1e-12). Held to 5e-7, 2.5 times the error
/// at this step and 4 times below the error at twice the step. ~4 s.
#[test]
fn bricard_matches_the_independent_reference() {
    for (t, e_q, e_p) in bricard_errors(&["solver.step=2.5e-5"], 2.5, 10) {
        assert!(
            e_q < 5e-7 && e_p < 5e-7,
            "t = {t} s: angle error {e_q:.3e} rad, point error {e_p:.3e} m"
        );
    }
}

/// The full 10 s of the benchmark, with dopri5 at tolerance 1e-12 (steps of
/// 1e-3 s, adaptive inside), against the reference. Measured:
/// ≤ 2e-10 through 2.5 s, 9.1e-10 at 5 s, 1.7e-8 rad / 1.3e-8 m at 10 s (the
/// error grows with the phase error; at tolerance 1e-14: 1.8e-10 at 5 s,
/// 5.0e-9 at 10 s, so flexdyn converges to the reference there too). Held to
/// 3e-9 up to 5 s and 5e-8 at 10 s, 3 times the measured errors. Also runs
/// the scene as shipped (rk4, h = 1e-4 s) to its end: finite throughout,
/// closed, and its energy kept. ~3 s.
#[test]
fn bricard_runs_its_ten_seconds_on_the_reference() {
    let dopri = [
        "solver.integrator=dopri5",
        "solver.tolerance=1e-12",
        "solver.step=1e-3",
    ];
    for (t, e_q, e_p) in bricard_errors(&dopri, 10.0, 1) {
        let tol = if t <= 5.0 { 3e-9 } else { 5e-8 };
        assert!(
            e_q < tol && e_p < tol,
            "t = {t} s: angle error {e_q:.3e} rad, point error {e_p:.3e} m"
        );
    }
    let mut sim = simulation("bricard", &[]);
    // duration: 10.0 in config/scenes/bricard.yaml, rk4 at h = 1e-4 s
    assert_eq!(sim.config.step, 1e-4, "the scene's own step");
    let n = (10.0 / sim.config.step).round() as u64;
    for _ in 0..n {
        sim.step(&Controls::NONE)
            .unwrap_or_else(|d| panic!("{}", d.message));
    }
    let snap = sim.observe(&Controls::NONE).expect("observable");
    assert!((snap.time - 10.0).abs() < 1e-9);
    assert!(snap
        .joints
        .iter()
        .all(|j| j.position.is_finite() && j.velocity.is_finite()));
    assert!(snap.energy.total().is_finite());
    assert!(sim.stats.residual_position_max < 1e-10);
    // The shipped settings keep the benchmark's criterion: measured drift
    // 1.16e-3 J of 29.43 J over 10 s (at the former h = 1e-3 s: 6.9 J
    // within 2.5 s). Held to 5e-3 J.
    let drift = sim.stats.energy_max_drift;
    assert!(
        drift < 5e-3,
        "energy drift {drift:.3e} J at the scene's own settings"
    );
}

/// IFToMM A04 as published (tests/data/bricard_a04.urdf: the cube chain
/// hanging to y = −1, C = (1, −1, 0); config/robots/bricard.urdf is its
/// mirror image in y), printed by
/// `.venv/bin/python tests/data/bricard_reference.py --a04` (the formulation
/// of that script, the geometry mirrored; rtol 1e-10, 1e-12 and 1e-13 agree
/// to 7e-15 rad over the 10 s, energy −29.43 J kept to 3e-14 J). The
/// mechanism falls through its flat passage and comes to rest in the mirror
/// cube configuration (j0 = π, the other joints back at 0) at 2.5 s, then
/// swings back: period 5 s, branch j2 = j0, j4 = −j0, j5 = −j1, j3 = j1.
const BRICARD_A04_REF: [BricardSample; 6] = [
    BricardSample {
        t: 0.5,
        q: [
            0.252528840524,
            -0.201262145609,
            0.252528840524,
            0.201262145609,
            -0.252528840524,
            -0.201262145609,
        ],
        v3: [0.968283679107, -1.224625159435, 0.750146609439],
        v2: [0.774717808040, -0.979815047656, -0.199906158953],
    },
    BricardSample {
        t: 1.0,
        q: [
            1.035028459514,
            -0.480621104176,
            1.035028459514,
            0.480621104176,
            -1.035028459514,
            -0.480621104176,
        ],
        v3: [0.510501461191, -1.649167599393, 0.140123114555],
        v2: [0.274481319267, -0.886707938735, -0.462330002687],
    },
    BricardSample {
        t: 2.0,
        q: [
            2.893328205977,
            -0.198554737799,
            2.893328205977,
            0.198554737799,
            -2.893328205977,
            -0.198554737799,
        ],
        v3: [-0.969340344777, -1.221246894960, 0.754278010775],
        v2: [-0.778135373030, -0.980352683443, -0.197252670620],
    },
    BricardSample {
        t: 2.5,
        q: [
            3.141575838741,
            -0.000016814566,
            3.141575838741,
            0.000016814566,
            -3.141575838741,
            -0.000016814566,
        ],
        v3: [-0.999999999859, -1.000016814707, 0.999983185151],
        v2: [-0.999983185293, -0.999999999859, -0.000016814566],
    },
    BricardSample {
        t: 5.0,
        q: [
            0.000067259960,
            -0.000067255436,
            0.000067259960,
            0.000067255436,
            -0.000067259960,
            -0.000067255436,
        ],
        v3: [0.999999997738, -1.000067257698, 0.999932740041],
        v2: [0.999932742302, -0.999999997738, -0.000067255436],
    },
    BricardSample {
        t: 10.0,
        q: [
            0.000269048883,
            -0.000268976515,
            0.000269048883,
            0.000268976515,
            -0.000269048883,
            -0.000268976515,
        ],
        v3: [0.999999963806, -1.000269012695, 0.999730951121],
        v2: [0.999730987305, -0.999999963826, -0.000268976512],
    },
];

fn bricard_a04(overrides: &[&str]) -> flexdyn::sim::Simulation {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/bricard_a04.yaml");
    simulation_at(&path, overrides)
}

/// A04 as published against its reference over the benchmark's 10 s, with
/// dopri5 at tolerance 1e-12 (the scene's 1e-3 s output steps), and its own
/// criterion: the energy −29.43 J conserved. The mirrored robot starts at
/// +29.43 J and is at j0 = −0.2317 rad at 0.5 s where A04 is at +0.2525, so
/// the mirrored geometry misses this reference by 0.48 rad at once; a loop
/// joint that lost its redundant equation, or a wrong branch (j2 = −j0),
/// misses it by as much. Measured: ≤ 8.7e-13 rad / 8.7e-13 m at every
/// sample to 10 s; held to 1e-10 (the reference is good to 1e-14, the error
/// is dopri5's at tolerance 1e-12 accumulated over 10⁴ output steps).
#[test]
fn bricard_a04_as_published_matches_its_reference() {
    let dopri = ["solver.integrator=dopri5", "solver.tolerance=1e-12"];
    let sim = bricard_a04(&dopri);
    let e0 = sim.stats.energy_initial;
    assert!(
        (e0 - -29.43).abs() < 1e-9,
        "initial energy {e0} J vs −29.43 J"
    );
    for (t, e_q, e_p) in errors_against(sim, &BRICARD_A04_REF, 10.0, 1) {
        println!("A04 t = {t} s: angle error {e_q:.3e} rad, point error {e_p:.3e} m");
        assert!(
            e_q < 1e-10 && e_p < 1e-10,
            "t = {t} s: angle error {e_q:.3e} rad, point error {e_p:.3e} m"
        );
    }
}
