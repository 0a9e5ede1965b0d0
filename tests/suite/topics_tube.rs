//! The tube mesh on `markers` (issue 14.4, docs/interface.md §4): its
//! vertices against the published node positions and the beam's section,
//! its bending strain against the Euler–Bernoulli cantilever mode, and the
//! marker array the node and the recorder publish.

use std::path::Path;

use flexdyn::load::load_file;
use flexdyn::model::{BeamAxis, BeamSpec, Material, ModalReference, ModesSpec, Section};
use flexdyn::msgs::from_cdr;
use flexdyn::msgs::visualization_msgs::{Marker, MarkerArray};
use flexdyn::output::Frame;
use flexdyn::topics::{self, LinkTube, Publication, Tubes};
use nalgebra::{Point3, Vector3};

use crate::topics::{run_status, simulate};

fn point(p: &flexdyn::msgs::geometry_msgs::Point) -> Point3<f64> {
    Point3::new(p.x, p.y, p.z)
}

/// First clamped-free Euler–Bernoulli mode φ(x) = cosh βx − cos βx
/// − σ (sinh βx − sin βx), σ = (cosh βL + cos βL)/(sinh βL + sin βL),
/// βL = 1.87510406871196 (Blevins, Formulas for Natural Frequency and Mode
/// Shape, table 8-1): φ''(x)/φ(L).
fn cantilever_curvature_per_tip(x: f64, l: f64) -> f64 {
    let bl = 1.875_104_068_711_96;
    let b = bl / l;
    let sigma = (bl.cosh() + bl.cos()) / (bl.sinh() + bl.sin());
    let phi_l = bl.cosh() - bl.cos() - sigma * (bl.sinh() - bl.sin());
    let (u, s) = (b * x, b * b);
    s * (u.cosh() + u.cos() - sigma * (u.sinh() + u.sin())) / phi_l
}

/// The tube's strain of the first cantilever mode of a round aluminium beam
/// along y, per metre of tip deflection, is r φ''(x)/φ(L) of Euler–Bernoulli
/// theory, an independent reference. 40 elements: the nodal curvature of
/// Hermite cubics (the average of the two adjacent elements) converges as
/// h²; 0.1 % of the root value bounds it on this mesh (0.018 % measured).
#[test]
fn first_mode_strain_is_the_euler_bernoulli_curvature_times_the_radius() {
    let (l, r) = (0.8, 0.01);
    let beam = BeamSpec {
        axis: BeamAxis::Y,
        length: l,
        elements: 40,
        material: Material {
            youngs_modulus: 7e10,
            density: 2700.0,
            poisson_ratio: 0.33,
        },
        section: Section::Circle { radius: r },
        point_masses: vec![],
        stations: vec![],
    };
    let spec = ModesSpec {
        count: 2,
        reference: ModalReference::Clamped,
        damping_ratio: None,
        plane: None,
    };
    let flex = flexdyn::modal::reduce_beam(&beam, &spec).unwrap();
    let tube = LinkTube::new("beam", &flex);
    let tip = flex.node_translation[flex.tip_node()].column(0).norm();
    let strains = tube.node_strains(&[1.0, 0.0]);
    let root = r * cantilever_curvature_per_tip(0.0, l);
    let mut worst: f64 = 0.0;
    for (x, e) in flex.node_stations.iter().zip(&strains) {
        let reference = r * cantilever_curvature_per_tip(*x, l).abs();
        worst = worst.max((e / tip - reference).abs() / root);
    }
    println!("first mode: worst strain error {worst:.2e} of the root strain");
    assert!(worst < 1e-3, "{worst}");
    // The free end carries no moment.
    assert!(strains[flex.tip_node()] / tip < 1e-3 * root);
}

/// The two-link arm bent by gravity and the shoulder torque: per link the
/// tube marker holds, for every triangle, the outline points around the
/// published node positions, each at the section's distance from its node
/// and in the plane normal to the deformed centre line, with the colour of
/// its node's strain.
#[test]
fn tube_vertices_sit_on_the_section_around_the_published_nodes() {
    let loaded = load_file(Path::new("config/scenes/two_link_arm.yaml"), &[]).unwrap();
    let (sim, snap) = simulate(&loaded, 3000);
    let tubes = Tubes::new(&sim.model, topics::DEFAULT_STRAIN_SCALE);
    let array = topics::markers(&snap, &tubes);
    let n_links = snap.deformations.len();
    assert_eq!(n_links, 2);
    assert_eq!(array.markers.len(), 2 * n_links);
    for (i, (tube, d)) in tubes.links.iter().zip(&snap.deformations).enumerate() {
        let m: &Marker = &array.markers[n_links + i];
        assert_eq!((m.ns.as_str(), m.id), (topics::TUBE_MARKER_NS, i as i32));
        assert_eq!(m.r#type, Marker::TRIANGLE_LIST);
        assert!(m.frame_locked);
        assert_eq!(m.header.frame_id, d.link);
        assert_eq!((m.scale.x, m.scale.y, m.scale.z), (1.0, 1.0, 1.0));

        // 0.02 × 0.01 m rectangle: four corners around each node.
        let s = tube.outline.points.len();
        assert_eq!(s, 4);
        let nodes = d.node_positions.len();
        assert_eq!(tube.vertex_count(), nodes * s);
        let tris = tube.triangles();
        assert_eq!(tris.len(), 2 * s * (nodes - 1) + 2 * (s - 2));
        assert_eq!(m.points.len(), 3 * tris.len());
        assert_eq!(m.colors.len(), m.points.len());

        let vertices = tube.vertices(&d.node_positions, &d.modal_coordinates);
        for (t, tri) in tris.iter().enumerate() {
            for j in 0..3 {
                assert_eq!(point(&m.points[3 * t + j]), vertices[tri[j]]);
            }
        }
        let corner = (0.01f64.powi(2) + 0.005f64.powi(2)).sqrt();
        let strains = tube.node_strains(&d.modal_coordinates);
        let bent = strains.iter().copied().fold(0.0, f64::max);
        // Curvature bound: the rectangle's corner strain is at least
        // |κ| min(b, h)/2.
        let kappa_max = bent / 0.005;
        let mut worst_angle = 0.0f64;
        for (n, x) in d.node_positions.iter().enumerate() {
            let ring = &vertices[n * s..(n + 1) * s];
            // Centred on the published node (the outline is symmetric).
            let centre = ring.iter().map(|v| v.coords).sum::<Vector3<f64>>() / s as f64;
            assert!((centre - x.coords).norm() < 1e-15, "{} node {n}", d.link);
            // Chord of the published centre line (one-sided at the ends).
            let (a, b) = (n.saturating_sub(1), (n + 1).min(nodes - 1));
            let chord = d.node_positions[b] - d.node_positions[a];
            let tangent = chord.normalize();
            for v in ring {
                let offset = v - x;
                assert!((offset.norm() - corner).abs() < 1e-15);
                // Normal to the centre line: the chord turns from the
                // tangent by at most its length times the curvature.
                let angle = (offset.dot(&tangent) / corner).abs();
                assert!(
                    angle <= chord.norm() * kappa_max,
                    "{} node {n}: {angle}",
                    d.link
                );
                worst_angle = worst_angle.max(angle / (chord.norm() * kappa_max));
            }
        }
        println!(
            "{}: section tilt from the chord up to {worst_angle:.2} of h κ_max",
            d.link
        );
        assert!(bent > 1e-6, "{} is not bent: {bent}", d.link);
        for (t, tri) in tris.iter().enumerate() {
            for (j, v) in tri.iter().enumerate() {
                let node = v / s;
                let c = topics::strain_colour(strains[node], topics::DEFAULT_STRAIN_SCALE);
                assert_eq!(m.colors[3 * t + j], c);
            }
        }
        // Outward: every side triangle faces away from the centre line.
        for (t, tri) in tris.iter().take(2 * s * (nodes - 1)).enumerate() {
            let [a, b, c] = tri.map(|k| vertices[k]);
            let normal = (b - a).cross(&(c - a));
            let node = t / (2 * s);
            let axis = (d.node_positions[node].coords + d.node_positions[node + 1].coords) / 2.0;
            let centroid = (a.coords + b.coords + c.coords) / 3.0;
            assert!(
                normal.dot(&(centroid - axis)) > 0.0,
                "{} triangle {t}",
                d.link
            );
        }
    }
}

/// The node and the recorder publish `markers` from the same
/// `Publication::frame`: the encoded message decodes to the centre lines
/// then the tubes, frame ids with the prefix, and its size for the default
/// scene (the two-link arm) stays small.
#[test]
fn publication_carries_centre_lines_then_tubes() {
    let loaded = load_file(Path::new("config/scenes/two_link_arm.yaml"), &[]).unwrap();
    let (sim, snap) = simulate(&loaded, 100);
    let status = run_status();
    let frame = Frame {
        snapshot: &snap,
        stats: &sim.stats,
        status: &status,
    };
    let mut publication = Publication::new(sim.model.clone()).with_frame_prefix("r1/");
    let encoded = publication.frame(&frame);
    let message = encoded
        .iter()
        .find(|e| e.topic.name == topics::MARKERS.name)
        .unwrap();
    let array: MarkerArray = from_cdr(&message.data).unwrap();
    let ids: Vec<(&str, i32, i32, &str)> = array
        .markers
        .iter()
        .map(|m| (m.ns.as_str(), m.id, m.r#type, m.header.frame_id.as_str()))
        .collect();
    assert_eq!(
        ids,
        [
            (
                topics::BEAM_MARKER_NS,
                0,
                Marker::LINE_STRIP,
                "r1/upper_arm"
            ),
            (topics::BEAM_MARKER_NS, 1, Marker::LINE_STRIP, "r1/forearm"),
            (
                topics::TUBE_MARKER_NS,
                0,
                Marker::TRIANGLE_LIST,
                "r1/upper_arm"
            ),
            (
                topics::TUBE_MARKER_NS,
                1,
                Marker::TRIANGLE_LIST,
                "r1/forearm"
            ),
        ]
    );
    let tubes = Tubes::new(&sim.model, topics::DEFAULT_STRAIN_SCALE);
    let mut expected = topics::markers(&snap, &tubes);
    for m in &mut expected.markers {
        m.header.frame_id.insert_str(0, "r1/");
    }
    assert_eq!(array, expected);
    // 11 + 9 nodes, rectangles: 84 + 68 triangles of 3 points (24 B) and
    // 3 colours (16 B) each, 18.2 kB, plus the centre lines and headers:
    // 19.7 kB measured (docs/interface.md §4).
    println!("markers of the default scene: {} bytes", message.data.len());
    assert!(message.data.len() < 24_000, "{}", message.data.len());
}

/// `ros.marker_strain_scale` sets the strain drawn red: halving it doubles
/// t = ε/scale of every unsaturated point; it must be a positive number.
#[test]
fn strain_scale_comes_from_the_scene() {
    let path = Path::new("config/scenes/two_link_arm.yaml");
    let set = |v: &str| vec![format!("ros.marker_strain_scale={v}")];
    let loaded = load_file(path, &set("2.0e-5")).unwrap();
    assert_eq!(loaded.scene.ros.marker_strain_scale, 2.0e-5);
    let (sim, snap) = simulate(&loaded, 3000);
    let status = run_status();
    let frame = Frame {
        snapshot: &snap,
        stats: &sim.stats,
        status: &status,
    };
    let tube_colours = |scale: f64| {
        let mut publication = Publication::new(sim.model.clone()).with_strain_scale(scale);
        let encoded = publication.frame(&frame);
        let message = encoded
            .iter()
            .find(|e| e.topic.name == topics::MARKERS.name)
            .unwrap();
        let array: MarkerArray = from_cdr(&message.data).unwrap();
        array.markers[2].colors.clone()
    };
    let (fine, coarse) = (tube_colours(2.0e-5), tube_colours(4.0e-5));
    let mut unsaturated = 0;
    for (f, c) in fine.iter().zip(&coarse) {
        if f.r < 1.0 {
            assert!((f.r - 2.0 * c.r).abs() < 1e-6, "{} vs {}", f.r, c.r);
            unsaturated += 1;
        }
    }
    assert!(unsaturated > 0 && unsaturated < fine.len());
    for bad in ["0", "-1e-3", ".nan"] {
        let Err(err) = load_file(path, &set(bad)) else {
            panic!("{bad} accepted");
        };
        let err = err.to_string();
        assert!(err.contains("ros.marker_strain_scale"), "{bad}: {err}");
    }
}
