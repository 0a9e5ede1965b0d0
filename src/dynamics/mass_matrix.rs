//! The body mass matrix of the floating frame of reference formulation
//! (docs/theory.md §2, Shabana ch. 5), in the velocity coordinates [Ṙ, ω̄, ṗ]:
//!
//!   M = T M̄ Tᵀ,  T = diag(A, I, I),
//!   M̄ = | m I     −S̃_t    S̄    |
//!       |  S̃_t    Ī_θθ    Ī_θf  |
//!       |  S̄ᵀ     Ī_θfᵀ   I     |
//!
//! with S_t = S̄₀ + S̄ p, Ī_θθ = ∫ρ(ūᵀū I − ū ūᵀ) dV, Ī_θf = ∫ρ ū~ S dV and
//! m_ff = I (mass-normalised modes). M̄ is factorised per body by blocks
//! (`BodyMassFactor`: the constant modal block first, then the 6 × 6 Schur
//! complement of the rigid-body block); since T is orthogonal,
//! M⁻¹ = T M̄⁻¹ Tᵀ.

use nalgebra::{DMatrix, DVector, DVectorViewMut, Matrix3, Vector3};

use crate::model::{Body, Effect, Model};

/// The deformation-dependent inertia integrals of one body at its current p,
/// with the constant stacks of shape integrals they are evaluated from.
#[derive(Debug, Clone)]
pub struct DeformedInertia {
    /// n_m (0 for a rigid body).
    nm: usize,
    /// S_t = ∫ρ ū dV = S̄₀ + S̄ p.
    pub s_t: Vector3<f64>,
    /// E = ∫ρ ū ūᵀ dV (the inertia tensor about the origin is tr(E) I − E).
    pub second_moment: Matrix3<f64>,
    /// C_kl = ∫ρ ū_k S_l dV = J_kl + S_lk p, the nine rows of n_m entries
    /// stacked: C_kl at rows (3k + l) n_m .. (3k + l + 1) n_m.
    c: DVector<f64>,
    /// Constant: J_kl stacked as `c` (C at p = 0).
    j_stack: DVector<f64>,
    /// Constant: S_lk stacked as `c`, 9 n_m × n_m, so that C = J + S_stack p
    /// is one matrix–vector product.
    s_stack: DMatrix<f64>,
    /// Constant: G_i = S_{i+1,i+2} − S_{i+2,i+1} (indices mod 3), the
    /// antisymmetric combinations of the Coriolis term of h_f
    /// (`forces::add_quadratic_velocity`).
    pub coriolis: [DMatrix<f64>; 3],
}

impl DeformedInertia {
    pub fn new(body: &Body) -> Self {
        let nm = body.mode_count();
        let mut d = DeformedInertia {
            nm,
            s_t: body.inertia.first_moment,
            second_moment: second_moment_of(body),
            c: DVector::zeros(9 * nm),
            j_stack: DVector::zeros(9 * nm),
            s_stack: DMatrix::zeros(9 * nm, nm),
            coriolis: std::array::from_fn(|_| DMatrix::zeros(nm, nm)),
        };
        if let Some(f) = &body.flexible {
            let ig = &f.integrals;
            for k in 0..3 {
                for l in 0..3 {
                    let r = (3 * k + l) * nm;
                    d.j_stack.rows_mut(r, nm).copy_from(&ig.j_kl[k][l]);
                    d.s_stack.rows_mut(r, nm).copy_from(&ig.s_kl[l][k]);
                }
            }
            d.c.copy_from(&d.j_stack);
            for (i, g) in d.coriolis.iter_mut().enumerate() {
                let (j, k) = ((i + 1) % 3, (i + 2) % 3);
                *g = &ig.s_kl[j][k] - &ig.s_kl[k][j];
            }
        }
        d
    }

    /// Evaluate at the modal coordinates p (docs/theory.md §2 with ū = ū₀ + S p):
    ///   S_t = S̄₀ + S̄ p,
    ///   C_kl = J_kl + S_lk p              (one stacked product, 9 n_m × n_m),
    ///   E_kl = E⁰_kl + J_kl·p + p·C_lk,
    /// the last since p·C_lk = J_lk·p + pᵀ S_kl p: the quadratic term comes
    /// from C without a second product with S_kl.
    pub fn update(&mut self, body: &Body, p: &DVector<f64>) {
        let Some(f) = &body.flexible else { return };
        let ig = &f.integrals;
        self.s_t = ig.first_moment + &ig.s_bar * p;
        // C = J + Σ_a (column a of S_stack) p_a, column by column (contiguous).
        let nm = self.nm;
        let c = self.c.as_mut_slice();
        c.copy_from_slice(self.j_stack.as_slice());
        if nm > 0 {
            for (col, &pa) in self.s_stack.as_slice().chunks_exact(9 * nm).zip(p.iter()) {
                for (ci, si) in c.iter_mut().zip(col) {
                    *ci += si * pa;
                }
            }
        }
        for k in 0..3 {
            for l in k..3 {
                let e = ig.second_moment[(k, l)] + ig.j_kl[k][l].dot(p) + self.c_kl(l, k).dot(p);
                self.second_moment[(k, l)] = e;
                self.second_moment[(l, k)] = e;
            }
        }
    }

    /// C_kl (n_m entries).
    #[inline]
    pub fn c_kl(&self, k: usize, l: usize) -> nalgebra::DVectorView<'_, f64> {
        self.c.rows((3 * k + l) * self.nm, self.nm)
    }

    /// C_kl as a slice.
    #[inline]
    pub fn c_kl_slice(&self, k: usize, l: usize) -> &[f64] {
        let r = (3 * k + l) * self.nm;
        &self.c.as_slice()[r..r + self.nm]
    }

    /// Ī_θθ = tr(E) I − E.
    pub fn inertia_tensor(&self) -> Matrix3<f64> {
        Matrix3::identity() * self.second_moment.trace() - self.second_moment
    }

    /// Entry (i, a) of Ī_θf = ∫ρ ū~ S: Σ_jk ε_ijk C_jk,a = C_jk,a − C_kj,a
    /// with (i, j, k) cyclic.
    pub fn inertia_theta_f(&self, i: usize, a: usize) -> f64 {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        let nm = self.nm;
        self.c[(3 * j + k) * nm + a] - self.c[(3 * k + j) * nm + a]
    }
}

fn second_moment_of(body: &Body) -> Matrix3<f64> {
    match &body.flexible {
        Some(f) => f.integrals.second_moment,
        None => {
            let i = body.inertia.inertia_origin;
            Matrix3::identity() * (0.5 * i.trace()) - i
        }
    }
}

/// Whether M̄ of this body changes with p (and must be rebuilt every evaluation).
pub fn mass_matrix_varies(model: &Model, body: &Body) -> bool {
    body.flexible.is_some() && model.effects.contains(Effect::DeformationInertia)
}

/// Assemble M̄ of one body into `out` ((6+n_m)², zeroed here).
pub fn body_mass_matrix(body: &Body, inertia: &DeformedInertia, out: &mut DMatrix<f64>) {
    out.as_mut_slice().fill(0.0);
    let m = body.inertia.mass;
    for i in 0..3 {
        out[(i, i)] = m;
    }
    if let Some(f) = &body.flexible {
        let nm = f.omega.len();
        for i in 0..3 {
            for a in 0..nm {
                let s = f.integrals.s_bar[(i, a)];
                out[(i, 6 + a)] = s;
                out[(6 + a, i)] = s;
            }
        }
        for a in 0..nm {
            out[(6 + a, 6 + a)] = 1.0;
        }
    }
    update_body_mass_matrix(inertia, out);
}

/// Rewrite the entries of M̄ that depend on p (S̃_t, Ī_θθ, Ī_θf) in `out`,
/// which holds M̄ of the same body (`body_mass_matrix`); m I, S̄ and m_ff
/// are constant.
pub fn update_body_mass_matrix(inertia: &DeformedInertia, out: &mut DMatrix<f64>) {
    let st = inertia.s_t.cross_matrix();
    let ith = inertia.inertia_tensor();
    for i in 0..3 {
        for j in 0..3 {
            out[(i, 3 + j)] = -st[(i, j)];
            out[(3 + i, j)] = st[(i, j)];
            out[(3 + i, 3 + j)] = ith[(i, j)];
        }
    }
    for i in 0..3 {
        for a in 0..inertia.nm {
            let v = inertia.inertia_theta_f(i, a);
            out[(3 + i, 6 + a)] = v;
            out[(6 + a, 3 + i)] = v;
        }
    }
}

/// A factorised body mass matrix, M̄ = U Uᵀ by blocks (block Cholesky with
/// the modal block eliminated first; docs/theory.md §2):
///
///   M̄ = | m_rr  m_rf |,  m_ff = L_f L_fᵀ,  X = L_f⁻¹ m_fr  (n_m × 6),
///       | m_fr  m_ff |   S = m_rr − Xᵀ X = L_s L_sᵀ       (6 × 6),
///
///   U = | L_s  Xᵀ  |,   U Uᵀ = | L_s L_sᵀ + XᵀX   Xᵀ L_fᵀ  | = M̄.
///       | 0    L_f |           | L_f X           L_f L_fᵀ |
///
/// Solves: U y = x is y_f = L_f⁻¹ x_f, y_r = L_s⁻¹ (x_r − Xᵀ y_f);
/// Uᵀ z = y is z_r = L_s⁻ᵀ y_r, z_f = L_f⁻ᵀ (y_f − X z_r).
///
/// With mass-normalised modes m_ff = I (docs/theory.md §4), so L_f = I and
/// X = m_fr, and an evaluation whose M̄ changes with p (`factor_unit_modal`)
/// forms only the 6 × 6 Schur complement S and its Cholesky factor. A rigid
/// body (n_m = 0) is the plain Cholesky factor of its 6 × 6 block.
#[derive(Debug, Clone)]
pub struct BodyMassFactor {
    /// n_m = dof − 6.
    nm: usize,
    /// L_s (lower triangle), row-major: (L_s)_ik at `ls[6 i + k]`, k ≤ i.
    ls: [f64; 36],
    /// 1 / (L_s)_ii (the solves multiply instead of dividing).
    ls_inv: [f64; 6],
    /// X row by row: X_ai at `x[6 a + i]` (a row of 6 contiguous).
    x: Vec<f64>,
    /// L_f (lower triangle), row-major n_m × n_m, unused when `unit_modal`.
    lf: Vec<f64>,
    /// 1 / (L_f)_aa.
    lf_inv: Vec<f64>,
    /// Whether m_ff = I, so that L_f = I.
    unit_modal: bool,
    /// Whether the factor is valid (false before the first successful
    /// factorisation and after a failed one).
    valid: bool,
}

impl BodyMassFactor {
    pub fn new(dof: usize) -> Self {
        let nm = dof - 6;
        BodyMassFactor {
            nm,
            ls: [0.0; 36],
            ls_inv: [0.0; 6],
            x: vec![0.0; 6 * nm],
            lf: vec![0.0; nm * nm],
            lf_inv: vec![0.0; nm],
            unit_modal: false,
            valid: false,
        }
    }

    /// Factorise a symmetric `m` by blocks (see the type): L_f by
    /// Cholesky–Banachiewicz, X by forward substitution, then S and L_s;
    /// false when `m` is not positive definite (m_ff or S is not).
    pub fn factor(&mut self, m: &DMatrix<f64>) -> bool {
        let nm = self.nm;
        debug_assert_eq!((m.nrows(), m.ncols()), (6 + nm, 6 + nm));
        self.valid = false;
        self.unit_modal = false;
        if !cholesky_rows(nm, |a, b| m[(6 + a, 6 + b)], &mut self.lf, &mut self.lf_inv) {
            return false;
        }
        self.copy_m_fr(m);
        // X = L_f⁻¹ m_fr, all six columns at once, row a after rows b < a:
        //   X_a = (m_fr,a − Σ_{b<a} (L_f)_ab X_b) / (L_f)_aa.
        let (lf, x) = (&self.lf, &mut self.x);
        for a in 0..nm {
            let (done, rest) = x.split_at_mut(6 * a);
            let row = &mut rest[..6];
            for (b, xb) in done.chunks_exact(6).enumerate() {
                let l = lf[a * nm + b];
                for (r, xbi) in row.iter_mut().zip(xb) {
                    *r -= l * xbi;
                }
            }
            for r in row.iter_mut() {
                *r *= self.lf_inv[a];
            }
        }
        self.factor_schur(m)
    }

    /// Factorise M̄ with m_ff = I (mass-normalised modes, as
    /// `body_mass_matrix` builds it): X = m_fr, then S and L_s only.
    pub fn factor_unit_modal(&mut self, m: &DMatrix<f64>) -> bool {
        let nm = self.nm;
        debug_assert_eq!((m.nrows(), m.ncols()), (6 + nm, 6 + nm));
        // Checked entry by entry: a debug check must not allocate either
        // (tests/no_alloc.rs runs in the dev profile).
        debug_assert!(
            (0..nm).all(|a| (0..nm).all(|b| m[(6 + a, 6 + b)] == if a == b { 1.0 } else { 0.0 }))
        );
        self.valid = false;
        self.unit_modal = true;
        self.copy_m_fr(m);
        self.factor_schur(m)
    }

    /// X ← m_fr (rows 6.. of the first six columns of `m`).
    fn copy_m_fr(&mut self, m: &DMatrix<f64>) {
        let n = 6 + self.nm;
        let m = m.as_slice();
        for (a, row) in self.x.chunks_exact_mut(6).enumerate() {
            for (i, r) in row.iter_mut().enumerate() {
                *r = m[i * n + 6 + a];
            }
        }
    }

    /// S = m_rr − Σ_a X_aᵀ X_a (X_a row a of X, one rank-1 update per row),
    /// lower triangle, then L_s.
    fn factor_schur(&mut self, m: &DMatrix<f64>) -> bool {
        let mut s = [0.0; 36];
        for i in 0..6 {
            for j in 0..=i {
                s[6 * i + j] = m[(i, j)];
            }
        }
        for xa in self.x.chunks_exact(6) {
            for i in 0..6 {
                for j in 0..=i {
                    s[6 * i + j] -= xa[i] * xa[j];
                }
            }
        }
        self.valid = cholesky_rows(6, |i, j| s[6 * i + j], &mut self.ls, &mut self.ls_inv);
        self.valid
    }

    /// x ← M̄⁻¹ x: U y = x, then Uᵀ x = y.
    pub fn solve_mut(&self, x: &mut [f64]) {
        self.forward_mut(x);
        self.backward_mut(x);
    }

    /// x ← U⁻¹ x: x_f ← L_f⁻¹ x_f, x_r ← L_s⁻¹ (x_r − Xᵀ x_f).
    #[inline]
    pub fn forward_mut(&self, x: &mut [f64]) {
        let nm = self.nm;
        debug_assert_eq!(x.len(), 6 + nm);
        let (xr, xf) = x.split_at_mut(6);
        if !self.unit_modal {
            forward_sized(nm, &self.lf, &self.lf_inv, xf);
        }
        for (xa, fa) in self.x.chunks_exact(6).zip(xf.iter()) {
            for (r, xai) in xr.iter_mut().zip(xa) {
                *r -= xai * fa;
            }
        }
        // Size known: the compiler unrolls the 6 × 6 substitution.
        forward_sized(6, &self.ls, &self.ls_inv, xr);
    }

    /// x ← U⁻ᵀ x: x_r ← L_s⁻ᵀ x_r, x_f ← L_f⁻ᵀ (x_f − X x_r).
    #[inline]
    pub fn backward_mut(&self, x: &mut [f64]) {
        let nm = self.nm;
        debug_assert_eq!(x.len(), 6 + nm);
        let (xr, xf) = x.split_at_mut(6);
        backward_sized(6, &self.ls, &self.ls_inv, xr);
        for (xa, fa) in self.x.chunks_exact(6).zip(xf.iter_mut()) {
            *fa -= xa.iter().zip(xr.iter()).map(|(a, b)| a * b).sum::<f64>();
        }
        if !self.unit_modal {
            backward_sized(nm, &self.lf, &self.lf_inv, xf);
        }
    }

    /// x ← M⁻¹ x for the body's velocity block, with M = T M̄ Tᵀ:
    /// rotate the translational part to the body frame, solve, rotate back.
    pub fn solve_world(&self, rotation: &Matrix3<f64>, mut x: DVectorViewMut<f64>) {
        self.forward_world(rotation, x.as_mut_slice());
        self.backward_world(rotation, x.as_mut_slice());
    }

    /// The first half of `solve_world`, x ← U⁻¹ Tᵀ x (M = (TU)(TU)ᵀ):
    /// rotate the translational part to the body frame, forward-substitute.
    /// Does nothing without a valid factor (as `solve_world`).
    #[inline]
    pub fn forward_world(&self, rotation: &Matrix3<f64>, x: &mut [f64]) {
        if !self.valid {
            return;
        }
        let xr = rotation.transpose() * Vector3::new(x[0], x[1], x[2]);
        x[..3].copy_from_slice(xr.as_slice());
        self.forward_mut(x);
    }

    /// The second half of `solve_world`, x ← T U⁻ᵀ x: backward-substitute,
    /// rotate the translational part back to the world.
    #[inline]
    pub fn backward_world(&self, rotation: &Matrix3<f64>, x: &mut [f64]) {
        if !self.valid {
            return;
        }
        self.backward_mut(x);
        let xw = rotation * Vector3::new(x[0], x[1], x[2]);
        x[..3].copy_from_slice(xw.as_slice());
    }
}

/// Cholesky–Banachiewicz of the symmetric n × n matrix with entries `a(i, j)`
/// (read for j ≤ i only):
///   L_jj = √(a_jj − Σ_{k<j} L_jk²),  L_ij = (a_ij − Σ_{k<j} L_ik L_jk) / L_jj (i > j),
/// into `l` (row-major, lower triangle) and `inv_diag` = 1 / L_ii; false
/// when it is not positive definite.
#[inline(always)]
fn cholesky_rows(
    n: usize,
    a: impl Fn(usize, usize) -> f64,
    l: &mut [f64],
    inv_diag: &mut [f64],
) -> bool {
    for i in 0..n {
        for j in 0..=i {
            let (row_i, row_j) = (i * n, j * n);
            let mut s = a(i, j);
            for k in 0..j {
                s -= l[row_i + k] * l[row_j + k];
            }
            if i == j {
                // Also rejects NaN.
                if s.is_nan() || s <= 0.0 {
                    return false;
                }
                l[row_i + i] = s.sqrt();
                inv_diag[i] = 1.0 / l[row_i + i];
            } else {
                l[row_i + j] = s * inv_diag[j];
            }
        }
    }
    true
}

/// Forward substitution with L row-major n × n (see `BodyMassFactor`);
/// inlined so that a constant n specialises it.
#[inline(always)]
fn forward_sized(n: usize, l: &[f64], inv: &[f64], x: &mut [f64]) {
    let (l, inv, x) = (&l[..n * n], &inv[..n], &mut x[..n]);
    for i in 0..n {
        let row = &l[i * n..i * n + i];
        let s = x[i] - row.iter().zip(&x[..i]).map(|(a, b)| a * b).sum::<f64>();
        x[i] = s * inv[i];
    }
}

/// Backward substitution with Lᵀ (see `forward_sized`).
#[inline(always)]
fn backward_sized(n: usize, l: &[f64], inv: &[f64], x: &mut [f64]) {
    let (l, inv, x) = (&l[..n * n], &inv[..n], &mut x[..n]);
    for i in (0..n).rev() {
        let xi = x[i] * inv[i];
        x[i] = xi;
        for (xk, lik) in x[..i].iter_mut().zip(&l[i * n..i * n + i]) {
            *xk -= lik * xi;
        }
    }
}

/// ½ vᵀ M v for one body, with M = T M̄ Tᵀ: the translational velocity is
/// rotated into the body frame first.
pub fn body_kinetic_energy(mbar: &DMatrix<f64>, rotation: &Matrix3<f64>, v: &[f64]) -> f64 {
    let n = v.len();
    let vr = rotation.transpose() * Vector3::new(v[0], v[1], v[2]);
    let vb = |i: usize| if i < 3 { vr[i] } else { v[i] };
    let mut t = 0.0;
    for i in 0..n {
        let mut row = 0.0;
        for j in 0..n {
            row += mbar[(i, j)] * vb(j);
        }
        t += vb(i) * row;
    }
    0.5 * t
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An SPD matrix of a flexible body's size (6 + 5 modes), with its
    /// modal block replaced by I when `unit`.
    fn spd(n: usize, unit: bool) -> DMatrix<f64> {
        let a = DMatrix::from_fn(n, n, |i, j| {
            ((i * 7 + j * 3) % 5) as f64 - 2.0 + 0.1 * i as f64
        });
        let mut m = &a * a.transpose() + DMatrix::identity(n, n);
        if unit {
            // D M D with D = diag(1, …, 1, m_aa^-½) has a unit modal
            // diagonal; set that block to I and shrink the coupling so that
            // it stays SPD (asserted with nalgebra's Cholesky).
            let mut d = DVector::from_element(n, 1.0);
            for a in 6..n {
                d[a] = 1.0 / m[(a, a)].sqrt();
            }
            m = DMatrix::from_diagonal(&d) * m * DMatrix::from_diagonal(&d);
            m.view_mut((6, 6), (n - 6, n - 6)).fill_with_identity();
            m.view_mut((6, 0), (n - 6, 6)).scale_mut(0.3);
            m.view_mut((0, 6), (6, n - 6)).scale_mut(0.3);
            assert!(m.clone().cholesky().is_some());
        }
        m
    }

    /// x ← M̄⁻¹ x against nalgebra's Cholesky solve, and U⁻¹ alone through
    /// |U⁻¹ b|² = bᵀ M̄⁻¹ b (true of any factor M̄ = U Uᵀ).
    fn check_solves(f: &BodyMassFactor, m: &DMatrix<f64>) {
        let n = m.nrows();
        let b = DVector::from_fn(n, |i, _| (i as f64).cos());
        let x_ref = m.clone().cholesky().expect("SPD").solve(&b);
        let mut x = b.clone();
        f.solve_mut(x.as_mut_slice());
        assert!(
            (&x - &x_ref).norm() < 1e-12 * x_ref.norm(),
            "{}",
            (x - &x_ref).norm()
        );
        let mut y = b.clone();
        f.forward_mut(y.as_mut_slice());
        let q = b.dot(&x_ref);
        assert!((y.norm_squared() - q).abs() < 1e-12 * q.abs());
        f.backward_mut(y.as_mut_slice());
        assert!((y - x_ref).norm() < 1e-12 * x.norm());
    }

    #[test]
    fn body_mass_factor_matches_nalgebra_cholesky() {
        let n = 11;
        let m = spd(n, false);
        let mut f = BodyMassFactor::new(n);
        assert!(f.factor(&m));
        check_solves(&f, &m);
        let mut rigid = BodyMassFactor::new(6);
        let m6 = spd(6, false);
        assert!(rigid.factor(&m6));
        check_solves(&rigid, &m6);
        let mut indefinite = m.clone();
        indefinite[(3, 3)] = -1.0;
        assert!(!f.factor(&indefinite));
        let mut modal_indefinite = m;
        modal_indefinite[(8, 8)] = -1.0;
        assert!(!f.factor(&modal_indefinite));
    }

    /// The unit-modal-block path against nalgebra, and against the general
    /// block factorisation of the same matrix.
    #[test]
    fn unit_modal_factor_matches_nalgebra_cholesky() {
        let n = 11;
        let m = spd(n, true);
        let mut f = BodyMassFactor::new(n);
        assert!(f.factor_unit_modal(&m));
        check_solves(&f, &m);
        let mut general = BodyMassFactor::new(n);
        assert!(general.factor(&m));
        check_solves(&general, &m);
        // A rigid-body block that m_rf m_fr exceeds: S not positive definite.
        let mut big = m;
        big.view_mut((6, 3), (n - 6, 1)).fill(10.0);
        big.view_mut((3, 6), (1, n - 6)).fill(10.0);
        assert!(!f.factor_unit_modal(&big));
    }
}
