//! Range-space solution of the saddle-point system (see `kkt`) with the
//! body Cholesky factors M = (T L)(T L)ᵀ, T = diag(A, I, I): per block side
//! Z = L⁻¹ Tᵀ Gᵀ (one forward substitution per constraint column), the
//! Schur complement S = G M⁻¹ Gᵀ = Σ_bodies Zᵀ Z assembled block by block
//! from the bodies the blocks share, and M⁻¹ Gᵀ λ = T L⁻ᵀ (Σ Z λ) with one
//! backward substitution per body instead of one per column.

use nalgebra::{DMatrix, DVector};

use super::friction::FrictionMode;
use super::{State, Workspace};

/// `factor_schur` at `state`, unless Z and S already hold the
/// factorisation at the same time, positions and friction modes (G, M and
/// hence S do not depend on v): after a velocity projection the next
/// step's first evaluation is at exactly that point. The reused
/// factorisation is bit-identical to a new one; a rank deficiency is
/// counted again as it would have been.
pub fn factor_schur_at(ws: &mut Workspace, state: &State) {
    let key = &ws.schur_key;
    let same = key.valid
        && key.t.to_bits() == state.t.to_bits()
        && key.q.len() == state.q.len()
        && key
            .q
            .iter()
            .zip(state.q.iter())
            .all(|(a, b)| a.to_bits() == b.to_bits())
        && ws
            .blocks
            .iter()
            .zip(&key.friction)
            .all(|(b, f)| b.friction == *f);
    if same {
        if key.rank_deficient {
            ws.rank_deficient_evaluations += 1;
        }
        return;
    }
    let rank_deficient = factor_schur(ws);
    let Workspace {
        schur_key, blocks, ..
    } = ws;
    schur_key.valid = true;
    schur_key.rank_deficient = rank_deficient;
    schur_key.t = state.t;
    schur_key.q.copy_from(&state.q);
    for (f, b) in schur_key.friction.iter_mut().zip(blocks.iter()) {
        *f = b.friction;
    }
}

/// Z = L⁻¹ Tᵀ Gᵀ for every block side, then S = Zᵀ Z, factorised, at the
/// workspace's current kinematics, mass factors and Jacobians. Returns
/// whether a dependent equation was dropped (counted in
/// `rank_deficient_evaluations`). Forgets `schur_key` (callers may lend
/// other factors, as generalized-α does).
pub fn factor_schur(ws: &mut Workspace) -> bool {
    ws.schur_key.valid = false;
    let Workspace {
        compiled,
        blocks,
        l_inv_gt,
        mass_factor,
        bodies,
        schur,
        rank_deficient_evaluations,
        dependent_equations,
        ..
    } = ws;
    let (friction_blocks, pairs) = (&compiled.friction_blocks, &compiled.pairs);
    for (blk, z) in blocks.iter().zip(l_inv_gt.iter_mut()) {
        for s in 0..2 {
            let (Some(jac), Some(z)) = (blk.jacobian_t[s].as_ref(), z[s].as_mut()) else {
                continue;
            };
            z.as_mut_slice().copy_from_slice(jac.as_slice());
            let b = blk.bodies[s].expect("a block side with a Jacobian acts on a body");
            let dof = z.nrows();
            if dof == 0 {
                continue;
            }
            for col in z.as_mut_slice().chunks_exact_mut(dof) {
                mass_factor[b].forward_world(&bodies[b].rotation, col);
            }
        }
    }
    schur.clear();
    for &(j, sj, k, sk, _) in pairs.iter() {
        let (bj, bk) = (&blocks[j], &blocks[k]);
        let (Some(zj), Some(zk)) = (l_inv_gt[j][sj].as_ref(), l_inv_gt[k][sk].as_ref()) else {
            continue;
        };
        // Column-major dof × rows: column r is a contiguous slice. A rigid
        // body's dof (6) gets its own, unrolled copy of the products.
        let dof = zj.nrows();
        let (zj, zk) = (zj.as_slice(), zk.as_slice());
        match dof {
            6 => add_pair_products_sized::<6>(schur, bj.row0, zj, bk.row0, bk.rows, zk),
            n => add_pair_products(schur, n, bj.row0, zj, bk.row0, bk.rows, zk),
        }
    }
    schur.factor();
    // Empty lock rows of slipping friction joints drop by design.
    let empty = friction_blocks
        .iter()
        .filter(|&&i| matches!(blocks[i].friction, Some(FrictionMode::Slip { .. })))
        .count();
    let rank_deficient = schur.dropped > empty;
    if rank_deficient {
        *rank_deficient_evaluations += 1;
        *dependent_equations = schur.dropped - empty;
    }
    rank_deficient
}

/// S_il += z_j,rᵀ z_k,c for the rows i = row0_j + r ≥ l = row0_k + c of
/// two block sides on one body (dof × rows column-major Z's).
fn add_pair_products(
    schur: &mut super::kkt::EnvelopeLdl,
    dof: usize,
    row0_j: usize,
    zj: &[f64],
    row0_k: usize,
    rows_k: usize,
    zk: &[f64],
) {
    for (r, a) in zj.chunks_exact(dof).enumerate() {
        let Some(row) = pair_row(schur, row0_j + r, row0_k, rows_k) else {
            break;
        };
        for (s, b) in row.iter_mut().zip(zk.chunks_exact(dof)) {
            *s += a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        }
    }
}

/// `add_pair_products` for dof = N known at compile time: the same sums in
/// the same order, unrolled.
fn add_pair_products_sized<const N: usize>(
    schur: &mut super::kkt::EnvelopeLdl,
    row0_j: usize,
    zj: &[f64],
    row0_k: usize,
    rows_k: usize,
    zk: &[f64],
) {
    let (zj, _) = zj.as_chunks::<N>();
    let (zk, _) = zk.as_chunks::<N>();
    for (r, a) in zj.iter().enumerate() {
        let Some(row) = pair_row(schur, row0_j + r, row0_k, rows_k) else {
            break;
        };
        for (s, b) in row.iter_mut().zip(zk) {
            *s += (0..N).map(|k| a[k] * b[k]).sum::<f64>();
        }
    }
}

/// Row i's entries in the columns of block k's rows row0_k.. up to the
/// diagonal in the factorised order (contiguous in the skyline row); `None`
/// if block k is factorised after row i.
#[inline(always)]
fn pair_row(
    schur: &mut super::kkt::EnvelopeLdl,
    i: usize,
    row0_k: usize,
    rows_k: usize,
) -> Option<&mut [f64]> {
    schur.lower_span_mut(i, row0_k, rows_k)
}

/// Per block and side, a dof × rows matrix: Z = L⁻¹ Tᵀ Gᵀ (or, for the
/// generalized-α iteration matrix, with the Cholesky factor of Ĥ in place
/// of M's), laid out like the blocks' Jacobians.
pub type BlockSideMatrices = [[Option<DMatrix<f64>>; 2]];

/// out = α M⁻¹ Gᵀ λ (overwritten): Σ Z λ per body, then x ← T L⁻ᵀ x.
pub fn minv_gt_times(ws: &Workspace, lambda: &DVector<f64>, alpha: f64, out: &mut DVector<f64>) {
    out.as_mut_slice().fill(0.0);
    add_y_times(ws, &ws.l_inv_gt, lambda, alpha, out);
    apply_l_inv_t(ws, out);
}

/// out += α Y λ for per-block-side matrices Y (every block side of `ws.blocks`).
pub fn add_y_times(
    ws: &Workspace,
    y: &BlockSideMatrices,
    lambda: &DVector<f64>,
    alpha: f64,
    out: &mut DVector<f64>,
) {
    for (blk, y) in ws.blocks.iter().zip(y.iter()) {
        let lam = lambda.rows(blk.row0, blk.rows);
        for s in 0..2 {
            let Some(y) = y[s].as_ref() else { continue };
            let b = blk.bodies[s].expect("side with Y acts on a body");
            let o = ws.compiled.layout.v_offset[b];
            let mut seg = out.rows_mut(o, y.nrows());
            seg.gemv(alpha, y, &lam, 1.0);
        }
    }
}

/// out = Yᵀ x for per-block-side matrices Y (every constraint row).
pub fn yt_times(ws: &Workspace, y: &BlockSideMatrices, x: &DVector<f64>, out: &mut DVector<f64>) {
    out.fill(0.0);
    for (blk, y) in ws.blocks.iter().zip(y.iter()) {
        for s in 0..2 {
            let Some(y) = y[s].as_ref() else { continue };
            let b = blk.bodies[s].expect("side with Y acts on a body");
            let o = ws.compiled.layout.v_offset[b];
            let mut seg = out.rows_mut(blk.row0, blk.rows);
            seg.gemv_tr(1.0, y, &x.rows(o, y.nrows()), 1.0);
        }
    }
}

/// out = G x (every constraint row).
pub fn g_times(ws: &Workspace, x: &DVector<f64>, out: &mut DVector<f64>) {
    out.as_mut_slice().fill(0.0);
    for blk in &ws.blocks {
        for s in 0..2 {
            let Some(jac) = blk.jacobian_t[s].as_ref() else {
                continue;
            };
            let b = blk.bodies[s].expect("side with a Jacobian acts on a body");
            let o = ws.compiled.layout.v_offset[b];
            let mut seg = out.rows_mut(blk.row0, blk.rows);
            seg.gemv_tr(1.0, jac, &x.rows(o, jac.nrows()), 1.0);
        }
    }
}

/// out += α Gᵀ λ (the constraint forces of multipliers λ).
pub fn add_gt_times(ws: &Workspace, lambda: &DVector<f64>, alpha: f64, out: &mut DVector<f64>) {
    for blk in &ws.blocks {
        let lam = lambda.rows(blk.row0, blk.rows);
        for s in 0..2 {
            let Some(jac) = blk.jacobian_t[s].as_ref() else {
                continue;
            };
            let b = blk.bodies[s].expect("side with a Jacobian acts on a body");
            let o = ws.compiled.layout.v_offset[b];
            let mut seg = out.rows_mut(o, jac.nrows());
            seg.gemv(alpha, jac, &lam, 1.0);
        }
    }
}

/// x ← M⁻¹ x, body by body.
pub fn apply_minv(ws: &Workspace, x: &mut DVector<f64>) {
    for b in 0..ws.bodies.len() {
        let (o, dof) = (ws.compiled.layout.v_offset[b], ws.compiled.layout.dof(b));
        ws.mass_factor[b].solve_world(&ws.bodies[b].rotation, x.rows_mut(o, dof));
    }
}

/// x ← L⁻¹ Tᵀ x, body by body (the first half of `apply_minv`).
pub fn apply_l_inv(ws: &Workspace, x: &mut DVector<f64>) {
    let x = x.as_mut_slice();
    for b in 0..ws.bodies.len() {
        let (o, dof) = (ws.compiled.layout.v_offset[b], ws.compiled.layout.dof(b));
        ws.mass_factor[b].forward_world(&ws.bodies[b].rotation, &mut x[o..o + dof]);
    }
}

/// x ← T L⁻ᵀ x, body by body (the second half of `apply_minv`).
pub fn apply_l_inv_t(ws: &Workspace, x: &mut DVector<f64>) {
    let x = x.as_mut_slice();
    for b in 0..ws.bodies.len() {
        let (o, dof) = (ws.compiled.layout.v_offset[b], ws.compiled.layout.dof(b));
        ws.mass_factor[b].backward_world(&ws.bodies[b].rotation, &mut x[o..o + dof]);
    }
}

/// out = M x, body by body, with M = T M̄ Tᵀ, T = diag(A, I, I): the
/// translational part is rotated into the body frame, multiplied by M̄ and
/// rotated back.
pub fn mass_times(ws: &Workspace, x: &DVector<f64>, out: &mut DVector<f64>) {
    for b in 0..ws.bodies.len() {
        let (o, dof) = (ws.compiled.layout.v_offset[b], ws.compiled.layout.dof(b));
        let a = &ws.bodies[b].rotation;
        let mbar = &ws.mass_body[b];
        let xr = a.transpose() * x.fixed_rows::<3>(o);
        let xb = |j: usize| if j < 3 { xr[j] } else { x[o + j] };
        for i in 0..dof {
            out[o + i] = (0..dof).map(|j| mbar[(i, j)] * xb(j)).sum();
        }
        let yw = a * out.fixed_rows::<3>(o);
        out.fixed_rows_mut::<3>(o).copy_from(&yw);
    }
}
