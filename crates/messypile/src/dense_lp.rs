//! A small dense linear program with two objectives taken in order,
//!
//! ```text
//! minimise   (c₁ · x, then c₂ · x)   subject to   A x = b,   x ≥ 0,
//! ```
//!
//! solved by the tableau simplex from a given feasible basis (Dantzig 1963,
//! ch. 9; the second objective is the "lexicographic" phase 2 that keeps
//! the first objective's row: only a column whose first reduced cost is
//! zero may enter once the first objective is optimal, so the second is
//! minimised over the first's optimal face without leaving it).
//!
//! For problems of tens of rows and hundreds of columns, as one item's
//! friction certificate ([`crate::friction`]) is: the whole tableau is
//! updated at each pivot, `O(rows × columns)`. Dantzig's rule (most negative
//! reduced cost) until [`DEGENERATE_RUN`] pivots in a row make no progress,
//! then Bland's rule (Bland 1977: lowest index enters, ties in the ratio test
//! go to the lowest basic index), which cannot cycle. Everything is
//! sequential f64 arithmetic: the same bits on every target.

/// A reduced cost above `-COST_EPS` counts as ≥ 0 (dimensionless: the
/// callers scale their rows and costs to order 1).
pub const COST_EPS: f64 = 1e-11;

/// A column entry at most this is not a pivot candidate in the ratio test
/// (dimensionless, as [`COST_EPS`]): dividing by it would amplify rounding.
/// Measured on a card resting on a card (its contact points 1 µm apart in
/// height, so nearly parallel columns): 1e-11 let the tableau pivot on
/// entries of ~1e-10 and its basic values drifted by 2e-6.
pub const PIVOT_EPS: f64 = 1e-9;

/// Basic values may fall this far below 0 within a step of the ratio test
/// (dimensionless, Harris's tolerance), so that it can choose the largest
/// pivot among near-ties.
pub const FEASIBILITY_TOL: f64 = 1e-12;

/// A pivot that lowers its objective by at most this is degenerate
/// (dimensionless, as [`COST_EPS`]).
pub const DEGENERATE_GAIN: f64 = 1e-14;

/// Pivots in a row that leave both objectives unchanged before Bland's rule
/// takes over from Dantzig's.
pub const DEGENERATE_RUN: u32 = 16;

/// Why a dense LP was not solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DenseLpError {
    /// The arrays' lengths disagree with `rows × columns`.
    Shape,
    /// `basis[row]` is not a unit column with its 1 in `row`, or some
    /// `b[row] < 0`: the start is not a feasible basis.
    Start(usize),
    /// An objective decreases without bound (never, when both cost vectors
    /// are ≥ 0 as the friction certificate's are).
    Unbounded,
    /// The pivot limit was reached.
    PivotLimit,
}

/// An optimal vertex.
#[derive(Clone, Debug, PartialEq)]
pub struct DenseLpSolution {
    /// The minimiser, one value per column.
    pub x: Vec<f64>,
    /// `(c₁ · x, c₂ · x)`.
    pub objective: [f64; 2],
    /// Pivots taken.
    pub pivots: u32,
}

/// Solves `minimise (c₁ · x, c₂ · x) subject to A x = b, x ≥ 0` from the
/// feasible basis `basis` (one column per row). `a` is row-major,
/// `rows × columns`; `costs` holds `c₁` then `c₂`, each `columns` long.
///
/// # Errors
/// [`DenseLpError`]: a bad shape or start, an unbounded objective, or more
/// than `max_pivots` pivots.
pub fn solve_lex(
    a: &[f64],
    b: &[f64],
    costs: [&[f64]; 2],
    basis: &[usize],
    max_pivots: u32,
) -> Result<DenseLpSolution, DenseLpError> {
    let m = b.len();
    let n = costs[0].len();
    if a.len() != m * n || costs[1].len() != n || basis.len() != m {
        return Err(DenseLpError::Shape);
    }
    for (r, &j) in basis.iter().enumerate() {
        let unit = j < n && (0..m).all(|i| a[i * n + j] == if i == r { 1.0 } else { 0.0 });
        if !unit || !(b[r] >= 0.0) {
            return Err(DenseLpError::Start(r));
        }
    }
    // The tableau: m constraint rows [A | b], then the two reduced-cost rows
    // [c_k − c_k,B A | −c_k,B b] (B = I at the start).
    let w = n + 1;
    let mut t = vec![0.0; (m + 2) * w];
    for i in 0..m {
        t[i * w..i * w + n].copy_from_slice(&a[i * n..(i + 1) * n]);
        t[i * w + n] = b[i];
    }
    for (k, c) in costs.iter().enumerate() {
        let row = (m + k) * w;
        t[row..row + n].copy_from_slice(c);
        for i in 0..m {
            let cb = c[basis[i]];
            if cb != 0.0 {
                for j in 0..w {
                    t[row + j] -= cb * t[i * w + j];
                }
            }
        }
    }
    let mut basis = basis.to_vec();
    let mut pivots = 0u32;
    let mut degenerate = 0u32;
    let mut eligible = None;
    loop {
        let phase = usize::from(eligible.is_some());
        let Some(e) = entering(&t, m, w, degenerate >= DEGENERATE_RUN, &mut eligible) else { break };
        if phase == 0 && eligible.is_some() {
            // The first objective is optimal: the second's run starts afresh.
            degenerate = 0;
        }
        let rc = t[(m + usize::from(eligible.is_some())) * w + e];
        let bland = degenerate >= DEGENERATE_RUN;
        // Ratio test. Under Dantzig's rule in two passes (Harris 1973): the
        // largest step that keeps every basic value above −FEASIBILITY_TOL,
        // then, among the rows that block within it, the largest pivot,
        // which keeps the tableau's rounding small. Under Bland's rule the
        // textbook test (least ratio, ties to the lowest basic index), which
        // its proof of termination needs.
        let mut bound = f64::INFINITY;
        for i in 0..m {
            let v = t[i * w + e];
            if v > PIVOT_EPS {
                let slack = if bland { 0.0 } else { FEASIBILITY_TOL };
                bound = bound.min((t[i * w + n].max(0.0) + slack) / v);
            }
        }
        let mut leave: Option<(usize, f64)> = None;
        for i in 0..m {
            let v = t[i * w + e];
            if v > PIVOT_EPS && t[i * w + n].max(0.0) / v <= bound {
                let better = match leave {
                    None => true,
                    Some((l, best)) => (!bland && v > best) || ((bland || v == best) && basis[i] < basis[l]),
                };
                if better {
                    leave = Some((i, v));
                }
            }
        }
        let Some((r, _)) = leave else { return Err(DenseLpError::Unbounded) };
        let ratio = t[r * w + n].max(0.0) / t[r * w + e];
        if pivots >= max_pivots {
            return Err(DenseLpError::PivotLimit);
        }
        pivot(&mut t, w, r, e);
        basis[r] = e;
        pivots += 1;
        // A step that lowers neither objective by more than rounding.
        degenerate = if ratio * -rc <= DEGENERATE_GAIN { degenerate + 1 } else { 0 };
    }
    // The basic values afresh from the original columns (B x_B = b by
    // Gaussian elimination with partial pivoting): the tableau's own carry
    // the rounding of every pivot.
    let mut x = vec![0.0; n];
    let xb = solve_basis(a, b, n, &basis).unwrap_or_else(|| (0..m).map(|i| t[i * w + n]).collect());
    for (&j, v) in basis.iter().zip(xb) {
        x[j] = v.max(0.0);
    }
    let objective = [0, 1].map(|k| costs[k].iter().zip(&x).map(|(c, v)| c * v).sum());
    Ok(DenseLpSolution { x, objective, pivots })
}

/// The column to enter, if any: one that lowers the first objective; once
/// none does, one of those the first objective's optimum lets move
/// (`eligible`, frozen then, so rounding in later pivots cannot bring the
/// first objective back: the two phases would then trade a rounding's
/// worth back and forth forever) that lowers the second.
fn entering(t: &[f64], m: usize, w: usize, bland: bool, eligible: &mut Option<Vec<bool>>) -> Option<usize> {
    let n = w - 1;
    let (r1, r2) = (&t[m * w..m * w + n], &t[(m + 1) * w..(m + 1) * w + n]);
    let pick = |rc: &dyn Fn(usize) -> Option<f64>| {
        let mut best: Option<(usize, f64)> = None;
        for j in 0..n {
            let Some(v) = rc(j) else { continue };
            if v < -COST_EPS && best.is_none_or(|(_, b)| v < b) {
                best = Some((j, v));
                if bland {
                    break;
                }
            }
        }
        best.map(|(j, _)| j)
    };
    if eligible.is_none() {
        if let Some(j) = pick(&|j| Some(r1[j])) {
            return Some(j);
        }
        *eligible = Some(r1.iter().map(|&v| v <= COST_EPS).collect());
    }
    let ok = eligible.as_deref().unwrap_or(&[]);
    pick(&|j| if ok[j] { Some(r2[j]) } else { None })
}

/// Solves `B y = b` for the basis columns of `a` (`n` columns, row-major);
/// `None` when `B` is singular to working precision.
fn solve_basis(a: &[f64], b: &[f64], n: usize, basis: &[usize]) -> Option<Vec<f64>> {
    let m = b.len();
    let w = m + 1;
    let mut lu = vec![0.0; m * w];
    for i in 0..m {
        for (k, &j) in basis.iter().enumerate() {
            lu[i * w + k] = a[i * n + j];
        }
        lu[i * w + m] = b[i];
    }
    for k in 0..m {
        let p = (k..m).max_by(|&i, &j| lu[i * w + k].abs().total_cmp(&lu[j * w + k].abs()).then(j.cmp(&i)))?;
        if !(lu[p * w + k].abs() > 0.0) {
            return None;
        }
        if p != k {
            for j in 0..w {
                lu.swap(k * w + j, p * w + j);
            }
        }
        for i in k + 1..m {
            let f = lu[i * w + k] / lu[k * w + k];
            if f != 0.0 {
                for j in k..w {
                    lu[i * w + j] -= f * lu[k * w + j];
                }
            }
        }
    }
    let mut y = vec![0.0; m];
    for k in (0..m).rev() {
        let mut v = lu[k * w + m];
        for j in k + 1..m {
            v -= lu[k * w + j] * y[j];
        }
        y[k] = v / lu[k * w + k];
    }
    Some(y)
}

/// Pivots the tableau on row `r`, column `e`.
fn pivot(t: &mut [f64], w: usize, r: usize, e: usize) {
    let inv = 1.0 / t[r * w + e];
    for j in 0..w {
        t[r * w + j] *= inv;
    }
    t[r * w + e] = 1.0;
    let (before, rest) = t.split_at_mut(r * w);
    let (row, after) = rest.split_at_mut(w);
    for other in before.chunks_exact_mut(w).chain(after.chunks_exact_mut(w)) {
        let f = other[e];
        if f != 0.0 {
            for (o, p) in other.iter_mut().zip(row.iter()) {
                *o -= f * p;
            }
            other[e] = 0.0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x₀ + x₁ = 1 with slack-free start on an artificial column 2:
    /// minimise the artificial first, then prefer x₁ (cost 1) over x₀ (2).
    #[test]
    fn lexicographic_phase_two_stays_on_the_first_objectives_optimum() {
        let a = [1.0, 1.0, 1.0];
        let s = solve_lex(&a, &[1.0], [&[0.0, 0.0, 1.0], &[2.0, 1.0, 0.0]], &[2], 100).unwrap();
        assert_eq!(s.x, vec![0.0, 1.0, 0.0]);
        assert_eq!(s.objective, [0.0, 1.0]);
    }

    #[test]
    fn an_infeasible_problem_ends_at_its_least_first_objective() {
        // −x₀ + s = 2: s = 2 + x₀ is least, 2, at x₀ = 0.
        let a = [-1.0, 1.0];
        let s = solve_lex(&a, &[2.0], [&[0.0, 1.0], &[1.0, 0.0]], &[1], 100).unwrap();
        assert_eq!(s.x, vec![0.0, 2.0]);
        assert_eq!(s.objective, [2.0, 0.0]);
    }

    #[test]
    fn a_start_that_is_not_a_unit_column_is_refused() {
        let a = [1.0, 2.0];
        assert_eq!(solve_lex(&a, &[1.0], [&[0.0, 1.0], &[0.0, 0.0]], &[1], 10), Err(DenseLpError::Start(0)));
        assert_eq!(solve_lex(&a, &[1.0], [&[0.0], &[0.0, 0.0]], &[0], 10), Err(DenseLpError::Shape));
        assert_eq!(solve_lex(&[1.0], &[-1.0], [&[1.0], &[0.0]], &[0], 10), Err(DenseLpError::Start(0)));
    }

    #[test]
    fn a_degenerate_cycle_prone_problem_terminates() {
        // Beale's (1955) cycling example under Dantzig's rule, in equality
        // form with slacks 4, 5, 6 as the start: minimise
        // −¾x₀ + 20x₁ − ½x₂ + 6x₃.
        let a = [
            0.25, -8.0, -1.0, 9.0, 1.0, 0.0, 0.0, //
            0.5, -12.0, -0.5, 3.0, 0.0, 1.0, 0.0, //
            0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
        ];
        let c1 = [-0.75, 20.0, -0.5, 6.0, 0.0, 0.0, 0.0];
        let s = solve_lex(&a, &[0.0, 0.0, 1.0], [&c1, &[0.0; 7]], &[4, 5, 6], 1000).unwrap();
        assert!((s.objective[0] + 1.25).abs() < 1e-12, "{s:?}");
    }
}
