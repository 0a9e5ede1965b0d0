//! The run loop shared by `run --no-ros` and the ROS node: steps the
//! simulation to its duration (or until stopped), hands every output sink a
//! frame when its [`Schedule`] says so, paces to a real-time factor
//! ([`Pacer`]), shows progress, and always ends with a summary and a
//! [`RunEnd`] — completed, diverged, interrupted or an output failed.
//!
//! The loop owns the [`Controls`] the steps are given; its [`Inputs`]
//! change them between steps.

mod clock;
mod end;
mod inputs;
mod pacer;
mod panic;
mod progress;
mod summary;

pub use clock::{after, Clock, WallClock};
pub use end::RunEnd;
pub use inputs::{Gate, Inputs, NoInputs};
pub use pacer::Pacer;
pub use progress::Progress;

use std::sync::atomic::{AtomicBool, Ordering};

use crate::output::summary::{Summary, TimingSummary};
use crate::output::{Frame, OutputSink, RunState, Schedule, SinkError};
use crate::scene::RealtimeFactor;
use crate::sim::{advisor, Controls, Simulation};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    /// Simulated seconds; 0 = until stopped.
    pub duration: f64,
    /// The pace to keep at first (inputs may change it).
    pub realtime_factor: RealtimeFactor,
    /// Simulated seconds per pacing tick: the steps of a tick run back to
    /// back, then the loop waits for the tick's deadline.
    pub tick: f64,
    /// Show progress on stderr (only when it is a terminal).
    pub progress: bool,
}

/// How a run ended: the summary, how and why it ended, and the warnings
/// printed while running.
#[derive(Debug)]
pub struct RunOutcome {
    pub summary: Summary,
    pub end: RunEnd,
    pub warnings: Vec<String>,
}

impl RunOutcome {
    pub fn exit_code(&self) -> i32 {
        self.end.exit_code()
    }
}

/// Run `sim` to the end. `stop` is set by SIGINT/SIGTERM handlers; `clock`
/// is the wall clock to pace against ([`WallClock`] outside tests). A panic
/// in the loop still finishes every sink and gives a summary (see
/// [`panic::guard`]).
pub fn run(
    sim: &mut Simulation,
    options: &RunOptions,
    sinks: &mut [Box<dyn OutputSink>],
    inputs: &mut dyn Inputs,
    stop: &AtomicBool,
    clock: &dyn Clock,
) -> RunOutcome {
    panic::guard(sim, sinks, clock, |sim, sinks| {
        run_loop(sim, options, sinks, inputs, stop, clock)
    })
}

fn run_loop(
    sim: &mut Simulation,
    options: &RunOptions,
    sinks: &mut [Box<dyn OutputSink>],
    inputs: &mut dyn Inputs,
    stop: &AtomicBool,
    clock: &dyn Clock,
) -> RunOutcome {
    let h = sim.config.step;
    // Saturating: a duration beyond u64 steps runs until stopped.
    let total_steps = (options.duration > 0.0).then(|| (options.duration / h).round() as u64);
    let mut controls = Controls::new(&sim.model);
    let mut schedules: Vec<Schedule> = sinks.iter().map(|s| Schedule::new(s.period())).collect();
    let mut pacer = Pacer::new(clock, options.realtime_factor, options.tick);
    let mut progress = Progress::new(options.progress);
    let mut status = summary::initial_status(sim);
    let mut state = RunState::Running;
    let mut last = None;
    let mut warnings = Vec::new();
    let end = loop {
        warn_once_of_rank_deficiency(sim, &mut warnings);
        // Outputs due at the current time (the initial state included).
        let t = sim.time();
        if schedules.iter().any(|s| s.due(t, h)) {
            let snap = match sim.observe(&controls) {
                Ok(snap) => snap,
                Err(d) => break RunEnd::Diverged(d.message),
            };
            pacer.report(clock, t, &mut status);
            status.state = state;
            status.sinks = sinks.iter().map(|s| s.health()).collect();
            status.commands = inputs.command_counts();
            let frame = Frame {
                snapshot: &snap,
                stats: &sim.stats,
                status: &status,
            };
            let mut failed: Option<SinkError> = None;
            for (sink, schedule) in sinks.iter_mut().zip(&mut schedules) {
                if schedule.due(t, h) {
                    if let Err(e) = sink.write(&frame) {
                        failed.get_or_insert(e);
                    }
                    schedule.advance(t, h);
                }
            }
            last = Some(snap);
            if let Some(e) = failed {
                break RunEnd::OutputFailed(e.to_string());
            }
        }
        if total_steps.is_some_and(|n| sim.stats.steps >= n) {
            break RunEnd::Completed;
        }
        if stop.load(Ordering::Relaxed) {
            break RunEnd::Interrupted { time: sim.time() };
        }
        match inputs.poll(t, &mut controls) {
            Gate::Step => state = RunState::Running,
            Gate::SingleStep => state = RunState::Paused,
            Gate::Hold => {
                pacer.hold(clock, stop);
                continue;
            }
            Gate::Reset => {
                sim.reset();
                schedules.iter_mut().for_each(Schedule::restart);
                pacer.restart(clock);
                status.resets += 1;
                state = RunState::Reset;
                continue;
            }
        }
        if let Err(d) = pacer.timed(clock, || sim.step(&controls)) {
            break RunEnd::Diverged(d.message);
        }
        if let Some(target) = inputs.new_realtime_factor() {
            pacer.retarget(clock, target, sim.time(), h);
        }
        pacer.after_step(clock, sim.time(), h, stop);
        progress.show(
            clock.now(),
            sim.time(),
            options.duration,
            pacer.wall_time(clock),
        );
    };
    progress.clear();
    let (snap, end) = match (sim.observe(&controls), last) {
        (Ok(s), _) => (s, end),
        (Err(_), Some(s)) => (s, end),
        // Nothing could be observed: report the state as it is.
        (Err(d), None) => (
            crate::output::snapshot(&sim.model, &sim.state.dynamics, &sim.commanded, &sim.ws),
            RunEnd::Diverged(d.message),
        ),
    };
    pacer.report(clock, sim.time(), &mut status);
    let finish_errors: Vec<String> = sinks
        .iter_mut()
        .filter_map(|s| s.finish().err())
        .map(|e| format!("finishing an output failed: {e}"))
        .collect();
    let mut message = end.message();
    let end = if finish_errors.is_empty() {
        end
    } else {
        let more = finish_errors.join("; ");
        message = Some(match message {
            Some(m) => format!("{m}; {more}"),
            None => more.clone(),
        });
        match end {
            RunEnd::Completed => RunEnd::OutputFailed(more),
            end => end,
        }
    };
    let mut summary = summary::summary(sim, &snap, end.status(), pacer.wall_time(clock));
    summary.message = message;
    summary.timing = Some(TimingSummary {
        realtime_factor_target: pacer.target().get(),
        realtime_factor: status.realtime_factor,
        ticks: status.ticks,
        deadline_misses: status.deadline_misses,
        worst_lateness: status.worst_lateness,
    });
    summary.commands = inputs.command_counts();
    RunOutcome {
        summary,
        end,
        warnings,
    }
}

/// Print the rank-deficiency warning when the simulation first meets a
/// dependent constraint equation (once per run: `warnings` holds only
/// this warning).
fn warn_once_of_rank_deficiency(sim: &Simulation, warnings: &mut Vec<String>) {
    if !warnings.is_empty() {
        return;
    }
    if let Some(r) = &sim.stats.rank_deficiency {
        let w = advisor::rank_deficiency_warning(r);
        eprintln!("flexdyn: warning: {w}");
        warnings.push(w);
    }
}
