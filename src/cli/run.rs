//! `flexdyn run [SCENE] [--no-ros] [--duration T] [--summary FILE] [--set K=V]... [--quiet]`
//! (docs/interface.md §1): build the model, assemble the initial state, simulate,
//! write the run summary (§5) on every exit path. Exit 0 completed, 1 bad
//! input, 3 the simulation failed, 4 an output failed while running, 130
//! interrupted (SIGINT/SIGTERM): `crate::error::exit`.

use std::path::Path;

use super::{record, signals, RunArgs};
use crate::error::{Error, Result};
use crate::load::{self, Loaded};
use crate::output::summary::{self, Summary};
use crate::output::OutputSink;
use crate::ros;
use crate::run::{self, NoInputs, RunOptions, WallClock};
use crate::scene::{check_node_identity, check_step, RealtimeFactor};
use crate::sim::{advisor, Simulation};

/// Run the command; returns the process exit code of a run that started.
pub(super) fn run(args: &RunArgs) -> Result<i32> {
    let mut loaded = load_scene(args, &args.set)?;
    let ros_setup = if args.no_ros {
        None
    } else {
        let ros_args = ros::RosArgs::parse(&args.ros_args)?;
        let settings = &loaded.scene.ros;
        let identity =
            ros::NodeIdentity::resolve(&ros_args, &settings.node_name, &settings.namespace);
        if ros_args.node_name.is_some() || ros_args.namespace.is_some() {
            check_node_identity(&identity.name, &identity.namespace).map_err(|(key, m)| {
                let remap = if key == "node_name" { "__node" } else { "__ns" };
                Error::input(Path::new("--ros-args"), format!("-r {remap}"), m)
            })?;
        }
        let params = ros_args.parameters(&identity.name, &identity.fully_qualified())?;
        ros::apply_parameters(&mut loaded.scene, &params, Path::new("--ros-args"))?;
        Some((ros_args, identity))
    };
    let duration = args.duration.unwrap_or(loaded.scene.duration);
    if !(duration >= 0.0 && duration.is_finite()) {
        return Err(Error::Usage(format!(
            "--duration must be ≥ 0 s, got {duration}"
        )));
    }
    // The scene as run: the node reports its `duration` parameter from here.
    loaded.scene.duration = duration;
    // Channels named as the node publishes (without ROS: in the scene's namespace).
    let record_options = record::options(&args.record, &loaded, |name| match &ros_setup {
        Some((ros_args, identity)) => ros_args.resolve(name, &identity.namespace, &identity.name),
        None => ros::expand_name(
            name,
            &loaded.scene.ros.namespace,
            &loaded.scene.ros.node_name,
        ),
    })?;
    // The step against what it is stepped over: a step longer than the
    // duration or an output period, or one that would take more than
    // scene::MAX_STEPS steps for either, is exit 1 naming solver.step.
    let publish_period = 1.0 / loaded.scene.ros.publish_rate;
    let mut periods = Vec::new();
    if ros_setup.is_some() {
        periods.push(("ros.publish_rate", publish_period));
    }
    if record_options.is_some() {
        periods.push(("record.rate", 1.0 / loaded.scene.record.rate));
    }
    check_step(loaded.scene.solver.step, duration, &periods)
        .map_err(|e| e.in_file(loaded.scene_file()))?;
    if let Some(path) = &args.summary {
        check_writable(path)?;
    }
    let say = |m: &str| {
        if !args.quiet {
            eprintln!("flexdyn: {m}");
        }
    };
    let flexible: Vec<_> = loaded
        .flexible_links
        .iter()
        .map(|f| (f.link.as_str(), &f.body))
        .collect();
    let mut warnings = loaded.warnings.clone();
    warnings.extend(advisor::startup_warnings(&loaded.model, &flexible));
    for w in &warnings {
        eprintln!("flexdyn: warning: {w}");
    }
    let config = loaded.scene.solver.config();
    let mut sim = Simulation::new(loaded.model.clone(), config, &loaded.initial_conditions())
        .map_err(|m| Error::input(loaded.scene_file(), "initial", m.to_string()))?;
    for w in &sim.initial_warnings {
        eprintln!("flexdyn: warning: {w}");
    }
    warnings.extend(sim.initial_warnings.iter().cloned());
    if let Some(e) = sim.stability_estimate().filter(|e| e.exceeded) {
        eprintln!("flexdyn: warning: {}", e.message);
        warnings.push(e.message);
    }
    let mut sinks: Vec<Box<dyn OutputSink>> = Vec::new();
    let mut drops = None;
    if let Some(options) = &record_options {
        let recorder = record::start(&args.record, options, &loaded)?;
        say(&format!("recording to {}", options.mcap_path().display()));
        drops = Some(recorder.drops());
        sinks.push(Box::new(recorder));
    }
    let stop = signals::install()?;
    // Unpaced without ROS; with it, the loop ticks at the publish rate.
    let mut options = RunOptions {
        duration,
        realtime_factor: RealtimeFactor::AS_FAST_AS_POSSIBLE,
        tick: publish_period,
        progress: !args.quiet,
    };
    let mut outcome = match &ros_setup {
        None => run::run(
            &mut sim,
            &options,
            &mut sinks,
            &mut NoInputs,
            &stop,
            &WallClock,
        ),
        Some((ros_args, identity)) => {
            let started = ros::start(&loaded, identity, ros_args)?;
            say(&format!(
                "ROS 2 node {} on domain {} ({:?} discovery), publishing at {} Hz, real-time factor {}",
                identity.fully_qualified(),
                started.domain_id,
                started.range,
                loaded.scene.ros.publish_rate,
                loaded.scene.ros.realtime_factor
            ));
            options.realtime_factor = RealtimeFactor::new(loaded.scene.ros.realtime_factor)
                .map_err(|e| {
                    Error::input(loaded.scene_file(), "ros.realtime_factor", e.to_string())
                })?;
            sinks.push(Box::new(started.sink));
            let mut inputs = started.inputs;
            run::run(
                &mut sim,
                &options,
                &mut sinks,
                &mut inputs,
                &stop,
                &WallClock,
            )
        }
    };
    warnings.append(&mut outcome.warnings);
    let found = advisor::run_warnings(&sim.model, &sim.stats);
    for w in &found {
        eprintln!("flexdyn: warning: {w}");
    }
    warnings.extend(found);
    outcome.summary.warnings = warnings;
    if let Some(n) = drops.map(|d| d.frames()).filter(|&n| n > 0) {
        eprintln!(
            "flexdyn: warning: the recorder dropped {n} frames (the writer could not keep up)"
        );
    }
    report(&loaded, &outcome.summary, args.quiet);
    if let Some(path) = &args.summary {
        write_summary(path, &outcome.summary)?;
    }
    Ok(outcome.exit_code())
}

fn load_scene(args: &RunArgs, set: &[String]) -> Result<Loaded> {
    match &args.scene {
        Some(path) => load::load_file(path, set),
        None => load::embedded_default(set),
    }
}

fn report(loaded: &Loaded, summary: &Summary, quiet: bool) {
    if let Some(m) = &summary.message {
        eprintln!("flexdyn: {}: {m}", loaded.scene_file().display());
    }
    if !quiet || summary.message.is_some() {
        eprintln!(
            "flexdyn: {} at t = {:.6} s after {} steps in {:.3} s wall time (max constraint residual {:.2e})",
            summary.status.as_str(),
            summary.time, summary.steps, summary.wall_time, summary.residuals.position_max
        );
    }
}

/// Fail before the run, not after it, when the summary cannot be written
/// (without creating it: it appears only when the run has ended).
fn check_writable(path: &Path) -> Result<()> {
    summary::check_atomically_writable(path).map_err(|e| {
        Error::input(
            path,
            "--summary",
            format!("cannot write the run summary: {e}"),
        )
    })
}

/// Atomically: a crash while writing leaves the previous summary or this one.
fn write_summary(path: &Path, summary: &Summary) -> Result<()> {
    let text = serde_json::to_string_pretty(summary)
        .map_err(|e| Error::input(path, "--summary", format!("cannot encode the summary: {e}")))?;
    summary::write_atomically(path, (text + "\n").as_bytes())
        .map_err(|e| Error::input(path, "--summary", format!("cannot write: {e}")))
}
