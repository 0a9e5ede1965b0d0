//! `flexdyn check` and `flexdyn modes` through the binary (docs/interface.md §1):
//! exit codes, output on stdout, errors on stderr without panics.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn flexdyn(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_flexdyn"))
        .args(args)
        .output()
        .expect("the flexdyn binary runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// `flexdyn check FILE` fails with exit 1 and `flexdyn: error: FILE: ...`
/// naming every one of `parts` on stderr, and no panic.
fn check_rejects(name: &str, parts: &[&str]) {
    let path = repo("tests/data/bad").join(name);
    let out = flexdyn(&["check", &path.to_string_lossy()]);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{name}: {stderr}");
    assert!(stderr.starts_with("flexdyn: error: "), "{stderr}");
    assert!(stderr.contains(name), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(!stderr.contains("backtrace"), "{stderr}");
    for part in parts {
        assert!(stderr.contains(part), "expected {part:?} in: {stderr}");
    }
    assert!(out.stdout.is_empty(), "{}", text(&out.stdout));
}

macro_rules! check_rejects {
    ($($test:ident: $file:literal => [$($part:literal),* $(,)?];)*) => {
        $(
            #[test]
            fn $test() {
                check_rejects($file, &[$($part),*]);
            }
        )*
    };
}

check_rejects! {
    malformed_xml: "malformed_xml.urdf" => ["line 18"];
    flexible_missing_link: "flexible_missing_link.urdf" => ["<flexible link=\"arn\">"];
    joint_missing_link: "joint_missing_link.urdf" => ["<joint name=\"shoulder\">"];
    zero_youngs_modulus: "zero_youngs_modulus.urdf" => ["youngs_modulus"];
    negative_density: "negative_density.urdf" => ["density"];
    zero_length: "zero_length.urdf" => ["length"];
    negative_section_size: "negative_section_width.urdf" => ["width"];
    tube_radii: "tube_inner_radius_too_large.urdf" => ["inner_radius"];
    zero_elements: "zero_elements.urdf" => ["elements"];
    unknown_section_shape: "unknown_section_shape.urdf" => ["hexagon"];
    unknown_reference: "unknown_reference.urdf" => ["pinned"];
    joint_off_beam: "joint_off_beam.urdf" => ["<joint name=\"elbow\">", "off the beam"];
    cycle: "cycle.urdf" => ["cycle"];
    two_parents: "two_parents.urdf" => ["two parents"];
    duplicate_link: "duplicate_link.urdf" => ["duplicate link name 'a'"];
    duplicate_joint: "duplicate_joint.urdf" => ["duplicate joint name 'j1'"];
    unknown_yaml_key: "unknown_key.yaml" => ["stepsize", "line 5"];
    wrong_yaml_type: "wrong_type.yaml" => ["duration", "line 2"];
    missing_robot_file: "missing_robot.yaml" => ["no_such_robot.urdf"];
    drive_on_missing_joint: "drive_missing_joint.yaml" => ["drives.elbow", "'elbow'"];
    floating_start_on_fixed_joint: "floating_initial_on_fixed.yaml" => ["initial.floating.j2", "not floating"];
    missing_file: "no_such_file.urdf" => ["cannot read"];
}

/// Needs `modal::reduce_beam`: its message (after the element) must name the modes.
#[test]
fn too_many_modes() {
    let element = "<flexible link=\"arm\"> (line 11): ";
    check_rejects("too_many_modes.urdf", &[element]);
    let path = repo("tests/data/bad/too_many_modes.urdf");
    let stderr = text(&flexdyn(&["check", &path.to_string_lossy()]).stderr);
    let what = stderr.split_once(element).map_or("", |(_, w)| w);
    assert!(
        what.contains("mode"),
        "expected the modes named in: {stderr}"
    );
}

#[test]
fn check_prints_the_model_summary() {
    let scene = repo("config/scenes/double_pendulum.yaml");
    let out = flexdyn(&["check", &scene.to_string_lossy()]);
    let stdout = text(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    for part in [
        "model 'double_pendulum'",
        "bodies: 2",
        "link1",
        "rigid",
        "coordinates: 12",
        "constraint equations: 10",
        "joint2",
        "effects: [gravity]",
        "solver: rk4",
        "stabilization: projection",
        "warnings: 0",
    ] {
        assert!(stdout.contains(part), "expected {part:?} in:\n{stdout}");
    }
}

#[test]
fn check_shows_loop_joints_and_overrides() {
    let scene = repo("config/scenes/four_bar.yaml");
    let out = flexdyn(&[
        "check",
        &scene.to_string_lossy(),
        "--set",
        "solver.integrator=dopri5",
        "--set",
        "effects=[gravity, joint_damping]",
    ]);
    let stdout = text(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(stdout.contains("coupler_rocker"), "{stdout}");
    assert!(stdout.contains("(loop)"), "{stdout}");
    assert!(stdout.contains("constraint equations: 20"), "{stdout}");
    assert!(stdout.contains("solver: dopri5"), "{stdout}");
    assert!(
        stdout.contains("effects: [gravity, joint_damping]"),
        "{stdout}"
    );
}

#[test]
fn check_rejects_an_override_of_an_unknown_key() {
    let scene = repo("config/scenes/four_bar.yaml");
    let out = flexdyn(&["check", &scene.to_string_lossy(), "--set", "solver.stepp=1"]);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("stepp"), "{stderr}");
}

/// Issue 16 item 2: the work of one projection is bounded (at most 1000
/// Gauss–Newton iterations), so a scene cannot ask for 4e9 of them.
#[test]
fn check_bounds_the_projection_iterations() {
    let scene = repo("config/scenes/four_bar.yaml");
    let scene = scene.to_string_lossy();
    for (value, code) in [("1000", 0), ("1001", 1), ("4000000000", 1), ("0", 1)] {
        let set = format!("solver.projection.max_iterations={value}");
        let out = flexdyn(&["check", &scene, "--set", &set]);
        let stderr = text(&out.stderr);
        assert_eq!(out.status.code(), Some(code), "{value}: {stderr}");
        if code == 1 {
            assert!(
                stderr.contains("solver.projection.max_iterations"),
                "{stderr}"
            );
        }
    }
}

#[test]
fn usage_errors_exit_1_and_help_exits_0() {
    assert_eq!(flexdyn(&[]).status.code(), Some(1));
    assert_eq!(flexdyn(&["frobnicate"]).status.code(), Some(1));
    let help = flexdyn(&["--help"]);
    assert_eq!(help.status.code(), Some(0));
    assert!(text(&help.stdout).contains("check"));
}

#[test]
fn modes_json_of_a_rigid_model_has_no_links() {
    let robot = repo("config/robots/double_pendulum.urdf");
    let out = flexdyn(&["modes", &robot.to_string_lossy(), "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    assert_eq!(json["links"], serde_json::json!([]));
}

/// Needs `modal::reduce_beam`. docs/interface.md §5 shape.
#[test]
fn modes_json_of_the_flexible_pendulum() {
    let scene = repo("config/scenes/flexible_pendulum.yaml");
    let out = flexdyn(&["modes", &scene.to_string_lossy(), "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    let link = &json["links"][0];
    assert_eq!(link["link"], "beam");
    assert_eq!(link["reference"], "clamped");
    let mass = link["mass"].as_f64().expect("mass is a number");
    assert!(
        (mass - 7850.0 * 0.02 * 0.02 * 1.0).abs() < 1e-6 * mass,
        "{mass}"
    );
    let f: Vec<f64> = link["frequencies_hz"]
        .as_array()
        .expect("frequencies_hz is an array")
        .iter()
        .filter_map(serde_json::Value::as_f64)
        .collect();
    assert_eq!(f.len(), 4);
    assert!(f.windows(2).all(|w| w[0] > 0.0 && w[0] <= w[1]), "{f:?}");
}

/// Needs `modal::reduce_beam`: every example scene passes `check`.
#[test]
fn every_example_scene_checks() {
    let dir = repo("config/scenes");
    let mut scenes: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("config/scenes exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    scenes.sort();
    assert!(scenes.len() >= 6, "{scenes:?}");
    for scene in scenes {
        let out = flexdyn(&["check", &scene.to_string_lossy()]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}: {}",
            scene.display(),
            text(&out.stderr)
        );
    }
}

/// `check` prints the explicit step limits of a flexible scene, and the one
/// it prints is the one `run` warns about: rk4 just above it is warned of,
/// just below it is not. A rigid scene has no modal stiffness: no limit.
#[test]
fn check_prints_the_explicit_step_limit_that_run_uses() {
    let scene = repo("config/scenes/flexible_pendulum.yaml");
    let scene = scene.to_string_lossy();
    let out = text(&flexdyn(&["check", &scene]).stdout);
    let limit: f64 = out
        .split("rk4 ")
        .nth(1)
        .and_then(|rest| rest.split(' ').next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no rk4 step limit in:\n{out}"));
    let warned = |h: f64| {
        let step = format!("solver.step={h:e}");
        let out = flexdyn(&[
            "run",
            &scene,
            "--no-ros",
            "--no-record",
            "--quiet",
            "--duration",
            "0.01",
            "--set",
            &step,
        ]);
        text(&out.stderr).contains("stability limit")
    };
    assert!(warned(1.02 * limit) && !warned(0.98 * limit));
    let rigid = repo("config/scenes/double_pendulum.yaml");
    let out = text(&flexdyn(&["check", &rigid.to_string_lossy()]).stdout);
    assert!(!out.contains("step limits"), "{out}");
}
