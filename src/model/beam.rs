//! The `<flexible><beam>` description: geometry, material and section of a
//! straight beam that starts at the link frame origin.

use nalgebra::Matrix3;

/// The link-frame axis the beam runs along.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BeamAxis {
    X,
    Y,
    Z,
}

impl BeamAxis {
    pub fn as_str(self) -> &'static str {
        match self {
            BeamAxis::X => "x",
            BeamAxis::Y => "y",
            BeamAxis::Z => "z",
        }
    }

    /// Rotation from beam-local axes (x along the beam, y the section `width`
    /// direction, z the section `height` direction) to link-frame axes. The map
    /// is the cyclic permutation, so axis="x" is the identity, axis="y" sends
    /// (x,y,z)_beam to (y,z,x)_link and axis="z" to (z,x,y)_link.
    pub fn beam_to_link(self) -> Matrix3<f64> {
        match self {
            BeamAxis::X => Matrix3::identity(),
            BeamAxis::Y => Matrix3::new(0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0),
            BeamAxis::Z => Matrix3::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0),
        }
    }
}

/// Linear isotropic material.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Young's modulus E, Pa.
    pub youngs_modulus: f64,
    /// Density ρ, kg/m³.
    pub density: f64,
    /// Poisson's ratio ν (shear modulus G = E / (2(1+ν))).
    pub poisson_ratio: f64,
}

impl Material {
    pub fn shear_modulus(&self) -> f64 {
        self.youngs_modulus / (2.0 * (1.0 + self.poisson_ratio))
    }
}

/// Cross-section of the beam (beam-local y = width direction, z = height direction).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Section {
    Rectangle {
        width: f64,
        height: f64,
    },
    Circle {
        radius: f64,
    },
    Tube {
        outer_radius: f64,
        inner_radius: f64,
    },
    /// Explicit properties: area A, second moments I_yy = ∫z² dA, I_zz = ∫y² dA,
    /// Saint-Venant torsion constant J.
    General {
        area: f64,
        iyy: f64,
        izz: f64,
        torsion: f64,
    },
}

/// A lumped mass on the beam centre line, `position` metres from the beam start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointMass {
    pub position: f64,
    pub mass: f64,
}

/// A straight Euler–Bernoulli beam starting at the link frame origin.
#[derive(Debug, Clone, PartialEq)]
pub struct BeamSpec {
    pub axis: BeamAxis,
    /// m
    pub length: f64,
    /// Minimum number of finite elements (the mesh adds nodes at `stations`).
    pub elements: usize,
    pub material: Material,
    pub section: Section,
    pub point_masses: Vec<PointMass>,
    /// Distances from the beam start (m) where the mesh must have a node:
    /// joints, loop joints and spring attachments on this link. Point-mass
    /// positions are added by the mesher itself.
    pub stations: Vec<f64>,
}
