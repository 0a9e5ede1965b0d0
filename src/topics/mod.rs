//! The topic layer (docs/interface.md §4): pure functions from a run's output
//! (`Frame`, `Snapshot`, `Model`) to the ROS 2 message of every published
//! topic, the table of topic names, types, QoS and delivery that the ROS
//! node and the MCAP recorder share, and [`Publication`], the frame →
//! messages step both of them publish from. Nothing here does I/O; stamps
//! are simulation time.
//!
//! Frame conventions (REP 105 / `robot_state_publisher` habit): link frames
//! are named after their links; `/tf` follows the URDF tree, parent link →
//! child link per tree joint (the ground link, the URDF `world` link or else
//! the root link, sits at the world origin); `/tf_static` gives the links rigidly attached by a
//! fixed tree joint to a rigid parent (or the ground), relative to that
//! parent, and `world → ground` (identity) when the ground link is not itself
//! called `world`. A link on `/tf_static` is not on `/tf`, so every frame has
//! exactly one parent.

mod deformation;
mod description;
mod diagnostics;
mod frames;
mod health;
mod joints;
mod publication;
mod table;
mod time;
mod tube;

pub use deformation::{deformations, markers, BEAM_MARKER_NS};
pub use description::robot_description;
pub use diagnostics::{diagnostics, DIAGNOSTICS_PERIOD, RESIDUAL_WARN};
pub use frames::{prefix_frames, static_links, tf, tf_static, WORLD_FRAME};
pub use health::{constraint_residuals, status};
pub use joints::{clock, joint_states};
pub use publication::{messages_per_frame, Encoded, Publication};
pub use table::{
    Delivery, Durability, Qos, Reliability, Topic, CLOCK, CONSTRAINT_RESIDUALS, DEFORMATIONS,
    DIAGNOSTICS, JOINT_COMMANDS, JOINT_STATES, MARKERS, PUBLISHED, ROBOT_DESCRIPTION, STATUS, TF,
    TF_STATIC,
};
pub use time::{header, sim_time_nanos, stamp};
pub use tube::{
    nodal_curvatures, strain_colour, LinkTube, SectionOutline, Tubes, CIRCLE_SEGMENTS,
    DEFAULT_STRAIN_SCALE, TUBE_MARKER_NS,
};
