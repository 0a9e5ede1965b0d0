//! A panic inside the run loop (a bug in flexdyn) still ends the run as
//! every other end does: the standard panic hook prints the message and
//! where it happened, then the unwinding is caught ([`guard`]) and every
//! output is finished (the MCAP gets its summary section and indexes, the
//! bag its `metadata.yaml`) and the run summary is written with status
//! `panicked` and exit code 101, Rust's own for a panic.

use std::any::Any;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};

use super::{summary, Clock, RunEnd, RunOutcome};
use crate::output::OutputSink;
use crate::sim::Simulation;

/// `body`'s outcome, or after a panic in it the outcome of a run that
/// panicked at the state `sim` was left in, with every sink finished.
pub fn guard(
    sim: &mut Simulation,
    sinks: &mut [Box<dyn OutputSink>],
    clock: &dyn Clock,
    body: impl FnOnce(&mut Simulation, &mut [Box<dyn OutputSink>]) -> RunOutcome,
) -> RunOutcome {
    let started = clock.now();
    let payload = match catch_unwind(AssertUnwindSafe(|| body(sim, sinks))) {
        Ok(outcome) => return outcome,
        Err(payload) => payload,
    };
    let mut message = format!(
        "the run panicked (a bug in flexdyn, please report it): {}",
        text(&*payload)
    );
    for sink in sinks.iter_mut() {
        let name = sink.health().name;
        match catch_unwind(AssertUnwindSafe(|| sink.finish())) {
            Ok(Ok(())) => {}
            Ok(Err(e)) => message.push_str(&format!("; finishing an output failed: {e}")),
            Err(p) => message.push_str(&format!("; finishing {name} panicked: {}", text(&*p))),
        }
    }
    // The state as the panic left it; if even that cannot be observed,
    // the outputs are finished and the panic goes on (no summary).
    let snap = match catch_unwind(AssertUnwindSafe(|| {
        crate::output::snapshot(&sim.model, &sim.state.dynamics, &sim.commanded, &sim.ws)
    })) {
        Ok(snap) => snap,
        Err(_) => resume_unwind(payload),
    };
    let end = RunEnd::Panicked(message);
    let wall_time = clock.now().saturating_duration_since(started).as_secs_f64();
    let mut summary = summary::summary(sim, &snap, end.status(), wall_time);
    summary.message = end.message();
    RunOutcome {
        summary,
        end,
        warnings: Vec::new(),
    }
}

/// The text a panic was raised with (`panic!("...")` gives `&str` or `String`).
fn text(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(no message)".to_string()
    }
}
