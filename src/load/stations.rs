//! Stations: where on a flexible link's beam a joint or attachment sits
//! (docs/interface.md §3: the mesh has a node there).

use std::path::Path;

use nalgebra::Vector3;

use super::extensions::{Extensions, FlexibleElement};
use super::tree::RobotTree;
use super::xml::describe;
use crate::error::{Error, Result};
use crate::model::BeamSpec;

/// Why a point of a flexible link is not a station of its beam.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StationError {
    #[error("{at} is {off_axis:.6} m off the beam centre line (a joint on a flexible link must sit on its beam)")]
    OffAxis { at: String, off_axis: f64 },
    #[error("{at} lies outside the beam: station {station} m not in [0, {length}]")]
    Outside {
        at: String,
        station: f64,
        length: f64,
    },
}

/// Relative tolerance (× beam length) for a point to count as on the beam.
pub const ON_BEAM_TOLERANCE: f64 = 1e-6;

/// The distance along the beam of `point` (link frame), if it lies on the
/// beam centre line within 1e-6·L and between its ends; else how far off it is.
pub fn station_of(beam: &BeamSpec, point: &Vector3<f64>) -> std::result::Result<f64, StationError> {
    let direction = beam.axis.beam_to_link().column(0).into_owned();
    let station = point.dot(&direction);
    let tolerance = ON_BEAM_TOLERANCE * beam.length;
    let off_axis = (point - station * direction).norm();
    let at = format!("({}, {}, {})", point.x, point.y, point.z);
    if off_axis > tolerance {
        return Err(StationError::OffAxis { at, off_axis });
    }
    if station < -tolerance || station > beam.length + tolerance {
        return Err(StationError::Outside {
            at,
            station,
            length: beam.length,
        });
    }
    Ok(station.clamp(0.0, beam.length))
}

/// `stations` sorted, with points closer than the on-beam tolerance merged.
pub fn merge_stations(beam_length: f64, mut stations: Vec<f64>) -> Vec<f64> {
    stations.sort_by(f64::total_cmp);
    let tolerance = ON_BEAM_TOLERANCE * beam_length;
    stations.dedup_by(|b, a| (*b - *a).abs() <= tolerance);
    stations
}

/// `flex.beam` with `stations` = every point of this link where a tree joint
/// (parent side), a loop joint (either side) or a spring end sits, each
/// checked to lie on the beam.
pub fn beam_with_stations(
    urdf: &Path,
    tree: &RobotTree,
    ext: &Extensions,
    flex: &FlexibleElement,
) -> Result<BeamSpec> {
    let link = flex.link.as_str();
    let mut points: Vec<(Vector3<f64>, String)> = Vec::new();
    for j in tree.joints.iter().filter(|j| j.urdf.parent.link == link) {
        points.push((Vector3::from(j.urdf.origin.xyz.0), describe(j.node)));
    }
    for lj in &ext.loop_joints {
        if lj.parent == link {
            points.push((lj.parent_frame.translation.vector, describe(lj.node)));
        }
        if lj.child == link {
            points.push((lj.child_frame.translation.vector, describe(lj.node)));
        }
    }
    for s in &ext.springs {
        for e in s.ends.iter().filter(|e| e.link == link) {
            points.push((e.point, describe(e.node)));
        }
    }
    let mut beam = flex.beam.clone();
    let stations = points
        .iter()
        .map(|(point, at)| {
            station_of(&beam, point).map_err(|m| {
                Error::input(urdf, at.clone(), format!("on {}: {m}", describe(flex.node)))
            })
        })
        .collect::<Result<Vec<f64>>>()?;
    beam.stations = merge_stations(beam.length, stations);
    check_mesh_size(urdf, flex, &beam)?;
    Ok(beam)
}

/// The most nodes a beam mesh may have. The modal reduction is dense: about
/// eight n × n matrices of f64 for n = 6 × nodes degrees of freedom and n³
/// work in the eigensolver; at 512 nodes that is 0.6 GB and about a minute
/// on one core (a 400-element beam took 25 s and 0.5 GB, docs/benchmarks.md).
pub const MAX_BEAM_NODES: usize = 512;

/// Refuse a mesh over [`MAX_BEAM_NODES`] before anything is allocated for it,
/// saying what it would need (`<beam elements="100000">` asked for 2.9 TB).
fn check_mesh_size(urdf: &Path, flex: &FlexibleElement, beam: &BeamSpec) -> Result<()> {
    // An upper bound: the mesh merges stations that fall on element nodes.
    let nodes = beam
        .elements
        .saturating_add(1 + beam.stations.len() + beam.point_masses.len());
    if nodes <= MAX_BEAM_NODES {
        return Ok(());
    }
    let dofs = 6.0 * nodes as f64;
    let bytes = 8.0 * dofs * dofs * 8.0;
    Err(Error::input(
        urdf,
        describe(flex.node),
        format!(
            "<beam elements=\"{}\">: the mesh would have up to {nodes} nodes ({} elements + 1, {} joint or spring stations, {} point masses), more than the limit of {MAX_BEAM_NODES}: the dense modal reduction of its {dofs:.0} degrees of freedom would need about {} of memory; a few dozen elements converge the first modes",
            beam.elements,
            beam.elements,
            beam.stations.len(),
            beam.point_masses.len(),
            human_bytes(bytes)
        ),
    ))
}

/// `bytes` with a decimal unit: 2.3e13 → "23.0 TB".
fn human_bytes(bytes: f64) -> String {
    let units = ["B", "kB", "MB", "GB", "TB", "PB", "EB"];
    let mut value = bytes;
    let mut unit = 0;
    while value >= 1000.0 && unit + 1 < units.len() {
        value /= 1000.0;
        unit += 1;
    }
    format!("{value:.1} {}", units[unit])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::load::xml;
    use crate::model::{BeamAxis, Material, Section};

    fn beam(axis: BeamAxis) -> BeamSpec {
        BeamSpec {
            axis,
            length: 2.0,
            elements: 4,
            material: Material {
                youngs_modulus: 1.0,
                density: 1.0,
                poisson_ratio: 0.3,
            },
            section: Section::Circle { radius: 0.01 },
            point_masses: vec![],
            stations: vec![],
        }
    }

    #[test]
    fn point_on_the_axis_gives_its_distance() {
        let b = beam(BeamAxis::Y);
        assert_eq!(station_of(&b, &Vector3::new(0.0, 1.5, 0.0)), Ok(1.5));
        assert_eq!(station_of(&b, &Vector3::new(0.0, 2.0 + 1e-7, 0.0)), Ok(2.0));
    }

    #[test]
    fn point_off_the_axis_or_beyond_the_end_is_rejected() {
        let b = beam(BeamAxis::X);
        let off = station_of(&b, &Vector3::new(1.0, 0.01, 0.0)).unwrap_err();
        assert!(off.to_string().contains("off the beam"), "{off}");
        assert!(matches!(off, StationError::OffAxis { .. }), "{off}");
        let beyond = station_of(&b, &Vector3::new(2.5, 0.0, 0.0)).unwrap_err();
        assert!(beyond.to_string().contains("outside the beam"), "{beyond}");
        assert!(matches!(beyond, StationError::Outside { .. }), "{beyond}");
        assert!(station_of(&b, &Vector3::new(-0.1, 0.0, 0.0)).is_err());
    }

    #[test]
    fn byte_counts_read_in_decimal_units() {
        assert_eq!(human_bytes(999.0), "999.0 B");
        assert_eq!(human_bytes(2.3e13), "23.0 TB");
    }

    #[test]
    fn stations_are_sorted_and_merged() {
        assert_eq!(
            merge_stations(1.0, vec![1.0, 0.5, 0.5 + 1e-9, 0.0]),
            vec![0.0, 0.5, 1.0]
        );
    }

    const ARM: &str = include_str!("../../config/robots/two_link_arm.urdf");

    #[test]
    fn stations_are_the_joint_points_on_each_beam() {
        let file = Path::new("two_link_arm.urdf");
        let doc = xml::parse(file, ARM).unwrap();
        let tree = RobotTree::read(file, ARM, &doc).unwrap();
        let ext = Extensions::read(file, &doc).unwrap();
        let upper = ext.flexible("upper_arm").unwrap();
        let beam = beam_with_stations(file, &tree, &ext, upper).unwrap();
        assert_eq!(beam.stations, vec![0.5]);
        let forearm = ext.flexible("forearm").unwrap();
        let beam = beam_with_stations(file, &tree, &ext, forearm).unwrap();
        assert!(beam.stations.is_empty());
        assert_eq!(beam.point_masses.len(), 1);
    }
}
