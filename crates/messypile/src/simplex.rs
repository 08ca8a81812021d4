//! A small exact LP in three variables: `minimise c·x subject to gᵣ·x ≥ qᵣ`,
//! `x ∈ ℝ³` free — one item's support plane with everything else fixed
//! (DESIGN §3: the plane of least height at the centre of mass that lies on
//! or above every candidate point).
//!
//! Solved through its dual, `maximise q·μ subject to Σ μᵣ gᵣ = c, μ ≥ 0`, by
//! the two-phase tableau simplex with Bland's rule (Bland 1977), which
//! cannot cycle, so it always terminates: at most a few pivots per point in
//! practice. The optimal basis names the three *active* rows, the dual
//! values `μ` are their support forces, and the primal `x` solves the 3 × 3
//! system of the active rows. The answer is a vertex, so it is exact up to
//! the rounding of that one 3 × 3 solve.

/// A row `g · x ≥ q`.
pub type Row3 = ([f64; 3], f64);

/// The solution of a three-variable LP.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lp3Solution {
    /// The minimiser.
    pub x: [f64; 3],
    /// Indices of the three active rows (the optimal basis).
    pub basis: [usize; 3],
    /// Their dual values (≥ 0): the forces the rows carry.
    pub mu: [f64; 3],
    /// Pivots taken.
    pub pivots: u32,
}

/// Why a three-variable LP has no solution.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lp3Error {
    /// The objective decreases without bound (the rows do not pin `x`:
    /// `c` is not a non-negative combination of the rows' normals).
    Unbounded,
    /// The pivot limit was reached (rounding trouble; never seen).
    PivotLimit,
    /// The active rows are singular (degenerate input).
    Singular,
}

/// Relative size below which a tableau entry is treated as zero.
const PIVOT_EPS: f64 = 1e-12;

/// Solves `min c·x s.t. rows`, see the module doc.
///
/// # Errors
/// [`Lp3Error`] when the LP is unbounded or degenerate.
pub fn solve_lp3(c: [f64; 3], rows: &[Row3]) -> Result<Lp3Solution, Lp3Error> {
    let m = rows.len();
    // Columns: m row-duals, then 3 artificials; tableau rows: the 3
    // equality constraints (signs flipped so the right side is ≥ 0).
    let ncol = m + 3;
    let width = ncol + 1;
    let mut t = vec![0.0; 3 * width];
    let sign: [f64; 3] = core::array::from_fn(|k| if c[k] < 0.0 { -1.0 } else { 1.0 });
    let scale = rows
        .iter()
        .fold(c.iter().fold(0.0f64, |a, v| a.max(v.abs())), |a, r| r.0.iter().fold(a, |a, v| a.max(v.abs())));
    let eps = PIVOT_EPS * scale.max(f64::MIN_POSITIVE);
    for k in 0..3 {
        for (r, row) in rows.iter().enumerate() {
            t[k * width + r] = sign[k] * row.0[k];
        }
        t[k * width + m + k] = 1.0;
        t[k * width + ncol] = sign[k] * c[k];
    }
    let mut basis = [m, m + 1, m + 2];
    let mut pivots = 0u32;
    let limit = 64 + 8 * m as u32;
    // Phase 1: maximise -Σ artificials; phase 2: maximise q·μ.
    for phase in 0..2 {
        let cost = |col: usize| -> f64 {
            if phase == 0 {
                if col >= m {
                    -1.0
                } else {
                    0.0
                }
            } else if col >= m {
                // Artificials may not re-enter in phase 2.
                f64::NEG_INFINITY
            } else {
                rows[col].1
            }
        };
        loop {
            // Reduced cost of column j: cost_j - Σ_k cost(basis_k) t_kj.
            let cb: [f64; 3] = core::array::from_fn(|k| {
                let v = cost(basis[k]);
                if v.is_finite() {
                    v
                } else {
                    0.0
                }
            });
            let mut entering = None;
            for j in 0..ncol {
                if basis.contains(&j) {
                    continue;
                }
                let cj = cost(j);
                if !cj.is_finite() {
                    continue;
                }
                let rc = cj - (0..3).map(|k| cb[k] * t[k * width + j]).sum::<f64>();
                // Bland: the first improving column.
                if rc > eps * (1.0 + cj.abs()) {
                    entering = Some(j);
                    break;
                }
            }
            let Some(j) = entering else { break };
            // Ratio test; Bland's tie-break on the smallest basic index.
            let mut leave: Option<(usize, f64)> = None;
            for k in 0..3 {
                let a = t[k * width + j];
                if a > eps {
                    let ratio = t[k * width + ncol] / a;
                    match leave {
                        Some((kk, r)) if ratio > r || (ratio == r && basis[k] > basis[kk]) => {}
                        _ => leave = Some((k, ratio)),
                    }
                }
            }
            let Some((k, _)) = leave else {
                // The dual is unbounded: the primal is infeasible. Cannot
                // happen for rows that include the table under a footprint,
                // reported rather than assumed.
                return Err(Lp3Error::Unbounded);
            };
            pivot(&mut t, width, k, j);
            basis[k] = j;
            pivots += 1;
            if pivots > limit {
                return Err(Lp3Error::PivotLimit);
            }
        }
        if phase == 0 {
            let infeas: f64 = (0..3).filter(|&k| basis[k] >= m).map(|k| t[k * width + ncol]).sum();
            if infeas > 1e-9 * (1.0 + c.iter().map(|v| v.abs()).sum::<f64>()) {
                return Err(Lp3Error::Unbounded);
            }
            // Drive zero-level artificials out of the basis.
            for k in 0..3 {
                if basis[k] >= m {
                    let col = (0..m).filter(|j| !basis.contains(j)).find(|&j| t[k * width + j].abs() > eps);
                    match col {
                        Some(j) => {
                            pivot(&mut t, width, k, j);
                            basis[k] = j;
                        }
                        None => return Err(Lp3Error::Unbounded),
                    }
                }
            }
        }
    }
    let mu: [f64; 3] = core::array::from_fn(|k| t[k * width + ncol].max(0.0));
    let g: [[f64; 3]; 3] = core::array::from_fn(|k| rows[basis[k]].0);
    let q: [f64; 3] = core::array::from_fn(|k| rows[basis[k]].1);
    let x = solve3(g, q).ok_or(Lp3Error::Singular)?;
    Ok(Lp3Solution { x, basis, mu, pivots })
}

fn pivot(t: &mut [f64], width: usize, k: usize, j: usize) {
    let p = t[k * width + j];
    for v in &mut t[k * width..(k + 1) * width] {
        *v /= p;
    }
    for r in 0..3 {
        if r != k {
            let f = t[r * width + j];
            if f != 0.0 {
                for col in 0..width {
                    t[r * width + col] -= f * t[k * width + col];
                }
            }
        }
    }
}

/// Solves the 3 × 3 system `rows · x = q` by Gaussian elimination with
/// partial pivoting; `None` when singular.
#[must_use]
pub fn solve3(rows: [[f64; 3]; 3], q: [f64; 3]) -> Option<[f64; 3]> {
    let mut a = [[0.0; 4]; 3];
    for k in 0..3 {
        a[k] = [rows[k][0], rows[k][1], rows[k][2], q[k]];
    }
    let scale = rows.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    for col in 0..3 {
        let p = (col..3).max_by(|&r, &s| a[r][col].abs().total_cmp(&a[s][col].abs()).then(s.cmp(&r)))?;
        if !(a[p][col].abs() > 1e-14 * scale) {
            return None;
        }
        a.swap(col, p);
        for r in col + 1..3 {
            let f = a[r][col] / a[col][col];
            for k in col..4 {
                a[r][k] -= f * a[col][k];
            }
        }
    }
    let mut x = [0.0; 3];
    for r in (0..3).rev() {
        let s: f64 = (r + 1..3).map(|k| a[r][k] * x[k]).sum();
        x[r] = (a[r][3] - s) / a[r][r];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A plane `y = a x + b z + e` over points `(x, y, z)`: rows
    /// `(x, z, 1) · (a, b, e) ≥ y`, objective the height at `(cx, cz)`.
    fn plane_rows(points: &[[f64; 3]]) -> Vec<Row3> {
        points.iter().map(|p| ([p[0], p[2], 1.0], p[1])).collect()
    }

    #[test]
    fn flat_square_gives_its_height() {
        let rows = plane_rows(&[[0.0, 1.0, 0.0], [1.0, 1.0, 0.0], [1.0, 1.0, 1.0], [0.0, 1.0, 1.0]]);
        let s = solve_lp3([0.5, 0.5, 1.0], &rows).unwrap();
        assert!((s.x[2] - 1.0).abs() < 1e-15 && s.x[0].abs() < 1e-15 && s.x[1].abs() < 1e-15, "{s:?}");
        let total: f64 = s.mu.iter().sum();
        assert!((total - 1.0).abs() < 1e-12, "forces carry the unit weight: {s:?}");
    }

    #[test]
    fn ramp_over_the_centre() {
        // Two low corners and one high edge: the plane through them.
        let rows = plane_rows(&[[0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0, 2.0, 0.0], [1.0, 2.0, 1.0], [0.5, 0.5, 0.5]]);
        let s = solve_lp3([0.5, 0.5, 1.0], &rows).unwrap();
        let h = s.x[0] * 0.5 + s.x[1] * 0.5 + s.x[2];
        assert!((h - 1.0).abs() < 1e-15, "{s:?}");
    }

    #[test]
    fn unpinned_is_unbounded() {
        // Points all on one line: the plane can turn about it for ever.
        let rows = plane_rows(&[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]);
        assert_eq!(solve_lp3([0.5, 0.5, 1.0], &rows), Err(Lp3Error::Unbounded));
    }
}
