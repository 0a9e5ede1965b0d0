//! `flexdyn run --no-ros` through the binary (interface.md §1, §5): exit
//! codes 0 / 1 / 3 / 130 and the run summary on every exit path.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::Duration;

fn repo(path: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(path)
        .to_string_lossy()
        .into_owned()
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("flexdyn-cli-run-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

fn flexdyn(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_flexdyn"))
        .args(args)
        .output()
        .expect("the flexdyn binary runs")
}

fn summary(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).expect("summary written");
    serde_json::from_str(&text).expect("summary is JSON")
}

#[test]
fn double_pendulum_run_writes_the_summary_of_the_contract() {
    let s = temp("double.json");
    let out = flexdyn(&[
        "run",
        &repo("config/scenes/double_pendulum.yaml"),
        "--no-ros",
        "--quiet",
        "--duration",
        "0.5",
        "--summary",
        &s.to_string_lossy(),
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let j = summary(&s);
    assert_eq!(j["status"], "completed");
    assert!((j["time"].as_f64().unwrap() - 0.5).abs() < 1e-12);
    assert_eq!(j["steps"], 5000);
    for joint in ["joint1", "joint2"] {
        for key in ["position", "velocity", "effort"] {
            assert!(j["joints"][joint][key].is_number(), "joints.{joint}.{key}");
        }
    }
    assert_eq!(
        j["links"]["link1"]["orientation"].as_array().unwrap().len(),
        4
    );
    assert!(j["residuals"]["position_max"].as_f64().unwrap() < 1e-10);
    // A conservative scene: rk4 at 1e-4 keeps the energy to far better than a mJ.
    assert!(j["energy"]["max_drift"].as_f64().unwrap() < 1e-6);
}

/// Redundant constraints (Bricard's sixth joint) give exactly one warning,
/// printed when met and kept in the summary; a regular mechanism gives none.
#[test]
fn a_rank_deficient_constraint_set_is_warned_of_once() {
    let warned = |scene: &str| {
        let s = temp(&format!("{scene}-rank.json"));
        let out = flexdyn(&[
            "run",
            &repo(&format!("config/scenes/{scene}.yaml")),
            "--no-ros",
            "--no-record",
            "--quiet",
            "--duration",
            "0.2",
            "--summary",
            &s.to_string_lossy(),
        ]);
        assert_eq!(out.status.code(), Some(0), "{scene}");
        let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
        let j = summary(&s);
        let in_summary: Vec<String> = j["warnings"]
            .as_array()
            .expect("warnings")
            .iter()
            .filter_map(|w| w.as_str())
            .filter(|w| w.contains("rank-deficient"))
            .map(str::to_string)
            .collect();
        let printed = stderr.matches("rank-deficient").count();
        assert_eq!(printed, in_summary.len(), "{scene}: {stderr}");
        (
            in_summary,
            j["solver"]["rank_deficient_evaluations"].as_u64(),
        )
    };
    let (w, evaluations) = warned("bricard");
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].contains("at the initial state") && w[0].contains("1 dependent equation"),
        "{}",
        w[0]
    );
    assert!(evaluations.unwrap() > 100, "{evaluations:?}");
    let (w, evaluations) = warned("double_pendulum");
    assert!(w.is_empty(), "{w:?}");
    assert_eq!(evaluations, Some(0));
}

#[test]
fn embedded_default_scene_runs_without_arguments() {
    let s = temp("default.json");
    let out = flexdyn(&[
        "run",
        "--no-ros",
        "--quiet",
        "--duration",
        "0.02",
        "--summary",
        &s.to_string_lossy(),
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let j = summary(&s);
    assert_eq!(j["status"], "completed");
    assert!(j["flexible_links"]["upper_arm"]["modal_coordinates"].is_array());
}

#[test]
fn a_step_above_the_stability_limit_diverges_with_exit_3_and_a_summary() {
    let s = temp("diverged.json");
    let out = flexdyn(&[
        "run",
        &repo("config/scenes/flexible_pendulum.yaml"),
        "--no-ros",
        "--quiet",
        "--set",
        "solver.step=1e-2",
        "--summary",
        &s.to_string_lossy(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    assert!(stderr.contains("stability limit"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    let j = summary(&s);
    assert_eq!(j["status"], "diverged");
    let message = j["message"].as_str().unwrap();
    assert!(
        message.contains("at t = ") && message.contains("step"),
        "{message}"
    );
}

/// An implicit step Newton cannot converge at is a simulation failure too.
#[test]
fn a_newton_failure_of_generalized_alpha_is_exit_3_with_a_summary() {
    let s = temp("newton_failed.json");
    let out = flexdyn(&[
        "run",
        &repo("config/scenes/double_pendulum.yaml"),
        "--no-ros",
        "--no-record",
        "--quiet",
        "--set",
        "solver.integrator=generalized_alpha",
        "--set",
        "solver.step=0.5",
        "--summary",
        &s.to_string_lossy(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    assert!(stderr.contains("Newton failed"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    let j = summary(&s);
    assert_eq!(j["status"], "diverged");
    assert!(j["solver"]["newton"]["iterations"].as_u64().unwrap() > 0);
}

#[test]
fn bad_override_is_exit_1() {
    let out = flexdyn(&[
        "run",
        &repo("config/scenes/double_pendulum.yaml"),
        "--no-ros",
        "--set",
        "solver.stepsize=1",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("stepsize"));
}

#[test]
fn sigint_and_sigterm_stop_cleanly_with_exit_130_and_a_summary() {
    for signal in ["INT", "TERM"] {
        let s = temp(&format!("signal-{signal}.json"));
        let child = Command::new(env!("CARGO_BIN_EXE_flexdyn"))
            .args([
                "run",
                &repo("config/scenes/double_pendulum.yaml"),
                "--no-ros",
                "--quiet",
                "--duration",
                "1000",
                "--summary",
                &s.to_string_lossy(),
            ])
            .stderr(Stdio::piped())
            .spawn()
            .expect("spawns");
        std::thread::sleep(Duration::from_millis(700));
        let status = Command::new("kill")
            .args([&format!("-{signal}"), &child.id().to_string()])
            .status()
            .expect("kill runs");
        assert!(status.success());
        let out = child.wait_with_output().expect("exits");
        assert_eq!(
            out.status.code(),
            Some(130),
            "SIG{signal}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let j = summary(&s);
        assert_eq!(j["status"], "interrupted");
        assert!(j["time"].as_f64().unwrap() > 0.0);
    }
}
