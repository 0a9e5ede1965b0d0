//! The run loop shared by `run --no-ros` and the ROS node: steps the
//! simulation to its duration (or until stopped), feeds every output sink at
//! its own rate, paces to a real-time factor against absolute deadlines (the
//! factor may change while running), and always ends with a summary —
//! completed, diverged or interrupted.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use crate::integrate::Method;
use crate::output::summary::{
    InternalSteps, NewtonStatistics, RunStatus as SummaryStatus, SolverSummary, Summary,
    TimingSummary,
};
use crate::output::{Frame, OutputSink, RunStatus, Snapshot};
use crate::sim::{advisor, Simulation};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    /// Simulated seconds; 0 = until stopped.
    pub duration: f64,
    /// Simulated seconds per wall second to keep at first (inputs may change
    /// it); 0 = as fast as possible.
    pub realtime_factor: f64,
    /// Show progress on stderr (only when it is a terminal).
    pub progress: bool,
}

/// How a run ended: the summary, the process exit code and, for early ends, why.
#[derive(Debug)]
pub struct RunOutcome {
    pub summary: Summary,
    pub exit_code: i32,
    /// Warnings printed while running (for the summary).
    pub warnings: Vec<String>,
}

struct Pacing {
    /// Wall time the run started (moved on by pauses and resets).
    start: Instant,
    /// Deadlines count from here: the wall instant and simulated time at
    /// which `target` began (the start, a reset or a new target).
    origin: (Instant, f64),
    /// Simulated seconds per wall second to keep; 0 = as fast as possible.
    target: f64,
    /// Wall time at the last output, and the step count then.
    last_output: (Instant, u64),
    status: RunStatus,
}

/// What the run loop does next, as an input source decides between steps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Gate {
    /// Take one step.
    Step,
    /// Paused: take no step now (pacing deadlines move with the pause).
    Hold,
    /// Back to the initial state, then go on.
    Reset,
}

/// Inputs applied between steps (the ROS node's commanded efforts, pause,
/// single step, reset).
pub trait Inputs {
    /// Apply pending inputs to `sim` and say what to do next.
    fn poll(&mut self, sim: &mut Simulation) -> Gate;

    /// A real-time factor to keep from now on, when one was asked for since
    /// the last call.
    fn new_realtime_factor(&mut self) -> Option<f64> {
        None
    }
}

/// No inputs: always step.
struct NoInputs;

impl Inputs for NoInputs {
    fn poll(&mut self, _: &mut Simulation) -> Gate {
        Gate::Step
    }
}

/// How long a paused loop sleeps between polls of its inputs.
const HOLD_POLL: Duration = Duration::from_millis(2);

/// Run `sim` to the end. `stop` is set by SIGINT/SIGTERM handlers.
pub fn run(
    sim: &mut Simulation,
    options: &RunOptions,
    sinks: &mut [Box<dyn OutputSink>],
    stop: &AtomicBool,
) -> RunOutcome {
    run_with_inputs(sim, options, sinks, &mut NoInputs, stop)
}

/// [`run`] with `inputs` polled before every step.
pub fn run_with_inputs(
    sim: &mut Simulation,
    options: &RunOptions,
    sinks: &mut [Box<dyn OutputSink>],
    inputs: &mut dyn Inputs,
    stop: &AtomicBool,
) -> RunOutcome {
    let h = sim.config.step;
    let total_steps = (options.duration > 0.0).then(|| (options.duration / h).round() as u64);
    let progress = options.progress && std::io::stderr().is_terminal();
    let now = Instant::now();
    let mut pacing = Pacing {
        start: now,
        origin: (now, 0.0),
        target: options.realtime_factor,
        last_output: (now, 0),
        status: RunStatus {
            integrator: sim.config.method.as_str(),
            stabilization: stabilization_name(sim),
            step_size: h,
            realtime_factor: 0.0,
            step_wall_time: 0.0,
            deadline_misses: 0,
            worst_lateness: 0.0,
        },
    };
    let mut next_output: Vec<f64> = sinks.iter().map(|_| 0.0).collect();
    let mut last = None;
    let mut end: (SummaryStatus, Option<String>, i32) = (SummaryStatus::Completed, None, 0);
    let mut last_progress = Instant::now();
    let mut warnings = Vec::new();
    loop {
        warn_once_of_rank_deficiency(sim, &mut warnings);
        // Outputs due at the current time (the initial state included).
        let t = sim.time();
        let due: Vec<usize> = (0..sinks.len())
            .filter(|&i| t >= next_output[i] - 0.5 * h)
            .collect();
        if !due.is_empty() {
            match sim.observe() {
                Ok(snap) => {
                    update_status(&mut pacing, sim);
                    let frame = Frame {
                        snapshot: &snap,
                        stats: &sim.stats,
                        status: &pacing.status,
                    };
                    for &i in &due {
                        if let Err(e) = sinks[i].write(&frame) {
                            end = (
                                SummaryStatus::Interrupted,
                                Some(format!("output stopped the run: {e}")),
                                1,
                            );
                        }
                        while next_output[i] <= t + 0.5 * h {
                            next_output[i] += sinks[i].period();
                        }
                    }
                    last = Some(snap);
                }
                Err(d) => {
                    end = (SummaryStatus::Diverged, Some(d.message), 3);
                    break;
                }
            }
            if end.2 != 0 {
                break;
            }
        }
        if total_steps.is_some_and(|n| sim.stats.steps >= n) {
            break;
        }
        if stop.load(Ordering::Relaxed) {
            end = (
                SummaryStatus::Interrupted,
                Some(format!("interrupted at t = {:.6} s", sim.time())),
                130,
            );
            break;
        }
        match inputs.poll(sim) {
            Gate::Step => {}
            Gate::Hold => {
                let held = Instant::now();
                std::thread::sleep(HOLD_POLL);
                let paused = held.elapsed();
                pacing.start += paused;
                pacing.origin.0 += paused;
                continue;
            }
            Gate::Reset => {
                sim.reset();
                next_output.fill(0.0);
                pacing.start = Instant::now();
                pacing.origin = (pacing.start, 0.0);
                pacing.last_output = (pacing.start, 0);
                continue;
            }
        }
        if let Err(d) = sim.step() {
            end = (SummaryStatus::Diverged, Some(d.message), 3);
            break;
        }
        if let Some(target) = inputs.new_realtime_factor() {
            pacing.target = target;
            pacing.origin = (Instant::now(), sim.time());
        }
        pace(&mut pacing, sim);
        if progress && last_progress.elapsed() > Duration::from_millis(500) {
            last_progress = Instant::now();
            show_progress(sim, options.duration, &pacing);
        }
    }
    if progress {
        eprint!("\r\x1b[2K");
    }
    let snap = match (sim.observe(), last) {
        (Ok(s), _) => s,
        (Err(_), Some(s)) => s,
        (Err(d), None) => {
            end = (SummaryStatus::Diverged, Some(d.message), 3);
            // Nothing could be observed: report the state as it is.
            crate::output::snapshot(&sim.model, &sim.state, &sim.ws)
        }
    };
    update_status(&mut pacing, sim);
    for sink in sinks.iter_mut() {
        if let Err(e) = sink.finish() {
            let msg = format!("finishing an output failed: {e}");
            end.1 = Some(end.1.map_or(msg.clone(), |m| format!("{m}; {msg}")));
            if end.2 == 0 {
                end.2 = 1;
            }
        }
    }
    let mut summary = summary(sim, &snap, end.0, pacing.start.elapsed().as_secs_f64());
    summary.message = end.1;
    summary.timing = Some(TimingSummary {
        realtime_factor_target: pacing.target,
        realtime_factor: pacing.status.realtime_factor,
        deadline_misses: pacing.status.deadline_misses,
        worst_lateness: pacing.status.worst_lateness,
    });
    RunOutcome {
        summary,
        exit_code: end.2,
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

fn stabilization_name(sim: &Simulation) -> &'static str {
    match sim.config.stabilization {
        crate::dynamics::Stabilization::None => "none",
        crate::dynamics::Stabilization::Baumgarte { .. } => "baumgarte",
        crate::dynamics::Stabilization::Projection { .. } => "projection",
    }
}

/// The measured real-time factor counts from the pacing origin, so it shows
/// a new target at once rather than averaged with the old one.
fn update_status(p: &mut Pacing, sim: &Simulation) {
    let wall = p.origin.0.elapsed().as_secs_f64();
    let simulated = sim.time() - p.origin.1;
    p.status.realtime_factor = if wall > 0.0 { simulated / wall } else { 0.0 };
    let steps = sim.stats.steps - p.last_output.1;
    if steps > 0 {
        p.status.step_wall_time = p.last_output.0.elapsed().as_secs_f64() / steps as f64;
    }
    p.last_output = (Instant::now(), sim.stats.steps);
}

/// Sleep until the absolute deadline of the current simulated time
/// (origin + (t − t_origin) / rtf), so sleeps never accumulate drift; a step
/// finished after its deadline is a miss.
fn pace(p: &mut Pacing, sim: &Simulation) {
    let realtime_factor = p.target;
    if realtime_factor <= 0.0 {
        return;
    }
    let (origin, t0) = p.origin;
    let deadline = origin + Duration::from_secs_f64((sim.time() - t0) / realtime_factor);
    let now = Instant::now();
    if now > deadline {
        let late = (now - deadline).as_secs_f64();
        if late > sim.config.step / realtime_factor {
            p.status.deadline_misses += 1;
        }
        p.status.worst_lateness = p.status.worst_lateness.max(late);
    } else {
        std::thread::sleep(deadline - now);
    }
}

fn show_progress(sim: &Simulation, duration: f64, p: &Pacing) {
    let wall = p.start.elapsed().as_secs_f64();
    let rtf = sim.time() / wall.max(1e-9);
    if duration > 0.0 {
        let eta = (duration - sim.time()).max(0.0) / rtf.max(1e-12);
        eprint!(
            "\r\x1b[2Kt = {:.3} / {:.3} s   real-time factor {:.2}   ETA {:.1} s",
            sim.time(),
            duration,
            rtf,
            eta
        );
    } else {
        eprint!(
            "\r\x1b[2Kt = {:.3} s   real-time factor {:.2}",
            sim.time(),
            rtf
        );
    }
}

fn summary(sim: &Simulation, snap: &Snapshot, status: SummaryStatus, wall_time: f64) -> Summary {
    let counters = sim.integrator_counters();
    let solver = SolverSummary {
        integrator: sim.config.method.as_str().into(),
        step: sim.config.step,
        stabilization: stabilization_name(sim).into(),
        evaluations: sim.ws.evaluations,
        rank_deficient_evaluations: sim.ws.rank_deficient_evaluations,
        internal_steps: matches!(sim.config.method, Method::Dopri5 { .. }).then(|| InternalSteps {
            accepted: counters.accepted,
            rejected: counters.rejected,
            smallest_step: counters.smallest_step,
        }),
        newton: matches!(sim.config.method, Method::GeneralizedAlpha { .. }).then(|| {
            NewtonStatistics {
                iterations: counters.newton_iterations,
                factorizations: counters.factorizations,
                retries: counters.rejected,
            }
        }),
    };
    Summary::new(status, snap, &sim.stats, wall_time, solver)
}
