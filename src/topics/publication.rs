//! Frame → messages: the one function the ROS node and the recorder both
//! publish from, so the recording holds exactly what the node sends for the
//! same frame. Each message comes encoded (CDR with its encapsulation
//! header, as DDS and MCAP `cdr` channels carry it) and tagged with its
//! entry of the topic table.

use crate::model::Model;
use crate::msgs::{to_cdr, RosMessage};
use crate::output::{Frame, Schedule};

use super::table::{Delivery, Topic, PUBLISHED};
use super::tube::{Tubes, DEFAULT_STRAIN_SCALE};
use super::{
    clock, constraint_residuals, deformations, diagnostics, joint_states, markers,
    robot_description, status, tf, tf_static, CLOCK, CONSTRAINT_RESIDUALS, DEFORMATIONS,
    DIAGNOSTICS, DIAGNOSTICS_PERIOD, JOINT_STATES, MARKERS, ROBOT_DESCRIPTION, STATUS, TF,
    TF_STATIC,
};

/// One message ready to publish or record.
#[derive(Debug, Clone)]
pub struct Encoded {
    pub topic: &'static Topic,
    /// Simulated time it belongs to (publish and log time), s.
    pub time: f64,
    /// CDR payload with the encapsulation header.
    pub data: Vec<u8>,
}

fn encoded<M: RosMessage>(topic: &'static Topic, time: f64, message: &M) -> Encoded {
    Encoded {
        topic,
        time,
        data: to_cdr(message),
    }
}

/// Messages of every frame: the table's [`Delivery::EveryFrame`] topics.
pub fn messages_per_frame() -> u64 {
    PUBLISHED
        .iter()
        .filter(|t| t.delivery == Delivery::EveryFrame)
        .count() as u64
}

/// Builds the messages of an output's frames, with the diagnostics
/// schedule (every [`DIAGNOSTICS_PERIOD`] of simulated time from t = 0,
/// and again from the first frame after a reset).
pub struct Publication {
    model: Model,
    diagnostics: Schedule,
    /// Resets seen in the frames so far.
    resets: u64,
    /// Before every frame id of `/tf`, `/tf_static` and `markers`.
    frame_prefix: String,
    /// The tube meshes on `markers`.
    tubes: Tubes,
}

impl Publication {
    pub fn new(model: Model) -> Self {
        Publication {
            tubes: Tubes::new(&model, DEFAULT_STRAIN_SCALE),
            model,
            diagnostics: Schedule::new(DIAGNOSTICS_PERIOD),
            resets: 0,
            frame_prefix: String::new(),
        }
    }

    /// The same, with the tubes' colour scale: `strain` drawn red
    /// (docs/interface.md §4, scene key `ros.marker_strain_scale`).
    pub fn with_strain_scale(mut self, strain: f64) -> Self {
        self.tubes.strain_scale = strain;
        self
    }

    /// The same, with `prefix` before every frame id (the `frame_prefix`
    /// parameter, docs/interface.md §4).
    pub fn with_frame_prefix(mut self, prefix: &str) -> Self {
        self.frame_prefix = prefix.to_string();
        self
    }

    fn tf_message(
        &self,
        mut msg: crate::msgs::tf2_msgs::TFMessage,
    ) -> crate::msgs::tf2_msgs::TFMessage {
        super::prefix_frames(&mut msg, &self.frame_prefix);
        msg
    }

    /// The latched messages, at t = 0: `robot_description` (the URDF
    /// without extensions) and `/tf_static`.
    pub fn latched(&self, urdf: &str) -> Vec<Encoded> {
        vec![
            encoded(&ROBOT_DESCRIPTION, 0.0, &robot_description(urdf)),
            encoded(
                &TF_STATIC,
                0.0,
                &self.tf_message(tf_static(&self.model, 0.0)),
            ),
        ]
    }

    fn markers(
        &self,
        snap: &crate::output::Snapshot,
    ) -> crate::msgs::visualization_msgs::MarkerArray {
        let mut msg = markers(snap, &self.tubes);
        for m in &mut msg.markers {
            m.header.frame_id.insert_str(0, &self.frame_prefix);
        }
        msg
    }

    /// Every message of `frame`, in table order; `/diagnostics` when due.
    pub fn frame(&mut self, frame: &Frame) -> Vec<Encoded> {
        let snap = frame.snapshot;
        let t = snap.time;
        if frame.status.resets != self.resets {
            self.resets = frame.status.resets;
            self.diagnostics.restart();
        }
        let mut out = vec![
            encoded(&CLOCK, t, &clock(snap)),
            encoded(&JOINT_STATES, t, &joint_states(snap)),
            encoded(&TF, t, &self.tf_message(tf(&self.model, snap))),
            encoded(&DEFORMATIONS, t, &deformations(snap)),
            encoded(&CONSTRAINT_RESIDUALS, t, &constraint_residuals(frame)),
            encoded(&STATUS, t, &status(frame)),
            encoded(&MARKERS, t, &self.markers(snap)),
        ];
        let h = frame.status.step_size;
        if self.diagnostics.due(t, h) {
            self.diagnostics.advance(t, h);
            out.push(encoded(
                &DIAGNOSTICS,
                t,
                &diagnostics(frame, &self.model.name),
            ));
        }
        out
    }
}
