//! The run summary JSON (docs/interface.md §5), written atomically.

use serde::Serialize;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

use crate::sim::RunStats;

use super::{CommandCounts, Snapshot};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RunStatus {
    Completed,
    Diverged,
    Interrupted,
    /// An output (the recording, the ROS node) failed and stopped the run.
    OutputFailed,
    /// A panic (a bug) ended the run; `message` has its text.
    Panicked,
}

impl RunStatus {
    pub fn as_str(self) -> &'static str {
        match self {
            RunStatus::Completed => "completed",
            RunStatus::Diverged => "diverged",
            RunStatus::Interrupted => "interrupted",
            RunStatus::OutputFailed => "output_failed",
            RunStatus::Panicked => "panicked",
        }
    }
}

#[derive(Debug, Serialize)]
pub struct JointSummary {
    pub position: f64,
    pub velocity: f64,
    pub effort: f64,
}

#[derive(Debug, Serialize)]
pub struct LinkSummary {
    pub position: [f64; 3],
    /// [x, y, z, w]
    pub orientation: [f64; 4],
}

/// A floating joint's child in the joint frame (docs/interface.md §5).
#[derive(Debug, Serialize)]
pub struct FloatingSummary {
    pub position: [f64; 3],
    /// [x, y, z, w]
    pub orientation: [f64; 4],
    pub linear_velocity: [f64; 3],
    pub angular_velocity: [f64; 3],
}

/// A planar joint's child in its plane (docs/interface.md §5).
#[derive(Debug, Serialize)]
pub struct PlanarSummary {
    pub position: [f64; 2],
    pub angle: f64,
    pub linear_velocity: [f64; 2],
    pub angular_velocity: f64,
}

#[derive(Debug, Serialize)]
pub struct FlexibleLinkSummary {
    pub modal_coordinates: Vec<f64>,
    pub tip_displacement: [f64; 3],
    pub max_tip_displacement: f64,
}

#[derive(Debug, Serialize)]
pub struct ResidualSummary {
    pub position_max: f64,
    pub velocity_max: f64,
    pub position_final: f64,
    pub velocity_final: f64,
}

#[derive(Debug, Serialize)]
pub struct EnergySummary {
    pub initial_total: f64,
    pub final_total: f64,
    pub max_drift: f64,
}

#[derive(Debug, Serialize)]
pub struct SolverSummary {
    pub integrator: String,
    pub step: f64,
    pub stabilization: String,
    pub evaluations: u64,
    pub rank_deficient_evaluations: u64,
    /// Internal steps of adaptive integrators (dopri5): accepted, rejected, smallest.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub internal_steps: Option<InternalSteps>,
    /// Newton statistics of implicit integrators (generalized_alpha).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub newton: Option<NewtonStatistics>,
}

#[derive(Debug, Serialize)]
pub struct NewtonStatistics {
    pub iterations: u64,
    /// Factorisations of the iteration matrix.
    pub factorizations: u64,
    /// Steps retried with a fresh iteration matrix after the old one failed.
    pub retries: u64,
}

#[derive(Debug, Serialize)]
pub struct InternalSteps {
    pub accepted: u64,
    pub rejected: u64,
    pub smallest_step: f64,
}

/// Pacing of the run against the wall clock (a flexdyn extension).
#[derive(Debug, Serialize)]
pub struct TimingSummary {
    /// The realtime factor asked for at the end (0 = as fast as possible).
    pub realtime_factor_target: f64,
    /// Simulated time / wall time since the last change of the target.
    pub realtime_factor: f64,
    /// Pacing ticks (one per publish period of simulated time) so far.
    pub ticks: u64,
    /// Ticks whose steps finished after the tick's deadline.
    pub deadline_misses: u64,
    /// Largest lateness of a tick against its deadline, s.
    pub worst_lateness: f64,
}

#[derive(Debug, Serialize)]
pub struct Summary {
    pub status: RunStatus,
    pub time: f64,
    pub steps: u64,
    pub wall_time: f64,
    pub joints: BTreeMap<String, JointSummary>,
    pub links: BTreeMap<String, LinkSummary>,
    /// Floating joints by name (absent when the robot has none).
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub floating: BTreeMap<String, FloatingSummary>,
    /// Planar joints by name (absent when the robot has none).
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub planar: BTreeMap<String, PlanarSummary>,
    pub flexible_links: BTreeMap<String, FlexibleLinkSummary>,
    pub residuals: ResidualSummary,
    pub energy: EnergySummary,
    pub solver: SolverSummary,
    /// Filled by the runner; absent when the summary is built elsewhere.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub timing: Option<TimingSummary>,
    /// `joint_commands` taken and refused by reason (runs with the ROS node).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub commands: Option<CommandCounts>,
    /// Why the run stopped early (diverged, interrupted, an output failed).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub message: Option<String>,
    pub warnings: Vec<String>,
}

impl Summary {
    pub fn new(
        status: RunStatus,
        snap: &Snapshot,
        stats: &RunStats,
        wall_time: f64,
        solver: SolverSummary,
    ) -> Self {
        let joints = snap
            .joints
            .iter()
            .map(|j| {
                (
                    j.name.clone(),
                    JointSummary {
                        position: j.position,
                        velocity: j.velocity,
                        effort: j.effort,
                    },
                )
            })
            .collect();
        let links = snap
            .links
            .iter()
            .map(|l| {
                let q = l.orientation.coords;
                (
                    l.name.clone(),
                    LinkSummary {
                        position: l.position.into(),
                        orientation: [q[0], q[1], q[2], q[3]],
                    },
                )
            })
            .collect();
        let floating = snap
            .floating
            .iter()
            .map(|f| {
                let q = f.orientation.coords;
                (
                    f.joint.clone(),
                    FloatingSummary {
                        position: f.position.into(),
                        orientation: [q[0], q[1], q[2], q[3]],
                        linear_velocity: f.linear_velocity.into(),
                        angular_velocity: f.angular_velocity.into(),
                    },
                )
            })
            .collect();
        let planar = snap
            .planar
            .iter()
            .map(|p| {
                (
                    p.joint.clone(),
                    PlanarSummary {
                        position: p.position,
                        angle: p.angle,
                        linear_velocity: p.linear_velocity,
                        angular_velocity: p.angular_velocity,
                    },
                )
            })
            .collect();
        let flexible_links = snap
            .deformations
            .iter()
            .zip(&stats.max_tip_displacement)
            .map(|(d, max)| {
                (
                    d.link.clone(),
                    FlexibleLinkSummary {
                        modal_coordinates: d.modal_coordinates.clone(),
                        tip_displacement: d.tip_displacement.into(),
                        max_tip_displacement: *max,
                    },
                )
            })
            .collect();
        Summary {
            status,
            time: snap.time,
            steps: stats.steps,
            wall_time,
            joints,
            links,
            floating,
            planar,
            flexible_links,
            residuals: ResidualSummary {
                position_max: stats.residual_position_max,
                velocity_max: stats.residual_velocity_max,
                position_final: snap.residuals.position_norm,
                velocity_final: snap.residuals.velocity_norm,
            },
            energy: EnergySummary {
                initial_total: stats.energy_initial,
                final_total: snap.energy.total(),
                max_drift: stats.energy_max_drift,
            },
            solver,
            timing: None,
            commands: None,
            message: None,
            warnings: Vec::new(),
        }
    }
}

/// Write `bytes` to `path` so that a reader (or a crash at any moment)
/// sees the previous file or the new one, never a partial one: a temporary
/// file in the same directory, flushed to disk, then renamed over `path`
/// (rename(2) replaces atomically within one file system).
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let temporary = temporary_path(path);
    let written = std::fs::File::create(&temporary).and_then(|mut f| {
        f.write_all(bytes)?;
        f.sync_all()
    });
    match written.and_then(|()| std::fs::rename(&temporary, path)) {
        Ok(()) => Ok(()),
        Err(e) => {
            // Best effort: the temporary file is useless now.
            let _ = std::fs::remove_file(&temporary);
            Err(e)
        }
    }
}

/// `dir/.name.PID.tmp` beside `path` (same directory, so the same file system).
fn temporary_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map_or("summary".into(), |n| n.to_string_lossy().into_owned());
    path.with_file_name(format!(".{name}.{}.tmp", std::process::id()))
}

/// Whether `path` can be written by [`write_atomically`], checked without
/// touching `path` itself (a run that never ends leaves no empty file):
/// a probe temporary file is created in its directory and removed.
pub fn check_atomically_writable(path: &Path) -> std::io::Result<()> {
    if path.is_dir() {
        return Err(std::io::Error::other("is a directory"));
    }
    let probe = temporary_path(path);
    std::fs::File::create(&probe)?;
    std::fs::remove_file(&probe)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atomic_write_replaces_the_whole_file_and_leaves_no_temporary() {
        let dir = std::env::temp_dir().join(format!("flexdyn-atomic-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("s.json");
        check_atomically_writable(&path).unwrap();
        assert!(!path.exists(), "the check must not create the file");
        write_atomically(&path, b"first, longer text").unwrap();
        write_atomically(&path, b"second").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"second");
        let names: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, ["s.json"]);
        let missing = dir.join("no_such_dir").join("s.json");
        assert!(check_atomically_writable(&missing).is_err());
        assert!(write_atomically(&missing, b"x").is_err());
        assert!(check_atomically_writable(&dir).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
