//! Inertia shape integrals: rigid limit against closed-form beam inertia,
//! modal orthonormality, and the modal S̄, S_kl, J_kl against an independent
//! quadrature of the interpolated nodal mode shapes.

use flexdyn::fem::{assemble, shape_integrals};
use flexdyn::modal::reduce_beam;
use flexdyn::model::{
    BeamAxis, BeamSpec, FlexibleBody, Material, ModalReference, ModesSpec, PointMass, Section,
};
use nalgebra::{DMatrix, Matrix3, Matrix3xX, Vector3};

const RHO: f64 = 2700.0;
const W: f64 = 0.02;
const H: f64 = 0.03;
const L: f64 = 1.2;

fn beam(axis: BeamAxis, elements: usize) -> BeamSpec {
    BeamSpec {
        axis,
        length: L,
        elements,
        material: Material {
            youngs_modulus: 7.0e10,
            density: RHO,
            poisson_ratio: 0.33,
        },
        section: Section::Rectangle {
            width: W,
            height: H,
        },
        point_masses: vec![
            PointMass {
                position: 0.37,
                mass: 1.5,
            },
            PointMass {
                position: L,
                mass: 0.8,
            },
        ],
        stations: vec![0.61],
    }
}

fn modes(count: usize, reference: ModalReference) -> ModesSpec {
    ModesSpec {
        count,
        reference,
        damping_ratio: None,
        plane: None,
    }
}

fn rel_err(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

/// Link-frame position of the beam-local point (x, y, z) for each axis
/// (interface: y = width direction, z = height direction, cyclic map).
fn to_link(axis: BeamAxis, v: Vector3<f64>) -> Vector3<f64> {
    match axis {
        BeamAxis::X => v,
        BeamAxis::Y => Vector3::new(v.z, v.x, v.y),
        BeamAxis::Z => Vector3::new(v.y, v.z, v.x),
    }
}

fn from_link(axis: BeamAxis, v: Vector3<f64>) -> Vector3<f64> {
    match axis {
        BeamAxis::X => v,
        BeamAxis::Y => Vector3::new(v.y, v.z, v.x),
        BeamAxis::Z => Vector3::new(v.z, v.x, v.y),
    }
}

#[test]
fn rigid_limit_mass_centre_and_inertia_for_axis_x_and_z() {
    let mb = RHO * W * H * L;
    let pm = [(0.37, 1.5), (L, 0.8)];
    let mass = mb + pm.iter().map(|p| p.1).sum::<f64>();
    let along = mb * L / 2.0 + pm.iter().map(|p| p.0 * p.1).sum::<f64>();
    let along2 = mb * L * L / 3.0 + pm.iter().map(|p| p.0 * p.0 * p.1).sum::<f64>();
    // Beam-local inertia about the origin: axis, width (y) and height (z) directions.
    let i_axis = mb * (W * W + H * H) / 12.0;
    let i_about_y = along2 + mb * H * H / 12.0;
    let i_about_z = along2 + mb * W * W / 12.0;
    let cases = [
        (
            BeamAxis::X,
            Vector3::new(along, 0.0, 0.0),
            Matrix3::from_diagonal(&Vector3::new(i_axis, i_about_y, i_about_z)),
        ),
        // axis z: beam x → link z, width → link x, height → link y.
        (
            BeamAxis::Z,
            Vector3::new(0.0, 0.0, along),
            Matrix3::from_diagonal(&Vector3::new(i_about_y, i_about_z, i_axis)),
        ),
    ];
    for (axis, first, inertia) in cases {
        for reference in [ModalReference::Clamped, ModalReference::Free] {
            let body = reduce_beam(&beam(axis, 10), &modes(4, reference)).expect("reduce");
            let i = &body.integrals;
            assert!(
                rel_err(i.mass, mass) < 1e-12,
                "{axis:?} mass {} vs {mass}",
                i.mass
            );
            assert!(
                (i.first_moment - first).norm() < 1e-12 * first.norm(),
                "{axis:?} S0 {}",
                i.first_moment
            );
            let com = i.first_moment / i.mass;
            assert!((com - first / mass).norm() < 1e-12 * com.norm());
            let got = i.inertia_origin();
            assert!(
                (got - inertia).amax() < 1e-12 * inertia.amax(),
                "{axis:?} inertia {got} vs {inertia}"
            );
        }
    }
}

/// B_m (n_f × n_m) rebuilt from the nodal outputs of a beam along x.
fn modal_matrix(body: &FlexibleBody) -> DMatrix<f64> {
    let nodes = body.node_stations.len();
    let nm = body.omega.len();
    DMatrix::from_fn(6 * nodes, nm, |r, j| {
        let (node, d) = (r / 6, r % 6);
        if d < 3 {
            body.node_translation[node][(d, j)]
        } else {
            body.node_rotation[node][(d - 3, j)]
        }
    })
}

#[test]
fn modes_are_mass_orthonormal_and_diagonalise_stiffness() {
    let spec = beam(BeamAxis::X, 12);
    let fe = assemble(&spec).expect("assemble");
    for reference in [ModalReference::Clamped, ModalReference::Free] {
        let body = reduce_beam(&spec, &modes(8, reference)).expect("reduce");
        let b = modal_matrix(&body);
        let nm = b.ncols();
        let eye = DMatrix::<f64>::identity(nm, nm);
        assert!(
            (b.transpose() * &fe.mass * &b - &eye).amax() < 1e-10,
            "{reference:?} BᵀMB"
        );
        let w2 = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
            nm,
            body.omega.iter().map(|w| w * w),
        ));
        let max = body.omega[nm - 1].powi(2);
        assert!(
            (b.transpose() * &fe.stiffness * &b - w2).amax() < 1e-10 * max,
            "{reference:?} BᵀKB"
        );
        let s = &body.integrals.s_kl;
        assert!(
            (&s[0][0] + &s[1][1] + &s[2][2] - &eye).amax() < 1e-10,
            "{reference:?} Σ S_kk"
        );
    }
}

#[test]
fn fe_form_diagonal_shape_integrals_sum_to_the_mass_matrix() {
    let fe = assemble(&beam(BeamAxis::X, 7)).expect("assemble");
    let si = shape_integrals(&fe);
    let sum = si.s_kl_dense(0, 0) + si.s_kl_dense(1, 1) + si.s_kl_dense(2, 2);
    assert!((&sum - &fe.mass).amax() < 1e-12 * fe.mass.amax());
    // Translating every node by e_k moves all mass: S̄ e_k-pattern = m.
    for k in 0..3 {
        let total: f64 = (0..fe.node_stations.len())
            .map(|n| si.s_bar[(k, 6 * n + k)])
            .sum();
        assert!(rel_err(total, si.mass) < 1e-12);
    }
}

/// 8-point Gauss–Legendre on [−1, 1].
const GAUSS_8: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
];

/// Cubic with values p0, p1 and slopes m0, m1 at the ends of [0, h], at s.
fn hermite(s: f64, h: f64, p0: f64, m0: f64, p1: f64, m1: f64) -> f64 {
    // Newton form from the four conditions: p = p0 + m0 s + c s² + d s³.
    let c = (3.0 * (p1 - p0) / h - 2.0 * m0 - m1) / h;
    let d = (m0 + m1 - 2.0 * (p1 - p0) / h) / (h * h);
    p0 + m0 * s + c * s * s + d * s * s * s
}

struct Reference {
    mass: f64,
    first: Vector3<f64>,
    second: Matrix3<f64>,
    s_bar: Matrix3xX<f64>,
    s_kl: [[DMatrix<f64>; 3]; 3],
    j_kl: [[DMatrix<f64>; 3]; 3],
}

impl Reference {
    fn new(nm: usize) -> Self {
        Reference {
            mass: 0.0,
            first: Vector3::zeros(),
            second: Matrix3::zeros(),
            s_bar: Matrix3xX::zeros(nm),
            s_kl: std::array::from_fn(|_| std::array::from_fn(|_| DMatrix::zeros(nm, nm))),
            j_kl: std::array::from_fn(|_| std::array::from_fn(|_| DMatrix::zeros(1, nm))),
        }
    }

    /// Add a mass `dm` at undeformed link position `u0` moving by `s` (3 × n_m).
    fn add(&mut self, dm: f64, u0: Vector3<f64>, s: &Matrix3xX<f64>) {
        self.mass += dm;
        self.first += dm * u0;
        self.second += dm * u0 * u0.transpose();
        self.s_bar += dm * s;
        for k in 0..3 {
            for l in 0..3 {
                self.s_kl[k][l] += dm * s.row(k).transpose() * s.row(l);
                self.j_kl[k][l] += (dm * u0[k]) * s.row(l);
            }
        }
    }
}

/// Integrate the deformation field of the nodal mode shapes independently:
/// per element 3 sub-intervals × 8 Gauss points along x and 3 × 3 Gauss points
/// over the rectangular section, centre-line Hermite/linear interpolation
/// of the nodal values plus the torsional section rotation.
fn reference_integrals(body: &FlexibleBody) -> Reference {
    let axis = body.beam.axis;
    let nm = body.omega.len();
    let mut out = Reference::new(nm);
    let g3 = [
        (-(0.6f64).sqrt(), 5.0 / 9.0),
        (0.0, 8.0 / 9.0),
        ((0.6f64).sqrt(), 5.0 / 9.0),
    ];
    let beam_t =
        |n: usize, j: usize| from_link(axis, body.node_translation[n].column(j).into_owned());
    let beam_r = |n: usize, j: usize| from_link(axis, body.node_rotation[n].column(j).into_owned());
    for e in 0..body.node_stations.len() - 1 {
        let (xa, xb) = (body.node_stations[e], body.node_stations[e + 1]);
        let h = xb - xa;
        for sub in 0..3 {
            let (s0, s1) = (h * sub as f64 / 3.0, h * (sub + 1) as f64 / 3.0);
            for &(gx, wx) in &GAUSS_8 {
                let s = 0.5 * (s0 + s1) + 0.5 * (s1 - s0) * gx;
                let x = xa + s;
                let centre = Matrix3xX::from_fn(nm, |d, j| {
                    let (ta, tb, ra, rb) = (
                        beam_t(e, j),
                        beam_t(e + 1, j),
                        beam_r(e, j),
                        beam_r(e + 1, j),
                    );
                    match d {
                        0 => ta.x + (tb.x - ta.x) * s / h,
                        1 => hermite(s, h, ta.y, ra.z, tb.y, rb.z),
                        _ => hermite(s, h, ta.z, -ra.y, tb.z, -rb.y),
                    }
                });
                let twist: Vec<f64> = (0..nm)
                    .map(|j| beam_r(e, j).x + (beam_r(e + 1, j).x - beam_r(e, j).x) * s / h)
                    .collect();
                for &(gy, wy) in &g3 {
                    for &(gz, wz) in &g3 {
                        let (y, z) = (0.5 * W * gy, 0.5 * H * gz);
                        let dm = RHO * (0.5 * (s1 - s0) * wx) * (0.5 * W * wy) * (0.5 * H * wz);
                        let field = Matrix3xX::from_fn(nm, |d, j| match d {
                            0 => centre[(0, j)],
                            1 => centre[(1, j)] - z * twist[j],
                            _ => centre[(2, j)] + y * twist[j],
                        });
                        let link = Matrix3xX::from_fn(nm, |d, j| {
                            to_link(axis, field.column(j).into_owned())[d]
                        });
                        out.add(dm, to_link(axis, Vector3::new(x, y, z)), &link);
                    }
                }
            }
        }
    }
    for p in &body.beam.point_masses {
        let node = body.node_at(p.position).expect("point-mass node");
        out.add(
            p.mass,
            to_link(axis, Vector3::new(p.position, 0.0, 0.0)),
            &body.node_translation[node],
        );
    }
    out
}

#[test]
fn modal_integrals_match_an_independent_quadrature_of_the_mode_shapes() {
    for axis in [BeamAxis::X, BeamAxis::Y, BeamAxis::Z] {
        for reference in [ModalReference::Clamped, ModalReference::Free] {
            let body = reduce_beam(&beam(axis, 9), &modes(7, reference)).expect("reduce");
            let r = reference_integrals(&body);
            let i = &body.integrals;
            let tag = format!("{axis:?} {reference:?}");
            assert!(rel_err(i.mass, r.mass) < 1e-12, "{tag} mass");
            assert!(
                (i.first_moment - r.first).amax() < 1e-12 * r.first.amax(),
                "{tag} S0"
            );
            assert!(
                (i.second_moment - r.second).amax() < 1e-12 * r.second.amax(),
                "{tag} second moment"
            );
            let scale = r.s_bar.amax().max(1e-3 * r.mass.sqrt());
            assert!(
                (&i.s_bar - &r.s_bar).amax() < 1e-10 * scale,
                "{tag} S̄ {} vs {}",
                i.s_bar,
                r.s_bar
            );
            let s_scale = (0..9)
                .map(|q| r.s_kl[q / 3][q % 3].amax())
                .fold(0.0, f64::max);
            // Free modes satisfy the mean-axis conditions, so many J_kl vanish:
            // floor the scale at √m·L (J of a unit-normalised mode).
            let j_scale = (0..9)
                .map(|q| r.j_kl[q / 3][q % 3].amax())
                .fold(r.mass.sqrt() * L, f64::max);
            for k in 0..3 {
                for l in 0..3 {
                    let ds = (&i.s_kl[k][l] - &r.s_kl[k][l]).amax();
                    assert!(ds < 1e-10 * s_scale, "{tag} S_{k}{l} differs by {ds}");
                    let dj = (i.j_kl[k][l].transpose() - &r.j_kl[k][l]).amax();
                    assert!(dj < 1e-10 * j_scale, "{tag} J_{k}{l} differs by {dj}");
                }
            }
        }
    }
}
