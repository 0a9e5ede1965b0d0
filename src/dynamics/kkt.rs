//! The saddle-point solve of the constrained equations of motion
//! (docs/theory.md §6):
//!
//!   | M  Gᵀ | | v̇ |   | f |
//!   | G  0  | | λ | = | γ |
//!
//! by the range-space method: with M block-diagonal per body, the Schur
//! complement S = G M⁻¹ Gᵀ is sparse (two constraint blocks couple only if
//! they share a body), S λ = G M⁻¹ f − γ, v̇ = M⁻¹ (f − Gᵀ λ).
//!
//! S is factorised by an envelope (skyline) LDLᵀ (Bathe, Finite Element
//! Procedures, §8.2.3): the fill stays inside each row's envelope, so a chain
//! of N bodies costs O(N). The rows are factorised in the order chosen once
//! by `ordering` (reverse Cuthill–McKee of the constraint blocks when it
//! narrows the envelope, as closed loops need); callers index rows as in g,
//! the permutation is applied inside. Redundant constraints (Bricard) and singular
//! configurations (a four-bar at its dead point) make S singular; a pivot
//! below `PIVOT_TOLERANCE` times its original diagonal marks a dependent
//! equation, which is dropped (its λ is 0): the remaining equations imply it
//! to that tolerance, so the accelerations are those of the consistent
//! constraint set. Dropped pivots are counted so the caller can warn once.

use nalgebra::DVector;

/// Relative pivot size below which an equation is treated as dependent.
pub const PIVOT_TOLERANCE: f64 = 1e-10;

/// Envelope LDLᵀ of a symmetric positive semi-definite matrix, in place, in
/// skyline storage: row i holds its columns env[i]..=i contiguously, so the
/// inner products of the factorisation and of the solves run over contiguous
/// memory (the row-oriented form of Bathe's COLSOL).
#[derive(Debug, Clone)]
pub struct EnvelopeLdl {
    /// Factorised position of each row of g (the identity unless `ordered`).
    position: Vec<usize>,
    /// One row of every cycle (of length > 1) of `position`, from which the
    /// solve permutes in place; empty for the identity.
    cycle_leaders: Vec<usize>,
    /// First column of the envelope of each row (lower triangle).
    env: Vec<usize>,
    /// Offset of row i's first entry (column env[i]) in `a`.
    start: Vec<usize>,
    /// Lower triangle by rows: the matrix on input, L (unit diagonal implied,
    /// the diagonal slot unused) after factor().
    a: Vec<f64>,
    /// D; 0 marks a dropped (dependent) equation.
    d: Vec<f64>,
    /// 1/D, 0 for dropped equations.
    inv_d: Vec<f64>,
    /// The nonzero entries of L below the diagonal by rows, columns in
    /// `l_cols` (ascending within a row) and values in `l_vals`: row i is
    /// `l_start[i]..l_start[i + 1]`. Filled by factor() for the solves
    /// (about half of a planar mechanism's envelope stays exactly zero);
    /// while a row is factorised they hold its nonzero u_ik.
    l_cols: Vec<usize>,
    l_vals: Vec<f64>,
    l_start: Vec<usize>,
    /// The same entries by columns, as (row, l_ik) with rows ascending:
    /// column k is `col_start[k]..col_start[k] + col_len[k]`, room for every
    /// row whose envelope reaches k.
    col_entries: Vec<(usize, f64)>,
    col_start: Vec<usize>,
    col_len: Vec<usize>,
    /// Σ_k u_ik l_jk accumulated per column j of the row being factorised
    /// (zero between rows).
    acc: Vec<f64>,
    /// Dropped pivots in the last factorisation.
    pub dropped: usize,
}

impl EnvelopeLdl {
    /// Rows factorised in the order of g; `env` as described at `env`.
    pub fn new(env: Vec<usize>) -> Self {
        let identity = (0..env.len()).collect();
        Self::ordered(identity, env)
    }

    /// Row i of g factorised as row `position[i]` (a permutation); `env`
    /// is the envelope in the factorised order.
    pub fn ordered(position: Vec<usize>, env: Vec<usize>) -> Self {
        let n = env.len();
        assert_eq!(position.len(), n, "one position per row");
        let mut seen = vec![false; n];
        let mut cycle_leaders = Vec::new();
        for i in 0..n {
            if seen[i] {
                continue;
            }
            let mut j = i;
            while !seen[j] {
                seen[j] = true;
                j = position[j];
            }
            assert_eq!(j, i, "the row positions are not a permutation");
            if position[i] != i {
                cycle_leaders.push(i);
            }
        }
        let mut start = Vec::with_capacity(n);
        let mut len = 0;
        for (i, &e) in env.iter().enumerate() {
            debug_assert!(e <= i);
            start.push(len);
            len += i - e + 1;
        }
        // Column k holds the rows i > k with env[i] ≤ k.
        let mut col_count = vec![0; n];
        for (i, &e) in env.iter().enumerate() {
            for c in &mut col_count[e..i] {
                *c += 1;
            }
        }
        let col_start = col_count
            .iter()
            .scan(0, |next, &c| {
                let s = *next;
                *next += c;
                Some(s)
            })
            .collect();
        EnvelopeLdl {
            position,
            cycle_leaders,
            env,
            start,
            a: vec![0.0; len],
            d: vec![0.0; n],
            inv_d: vec![0.0; n],
            l_cols: vec![0; len],
            l_vals: vec![0.0; len],
            col_entries: vec![(0, 0.0); len],
            col_start,
            col_len: vec![0; n],
            acc: vec![0.0; n],
            l_start: vec![0; n + 1],
            dropped: 0,
        }
    }

    /// Entries stored in the envelope (the factorisation's memory; its work
    /// grows with the envelope's width times this).
    pub fn stored_entries(&self) -> usize {
        self.a.len()
    }

    /// Zero the envelope before a new matrix is accumulated.
    pub fn clear(&mut self) {
        self.a.fill(0.0);
    }

    /// A_ij += v for rows i, j of g, j factorised no later than i (the
    /// tests' assembly; the solver adds runs of columns through
    /// `lower_span_mut`).
    #[cfg(test)]
    fn add(&mut self, i: usize, j: usize, v: f64) {
        self.lower_span_mut(i, j, 1).expect("j not after i")[0] += v;
    }

    /// The stored entries of row i (of g) in the columns of rows j0..j0 + len
    /// (of g, consecutive in the factorised order too, as a constraint
    /// block's rows are), cut at the diagonal: `None` if row j0 is
    /// factorised after row i, else the columns up to min(j0 + len − 1, i)
    /// in the factorised order. For callers that accumulate S by runs of
    /// columns; the rows must lie inside the envelope. Inlined: the
    /// assembly of S calls it once per row of every block pair.
    #[inline(always)]
    pub fn lower_span_mut(&mut self, i: usize, j0: usize, len: usize) -> Option<&mut [f64]> {
        if len == 0 {
            return Some(&mut []);
        }
        let (pi, pj) = (self.position[i], self.position[j0]);
        if pj > pi {
            return None;
        }
        let len = len.min(pi + 1 - pj);
        debug_assert!((0..len).all(|t| self.position[j0 + t] == pj + t));
        debug_assert!(pj >= self.env[pi]);
        let o = self.start[pi] + pj - self.env[pi];
        Some(&mut self.a[o..o + len])
    }

    /// A = L D Lᵀ inside the envelope, dropping dependent pivots. Row by row:
    ///   u_ij = a_ij − Σ_{k<j} u_ik l_jk   (u_ij = l_ij d_j),
    ///   l_ij = u_ij / d_j,  d_i = a_ii − Σ_{k<i} u_ik l_ik.
    /// Only nonzero terms are formed: once u_ik is known it is scattered,
    /// u_ik l_jk into `acc[j]`, over the nonzero entries of column k of L;
    /// each `acc[j]` receives its terms in ascending k, the order of the
    /// sum above, and a skipped term is an exact zero, so every u_ij and
    /// d_i is the one of the sum over the whole envelope, bit for bit. About
    /// half of a planar mechanism's envelope stays exactly zero, and the
    /// work goes with the nonzero products.
    pub fn factor(&mut self) {
        let n = self.env.len();
        let Self {
            env,
            start,
            a,
            d,
            inv_d,
            l_cols,
            l_vals,
            l_start,
            col_entries,
            col_start,
            col_len,
            acc,
            dropped,
            ..
        } = self;
        *dropped = 0;
        col_len.fill(0);
        let mut count = 0;
        for i in 0..n {
            let (ei, si) = (env[i], start[i]);
            let row0 = count;
            l_start[i] = row0;
            let row_i = &mut a[si..si + i + 1 - ei];
            for (j, a_ij) in (ei..i).zip(row_i.iter_mut()) {
                let u = *a_ij - acc[j];
                acc[j] = 0.0;
                *a_ij = u;
                if u == 0.0 {
                    continue;
                }
                l_cols[count] = j;
                l_vals[count] = u;
                count += 1;
                let c0 = col_start[j];
                for &(r, l) in &col_entries[c0..c0 + col_len[j]] {
                    acc[r] += u * l;
                }
            }
            let diag = row_i[i - ei];
            let mut s = diag;
            // l_ik = u_ik / d_k; the columns of dropped pivots (l = 0) leave
            // the lists.
            let mut kept = row0;
            for t in row0..count {
                let (k, u) = (l_cols[t], l_vals[t]);
                let l = u * inv_d[k];
                s -= u * l;
                row_i[k - ei] = l;
                if l != 0.0 {
                    l_cols[kept] = k;
                    l_vals[kept] = l;
                    kept += 1;
                    col_entries[col_start[k] + col_len[k]] = (i, l);
                    col_len[k] += 1;
                }
            }
            count = kept;
            if s > PIVOT_TOLERANCE * diag.abs() && s > 0.0 {
                d[i] = s;
                inv_d[i] = 1.0 / s;
            } else {
                d[i] = 0.0;
                inv_d[i] = 0.0;
                *dropped += 1;
            }
        }
        l_start[n] = count;
    }

    /// Whether equation i was dropped as dependent in the last factorisation.
    pub fn is_dropped(&self, i: usize) -> bool {
        self.d[self.position[i]] == 0.0
    }

    /// Solve A x = b in place (dropped equations get x_i = 0), x and b
    /// indexed as g.
    pub fn solve_mut(&self, x: &mut DVector<f64>) {
        let x = x.as_mut_slice();
        self.to_factorised_order(x);
        self.solve_factorised(x);
        self.to_original_order(x);
    }

    /// x'[position[i]] = x[i], in place, cycle by cycle.
    fn to_factorised_order(&self, x: &mut [f64]) {
        for &s in &self.cycle_leaders {
            let mut carry = x[s];
            let mut j = self.position[s];
            while j != s {
                std::mem::swap(&mut carry, &mut x[j]);
                j = self.position[j];
            }
            x[s] = carry;
        }
    }

    /// x'[i] = x[position[i]], in place (the inverse of `to_factorised_order`).
    fn to_original_order(&self, x: &mut [f64]) {
        for &s in &self.cycle_leaders {
            let first = x[s];
            let mut i = s;
            loop {
                let next = self.position[i];
                if next == s {
                    x[i] = first;
                    break;
                }
                x[i] = x[next];
                i = next;
            }
        }
    }

    /// The solve in the factorised order, over the nonzero entries of L
    /// (the skipped terms are exact zeros).
    fn solve_factorised(&self, x: &mut [f64]) {
        let n = self.env.len();
        for i in 0..n {
            let (cols, vals) = self.l_row(i);
            let s: f64 = cols.iter().zip(vals).map(|(&k, &l)| l * x[k]).sum();
            x[i] -= s;
        }
        for (xi, inv) in x.iter_mut().zip(&self.inv_d) {
            *xi *= inv;
        }
        for i in (0..n).rev() {
            let xi = x[i];
            let (cols, vals) = self.l_row(i);
            for (&k, &l) in cols.iter().zip(vals) {
                x[k] -= l * xi;
            }
        }
    }

    /// Columns and values of the nonzero entries of row i of L below the
    /// diagonal.
    fn l_row(&self, i: usize) -> (&[usize], &[f64]) {
        let r = self.l_start[i]..self.l_start[i + 1];
        (&self.l_cols[r.clone()], &self.l_vals[r])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    /// Reference: a dense SPD solve of the same tridiagonal system.
    #[test]
    fn envelope_ldl_solves_banded_spd_system() {
        let n = 6;
        let env: Vec<usize> = (0..n).map(|i: usize| i.saturating_sub(1)).collect();
        let mut f = EnvelopeLdl::new(env);
        let mut dense = DMatrix::zeros(n, n);
        for i in 0..n {
            f.add(i, i, 4.0 + i as f64);
            dense[(i, i)] = 4.0 + i as f64;
            if i > 0 {
                f.add(i, i - 1, -1.0);
                dense[(i, i - 1)] = -1.0;
                dense[(i - 1, i)] = -1.0;
            }
        }
        f.factor();
        let b = DVector::from_fn(n, |i, _| (i as f64).sin() + 1.0);
        let mut x = b.clone();
        f.solve_mut(&mut x);
        let x_ref = dense.cholesky().expect("SPD").solve(&b);
        assert!((x - x_ref).norm() < 1e-13);
        assert_eq!(f.dropped, 0);
    }

    /// A duplicated (redundant) equation is dropped and the solution still
    /// satisfies the consistent system.
    #[test]
    fn dependent_equation_is_dropped() {
        // S = g gᵀ-like: rows 0 and 1 identical.
        let n = 3;
        let mut f = EnvelopeLdl::new(vec![0, 0, 0]);
        let s = [[2.0, 2.0, 1.0], [2.0, 2.0, 1.0], [1.0, 1.0, 3.0]];
        for (i, row) in s.iter().enumerate() {
            for (j, v) in row.iter().enumerate().take(i + 1) {
                f.add(i, j, *v);
            }
        }
        f.factor();
        assert_eq!(f.dropped, 1);
        let b = DVector::from_vec(vec![3.0, 3.0, 4.0]);
        let mut x = b.clone();
        f.solve_mut(&mut x);
        for i in 0..n {
            let r: f64 = (0..n).map(|j| s[i][j] * x[j]).sum();
            assert!((r - b[i]).abs() < 1e-12, "row {i}: {r} vs {}", b[i]);
        }
    }

    /// An arrow matrix (row 0 coupled to every row) factorised with row 0
    /// last: envelope of one subdiagonal, and the solution in g's order
    /// equals a dense solve of the unpermuted system.
    #[test]
    fn permuted_rows_solve_the_original_system() {
        let n = 5;
        let mut dense = DMatrix::zeros(n, n);
        for i in 0..n {
            dense[(i, i)] = 10.0 + i as f64;
        }
        for i in 1..n {
            dense[(i, 0)] = 1.0 + 0.5 * i as f64;
            dense[(0, i)] = dense[(i, 0)];
        }
        // Row 0 last, the others shifted up by one.
        let position: Vec<usize> = (0..n).map(|i| if i == 0 { n - 1 } else { i - 1 }).collect();
        let env: Vec<usize> = (0..n).map(|p| if p == n - 1 { 0 } else { p }).collect();
        let mut f = EnvelopeLdl::ordered(position.clone(), env);
        for i in 0..n {
            for j in 0..n {
                if position[j] <= position[i] && dense[(i, j)] != 0.0 {
                    f.add(i, j, dense[(i, j)]);
                }
            }
        }
        f.factor();
        assert_eq!(f.dropped, 0);
        let b = DVector::from_fn(n, |i, _| 1.0 + (i as f64).cos());
        let mut x = b.clone();
        f.solve_mut(&mut x);
        let x_ref = dense.cholesky().expect("SPD").solve(&b);
        assert!((&x - &x_ref).norm() < 1e-13, "{x} vs {x_ref}");
    }

    /// Two uncoupled systems interleaved row by row (as a planar
    /// mechanism's in-plane and out-of-plane equations are in S), so half
    /// of the full envelope is exactly zero and stays zero in L, and the
    /// second system has a duplicated equation: the solution equals dense
    /// solves of the two systems separately, the duplicate dropped.
    #[test]
    fn interleaved_uncoupled_systems_solve_like_each_alone() {
        // System a: tridiagonal SPD, 4 rows; system b: 3 rows, b2 = b1.
        let sa = DMatrix::from_fn(4, 4, |i, j| match i.abs_diff(j) {
            0 => 5.0 + i as f64,
            1 => -1.5,
            _ => 0.0,
        });
        let sb = DMatrix::from_row_slice(3, 3, &[4.0, 1.0, 1.0, 1.0, 3.0, 3.0, 1.0, 3.0, 3.0]);
        // Rows of the whole: a0 b0 a1 b1 a2 b2 a3.
        let which = [(0, 0), (1, 0), (0, 1), (1, 1), (0, 2), (1, 2), (0, 3)];
        let n = which.len();
        let mut f = EnvelopeLdl::new(vec![0; n]);
        for i in 0..n {
            for j in 0..=i {
                let ((si, ri), (sj, rj)) = (which[i], which[j]);
                if si == sj {
                    f.add(i, j, if si == 0 { sa[(ri, rj)] } else { sb[(ri, rj)] });
                }
            }
        }
        f.factor();
        assert_eq!(f.dropped, 1);
        let ba = DVector::from_vec(vec![1.0, -2.0, 0.5, 3.0]);
        let bb = DVector::from_vec(vec![2.0, 1.0, 1.0]);
        let mut x = DVector::from_fn(n, |i, _| match which[i] {
            (0, r) => ba[r],
            (_, r) => bb[r],
        });
        f.solve_mut(&mut x);
        let xa = sa.cholesky().expect("SPD").solve(&ba);
        // b without its dependent last equation (λ = 0 there).
        let xb = sb
            .view((0, 0), (2, 2))
            .into_owned()
            .cholesky()
            .expect("SPD");
        let xb = xb.solve(&bb.rows(0, 2).into_owned());
        for (i, &(sys, r)) in which.iter().enumerate() {
            let reference = match (sys, r) {
                (0, r) => xa[r],
                (_, 2) => 0.0,
                (_, r) => xb[r],
            };
            assert!(
                (x[i] - reference).abs() < 1e-13,
                "row {i}: {} vs {reference}",
                x[i]
            );
        }
    }

    #[test]
    #[should_panic(expected = "not a permutation")]
    fn positions_must_be_a_permutation() {
        EnvelopeLdl::ordered(vec![1, 1, 0], vec![0, 0, 0]);
    }
}
