//! The deformed tube mesh of every flexible link on `markers`
//! (docs/interface.md §4, docs/theory.md §4): the beam's cross-section swept
//! along the published node positions, each section turned by its FE node's
//! rotation and coloured by the outer-fibre bending strain κ·c.
//!
//! Everything that depends only on the model (section outline, the nodal
//! curvature per unit modal coordinate) is computed once in [`Tubes::new`];
//! a frame is a matrix-vector product per node and the triangle list.

use nalgebra::{DMatrix, Matrix2xX, Matrix3, Matrix3xX, Point3, Rotation3, Vector2, Vector3};

use crate::model::{FlexibleBody, Model, Section};
use crate::msgs::geometry_msgs::{Point, Vector3 as MsgVector3};
use crate::msgs::std_msgs::ColorRGBA;
use crate::msgs::visualization_msgs::Marker;
use crate::output::Snapshot;

use super::header;

/// Namespace of the tube markers; the id is the flexible link's index in
/// URDF order (as the centre lines' ids).
pub const TUBE_MARKER_NS: &str = "flexdyn/tubes";

/// Points around a circular (or tube, or general) section.
pub const CIRCLE_SEGMENTS: usize = 12;

/// Outer-fibre bending strain drawn fully red when the scene gives none
/// (a scene default, `ros.marker_strain_scale`).
pub use crate::scene::DEFAULT_MARKER_STRAIN_SCALE as DEFAULT_STRAIN_SCALE;

/// The outline of a beam section in beam-local (y, z), counter-clockwise
/// about the beam axis x, and the outer-fibre strain of a curvature.
#[derive(Debug, Clone, PartialEq)]
pub struct SectionOutline {
    /// Outline points (y, z), m, counter-clockwise seen from +x.
    pub points: Vec<Vector2<f64>>,
    shape: FibreShape,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum FibreShape {
    /// Round: the outer fibre at radius r in every direction.
    Round { radius: f64 },
    /// Rectangle b × h: the corner fibre (±b/2, ±h/2).
    Rectangle { half_width: f64, half_height: f64 },
}

impl SectionOutline {
    /// * rectangle w × h: its four corners;
    /// * circle r, tube r_o: [`CIRCLE_SEGMENTS`] points on the (outer) circle;
    /// * general (only A, I and J given): the circle of the same area,
    ///   r = √(A/π).
    pub fn of(section: &Section) -> Self {
        match *section {
            Section::Rectangle { width, height } => {
                let (b, h) = (0.5 * width, 0.5 * height);
                SectionOutline {
                    points: vec![
                        Vector2::new(b, h),
                        Vector2::new(-b, h),
                        Vector2::new(-b, -h),
                        Vector2::new(b, -h),
                    ],
                    shape: FibreShape::Rectangle {
                        half_width: b,
                        half_height: h,
                    },
                }
            }
            Section::Circle { radius } => Self::circle(radius),
            Section::Tube { outer_radius, .. } => Self::circle(outer_radius),
            Section::General { area, .. } => Self::circle((area / std::f64::consts::PI).sqrt()),
        }
    }

    fn circle(radius: f64) -> Self {
        let step = 2.0 * std::f64::consts::PI / CIRCLE_SEGMENTS as f64;
        SectionOutline {
            points: (0..CIRCLE_SEGMENTS)
                .map(|k| {
                    let (s, c) = (k as f64 * step).sin_cos();
                    Vector2::new(radius * c, radius * s)
                })
                .collect(),
            shape: FibreShape::Round { radius },
        }
    }

    /// Largest |ε| over the section for the curvatures κ = (v'', w'') of the
    /// centre line (v along y, w along z): with ε = −(y v'' + z w'')
    /// (Euler–Bernoulli, plane sections stay plane and normal),
    /// * round: r √(v''² + w''²);
    /// * rectangle: |v''| b/2 + |w''| h/2 (at a corner).
    pub fn outer_fibre_strain(&self, curvature: Vector2<f64>) -> f64 {
        match self.shape {
            FibreShape::Round { radius } => radius * curvature.norm(),
            FibreShape::Rectangle {
                half_width,
                half_height,
            } => curvature.x.abs() * half_width + curvature.y.abs() * half_height,
        }
    }
}

/// Curvatures (v'', w'') at the nodes of a Hermite-cubic beam mesh from the
/// nodal displacements and rotations, beam-local: v = u_y with θ_z = v',
/// w = u_z with θ_y = −w' (src/fem/element.rs). On an element of length L,
/// ξ = x/L, the Hermite interpolation gives
///   v''(0) = (−6 v₁ − 4L v₁' + 6 v₂ − 2L v₂')/L²,
///   v''(L) = ( 6 v₁ + 2L v₁' − 6 v₂ + 4L v₂')/L²
/// (Przemieniecki, Theory of Matrix Structural Analysis, §5.4); at an
/// interior node the two adjacent elements' values are averaged. A
/// quadratic v (constant curvature) is reproduced exactly.
///
/// `displacement` and `rotation` are 3 × k per node (k columns, e.g. the
/// modes); the result is 2 × k per node (rows v'', w'').
pub fn nodal_curvatures(
    stations: &[f64],
    displacement: &[DMatrix<f64>],
    rotation: &[DMatrix<f64>],
) -> Vec<DMatrix<f64>> {
    let n = stations.len();
    let k = displacement.first().map_or(0, |d| d.ncols());
    let mut sum = vec![DMatrix::zeros(2, k); n];
    let mut count = vec![0usize; n];
    // Rows 0, 1: (v, v'), (w, w') of node `i`, column `j`.
    let slope = |i: usize, j: usize| {
        [
            (displacement[i][(1, j)], rotation[i][(2, j)]),
            (displacement[i][(2, j)], -rotation[i][(1, j)]),
        ]
    };
    for e in 0..n.saturating_sub(1) {
        let l = stations[e + 1] - stations[e];
        for j in 0..k {
            let (a, b) = (slope(e, j), slope(e + 1, j));
            for r in 0..2 {
                let ((v1, d1), (v2, d2)) = (a[r], b[r]);
                sum[e][(r, j)] += (-6.0 * v1 - 4.0 * l * d1 + 6.0 * v2 - 2.0 * l * d2) / (l * l);
                sum[e + 1][(r, j)] += (6.0 * v1 + 2.0 * l * d1 - 6.0 * v2 + 4.0 * l * d2) / (l * l);
            }
        }
        count[e] += 1;
        count[e + 1] += 1;
    }
    for (s, c) in sum.iter_mut().zip(count) {
        if c > 1 {
            *s /= c as f64;
        }
    }
    sum
}

/// What one flexible link's tube needs from the model.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkTube {
    pub link: String,
    pub outline: SectionOutline,
    /// Beam-local axes in the link frame (columns x, y, z).
    beam_to_link: Matrix3<f64>,
    /// Per node: rotation vector of the section per unit modal coordinate, link frame.
    node_rotation: Vec<Matrix3xX<f64>>,
    /// Per node: (v'', w'') per unit modal coordinate, 2 × n_m.
    node_curvature: Vec<Matrix2xX<f64>>,
}

impl LinkTube {
    pub fn new(link: &str, flex: &FlexibleBody) -> Self {
        let beam = &flex.beam;
        let a = beam.axis.beam_to_link();
        let local = |m: &Matrix3xX<f64>| {
            let l = a.transpose() * m;
            DMatrix::from_column_slice(3, l.ncols(), l.as_slice())
        };
        let disp: Vec<_> = flex.node_translation.iter().map(local).collect();
        let rot: Vec<_> = flex.node_rotation.iter().map(local).collect();
        let node_curvature = nodal_curvatures(&flex.node_stations, &disp, &rot)
            .into_iter()
            .map(|c| Matrix2xX::from_column_slice(c.as_slice()))
            .collect();
        LinkTube {
            link: link.to_string(),
            outline: SectionOutline::of(&beam.section),
            beam_to_link: a,
            node_rotation: flex.node_rotation.clone(),
            node_curvature,
        }
    }

    /// Nodes × outline points.
    pub fn vertex_count(&self) -> usize {
        self.node_rotation.len() * self.outline.points.len()
    }

    /// Triangles: two per outline edge and element, and a fan closing each end.
    pub fn triangle_count(&self) -> usize {
        let (n, s) = (self.node_rotation.len(), self.outline.points.len());
        2 * s * (n - 1) + 2 * (s - 2)
    }

    /// Outer-fibre strain |κ|·c at every node for the modal coordinates `p`.
    pub fn node_strains(&self, p: &[f64]) -> Vec<f64> {
        self.node_curvature
            .iter()
            .map(|k| {
                let kappa = Vector2::from_iterator(
                    (0..2).map(|r| p.iter().enumerate().map(|(j, q)| k[(r, j)] * q).sum()),
                );
                self.outline.outer_fibre_strain(kappa)
            })
            .collect()
    }

    /// The outline points around every node, node-major, link frame:
    /// x_n + R_n A (0, y, z) with x_n the published node position and R_n
    /// the rotation (exponential map) of the node's rotation vector Θ_n p.
    pub fn vertices(&self, node_positions: &[Point3<f64>], p: &[f64]) -> Vec<Point3<f64>> {
        let mut out = Vec::with_capacity(self.vertex_count());
        for (x, phi) in node_positions.iter().zip(&self.node_rotation) {
            let theta: Vector3<f64> = (0..p.len()).map(|j| phi.column(j) * p[j]).sum();
            let frame = Rotation3::new(theta).matrix() * self.beam_to_link;
            for q in &self.outline.points {
                out.push(x + frame * Vector3::new(0.0, q.x, q.y));
            }
        }
        out
    }

    /// Vertex indices of the triangles, counter-clockwise seen from outside
    /// (outward normals (b − a) × (c − a), as RViz shades them).
    pub fn triangles(&self) -> Vec<[usize; 3]> {
        let (n, s) = (self.node_rotation.len(), self.outline.points.len());
        let mut out = Vec::with_capacity(self.triangle_count());
        for i in 0..n - 1 {
            for k in 0..s {
                let (a, b) = (i * s + k, i * s + (k + 1) % s);
                let (c, d) = (b + s, a + s);
                out.push([a, b, c]);
                out.push([a, c, d]);
            }
        }
        let last = (n - 1) * s;
        for k in 1..s - 1 {
            out.push([0, k + 1, k]);
            out.push([last, last + k, last + k + 1]);
        }
        out
    }
}

/// Colour of a strain on the documented scale (docs/interface.md §4):
/// t = min(|ε| / scale, 1), (r, g, b) = (t, 0, 1 − t): blue at 0, red from
/// `scale` on.
pub fn strain_colour(strain: f64, scale: f64) -> ColorRGBA {
    let t = (strain.abs() / scale).min(1.0) as f32;
    ColorRGBA {
        r: t,
        g: 0.0,
        b: 1.0 - t,
        a: 1.0,
    }
}

/// The tubes of every flexible link (URDF order, as `Snapshot::deformations`).
#[derive(Debug, Clone, PartialEq)]
pub struct Tubes {
    pub links: Vec<LinkTube>,
    /// Strain drawn fully red.
    pub strain_scale: f64,
}

impl Tubes {
    pub fn new(model: &Model, strain_scale: f64) -> Self {
        Tubes {
            links: model
                .bodies
                .iter()
                .filter_map(|b| b.flexible.as_ref().map(|f| LinkTube::new(&b.name, f)))
                .collect(),
            strain_scale,
        }
    }

    /// One TRIANGLE_LIST per flexible link, frame-locked in the link frame:
    /// three `points` per triangle and their per-vertex `colors`.
    pub fn markers(&self, snap: &Snapshot) -> Vec<Marker> {
        self.links
            .iter()
            .zip(&snap.deformations)
            .enumerate()
            .map(|(i, (tube, d))| {
                debug_assert_eq!(tube.link, d.link);
                let vertices = tube.vertices(&d.node_positions, &d.modal_coordinates);
                let strains = tube.node_strains(&d.modal_coordinates);
                let per_node = tube.outline.points.len();
                let triangles = tube.triangles();
                let mut points = Vec::with_capacity(3 * triangles.len());
                let mut colors = Vec::with_capacity(3 * triangles.len());
                for v in triangles.iter().flatten() {
                    let x = vertices[*v];
                    points.push(Point {
                        x: x.x,
                        y: x.y,
                        z: x.z,
                    });
                    colors.push(strain_colour(strains[v / per_node], self.strain_scale));
                }
                Marker {
                    header: header(snap.time, &d.link),
                    ns: TUBE_MARKER_NS.to_string(),
                    id: i as i32,
                    r#type: Marker::TRIANGLE_LIST,
                    action: Marker::ADD,
                    // RViz scales a triangle list by `scale`: 1 draws it as given.
                    scale: MsgVector3 {
                        x: 1.0,
                        y: 1.0,
                        z: 1.0,
                    },
                    color: ColorRGBA {
                        r: 0.0,
                        g: 0.0,
                        b: 1.0,
                        a: 1.0,
                    },
                    frame_locked: true,
                    points,
                    colors,
                    ..Marker::default()
                }
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A constant-curvature arc v = κ_v x²/2, w = κ_w x²/2 (slopes θ_z = v',
    /// θ_y = −w') on an uneven mesh: every node's curvature is (κ_v, κ_w).
    #[test]
    fn constant_curvature_arc_has_its_curvature_at_every_node() {
        let stations = [0.0, 0.07, 0.2, 0.26, 0.41, 0.5];
        let (kv, kw) = (0.8, -0.3);
        let disp: Vec<DMatrix<f64>> = stations
            .iter()
            .map(|x| DMatrix::from_column_slice(3, 1, &[0.0, 0.5 * kv * x * x, 0.5 * kw * x * x]))
            .collect();
        let rot: Vec<DMatrix<f64>> = stations
            .iter()
            .map(|x| DMatrix::from_column_slice(3, 1, &[0.0, -kw * x, kv * x]))
            .collect();
        for k in nodal_curvatures(&stations, &disp, &rot) {
            assert!(
                (k[(0, 0)] - kv).abs() < 1e-12 && (k[(1, 0)] - kw).abs() < 1e-12,
                "{k}"
            );
        }
    }

    /// The outer-fibre strain is the largest |ε| = |y v'' + z w''| over the
    /// section, found here by sampling the section's boundary densely.
    #[test]
    fn outer_fibre_strain_is_the_largest_strain_on_the_section() {
        let kappa = Vector2::new(0.7, -1.9);
        let strain = |y: f64, z: f64| (y * kappa.x + z * kappa.y).abs();
        let n = 100_000;
        let (b, h) = (0.02, 0.01);
        let rect = SectionOutline::of(&Section::Rectangle {
            width: b,
            height: h,
        });
        let edge = (0..=n)
            .flat_map(|i| {
                let s = i as f64 / n as f64 - 0.5;
                [
                    (s * b, 0.5 * h),
                    (s * b, -0.5 * h),
                    (0.5 * b, s * h),
                    (-0.5 * b, s * h),
                ]
            })
            .map(|(y, z)| strain(y, z))
            .fold(0.0, f64::max);
        assert!((rect.outer_fibre_strain(kappa) - edge).abs() < 1e-15);
        let r = 0.015;
        let circle = SectionOutline::of(&Section::Circle { radius: r });
        let round = (0..n)
            .map(|i| {
                let a = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
                strain(r * a.cos(), r * a.sin())
            })
            .fold(0.0, f64::max);
        assert!((circle.outer_fibre_strain(kappa) - round).abs() < 1e-9 * round);
    }

    #[test]
    fn outlines_have_the_section_shape() {
        let rect = SectionOutline::of(&Section::Rectangle {
            width: 0.02,
            height: 0.01,
        });
        assert_eq!(rect.points.len(), 4);
        assert!(rect
            .points
            .iter()
            .all(|p| p.x.abs() == 0.01 && p.y.abs() == 0.005));
        let tube = SectionOutline::of(&Section::Tube {
            outer_radius: 0.03,
            inner_radius: 0.02,
        });
        assert_eq!(tube.points.len(), CIRCLE_SEGMENTS);
        assert!(tube.points.iter().all(|p| (p.norm() - 0.03).abs() < 1e-15));
        let general = SectionOutline::of(&Section::General {
            area: 2e-4,
            iyy: 1e-9,
            izz: 1e-9,
            torsion: 2e-9,
        });
        // The polygon's area tends to πr² = A.
        let r = general.points[0].norm();
        assert!((std::f64::consts::PI * r * r - 2e-4).abs() < 1e-15);
        // Counter-clockwise about +x: every edge turns positively.
        for o in [&rect, &tube, &general] {
            let n = o.points.len();
            for k in 0..n {
                let (a, b) = (o.points[k], o.points[(k + 1) % n]);
                assert!(a.x * b.y - a.y * b.x > 0.0);
            }
        }
    }

    #[test]
    fn colours_run_from_blue_to_red_monotonically() {
        let scale = 2e-3;
        let colours: Vec<ColorRGBA> = (0..=40)
            .map(|i| strain_colour(i as f64 * 1e-4, scale))
            .collect();
        assert_eq!((colours[0].r, colours[0].b), (0.0, 1.0));
        assert_eq!((colours[20].r, colours[20].b), (1.0, 0.0));
        assert_eq!(colours[40], colours[20]);
        for w in colours.windows(2) {
            assert!(w[1].r >= w[0].r && w[1].b <= w[0].b && w[0].a == 1.0);
        }
        for i in 1..20 {
            assert!(colours[i].r > colours[i - 1].r);
        }
        assert_eq!(strain_colour(-1e-3, scale), strain_colour(1e-3, scale));
    }

    /// A straight tube of `nodes` nodes with `outline`.
    fn straight(nodes: usize, outline: SectionOutline) -> LinkTube {
        LinkTube {
            link: "l".into(),
            outline,
            beam_to_link: Matrix3::identity(),
            node_rotation: vec![Matrix3xX::zeros(1); nodes],
            node_curvature: vec![Matrix2xX::zeros(1); nodes],
        }
    }

    /// The triangles close the surface with one orientation: every edge is
    /// used once in each direction, so neighbouring triangles agree and the
    /// normals point all out or all in (the volume test below says out).
    #[test]
    fn triangles_close_the_tube_consistently() {
        for outline in [
            SectionOutline::of(&Section::Circle { radius: 0.01 }),
            SectionOutline::of(&Section::Rectangle {
                width: 0.02,
                height: 0.01,
            }),
        ] {
            let s = outline.points.len();
            let tube = straight(7, outline);
            let tris = tube.triangles();
            assert_eq!(tris.len(), tube.triangle_count());
            assert_eq!(tube.triangle_count(), 2 * s * 6 + 2 * (s - 2));
            let mut edges = std::collections::BTreeMap::new();
            for t in &tris {
                for j in 0..3 {
                    *edges.entry((t[j], t[(j + 1) % 3])).or_insert(0) += 1;
                }
            }
            for (&(a, b), &n) in &edges {
                assert_eq!(n, 1, "edge {a}->{b}");
                assert_eq!(edges.get(&(b, a)), Some(&1), "edge {b}->{a}");
            }
            let used: std::collections::BTreeSet<usize> = tris.iter().flatten().copied().collect();
            assert_eq!(used.len(), tube.vertex_count());
        }
    }

    /// Closed and outward: the divergence theorem Σ a·(b × c)/6 over the
    /// triangles gives the prism's volume (polygon area × length), positive.
    #[test]
    fn straight_tube_encloses_its_prism() {
        let outline = SectionOutline::of(&Section::Circle { radius: 0.01 });
        let s = outline.points.len() as f64;
        let polygon = 0.5 * s * 0.01f64.powi(2) * (2.0 * std::f64::consts::PI / s).sin();
        let tube = straight(5, outline);
        let nodes: Vec<Point3<f64>> = (0..5)
            .map(|i| Point3::new(0.1 * i as f64, 0.0, 0.0))
            .collect();
        let v = tube.vertices(&nodes, &[0.0]);
        assert_eq!(v.len(), tube.vertex_count());
        let volume: f64 = tube
            .triangles()
            .iter()
            .map(|t| v[t[0]].coords.dot(&v[t[1]].coords.cross(&v[t[2]].coords)) / 6.0)
            .sum();
        assert!(
            (volume - polygon * 0.4).abs() < 1e-15,
            "{volume} vs {}",
            polygon * 0.4
        );
    }
}
