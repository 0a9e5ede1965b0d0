//! `deformations` and `markers` (the deformed beam centre lines and tubes).

use crate::msgs::flexdyn::{Deformation, Deformations};
use crate::msgs::geometry_msgs::{Point, Vector3};
use crate::msgs::std_msgs::ColorRGBA;
use crate::msgs::visualization_msgs::{Marker, MarkerArray};
use crate::output::Snapshot;

use super::header;
use super::tube::Tubes;

/// Namespace of the beam centre-line markers; the id is the flexible link's
/// index in URDF order, so each link keeps its marker for the whole run.
pub const BEAM_MARKER_NS: &str = "flexdyn/beams";

/// Line width of the centre lines, m.
const BEAM_LINE_WIDTH: f64 = 0.01;

/// `deformations`: every flexible link (URDF order), each in its own frame.
pub fn deformations(snap: &Snapshot) -> Deformations {
    Deformations {
        header: header(snap.time, ""),
        links: snap
            .deformations
            .iter()
            .map(|d| Deformation {
                link: d.link.clone(),
                reference: d.reference.to_string(),
                natural_frequencies: d.natural_frequencies_hz.clone(),
                modal_coordinates: d.modal_coordinates.clone(),
                modal_velocities: d.modal_velocities.clone(),
                node_positions: d.node_positions.iter().map(|p| point(p.coords)).collect(),
                tip_displacement: Vector3 {
                    x: d.tip_displacement.x,
                    y: d.tip_displacement.y,
                    z: d.tip_displacement.z,
                },
                strain_energy: d.strain_energy,
            })
            .collect(),
    }
}

/// `markers`: per flexible link (URDF order) a LINE_STRIP through the
/// deformed beam nodes, then per link its tube mesh (`tubes`); all in the
/// link frame and frame-locked (they move with `/tf`).
pub fn markers(snap: &Snapshot, tubes: &Tubes) -> MarkerArray {
    let mut markers: Vec<Marker> = snap
        .deformations
        .iter()
        .enumerate()
        .map(|(i, d)| Marker {
            header: header(snap.time, &d.link),
            ns: BEAM_MARKER_NS.to_string(),
            id: i as i32,
            r#type: Marker::LINE_STRIP,
            action: Marker::ADD,
            scale: Vector3 {
                x: BEAM_LINE_WIDTH,
                y: 0.0,
                z: 0.0,
            },
            color: ColorRGBA {
                r: 0.1,
                g: 0.5,
                b: 0.9,
                a: 1.0,
            },
            frame_locked: true,
            points: d.node_positions.iter().map(|p| point(p.coords)).collect(),
            ..Marker::default()
        })
        .collect();
    markers.extend(tubes.markers(snap));
    MarkerArray { markers }
}

fn point(p: nalgebra::Vector3<f64>) -> Point {
    Point {
        x: p.x,
        y: p.y,
        z: p.z,
    }
}
