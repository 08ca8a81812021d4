//! The whole pile as one linear program, solved by an active-set (primal
//! simplex) method that uses the pile's structure (DESIGN §3).
//!
//! Each item `j` has three variables `xⱼ` (its bottom plane's two slopes and
//! height, or increments of them). Each row couples at most two items, the
//! upper `u` and the lower `d < u` (or the table):
//!
//! ```text
//! minimise   Σⱼ cⱼ · xⱼ                        (potential energy)
//! subject to g_up · x_u + g_down · x_d ≥ rhs    (u on or above d)
//! ```
//!
//! Why not a general solver: the start is already a vertex of a very
//! particular shape. Solving each item in placement order with everything
//! below it fixed (a three-variable LP, [`crate::simplex`]) gives a
//! feasible point where every item has three active rows of its own, so the
//! active matrix `B₀` is block lower-triangular with 3 × 3 diagonal blocks:
//! `B₀ x = r` is forward substitution item by item, `B₀ᵀ λ = c` backward,
//! both O(N). (The items may be placed for another objective than the
//! LP's, [`solve_pile_with`]: mode `believable` places each for its weight
//! and the loads expected on it, a start the optimum is nearer to.) The
//! multipliers `λ` of the active rows are the contact
//! forces. Where they are all ≥ 0 the start is optimal: a static
//! equilibrium. Otherwise the row with the most negative force is released
//! (the item tips off that support, carrying what lies on it), the step
//! stops at the first row that becomes active, and that row enters. Each
//! such exchange is a rank-one change of the active matrix, kept as a
//! Sherman–Morrison–Woodbury correction of `B₀` (a k × k capacitance matrix
//! after k exchanges), so a pivot costs O(N·k), not O(N³); a small LP
//! (at most [`DENSE_MAX_VARIABLES`]) keeps the inverse itself instead,
//! updated in place by each exchange (O(N²), and a step direction is one
//! of its columns). Dantzig's rule
//! is used until a run of degenerate pivots, then Bland's rule, which
//! cannot cycle. Among the first few candidates to release (top-down), the
//! one that lowers the energy fastest per unit of motion goes (steepest
//! edge over a short list). A nearby LP's optimum is a warm start; when its
//! point lies outside the new rows (a trust region shrank), the dual
//! simplex walks back to feasibility before the primal exchanges resume;
//! one that has lost its rank on the new rows is repaired first (its
//! dependent rows swapped for rows along the free directions).
//! Everything is sequential f64 arithmetic: the same bits on every target.

use crate::groups::Groups;
use crate::simplex::{solve3, solve_lp3, Row3};

/// For each item `j` of `0..n` (and `n`), the first row whose upper item
/// is `j` or later (`rows.len()` past the last): where each item's rows
/// start, for rows that come in order of their upper item.
pub(crate) fn row_starts(n: usize, rows: &[PileRow]) -> Vec<usize> {
    let mut start = vec![rows.len(); n + 1];
    for (id, r) in rows.iter().enumerate().rev() {
        start[r.up] = id;
    }
    for j in (0..n).rev() {
        start[j] = start[j].min(start[j + 1]);
    }
    start
}

/// One row of the pile LP: `g_up · x[up] + g_down · x[down] ≥ rhs`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PileRow {
    /// The item the row holds up (it must be above `down`).
    pub up: usize,
    /// The item below, or `None` for the table or a bound.
    pub down: Option<usize>,
    /// Coefficients on `x[up]`.
    pub g_up: [f64; 3],
    /// Coefficients on `x[down]` (ignored without `down`).
    pub g_down: [f64; 3],
    /// Right-hand side.
    pub rhs: f64,
}

/// The solution of a pile LP.
#[derive(Clone, Debug, PartialEq)]
pub struct PileSolution {
    /// The variables, 3 per item.
    pub x: Vec<[f64; 3]>,
    /// The active rows (3 per item) and their multipliers (forces).
    pub active: Vec<(usize, f64)>,
    /// Exchanges made after the start (the walk's included).
    pub pivots: u32,
    /// Of those, the exchanges a warm start's walk back to feasibility took
    /// (whether or not the walk got there).
    pub walked: u32,
    /// Whether the solve started cold (no warm start given, or the warm
    /// start given was abandoned): then `pivots - walked` is what the cold
    /// start cost, the measure [`Budget::walk`] is meant to be set from.
    pub cold: bool,
    /// False when the pivot limit stopped the search before every
    /// multiplier was ≥ 0 (the point is still feasible).
    pub optimal: bool,
}

/// Why a pile LP could not be solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PileLpError {
    /// Item `0`'s own rows do not pin it (its start LP is unbounded or
    /// degenerate).
    Start(usize),
}

/// Multipliers above `-FORCE_EPS × (largest weight)` count as ≥ 0.
const FORCE_EPS: f64 = 1e-12;
/// Rows whose `|a·d|` is below this, relative to `‖d‖∞` and the row's largest
/// coefficient (at least 1), do not block a step; they are crossed, and
/// their right-hand side shifted to the new point (bound shifting), so the
/// point stays feasible for the rows as shifted. Measured with
/// `cargo run --release --example probe -- offset N 7` (solitaire columns
/// of N cards, 15 mm steps):
///
/// * 1e-12, crossed rows left violated (before): the LP pivoted on rows with
///   relative `|a·d|` ≈ 1e-12, `‖d‖` grew to 1e9–1e16 and every later
///   refactorisation met an exact zero pivot; N = 200: 11 of 15 rounds
///   unsolved, 3.8 s; N = 500: 10 of 12, 12.5 s, 223 items out of
///   equilibrium (test `offset_stack_of_500_cards_never_pivots_on_a_parallel_row`);
/// * 1e-9, left violated: N = 500 66 s (violated rows then block every step);
/// * 1e-12, shifted: N = 200 18 rounds, 4.4 s; N = 500 3 rounds, 6.0 s;
/// * 1e-9, shifted (this): N = 200 3 rounds, 0.43 s; N = 500 3 rounds, 4.4 s;
///   1e-7 measured the same with larger shifts.
const STEP_EPS: f64 = 1e-9;
/// Rows may be violated by this much within a step (Harris's tolerance),
/// metres: far below anything measurable, far above rounding.
pub const FEASIBILITY_TOL_M: f64 = 1e-11;
/// A warm start may violate rows by at most this (metres, and radians for
/// bounds); those rows are relaxed to it, further out the dual simplex
/// restores feasibility first.
pub const WARM_START_TOL_M: f64 = 1e-7;
/// Most exchanges between refactorisations (fewer for small piles: 3N + 32).
/// Each exchange's correction costs O(N · k) after k exchanges, a sparse
/// refactorisation about O(N · fill): measured with `messypile layout` on a
/// 300-card spread, 64 takes 1.0 s where 3N + 32 (932) took 6.7 s and 128
/// took 12.8 s; a 100-card deal 2.6 s against 9 s.
pub const REFACTOR_INTERVAL: usize = 64;
/// Exchanges between refactorisations once a factorisation has found the
/// updated active set singular (see `solve_pile_from`): short enough that
/// the product-form updates do not drift (measured: 16 left no 100-card
/// deal round unsolved, 64 left 8 of 24).
pub const SAFE_REFACTOR_INTERVAL: usize = 16;
/// Most dual exchanges a warm start's walk back to feasibility may take,
/// per item (a caller that has measured its cold start bounds it further,
/// [`Budget::walk`]): past that it is abandoned for the cold start, which takes
/// fewer (a 1 000-card deal's cold round takes 7 325 exchanges; one walk
/// back from a repaired set took 31 153). Measured (`examples/probe`,
/// 200 items): 4 made mixed and thick piles slower (mixed seed 1 7 203 →
/// 10 693 exchanges: their walks take ~8 per item and still beat a cold
/// start's ~25); 16 left every walk of the 200-item piles measured whole.
pub const RESTORE_PIVOTS_PER_ITEM: u32 = 16;
/// Size of the anti-degeneracy shift of the right-hand sides, metres.
pub const DEGENERACY_SHIFT_M: f64 = 1e-12;

/// A warm start's walk back to feasibility that, after `1 / WALK_HEADWAY_AT`
/// of its exchange budget, violates as many rows as it started with is
/// abandoned then for the cold start, not at the end of its budget. A
/// stack of cards' walk makes no headway: its warm point is off where one
/// low card's carried-over rows tilt it and every card above inherits the
/// error (a 3 000-card stack's round 1 started with 10 956 rows violated,
/// up to 3.1 m, and had 10 509 after 925 exchanges), while walks that
/// finish fall fast well before half their budget (the report's fan of
/// 200, k = 0: 2 988 rows at the start, 561 after 150 exchanges, none after
/// 235 of 3 200). Measured (`examples/probe`-style counts over the
/// report's seeds, exchanges before → after): stacks of 52 (42 piles)
/// 1 173 → 1 093, of 200 (12) 556 → 448, a stack of 3 000 1 385 → 856;
/// deals, fans and thick piles of 52 and 200, mixed of 100 and 200 the
/// same layouts or within 1.3 % (mixed 52 23 383 → 23 616, thick 100
/// 357 453 → 361 995), with the same items out of equilibrium with the
/// reported ones held (thick 100: one item fewer listed unbalanced).
/// Asking more, half the rows violated at the start by then, cut stacks
/// of 200 to 325 but cost deals of 200 4 % more exchanges and mixed piles
/// of 200 5 %, and moved thick piles of 200 (12 piles) from 31 items out
/// with the reported ones held to 44.
pub const WALK_HEADWAY_AT: u32 = 2;
/// A direction's part on one item smaller than this fraction of its
/// largest entry is rounding, and is dropped (dimensionless; see the ratio
/// test in [`solve_pile_from`]).
const DIRECTION_ROUNDOFF: f64 = 1e-12;

/// Degenerate pivots in a row before Bland's rule takes over.
const DEGENERATE_RUN: u32 = 20;

/// How many of the leading candidates to leave (in the top-down order) are
/// priced by their edge (see the leaving rule in [`solve_pile_from`]).
/// Measured when it came in (`examples/probe`, seed 1 unless said,
/// exchanges over all rounds, before → after; BENCHMARKS.md has the figures
/// of the finished solver): deal 52 271 → 145 (seeds 2, 3: 296 → 244,
/// 73 → 70), fan 52 1 145 → 360, mixed 52 1 664 → 780 (seed 2: 3 089 →
/// 1 665), thick 52 17 129 → 7 282, deal 200 17 401 → 7 075, mixed 200
/// 101 561 → 55 902. 3 and 6 candidates were worse than 4 on most of
/// these; 8 fewer exchanges on some but dearer ones.
const LEAVE_CANDIDATES: usize = 4;

/// A further candidate is priced only when its force is at least this
/// fraction of the most negative one among them (dimensionless).
const PRICE_FRACTION: f64 = 1e-6;

/// ... and only when its item lies at most this many places below the
/// first candidate's: a deeper one costs a solve through everything above
/// it. Measured (`examples/probe` over deal, fan, mixed and thick, seeds
/// 1–6 at 52 and 1–2 at 200, in all; and the aligned 10 000-card stack):
/// no limit 0.99 s, 9.1 s, 10.9 s; 8 items 1.00 s, 6.8 s, 9.9 s; 4 items
/// 0.90 s, 7.8 s, 10.5 s; 32 items 0.94 s, 7.8 s, 10.7 s.
const PRICE_SPAN_ITEMS: usize = 8;

/// "No item" in a packed row (the table). Items are fewer than
/// `MAX_ITEMS` (10⁵), far below it.
const NO_ITEM: u32 = u32::MAX;

fn dot3(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn row_dot(r: &PileRow, x: &[f64]) -> f64 {
    let mut s = dot3(r.g_up, [x[3 * r.up], x[3 * r.up + 1], x[3 * r.up + 2]]);
    if let Some(d) = r.down {
        s += dot3(r.g_down, [x[3 * d], x[3 * d + 1], x[3 * d + 2]]);
    }
    s
}

/// The block lower-triangular start matrix and its solves.
#[derive(Clone)]
struct TriBase<'a> {
    rows: &'a [PileRow],
    /// Row id at each position (position 3j + k belongs to item j).
    w0: Vec<usize>,
    /// Inverse of each item's 3 × 3 diagonal block (rows = its g_up).
    inv: Vec<[[f64; 3]; 3]>,
    /// For each item, the start positions whose `down` is that item.
    below_of: Vec<Vec<usize>>,
}

impl<'a> TriBase<'a> {
    /// A block-triangular base from an active set in which every item has
    /// exactly three rows of its own; returns it and the active set
    /// reordered so that positions `3j..3j + 3` are item `j`'s.
    fn from_active(rows: &'a [PileRow], active: &[usize], n: usize) -> Option<(Self, Vec<usize>)> {
        let mut own: Vec<Vec<usize>> = vec![Vec::new(); n];
        for &id in active {
            own[rows[id].up].push(id);
        }
        if own.iter().any(|o| o.len() != 3) {
            return None;
        }
        let w0: Vec<usize> = own.iter().flatten().copied().collect();
        let mut inv = Vec::with_capacity(n);
        for o in &own {
            inv.push(invert3([rows[o[0]].g_up, rows[o[1]].g_up, rows[o[2]].g_up])?);
        }
        let mut below_of = vec![Vec::new(); n];
        for (p, &id) in w0.iter().enumerate() {
            if let Some(d) = rows[id].down {
                below_of[d].push(p);
            }
        }
        Some((Self { rows, w0: w0.clone(), inv, below_of }, w0))
    }

    /// Replaces the row at position `p` by row `s` of the same item, if the
    /// item's block stays invertible.
    fn replace_own(&mut self, p: usize, s: usize) -> bool {
        let j = p / 3;
        if self.rows[s].up != j {
            return false;
        }
        let mut g =
            [self.rows[self.w0[3 * j]].g_up, self.rows[self.w0[3 * j + 1]].g_up, self.rows[self.w0[3 * j + 2]].g_up];
        g[p - 3 * j] = self.rows[s].g_up;
        let Some(inv) = invert3(g) else { return false };
        if let Some(d) = self.rows[self.w0[p]].down {
            self.below_of[d].retain(|&q| q != p);
        }
        if let Some(d) = self.rows[s].down {
            self.below_of[d].push(p);
            self.below_of[d].sort_unstable();
        }
        self.w0[p] = s;
        self.inv[j] = inv;
        true
    }

    /// Solves `B₀ y = r` (forward, items in placement order).
    fn solve(&self, r: &[f64]) -> Vec<f64> {
        self.solve_from(r, 0)
    }

    /// [`Self::solve`] for an `r` that is zero on every item before
    /// `first`: so is `y` (rows only look down, at earlier items), and the
    /// substitution starts there. A release near the top of a tall pile
    /// then costs what lies above it, not the whole pile.
    fn solve_from(&self, r: &[f64], first: usize) -> Vec<f64> {
        self.solve_with(first, |p| r[p])
    }

    /// `B₀⁻¹ e_p`, without the unit vector (the same arithmetic as
    /// [`Self::solve_from`] on it).
    fn solve_unit(&self, p: usize) -> Vec<f64> {
        self.solve_with(p / 3, |q| if q == p { 1.0 } else { 0.0 })
    }

    /// [`Self::solve_from`] with `r` read through `r_at`.
    fn solve_with(&self, first: usize, r_at: impl Fn(usize) -> f64) -> Vec<f64> {
        let n = self.inv.len();
        let mut y = vec![0.0; 3 * n];
        for j in first..n {
            let mut b = [0.0; 3];
            for k in 0..3 {
                let p = 3 * j + k;
                let row = &self.rows[self.w0[p]];
                let mut v = r_at(p);
                if let Some(d) = row.down {
                    v -= dot3(row.g_down, [y[3 * d], y[3 * d + 1], y[3 * d + 2]]);
                }
                b[k] = v;
            }
            let m = &self.inv[j];
            for k in 0..3 {
                y[3 * j + k] = dot3(m[k], b);
            }
        }
        y
    }

    /// Solves `B₀ᵀ λ = c` (backward).
    fn solve_t(&self, c: &[f64]) -> Vec<f64> {
        let n = self.inv.len();
        let mut lam = vec![0.0; 3 * n];
        for j in (0..n).rev() {
            let mut rhs = [c[3 * j], c[3 * j + 1], c[3 * j + 2]];
            for &p in &self.below_of[j] {
                let g = self.rows[self.w0[p]].g_down;
                for k in 0..3 {
                    rhs[k] -= g[k] * lam[p];
                }
            }
            // Gⱼᵀ λⱼ = rhs  →  λⱼ = (Gⱼ⁻¹)ᵀ rhs.
            let m = &self.inv[j];
            for k in 0..3 {
                lam[3 * j + k] = m[0][k] * rhs[0] + m[1][k] * rhs[1] + m[2][k] * rhs[2];
            }
        }
        lam
    }
}

/// A sparse LU factorisation `P B = L U` (partial pivoting), for a warm
/// start from an arbitrary active set and for refactorisations.
#[derive(Clone)]
struct LuBase {
    n: usize,
    /// `L` by rows: the entries left of the unit diagonal that are not 0.
    lower: Vec<Vec<(usize, f64)>>,
    /// `U` by rows: the entries right of the diagonal that are not 0.
    upper: Vec<Vec<(usize, f64)>>,
    /// The diagonal of `U`.
    diag: Vec<f64>,
    perm: Vec<usize>,
}

/// Where a square matrix is singular ([`LuBase::eliminate`]): the columns
/// that found no pivot, and the rows (by position) left over.
#[derive(Debug, Default)]
struct Deficiency {
    columns: Vec<usize>,
    rows: Vec<usize>,
    /// Per deficient column, a direction the pivoted rows do not see
    /// (`a · d = 0` for each): that column's entry 1, the other deficient
    /// columns' 0.
    null: Vec<Vec<f64>>,
}

impl LuBase {
    /// Factorises the matrix whose row `r` has the entries `a[r]` (column,
    /// value; any order, repeats summed). Right-looking elimination in
    /// column order with partial pivoting (largest magnitude, ties to the
    /// smaller row): a pile's active rows couple an item with one below it,
    /// so in placement order the fill stays within the items' own columns
    /// and the work follows the non-zeros — where the dense factorisation it
    /// replaces took O(n²) memory (7 GB for 10 000 items) and O(n³) time.
    /// `None` when a pivot is below 1e-13 of the largest entry (singular).
    fn factor(a: Vec<Vec<(usize, f64)>>, n: usize) -> Option<Self> {
        Self::eliminate(a, n).ok()
    }

    /// [`Self::factor`], or where the matrix is singular, which columns
    /// found no pivot and which rows were left over (dependent on the
    /// others): as many of one as of the other (both empty when the input
    /// is not an `n × n` matrix).
    fn eliminate(a: Vec<Vec<(usize, f64)>>, n: usize) -> Result<Self, Deficiency> {
        // Each row sorted by column, repeats summed, zeros dropped.
        let mut rows: Vec<Vec<(usize, f64)>> = a
            .into_iter()
            .map(|mut r| {
                r.sort_unstable_by_key(|e| e.0);
                let mut out: Vec<(usize, f64)> = Vec::with_capacity(r.len());
                for (c, v) in r {
                    match out.last_mut() {
                        Some(last) if last.0 == c => last.1 += v,
                        _ => out.push((c, v)),
                    }
                }
                out.retain(|e| e.1 != 0.0);
                out
            })
            .collect();
        if rows.len() != n || rows.iter().any(|r| r.last().is_some_and(|e| e.0 >= n)) {
            return Err(Deficiency::default());
        }
        let scale = rows.iter().flatten().fold(0.0f64, |m, e| m.max(e.1.abs())).max(f64::MIN_POSITIVE);
        // Rows with an entry in each column (may name rows already pivoted,
        // or whose entry was cancelled: checked on use).
        let mut col_rows: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (r, row) in rows.iter().enumerate() {
            for &(c, _) in row {
                col_rows[c].push(r);
            }
        }
        // Multipliers of each original row, by pivot column.
        let mut mult: Vec<Vec<(usize, f64)>> = vec![Vec::new(); n];
        let mut pivoted = vec![false; n];
        let mut perm = Vec::with_capacity(n);
        let mut upper = Vec::with_capacity(n);
        let mut diag = Vec::with_capacity(n);
        let mut merged: Vec<(usize, f64)> = Vec::new();
        let mut deficient: Vec<usize> = Vec::new();
        let mut pcols: Vec<usize> = Vec::with_capacity(n);
        for k in 0..n {
            // Entries left of column k are gone from unpivoted rows, so a
            // row's entry in column k, if any, is its first.
            let lead = |r: usize, rows: &[Vec<(usize, f64)>]| rows[r].first().filter(|e| e.0 == k).map(|e| e.1);
            let mut cands = core::mem::take(&mut col_rows[k]);
            cands.sort_unstable();
            cands.dedup();
            cands.retain(|&r| !pivoted[r] && lead(r, &rows).is_some());
            let mut best: Option<(usize, f64)> = None;
            for &r in &cands {
                let v = lead(r, &rows).unwrap_or(0.0).abs();
                if best.is_none_or(|(_, bv)| v > bv) {
                    best = Some((r, v));
                }
            }
            let Some((p, _)) = best.filter(|&(_, pv)| pv > 1e-13 * scale) else {
                // No pivot here: the column is deficient. What is left of
                // it in the other rows is rounding; dropped, so they can
                // still pivot on later columns.
                deficient.push(k);
                for &r in &cands {
                    rows[r].remove(0);
                }
                continue;
            };
            pivoted[p] = true;
            let prow = core::mem::take(&mut rows[p]);
            let piv = prow[0].1;
            for &r in &cands {
                if r == p {
                    continue;
                }
                let row = core::mem::take(&mut rows[r]);
                let f = row[0].1 / piv;
                mult[r].push((k, f));
                // row[1..] - f · prow[1..], merged by column.
                merged.clear();
                let (mut i, mut j) = (1, 1);
                while i < row.len() || j < prow.len() {
                    let ci = row.get(i).map_or(usize::MAX, |e| e.0);
                    let cj = prow.get(j).map_or(usize::MAX, |e| e.0);
                    if ci < cj {
                        merged.push(row[i]);
                        i += 1;
                    } else if cj < ci {
                        merged.push((cj, -f * prow[j].1));
                        col_rows[cj].push(r);
                        j += 1;
                    } else {
                        let v = row[i].1 - f * prow[j].1;
                        if v != 0.0 {
                            merged.push((ci, v));
                        }
                        i += 1;
                        j += 1;
                    }
                }
                rows[r] = merged.clone();
            }
            perm.push(p);
            pcols.push(k);
            diag.push(piv);
            upper.push(prow[1..].to_vec());
        }
        if !deficient.is_empty() {
            // Back substitution through the pivoted rows, each deficient
            // column's variable set to 1 in turn.
            let null = deficient
                .iter()
                .map(|&k0| {
                    let mut d = vec![0.0; n];
                    d[k0] = 1.0;
                    for (i, &col) in pcols.iter().enumerate().rev() {
                        let s: f64 = upper[i].iter().map(|&(c, u): &(usize, f64)| u * d[c]).sum();
                        d[col] = -s / diag[i];
                    }
                    d
                })
                .collect();
            let rows = (0..n).filter(|&r| !pivoted[r]).collect();
            return Err(Deficiency { columns: deficient, rows, null });
        }
        // Row perm[k] of `P B` is at position k: its multipliers name pivot
        // columns, which are positions.
        let lower = perm.iter().map(|&r| core::mem::take(&mut mult[r])).collect();
        Ok(Self { n, lower, upper, diag, perm })
    }

    fn solve(&self, b: &[f64]) -> Vec<f64> {
        self.solve_permuted(self.perm.iter().map(|&p| b[p]).collect())
    }

    /// `B⁻¹ e_p`, without the unit vector.
    fn solve_unit(&self, p: usize) -> Vec<f64> {
        self.solve_permuted(self.perm.iter().map(|&q| if q == p { 1.0 } else { 0.0 }).collect())
    }

    /// The solve from `y = P b`.
    fn solve_permuted(&self, mut y: Vec<f64>) -> Vec<f64> {
        let n = self.n;
        for r in 0..n {
            let mut s = y[r];
            for &(c, l) in &self.lower[r] {
                s -= l * y[c];
            }
            y[r] = s;
        }
        for r in (0..n).rev() {
            let mut s = y[r];
            for &(c, u) in &self.upper[r] {
                s -= u * y[c];
            }
            y[r] = s / self.diag[r];
        }
        y
    }

    fn solve_t(&self, c: &[f64]) -> Vec<f64> {
        let n = self.n;
        // Uᵀ z = c, Lᵀ w = z, y = Pᵀ w — by columns of Uᵀ and Lᵀ, i.e. by
        // rows of U and L: each finished entry is scattered forward.
        let mut z = c.to_vec();
        for r in 0..n {
            z[r] /= self.diag[r];
            let zr = z[r];
            if zr != 0.0 {
                for &(k, u) in &self.upper[r] {
                    z[k] -= u * zr;
                }
            }
        }
        for r in (0..n).rev() {
            let zr = z[r];
            if zr != 0.0 {
                for &(k, l) in &self.lower[r] {
                    z[k] -= l * zr;
                }
            }
        }
        let mut y = vec![0.0; n];
        for (k, &p) in self.perm.iter().enumerate() {
            y[p] = z[k];
        }
        y
    }
}

/// The start matrix: block-triangular (cold start), a sparse LU (warm
/// start), or for a small LP its explicit inverse.
#[derive(Clone)]
enum Base<'a> {
    Tri(TriBase<'a>),
    Lu(LuBase),
    Dense(DenseInverse),
}

impl Base<'_> {
    fn n3(&self) -> usize {
        match self {
            Self::Tri(t) => 3 * t.inv.len(),
            Self::Lu(d) => d.n,
            Self::Dense(d) => d.n,
        }
    }

    /// `B₀⁻¹ e_p`.
    fn solve_unit(&self, p: usize) -> Vec<f64> {
        match self {
            Self::Tri(t) => t.solve_unit(p),
            Self::Lu(d) => d.solve_unit(p),
            Self::Dense(d) => d.column(p).to_vec(),
        }
    }

    fn solve_t(&self, c: &[f64]) -> Vec<f64> {
        match self {
            Self::Tri(t) => t.solve_t(c),
            Self::Lu(d) => d.solve_t(c),
            Self::Dense(d) => d.solve_t(c),
        }
    }

    fn replace_own(&mut self, p: usize, s: usize) -> bool {
        match self {
            Self::Tri(t) => t.replace_own(p, s),
            Self::Lu(_) | Self::Dense(_) => false,
        }
    }
}

/// LPs of at most this many variables (3 per item: 64 items) keep the
/// active matrix's inverse explicitly (`DenseInverse`): an exchange then
/// costs O(n²) in all, where the Woodbury correction costs O(n·k) per solve
/// after k exchanges, and a step direction, one of which is solved per
/// candidate priced, is a column read. Measured (instructions, callgrind,
/// `examples/probe FAMILY N 1`, against the correction alone): at 52 items
/// deal −15 %, mixed −18 %, fan −5 %, thick −3 %, stack +2 %, scatter 0;
/// at 100 items, with the bound raised to 320, deal +7 %, mixed −4 %, fan
/// +3 %.
pub const DENSE_MAX_VARIABLES: usize = 192;

/// The explicit inverse of the active matrix, by columns, updated in place
/// by each exchange (the product form of the inverse, Dantzig &
/// Orchard-Hays 1954, kept as one matrix).
#[derive(Clone)]
struct DenseInverse {
    n: usize,
    /// Column `p` of `B⁻¹` at `cols[p n .. (p + 1) n]`.
    cols: Vec<f64>,
    /// The last exchange's position, `w = aᵀ B⁻¹` and `α` (for the forces'
    /// update, [`DenseInverse::update_forces`]).
    last: Option<(usize, Vec<f64>, f64)>,
}

impl DenseInverse {
    fn of(base: &Base<'_>) -> Self {
        let n = base.n3();
        let mut cols = Vec::with_capacity(n * n);
        for p in 0..n {
            cols.extend(base.solve_unit(p));
        }
        Self { n, cols, last: None }
    }

    /// `B⁻¹ e_p`.
    fn column(&self, p: usize) -> &[f64] {
        &self.cols[p * self.n..(p + 1) * self.n]
    }

    /// `B⁻ᵀ c`.
    fn solve_t(&self, c: &[f64]) -> Vec<f64> {
        (0..self.n).map(|p| self.column(p).iter().zip(c).map(|(a, b)| a * b).sum()).collect()
    }

    /// The row at position `p` of `B` becomes `a` (sparse): with
    /// `w = aᵀ B⁻¹` and `α = w_p`, `B'⁻¹ = B⁻¹ − B⁻¹e_p (w − e_p)ᵀ / α`.
    /// False, and nothing changes, when `α` is (nearly) 0: the new matrix is
    /// singular (the same test as the Woodbury correction's).
    fn replace_row(&mut self, p: usize, a: &[(usize, f64)]) -> bool {
        let n = self.n;
        let w: Vec<f64> = (0..n).map(|q| a.iter().map(|&(i, v)| v * self.cols[q * n + i]).sum()).collect();
        let alpha = w[p];
        if !(alpha.abs() > 1e-13) || !alpha.is_finite() {
            return false;
        }
        let d: Vec<f64> = self.column(p).to_vec();
        for (q, &wq) in w.iter().enumerate() {
            let col = &mut self.cols[q * n..(q + 1) * n];
            if q == p {
                for (ci, di) in col.iter_mut().zip(&d) {
                    *ci = di / alpha;
                }
            } else if wq != 0.0 {
                let f = wq / alpha;
                for (ci, di) in col.iter_mut().zip(&d) {
                    *ci -= di * f;
                }
            }
        }
        self.last = Some((p, w, alpha));
        true
    }

    /// The forces `λ = B⁻ᵀ c` after the last exchange, from those before
    /// it: `λ' = λ − λ_p (w − e_p) / α` (O(n) where solving afresh is
    /// O(n²)).
    fn update_forces(&self, mut lam: Vec<f64>) -> Vec<f64> {
        if let Some((p, w, alpha)) = &self.last {
            let f = lam[*p] / alpha;
            for (q, (l, wq)) in lam.iter_mut().zip(w).enumerate() {
                if q == *p {
                    *l = f;
                } else {
                    *l -= f * wq;
                }
            }
        }
        lam
    }
}

fn invert3(g: [[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let mut inv = [[0.0; 3]; 3];
    for col in 0..3 {
        let mut e = [0.0; 3];
        e[col] = 1.0;
        let x = solve3(g, e)?;
        for k in 0..3 {
            inv[k][col] = x[k];
        }
    }
    Some(inv)
}

/// Rank-one updates of the active matrix: `B = B₀ + Σ e_{p_i} v_iᵀ`.
struct Updates {
    pos: Vec<usize>,
    /// `v_i` as sparse (index, value) pairs over the 3N variables.
    v: Vec<Vec<(usize, f64)>>,
    /// `z_i = B₀⁻¹ e_{p_i}`.
    z: Vec<Vec<f64>>,
    /// `w_i = B₀⁻ᵀ v_i`.
    w: Vec<Vec<f64>>,
    /// Inverse of the capacitance matrix `C = I + Vᵀ Z`, row-major k × k.
    cinv: Vec<f64>,
    /// The previous `cinv`'s storage, reused by the next exchange.
    spare: Vec<f64>,
}

impl Updates {
    fn new() -> Self {
        Self { pos: Vec::new(), v: Vec::new(), z: Vec::new(), w: Vec::new(), cinv: Vec::new(), spare: Vec::new() }
    }

    fn len(&self) -> usize {
        self.pos.len()
    }

    fn vdot(v: &[(usize, f64)], y: &[f64]) -> f64 {
        v.iter().map(|&(i, a)| a * y[i]).sum()
    }

    /// `B⁻¹ r` from `y = B₀⁻¹ r`: `y - Z C⁻¹ (Vᵀ y)`.
    fn apply(&self, mut y: Vec<f64>) -> Vec<f64> {
        let k = self.len();
        if k == 0 {
            return y;
        }
        let vy: Vec<f64> = self.v.iter().map(|v| Self::vdot(v, &y)).collect();
        for a in 0..k {
            let s: f64 = (0..k).map(|b| self.cinv[a * k + b] * vy[b]).sum();
            if s != 0.0 {
                for (yi, zi) in y.iter_mut().zip(&self.z[a]) {
                    *yi -= zi * s;
                }
            }
        }
        y
    }

    /// `B⁻ᵀ c` from `l = B₀⁻ᵀ c`: `l - W C⁻ᵀ (Uᵀ l)`.
    fn apply_t(&self, mut l: Vec<f64>) -> Vec<f64> {
        let k = self.len();
        if k == 0 {
            return l;
        }
        let ul: Vec<f64> = self.pos.iter().map(|&p| l[p]).collect();
        for a in 0..k {
            let s: f64 = (0..k).map(|b| self.cinv[b * k + a] * ul[b]).sum();
            if s != 0.0 {
                for (li, wi) in l.iter_mut().zip(&self.w[a]) {
                    *li -= wi * s;
                }
            }
        }
        l
    }

    /// Adds the update `e_p vᵀ`, growing `C⁻¹` by bordering. Returns false
    /// when the new capacitance matrix is (near) singular.
    /// `z` is `B₀⁻¹ e_p` (the caller has it: the step direction before
    /// the correction).
    fn push(&mut self, base: &Base<'_>, p: usize, v: Vec<(usize, f64)>, z: Vec<f64>) -> bool {
        let n3 = base.n3();
        let mut vd = vec![0.0; n3];
        for &(i, a) in &v {
            vd[i] += a;
        }
        let w = base.solve_t(&vd);
        let k = self.len();
        // New border: column u_a = v_a · z (a < k), row r_b = v · z_b, corner d.
        let col: Vec<f64> = self.v.iter().map(|va| Self::vdot(va, &z)).collect();
        let row: Vec<f64> = self.z.iter().map(|zb| Self::vdot(&v, zb)).collect();
        let d = 1.0 + Self::vdot(&v, &z);
        // Schur complement s = d - row · C⁻¹ · col.
        let cinv_col: Vec<f64> = (0..k).map(|a| (0..k).map(|b| self.cinv[a * k + b] * col[b]).sum()).collect();
        let row_cinv: Vec<f64> = (0..k).map(|b| (0..k).map(|a| row[a] * self.cinv[a * k + b]).sum()).collect();
        let s = d - (0..k).map(|a| row[a] * cinv_col[a]).sum::<f64>();
        if !(s.abs() > 1e-13) || !s.is_finite() {
            return false;
        }
        // Into the spare buffer (kept between exchanges: a fresh (k+1)²
        // allocation per exchange was a tenth of an LP's time).
        let mut next = core::mem::take(&mut self.spare);
        next.clear();
        next.resize((k + 1) * (k + 1), 0.0);
        for a in 0..k {
            for b in 0..k {
                next[a * (k + 1) + b] = self.cinv[a * k + b] + cinv_col[a] * row_cinv[b] / s;
            }
            next[a * (k + 1) + k] = -cinv_col[a] / s;
            next[k * (k + 1) + a] = -row_cinv[a] / s;
        }
        next[k * (k + 1) + k] = 1.0 / s;
        self.spare = core::mem::replace(&mut self.cinv, next);
        self.pos.push(p);
        self.v.push(v);
        self.z.push(z);
        self.w.push(w);
        true
    }
}

/// Each row's largest coefficient (at least 1), the scale of its a·d.
fn row_norms(rows: &[PileRow]) -> Vec<f64> {
    rows.iter()
        .map(|r| {
            let down = if r.down.is_some() { r.g_down } else { [0.0; 3] };
            r.g_up.iter().chain(&down).fold(1.0f64, |m, v| m.max(v.abs()))
        })
        .collect()
}

/// The sparse full-length vector of row `r`.
fn row_vec(r: &PileRow) -> Vec<(usize, f64)> {
    let mut v: Vec<(usize, f64)> = (0..3).map(|k| (3 * r.up + k, r.g_up[k])).collect();
    if let Some(d) = r.down {
        v.extend((0..3).map(|k| (3 * d + k, r.g_down[k])));
    }
    v
}

/// Solves the pile LP: `c[j]` is item `j`'s objective, `rows` every row.
/// Rows of item `j` (`up == j`) must pin it given the items below (every
/// item needs rows bounding all three of its variables, e.g. table rows
/// under its footprint and bounds on its slopes).
///
/// # Errors
/// [`PileLpError::Start`] naming the first item whose own rows do not pin
/// it.
pub fn solve_pile(c: &[[f64; 3]], rows: &[PileRow], max_pivots: u32) -> Result<PileSolution, PileLpError> {
    solve_pile_from(c, rows, None, Budget::new(max_pivots, u64::MAX))
}

/// Bounds on one solve: exchanges, and work. A solve that reaches either
/// stops at its current (feasible) point, with `optimal: false`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Budget {
    /// Most exchanges.
    pub pivots: u32,
    /// Most work, in entries touched: each exchange costs the rows its
    /// ratio test reads plus `3N × (k + 4)` for the solves and the
    /// correction after `k` updates (a refactorisation counts the entries
    /// of its matrix). With `work` = C × (rows + 3N) the solve is linear in
    /// the size of its LP, whatever the input.
    pub work: u64,
    /// Most exchanges a warm start's walk back to feasibility may take
    /// before it is abandoned for the cold start (never more than
    /// [`RESTORE_PIVOTS_PER_ITEM`] per item). A walk abandoned after `w`
    /// exchanges costs `w` on top of the cold start, so the cold start's
    /// own cost, where it is known, is the bound that keeps the worst case
    /// at twice it (see the believable layout's use of it).
    pub walk: u32,
}

impl Budget {
    /// `pivots` exchanges and `work`, the walk bounded only per item.
    #[must_use]
    pub const fn new(pivots: u32, work: u64) -> Self {
        Self { pivots, work, walk: u32::MAX }
    }
}

/// [`solve_pile`] from a given active set (`3 N` row ids, e.g. the optimum
/// of a nearby LP): a warm start that usually needs only a few exchanges.
/// The set may also cover only the first `k` items (`3 k` rows, every one
/// of an item below `k`: the same pile before items were added on top);
/// the items from `k` on are then placed as the cold start places them,
/// on their own rows with everything below fixed.
/// Rows its point violates by at most [`WARM_START_TOL_M`] (linearisation
/// error) are relaxed to it; from a point further out the dual simplex
/// first walks back to feasibility (measured when it came in,
/// `examples/probe`, exchanges over all rounds: thick 52 7 282 → 2 691, mixed 52 seed 2 1 665 → 729,
/// mixed 200 55 902 → 22 067; fan 52 360 → 408). Where those rows are
/// singular they are repaired first (basis repair: dependent rows swapped
/// for rows along the free directions); falls back to the cold start when
/// the repair or the walk fails.
///
/// # Errors
/// As [`solve_pile`].
pub fn solve_pile_from(
    c: &[[f64; 3]],
    rows: &[PileRow],
    start: Option<&[usize]>,
    budget: Budget,
) -> Result<PileSolution, PileLpError> {
    solve_pile_with(c, rows, start, budget, None)
}

/// [`solve_pile_from`] whose cold start, if it comes to one, places each
/// item by `cold` instead of `c` (one objective per item): any objective
/// gives a feasible start vertex, and one that foresees the loads from
/// above picks supports the optimum keeps (see the believable layout's
/// start objective). The optimum sought is `c`'s either way.
///
/// # Errors
/// As [`solve_pile`].
pub fn solve_pile_with(
    c: &[[f64; 3]],
    rows: &[PileRow],
    start: Option<&[usize]>,
    budget: Budget,
    cold: Option<&[[f64; 3]]>,
) -> Result<PileSolution, PileLpError> {
    // Break degeneracy: loosen row r by a tiny, fixed, row-dependent amount
    // (at most 2 pm), so no two rows meet a vertex at exactly the same
    // slack and pivots are rarely degenerate (Charnes 1952, in spirit).
    let mut perturbed: Vec<PileRow> = rows
        .iter()
        .enumerate()
        .map(|(r, row)| {
            let frac = (r as f64 * 0.618_033_988_749_894_9).fract();
            PileRow { rhs: row.rhs - DEGENERACY_SHIFT_M * (1.0 + frac), ..*row }
        })
        .collect();
    let n = c.len();
    // Exchanges and work spent restoring a warm start's feasibility.
    let mut restored = (0u32, 0u64);
    let warm = start.filter(|w| !w.is_empty() && w.iter().all(|&id| id < rows.len())).and_then(|w| {
        // The carried-over set is repaired where the new rows make it
        // singular, and so is a set the walk below reaches singular
        // (`restore_feasibility`). That costs stacks of cards, whose cold
        // start is cheap: stacks of 1 000 (the report's six seeds) 7 925
        // exchanges without the repair at the walk's refactorisation,
        // 11 109 with it; a stack of 10 000, 7 367 and 32 893. It saves
        // every other family, whose cold starts take thousands: a deal of
        // 1 000, 103 256 and 33 230; deals of 200, 42 316 and 36 178; fans
        // of 200, 79 887 and 78 296 (BENCHMARKS.md, session 14).
        // A point the other rows (nearly) accept is a warm start as it is:
        // the active set of a nearby LP puts it within rounding of
        // feasible. A far-off one means the rows changed (a trust region
        // shrank, the linearisation moved): relaxing them to it would throw
        // away real constraints. Then the rows closed here, three per item,
        // where every item has them (`closed_basis`): a vertex within their
        // slack of the current point. Else the dual simplex walks back to a
        // feasible point from the first basis (a few exchanges where the
        // cold start takes hundreds).
        let worst = |x: &[f64]| perturbed.iter().map(|r| r.rhs - row_dot(r, x)).fold(0.0f64, f64::max);
        let near = |(order, lu, x): (Vec<usize>, Option<LuBase>, Vec<f64>)| {
            (x.iter().all(|v| v.is_finite()) && worst(&x) <= WARM_START_TOL_M).then_some((order, lu, x))
        };
        let first = match active_point(c, &perturbed, w, n, true) {
            Some((_, _, x)) if !x.iter().all(|v| v.is_finite()) => return None,
            Some(start) if worst(&start.2) <= WARM_START_TOL_M => return Some(start),
            other => other,
        };
        // (Also where the first basis is singular on the new rows: a
        // 10 000-card stack's round 1.)
        if let Some(closed) = closed_basis(&perturbed, w, n) {
            if let Some(start) = active_point(c, &perturbed, &closed, n, true).and_then(near) {
                return Some(start);
            }
        }
        let (order, lu, x) = first?;
        // A walk back longer than a cold start would take is abandoned
        // for it (RESTORE_PIVOTS_PER_ITEM, or the caller's measure of the
        // cold start, `budget.walk`); its exchanges count either way.
        let most = RESTORE_PIVOTS_PER_ITEM.saturating_mul(n as u32).min(budget.walk);
        let walk = Budget { pivots: budget.pivots.min(most), ..budget };
        let active = restore_feasibility(c, &perturbed, order, lu, x, walk, &mut restored)?;
        let (order, lu, x) = active_point(c, &perturbed, &active, n, false)?;
        (x.iter().all(|v| v.is_finite()) && worst(&x) <= WARM_START_TOL_M).then_some((order, lu, x))
    });
    let mut dense = None;
    let started_cold = warm.is_none();
    let cold = cold.filter(|v| v.len() == n);
    // A block-triangular warm start is made better as a cold one is, on the
    // piles whose cold start foresees loads (`refine_start`).
    let warm = match warm {
        Some((w, None, x)) if cold.is_some() => match TriBase::from_active(&perturbed, &w, n) {
            Some((tri, _)) => {
                let (tri, x) = refine_start(c, &perturbed, &own_rows(n, &perturbed), (tri, x));
                Some((tri.w0, None, x))
            }
            None => Some((w, None, x)),
        },
        other => other,
    };
    let (mut x, w0) = match warm {
        Some((w, lu, x)) => {
            for r in perturbed.iter_mut() {
                let v = row_dot(r, &x);
                if v < r.rhs {
                    r.rhs = v;
                }
            }
            dense = lu;
            (x, w)
        }
        None => {
            let (tri, x) = cold_start(c, cold.unwrap_or(c), cold.is_some(), &perturbed)?;
            (x, tri.w0)
        }
    };
    let rows = &perturbed[..];
    let mut base = match dense {
        Some(lu) => Base::Lu(lu),
        None => match TriBase::from_active(rows, &w0, n) {
            Some((tri, _)) => Base::Tri(tri),
            None => return Err(PileLpError::Start(0)),
        },
    };
    // Exchanges since the explicit inverse was made (it drifts like the
    // Woodbury correction, and is made afresh as often).
    let mut dense_age = 0usize;
    let cvec: Vec<f64> = c.iter().flatten().copied().collect();
    let wmax = c.iter().map(|v| v[2].abs()).fold(0.0, f64::max).max(f64::MIN_POSITIVE);
    let mut active = w0;
    let mut in_active = vec![false; rows.len()];
    let rows_of_item = Groups::new(n, || {
        rows.iter().enumerate().flat_map(|(id, r)| [Some((r.up, id)), r.down.map(|dn| (dn, id))].into_iter().flatten())
    });
    // Right-hand sides, shifted where a skipped row was crossed.
    let mut rhs: Vec<f64> = rows.iter().map(|r| r.rhs).collect();
    let mut skipped: Vec<usize> = Vec::new();
    let mut cand: Vec<(usize, f64, f64)> = Vec::new();
    // The rows' items and coefficients, packed (table rows: NO_ITEM below).
    let flat: Vec<(u32, u32, [f64; 6])> = rows
        .iter()
        .map(|r| {
            let (dn, gd) = r.down.map_or((NO_ITEM, [0.0; 3]), |dn| (dn as u32, r.g_down));
            (r.up as u32, dn, [r.g_up[0], r.g_up[1], r.g_up[2], gd[0], gd[1], gd[2]])
        })
        .collect();
    let mut stamp = vec![0u32; rows.len()];
    let mut touched: Vec<usize> = Vec::new();
    let mut moved = vec![false; n];
    let row_norm = row_norms(rows);
    // Where each item's rows start, when the rows come in order of their
    // upper item and every row's lower item is below its upper one (the
    // pile's rows are built so): the ratio test's pass over every row then
    // starts at the lowest moved item (a stack of 10 000 cards: every
    // exchange moves the cards above the one that tips).
    let first_row = (rows.windows(2).all(|w| w[0].up <= w[1].up)
        && rows.iter().all(|r| r.down.is_none_or(|d| d < r.up)))
    .then(|| row_starts(n, rows));
    for &id in &active {
        in_active[id] = true;
    }
    let mut upd = Updates::new();
    let mut pivots = restored.0;
    let mut degenerate = 0u32;
    let mut bland = false;
    let mut optimal = false;
    let mut lam = upd.apply_t(base.solve_t(&cvec));
    // The Woodbury correction grows by one per exchange and each solve costs
    // O(N·k): after this many exchanges the active matrix is factorised
    // afresh (LU with sparse factors) and the correction starts empty again.
    let mut refactor_at = (3 * n + 32).min(REFACTOR_INTERVAL);
    // The state right after the last factorisation. The updates drift; if
    // the next factorisation finds the active set singular (seen from about
    // 100 cards: an exactly zero pivot), the solve goes back here and
    // refactorises every SAFE_REFACTOR_INTERVAL exchanges from then on.
    let mut checkpoint = (x.clone(), active.clone(), base.clone(), degenerate, bland);
    let n3 = 3 * n as u64;
    let mut work = restored.1;
    while pivots < budget.pivots && work < budget.work {
        if upd.len().max(dense_age) >= refactor_at {
            dense_age = 0;
            // Each item back to exactly three rows of its own? Then the
            // active matrix is block-triangular again: O(N), not O(N³).
            if let Some((tri, order)) = TriBase::from_active(rows, &active, n) {
                active = order;
                base = Base::Tri(tri);
                upd = Updates::new();
                lam = base.solve_t(&cvec);
                checkpoint = (x.clone(), active.clone(), base.clone(), degenerate, bland);
                continue;
            }
            let a: Vec<Vec<(usize, f64)>> = active.iter().map(|&id| row_vec(&rows[id])).collect();
            let lu = LuBase::factor(a, 3 * n);
            // Its cost follows the factors' non-zeros.
            let nnz = lu.as_ref().map_or(0, |f| f.lower.iter().chain(&f.upper).map(Vec::len).sum::<usize>());
            work = work.saturating_add((nnz + 3 * n) as u64);
            match lu {
                Some(lu) => {
                    base = Base::Lu(lu);
                    upd = Updates::new();
                    lam = base.solve_t(&cvec);
                    checkpoint = (x.clone(), active.clone(), base.clone(), degenerate, bland);
                }
                None if refactor_at > SAFE_REFACTOR_INTERVAL => {
                    (x, active, base, degenerate, bland) = checkpoint.clone();
                    in_active.iter_mut().for_each(|a| *a = false);
                    for &id in &active {
                        in_active[id] = true;
                    }
                    upd = Updates::new();
                    lam = base.solve_t(&cvec);
                    refactor_at = SAFE_REFACTOR_INTERVAL;
                }
                None => break,
            }
        }
        // Leaving row: the most negative force (Bland: the first negative).
        // Once a run of degenerate pivots is seen, Bland's rule stays on for
        // the rest of the solve: with it the method cannot cycle.
        bland |= degenerate >= DEGENERATE_RUN;
        // Dantzig's rule is poor here: the largest negative forces are at
        // the bottom, under everything, and releasing one moves the whole
        // pile. The candidates are taken as a pile settles, from the top:
        // the topmost item's supports first (ties: the most negative force),
        // so its load then flows down. Among the first LEAVE_CANDIDATES of
        // them the one that lowers the energy fastest per unit of motion is
        // released (steepest edge, Goldfarb & Reid 1977, priced over a short
        // list; see LEAVE_CANDIDATES for the measured effect).
        let precedes = |p: usize, l: f64, pp: usize, ll: f64| {
            let (u, uu) = (rows[active[p]].up, rows[active[pp]].up);
            if bland {
                active[p] < active[pp]
            } else {
                u > uu || (u == uu && (l < ll || (l == ll && active[p] < active[pp])))
            }
        };
        let mut leave = [(usize::MAX, 0.0f64); LEAVE_CANDIDATES];
        let mut n_leave = 0usize;
        for (p, &l) in lam.iter().enumerate() {
            if !(l < -FORCE_EPS * wmax) {
                continue;
            }
            // Insert into the short sorted list (its last entry drops out).
            let mut k = n_leave.min(LEAVE_CANDIDATES - 1);
            if n_leave == LEAVE_CANDIDATES && !precedes(p, l, leave[k].0, leave[k].1) {
                continue;
            }
            while k > 0 && precedes(p, l, leave[k - 1].0, leave[k - 1].1) {
                leave[k] = leave[k - 1];
                k -= 1;
            }
            leave[k] = (p, l);
            n_leave = (n_leave + 1).min(LEAVE_CANDIDATES);
        }
        if n_leave == 0 {
            optimal = true;
            break;
        }
        // Direction: keep every other active row, move off row p. Scored by
        // the force released per unit of weighted height change
        // (Σ weightⱼ |δeⱼ|: how much of the pile moves, and how far).
        // (With B₀⁻¹ e_p, which an exchange's update needs again.)
        let direction = |p: usize| {
            let z = base.solve_unit(p);
            (upd.apply(z.clone()), z)
        };
        let candidates = if bland { 1 } else { n_leave };
        let (mut p, (mut d, mut z)) = (leave[0].0, direction(leave[0].0));
        if candidates > 1 {
            let score = |l: f64, d: &[f64]| {
                let moved: f64 = (0..n).map(|j| d[3 * j + 2].abs() * c[j][2].abs()).sum();
                l / moved.max(f64::MIN_POSITIVE)
            };
            let mut best = score(leave[0].1, &d);
            // Candidates whose force is negative only by a hair are not
            // worth a solve each (a 10 000-card stack kept three at ~−1e-10
            // weights in its list for thousands of exchanges, never chosen).
            let lmin = leave[..candidates].iter().fold(0.0f64, |m, e| m.min(e.1));
            let top = rows[active[leave[0].0]].up;
            let priced =
                |e: &&(usize, f64)| e.1 <= PRICE_FRACTION * lmin && rows[active[e.0]].up + PRICE_SPAN_ITEMS >= top;
            for &(q, l) in leave[1..candidates].iter().filter(priced) {
                let (dq, zq) = direction(q);
                // Each priced candidate costs a solve and a correction.
                work = work.saturating_add(n3 * (upd.len() as u64 + 2));
                let sq = score(l, &dq);
                if sq < best {
                    (best, p, d, z) = (sq, q, dq, zq);
                }
            }
        }
        let dnorm = d.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(f64::MIN_POSITIVE);
        // Items the step moves only by rounding (the solves leave ~1e-16 ×
        // ‖d‖ where the exact direction is 0: releasing a support moves the
        // item and what rests on it, nothing else) do not move: their rows
        // then stay out of the ratio test. Measured on a 200-card deal's
        // first LP: of 200 items per exchange, 116 moved by less than
        // 1e-12 ‖d‖, 79 by more than 1e-6 ‖d‖. The active rows they share
        // with moving items drift by at most that part of the step, far
        // below FEASIBILITY_TOL_M. Over deal, fan, mixed and thick piles
        // (`examples/probe`, seeds 1–6 at 52, 1–2 at 200): 1.21 → 1.07 s
        // and 12.2 → 10.3 s in all (1e-14: 1.27 and 16.8 s; 1e-10: 1.21
        // and 10.3 s).
        for j in 0..n {
            let m = d[3 * j].abs().max(d[3 * j + 1].abs()).max(d[3 * j + 2].abs());
            if m < DIRECTION_ROUNDOFF * dnorm {
                d[3 * j..3 * j + 3].fill(0.0);
            }
        }
        // Harris's two-pass ratio test (Harris 1973): first the longest step
        // that keeps every row within the feasibility tolerance, then, among
        // the rows that block within it, the one with the largest |a·d| — a
        // well-conditioned pivot, so the active matrix never goes near
        // singular on nearly parallel rows. Ties go to the smallest row id
        // (Bland's rule, when it is on, needs a fixed order).
        cand.clear(); // (row, a·d, slack)
        skipped.clear();
        let mut t_max = f64::INFINITY;
        // Only rows of items that move along d can block the step: a
        // released support usually moves one item and what rests on it, so
        // the test is local.
        let mut reach = 0usize;
        for j in 0..n {
            moved[j] = d[3 * j] != 0.0 || d[3 * j + 1] != 0.0 || d[3 * j + 2] != 0.0;
            if moved[j] {
                reach += rows_of_item.of(j).len();
            }
        }
        // One row's part of the test (rows in id order, so ties stay
        // deterministic). The rows' coefficients are read from a flat
        // copy (`flat`): a pass over them is most of an LP's time.
        let mut consider = |id: usize, cand: &mut Vec<(usize, f64, f64)>, skipped: &mut Vec<usize>| {
            let (up, down, g) = flat[id];
            let u = 3 * up as usize;
            let w = if down == NO_ITEM { usize::MAX } else { 3 * down as usize };
            let mut ad = dot3([g[0], g[1], g[2]], [d[u], d[u + 1], d[u + 2]]);
            if down != NO_ITEM {
                ad += dot3([g[3], g[4], g[5]], [d[w], d[w + 1], d[w + 2]]);
            }
            if ad < -STEP_EPS * dnorm * row_norm[id] {
                // The row's activity at `x`, as `row_dot` computes it (the
                // same operations in the same order), from the packed copy.
                // Written out like `ad` above: one closure over both vectors
                // cost a 52-card deal 5 % more instructions (callgrind).
                let mut act = dot3([g[0], g[1], g[2]], [x[u], x[u + 1], x[u + 2]]);
                if down != NO_ITEM {
                    act += dot3([g[3], g[4], g[5]], [x[w], x[w + 1], x[w + 2]]);
                }
                let slack = (act - rhs[id]).max(0.0);
                t_max = t_max.min((slack + FEASIBILITY_TOL_M) / -ad);
                cand.push((id, ad, slack));
            } else if ad < 0.0 {
                // Nearly parallel to the step (see STEP_EPS): crossed by at
                // most t·|a·d|, then shifted so the point stays feasible.
                skipped.push(id);
            }
        };
        let mut n_touched = 0usize;
        if 4 * reach > rows.len() {
            // Most of the pile moves (a support low in a deal): one pass
            // over every row in id order beats gathering and sorting them
            // (the sort was a fifth of a 52-card deal's time). Same rows,
            // same order.
            // Rows in order of their upper item, each below it: no row
            // before the lowest moved item's first can touch a moved item.
            let from = match (&first_row, moved.iter().position(|&m| m)) {
                (Some(first), Some(j)) => first[j],
                _ => 0,
            };
            for (id, &(up, down, _)) in flat.iter().enumerate().skip(from) {
                if moved[up as usize] || (down != NO_ITEM && moved[down as usize]) {
                    n_touched += 1;
                    if !in_active[id] {
                        consider(id, &mut cand, &mut skipped);
                    }
                }
            }
        } else {
            touched.clear();
            for j in 0..n {
                if moved[j] {
                    for &id in rows_of_item.of(j) {
                        if stamp[id] != pivots + 1 {
                            stamp[id] = pivots + 1;
                            touched.push(id);
                        }
                    }
                }
            }
            touched.sort_unstable();
            n_touched = touched.len();
            for &id in &touched {
                if !in_active[id] {
                    consider(id, &mut cand, &mut skipped);
                }
            }
        }
        work = work.saturating_add(n_touched as u64 + n3 * (upd.len() as u64 + 4));
        let mut enter: Option<(usize, f64, f64)> = None; // (row, t, |a·d|)
        for &(id, ad, slack) in &cand {
            let t = slack / -ad;
            if t > t_max {
                continue;
            }
            let better = match enter {
                None => true,
                Some((eid, _, ead)) => {
                    if bland {
                        id < eid
                    } else {
                        -ad > ead || (-ad == ead && id < eid)
                    }
                }
            };
            if better {
                enter = Some((id, t, -ad));
            }
        }
        let enter = enter.map(|(id, t, _)| (id, t));
        let tie = 1e-15 * (1.0 + x.iter().fold(0.0f64, |m, v| m.max(v.abs())));
        let Some((s, t)) = enter else {
            // Unbounded direction: cannot happen with rows that pin every
            // item; stop at the feasible point.
            break;
        };
        for (xi, di) in x.iter_mut().zip(&d) {
            *xi += t * di;
        }
        for &id in &skipped {
            let v = row_dot(&rows[id], &x);
            if v < rhs[id] {
                rhs[id] = v;
            }
        }
        // Row s takes position p.
        if !exchange(rows, &mut base, &mut upd, &mut active, &mut in_active, (p, s), z, true) {
            break;
        }
        pivots += 1;
        if matches!(base, Base::Dense(_)) {
            dense_age += 1;
        }
        degenerate = if t <= tie { degenerate + 1 } else { 0 };
        lam = match &base {
            Base::Dense(inv) => inv.update_forces(lam),
            _ => upd.apply_t(base.solve_t(&cvec)),
        };
    }
    let xs = (0..n).map(|j| [x[3 * j], x[3 * j + 1], x[3 * j + 2]]).collect();
    Ok(PileSolution {
        x: xs,
        active: active.into_iter().zip(lam).collect(),
        pivots,
        walked: restored.0,
        cold: started_cold,
        optimal,
    })
}

/// Row `s` takes the place of the active row at position `p` (`z` is
/// `B₀⁻¹ e_p`). When an item only swaps one of its own supports for
/// another and no correction is pending, the start matrix stays
/// block-triangular: it is updated in place (O(1)) instead of growing the
/// correction. With `densify`, a small LP's first exchange that is not
/// such a swap turns the start matrix into its explicit inverse
/// ([`DENSE_MAX_VARIABLES`]), which every later exchange updates. False
/// when the update would be (near) singular; the active set is then
/// unchanged.
#[allow(clippy::too_many_arguments)]
fn exchange(
    rows: &[PileRow],
    base: &mut Base<'_>,
    upd: &mut Updates,
    active: &mut [usize],
    in_active: &mut [bool],
    (p, s): (usize, usize),
    z: Vec<f64>,
    densify: bool,
) -> bool {
    let own = upd.len() == 0 && rows[s].up == rows[active[p]].up && base.replace_own(p, s);
    if !own {
        if densify && upd.len() == 0 && !matches!(base, Base::Dense(_)) && base.n3() <= DENSE_MAX_VARIABLES {
            // The first exchange the start matrix cannot take in place.
            *base = Base::Dense(DenseInverse::of(base));
        }
        let taken = match base {
            Base::Dense(inv) => inv.replace_row(p, &row_vec(&rows[s])),
            _ => {
                let mut v = row_vec(&rows[s]);
                v.extend(row_vec(&rows[active[p]]).into_iter().map(|(i, a)| (i, -a)));
                upd.push(base, p, v, z)
            }
        };
        if !taken {
            return false;
        }
    }
    in_active[active[p]] = false;
    in_active[s] = true;
    active[p] = s;
    true
}

/// The point where the rows `w` hold with equality, with those rows in the
/// order the start matrix wants and its LU when it is not block-triangular.
/// `w` holds three rows per item for the items `0..k` (every row's item
/// below `k`: a pile's first `k` items, whose rows look only down, at
/// each other); the items `k..` are then placed as the cold start places
/// them, each on its own rows with everything below it fixed, and their
/// rows join the set (a warm start for a pile that grew: the previous
/// layout's optimum for its items, the new ones on top). With `repair`,
/// rows `w` that are singular are repaired ([`factor_repaired`]; the set
/// returned then differs from `w`). `None` when the rows are singular (and
/// not repaired) or a new item's own rows do not pin it.
fn active_point(
    c: &[[f64; 3]],
    rows: &[PileRow],
    w: &[usize],
    n: usize,
    repair: bool,
) -> Option<(Vec<usize>, Option<LuBase>, Vec<f64>)> {
    let k = w.len() / 3;
    if w.len() % 3 != 0 || k > n || w.iter().any(|&id| rows[id].up >= k) {
        return None;
    }
    // Block-triangular when every item has three rows of its own (the
    // usual case): O(N). Otherwise a sparse LU.
    let (mut order, lu, mut x) = match TriBase::from_active(rows, w, k) {
        Some((tri, order)) => {
            let rhs: Vec<f64> = order.iter().map(|&id| rows[id].rhs).collect();
            let x = tri.solve(&rhs);
            (order, None, x)
        }
        None => {
            let (w, lu) = if repair {
                factor_repaired(rows, w, k)?
            } else {
                (w.to_vec(), LuBase::factor(w.iter().map(|&id| row_vec(&rows[id])).collect(), 3 * k)?)
            };
            let rhs: Vec<f64> = w.iter().map(|&id| rows[id].rhs).collect();
            let x = lu.solve(&rhs);
            (w, Some(lu), x)
        }
    };
    if k == n {
        return Some((order, lu, x));
    }
    x.resize(3 * n, 0.0);
    let mut own: Vec<Vec<usize>> = vec![Vec::new(); n - k];
    for (id, r) in rows.iter().enumerate() {
        if r.up >= k && r.up < n {
            own[r.up - k].push(id);
        }
    }
    let mut buf: Vec<Row3> = Vec::new();
    for j in k..n {
        buf.clear();
        for &id in &own[j - k] {
            let r = &rows[id];
            let mut q = r.rhs;
            if let Some(d) = r.down {
                q -= dot3(r.g_down, [x[3 * d], x[3 * d + 1], x[3 * d + 2]]);
            }
            buf.push((r.g_up, q));
        }
        let s = solve_lp3(c[j], &buf).ok()?;
        x[3 * j..3 * j + 3].copy_from_slice(&s.x);
        order.extend(s.basis.iter().map(|&b| own[j - k][b]));
    }
    match lu {
        // Positions 3j.. are item j's: still block-triangular.
        None => Some((order, None, x)),
        Some(_) => {
            let a = order.iter().map(|&id| row_vec(&rows[id])).collect();
            let lu = LuBase::factor(a, 3 * n)?;
            Some((order, Some(lu), x))
        }
    }
}

/// A row of the pile LP is closed at the current point (`x = 0`, the
/// increments' origin) when its slack there, `−rhs`, is at most this
/// (metres: the base length, [`crate::tolerance::LINEAR_SLOP_M`]).
/// Measured with `closed_basis` (`examples/probe`, exchanges summed over
/// `Family::generate(N, 1..)`), 1e-6, 1e-5 and 1e-4: deals of 52 (12
/// seeds) 1 262, 1 262, 2 337; thick 52 (6) 11 514, 11 514, 12 538; every
/// other family measured the same at each.
pub const CLOSED_SLACK_M: f64 = crate::tolerance::LINEAR_SLOP_M;

/// The warm start's basis made of rows closed at the current point
/// ([`CLOSED_SLACK_M`]), where the warm set's own point is not feasible
/// (or the set is singular on the new rows), block-triangular: each item of the warm set `w`
/// (the first `w.len() / 3` items) keeps its rows of `w` that are closed,
/// in order, while they stay independent, and takes its other closed rows,
/// tightest first, until it has three; `None` where some item has not
/// three independent closed rows (the warm set is used as it is). The
/// vertex such a basis makes lies within the rows' slack of the current
/// point, which is feasible, so a walk back, where one is needed at all,
/// is short; and it keeps the previous optimum's supports wherever they
/// still touch. The warm set as
/// it is (the previous optimum's basis on the new rows) can make a vertex
/// far from the current point where its rows are nearly dependent: a
/// 3 000-card stack's round 1 put card 280 at a slope of 0.085 about its
/// left edge, 5 mm into the card below, and the walk back ran out of its
/// budget (a cold start followed, each round). Measured (`examples/probe
/// stack N 1 0`, exchanges, without → with): N = 1 000 68 → 32, 3 000
/// 587 → 139, 10 000 1 590 → 506; stacks of 52 (12 seeds) 202 → 201, of
/// 1 000 (2) 141 → 66; deals, fans, mixed and thick piles of 52 and 200
/// the same exchanges. Taken in place of every warm set, not only one
/// whose point is infeasible, it moved the corpus's deal of 7 by 4e-12 and
/// doubled a thick pile of 1 000's exchanges (seed 1: 33 490 → 66 902, the
/// same poses; its LPs end at their budgets).
fn closed_basis(rows: &[PileRow], w: &[usize], n: usize) -> Option<Vec<usize>> {
    let k = w.len() / 3;
    if w.len() % 3 != 0 || k > n || w.iter().any(|&id| rows[id].up >= k) {
        return None;
    }
    let closed = |id: usize| rows[id].rhs >= -CLOSED_SLACK_M;
    let mut own_w: Vec<Vec<usize>> = vec![Vec::new(); k];
    for &id in w {
        own_w[rows[id].up].push(id);
    }
    let mut own: Vec<Vec<usize>> = vec![Vec::new(); k];
    for (id, r) in rows.iter().enumerate() {
        if r.up < k && closed(id) && !own_w[r.up].contains(&id) {
            own[r.up].push(id);
        }
    }
    let mut out = Vec::with_capacity(w.len());
    for j in 0..k {
        own[j].sort_by(|&a, &b| rows[b].rhs.total_cmp(&rows[a].rhs).then(a.cmp(&b)));
        let mut chosen: Vec<[f64; 3]> = Vec::with_capacity(3);
        for &id in own_w[j].iter().filter(|&&id| closed(id)).chain(&own[j]) {
            if chosen.len() == 3 {
                break;
            }
            let g = rows[id].g_up;
            let independent = match chosen.len() {
                0 => g.iter().any(|v| *v != 0.0),
                1 => {
                    let a = chosen[0];
                    let x = [a[1] * g[2] - a[2] * g[1], a[2] * g[0] - a[0] * g[2], a[0] * g[1] - a[1] * g[0]];
                    dot3(x, x) > INDEPENDENT_SIN2 * dot3(a, a) * dot3(g, g)
                }
                _ => invert3([chosen[0], chosen[1], g]).is_some(),
            };
            if independent {
                chosen.push(g);
                out.push(id);
            }
        }
        if chosen.len() < 3 {
            return None;
        }
    }
    Some(out)
}

/// Two rows' gradients are independent in [`closed_basis`] when the sine
/// of their angle exceeds 1e-9 (this is its square).
const INDEPENDENT_SIN2: f64 = 1e-18;

/// Rounds of basis repair in [`factor_repaired`] (a replacement row can
/// itself be dependent on the others; each round replaces what is left).
/// Measured: the piles below needed at most two.
const REPAIR_ROUNDS: usize = 3;

/// A replacement row must move along the free direction `d` by at least
/// this fraction of `‖a‖∞ ‖d‖∞` (dimensionless); of those, the one that
/// moves most is taken (the best-conditioned pivot), ties to the tightest.
/// Taking the tightest row above 1e-3 instead measured the same on most
/// piles (`examples/probe`, 200 items, seed 1, when the walk's own
/// refactorisations were repaired too: mixed 7 008 against 7 203
/// exchanges, thick 7 045 against 11 333; seed 3 and thick seed 2 the
/// other way) but left a fan's walk on an ill-conditioned basis; the row
/// nearest the current point (least `|rhs|`) made a mixed pile's walk
/// fail.
const REPAIR_MIN_COEFF: f64 = 0.1;

/// The LU of the active rows `w` (of items below `k`), repaired where they
/// are singular. A nearby LP's active set, carried over to rows linearised
/// afresh, can lose its rank (two supports of an item become parallel, a
/// row is carried to a face pair another already holds). The elimination
/// then reports the columns that found no pivot, a direction `d` the
/// pivoted rows do not constrain, and the rows left over; each leftover row
/// is dropped and a row of the pile that moves along `d` takes its place —
/// basis repair as LP codes do it after a singular factorisation (dependent
/// columns swapped for slacks: Bixby 1992, Koberstein 2005 §6.2), with a
/// row of the LP for a slack since these LPs keep no slacks in the basis.
/// The point it pins may violate rows; the dual simplex then walks back to
/// feasibility as from any warm start the new rows cut off.
///
/// Before it a singular carried-over set meant a cold start (`examples/probe`
/// with a trace of every round, seed 1: 7 of a 200-card fan's 12 rounds
/// before its polish, a 200-item mixed pile's rounds 1 and 2 — 5 228 and
/// 1 426 exchanges where a warm round takes tens to hundreds). A 1 000-card
/// deal (seed 1) took 311 504 exchanges over its 18 rounds, 32 117 in one
/// of them; with the repair (and [`RESTORE_PIVOTS_PER_ITEM`]) 41 418, and
/// no round starts cold after the first. `None` when no repair is found
/// within [`REPAIR_ROUNDS`].
fn factor_repaired(rows: &[PileRow], w: &[usize], k: usize) -> Option<(Vec<usize>, LuBase)> {
    let mut set = w.to_vec();
    for _ in 0..=REPAIR_ROUNDS {
        let a = set.iter().map(|&id| row_vec(&rows[id])).collect();
        let d = match LuBase::eliminate(a, 3 * k) {
            Ok(lu) => return Some((set, lu)),
            Err(d) => d,
        };
        if d.columns.is_empty() || d.columns.len() != d.rows.len() {
            return None;
        }
        let mut used = vec![false; rows.len()];
        for &id in &set {
            used[id] = true;
        }
        let mut dropped = vec![false; set.len()];
        for &p in &d.rows {
            dropped[p] = true;
        }
        let mut next: Vec<usize> = set.iter().zip(&dropped).filter(|(_, &x)| !x).map(|(&id, _)| id).collect();
        for null in &d.null {
            let dmax = null.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let mut best: Option<(usize, f64)> = None;
            for (id, r) in rows.iter().enumerate() {
                if used[id] || r.up >= k {
                    continue;
                }
                let amax = r.g_up.iter().chain(&r.g_down).fold(0.0f64, |m, v| m.max(v.abs()));
                let q = row_dot(r, null).abs() / (amax * dmax).max(f64::MIN_POSITIVE);
                if q >= REPAIR_MIN_COEFF && best.is_none_or(|(b, bq)| q > bq || (q == bq && r.rhs > rows[b].rhs)) {
                    best = Some((id, q));
                }
            }
            let (id, _) = best?;
            used[id] = true;
            next.push(id);
        }
        set = next;
    }
    None
}

/// The start matrix of the active rows `order` (its LU if given), with
/// the rows in the order its positions follow.
fn start_base(rows: &[PileRow], order: Vec<usize>, lu: Option<LuBase>, n: usize) -> Option<(Vec<usize>, Base<'_>)> {
    match lu {
        Some(lu) => Some((order, Base::Lu(lu))),
        None => {
            let (tri, order) = TriBase::from_active(rows, &order, n)?;
            Some((order, Base::Tri(tri)))
        }
    }
}

/// The dual simplex from the active set `order` (at the point `x`, which
/// violates some rows) until no row is violated by more than
/// [`FEASIBILITY_TOL_M`] (Lemke 1954; in the active-set form of Gill,
/// Murray & Wright, "Practical Optimization", 1981, §5.8): the most
/// violated row enters; the active row whose release raises it at the
/// least cost in force per unit (the dual ratio test, forces clamped at 0,
/// Harris's two passes) leaves, and the point moves along that release
/// until the entering row holds. Every other active row stays exact. Returns the new active set,
/// or `None` when it cannot (no release raises the row, a singular update,
/// the budget): the caller then starts cold. Either way the exchanges and
/// the work spent are added to `spent` (an abandoned walk is paid for too).
fn restore_feasibility(
    c: &[[f64; 3]],
    rows: &[PileRow],
    order: Vec<usize>,
    lu: Option<LuBase>,
    mut x: Vec<f64>,
    budget: Budget,
    spent: &mut (u32, u64),
) -> Option<Vec<usize>> {
    let n = c.len();
    let n3 = 3 * n;
    let (mut active, mut base) = start_base(rows, order, lu, n)?;
    let mut upd = Updates::new();
    // The active set's factorisation afresh, at its exact point; a set the
    // walk has led to singular is repaired as a warm start is (measured:
    // the report's fan of 200 k = 32, whose walks met singular sets in
    // four rounds and fell back to cold starts of 1 000–4 800 exchanges
    // each: 13 879 → 3 347 exchanges over its layout, 4.4 → 1.4 s).
    let afresh = |active: &[usize]| {
        let (order, lu, exact) = active_point(c, rows, active, n, true)?;
        let (active, base) = start_base(rows, order, lu, n)?;
        Some((active, base, exact))
    };
    let mark = |active: &[usize], in_active: &mut [bool]| {
        in_active.iter_mut().for_each(|a| *a = false);
        for &id in active {
            in_active[id] = true;
        }
    };
    let mut in_active = vec![false; rows.len()];
    mark(&active, &mut in_active);
    let row_norm = row_norms(rows);
    let cvec: Vec<f64> = c.iter().flatten().copied().collect();
    let wmax = c.iter().map(|v| v[2].abs()).fold(0.0, f64::max).max(f64::MIN_POSITIVE);
    let mut violated_at_start = usize::MAX;
    while spent.0 < budget.pivots && spent.1 < budget.work {
        // Entering: the most violated row (scaled by its coefficients).
        let mut enter: Option<(usize, f64)> = None;
        let mut violated = 0usize;
        for (id, r) in rows.iter().enumerate() {
            if in_active[id] {
                continue;
            }
            let v = (r.rhs - row_dot(r, &x)) / row_norm[id];
            if v > FEASIBILITY_TOL_M {
                violated += 1;
                if enter.is_none_or(|(_, best)| v > best) {
                    enter = Some((id, v));
                }
            }
        }
        // A walk half way through its budget that has not lowered the
        // number of violated rows is not on its way (WALK_HEADWAY_AT).
        if spent.0 == 0 {
            violated_at_start = violated;
        } else if spent.0 == budget.pivots / WALK_HEADWAY_AT && violated >= violated_at_start {
            return None;
        }
        spent.1 = spent.1.saturating_add(rows.len() as u64 + n3 as u64 * (upd.len() as u64 + 4));
        let Some((r, _)) = enter else {
            return Some(active);
        };
        // How releasing each active row moves row r (α = B⁻ᵀ a_r), and
        // what each release costs (the forces λ = B⁻ᵀ c).
        let mut ar = vec![0.0; n3];
        for (i, a) in row_vec(&rows[r]) {
            ar[i] += a;
        }
        let alpha = upd.apply_t(base.solve_t(&ar));
        let lam = upd.apply_t(base.solve_t(&cvec));
        let amax = alpha.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        // Harris's two passes, as in the primal ratio test: the largest
        // cost per unit that keeps every force within a tolerance of ≥ 0,
        // then, among the releases within it, the one that moves row r the
        // most (tiny α make the active matrix near singular).
        let mut t_max = f64::INFINITY;
        for (p, &a) in alpha.iter().enumerate() {
            if a > STEP_EPS * amax {
                t_max = t_max.min((lam[p].max(0.0) + FORCE_EPS * wmax) / a);
            }
        }
        let mut leave: Option<(usize, f64)> = None;
        for (p, &a) in alpha.iter().enumerate() {
            if a > STEP_EPS * amax && lam[p].max(0.0) / a <= t_max && leave.is_none_or(|(_, best)| a > best) {
                leave = Some((p, a));
            }
        }
        let (p, _) = leave?;
        let z = base.solve_unit(p);
        let d = upd.apply(z.clone());
        let ad = row_dot(&rows[r], &d);
        if !(ad > 0.0) && upd.len() > 0 {
            // The direction contradicts the release it was chosen for
            // (α > 0): the correction has drifted on a nearly singular
            // active set. Factorised afresh at the same set, the walk goes
            // on (measured: the report's fan of 200 k = 31, whose walk
            // failed this way after 3 exchanges in two rounds and fell back
            // to cold starts of ~6 000 exchanges each: 13 211 → 1 873
            // exchanges over its layout, 4.2 → 1.1 s).
            (active, base, x) = afresh(&active)?;
            upd = Updates::new();
            mark(&active, &mut in_active);
            continue;
        }
        if !(ad > 0.0) {
            return None;
        }
        let t = (rows[r].rhs - row_dot(&rows[r], &x)) / ad;
        for (xi, di) in x.iter_mut().zip(&d) {
            *xi += t * di;
        }
        if !exchange(rows, &mut base, &mut upd, &mut active, &mut in_active, (p, r), z, false) {
            return None;
        }
        spent.0 += 1;
        if upd.len() >= REFACTOR_INTERVAL {
            // Afresh, at the exact point of the new active set.
            (active, base, x) = afresh(&active)?;
            upd = Updates::new();
            mark(&active, &mut in_active);
        }
    }
    None
}

/// The cold start: each item on its own rows with the items below fixed,
/// for the objective `start` (`c`, or one that foresees the loads), then,
/// with `refine`, [`refine_start`].
fn cold_start<'a>(
    c: &[[f64; 3]],
    start: &[[f64; 3]],
    refine: bool,
    rows: &'a [PileRow],
) -> Result<(TriBase<'a>, Vec<f64>), PileLpError> {
    let own = own_rows(c.len(), rows);
    let first = bottom_up(rows, &own, &|j| start[j])?;
    Ok(if refine { refine_start(c, rows, &own, first) } else { first })
}

/// Each item's rows (those whose upper item it is), by item.
fn own_rows(n: usize, rows: &[PileRow]) -> Vec<Vec<usize>> {
    let mut own: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (id, r) in rows.iter().enumerate() {
        if r.up < n {
            own[r.up].push(id);
        }
    }
    own
}

/// One pass from the bottom up: each item at the optimum of its own
/// three-variable LP for the objective `obj(j)`, the items below it where
/// this pass put them. Every row then holds (each row is its upper item's),
/// and the start matrix is block-triangular.
fn bottom_up<'a>(
    rows: &'a [PileRow],
    own: &[Vec<usize>],
    obj: &dyn Fn(usize) -> [f64; 3],
) -> Result<(TriBase<'a>, Vec<f64>), PileLpError> {
    let n = own.len();
    let mut x = vec![0.0; 3 * n];
    let mut w0 = vec![0usize; 3 * n];
    let mut inv = Vec::with_capacity(n);
    let mut buf: Vec<Row3> = Vec::new();
    for j in 0..n {
        buf.clear();
        for &id in &own[j] {
            let r = &rows[id];
            let mut q = r.rhs;
            if let Some(d) = r.down {
                q -= dot3(r.g_down, [x[3 * d], x[3 * d + 1], x[3 * d + 2]]);
            }
            buf.push((r.g_up, q));
        }
        let s = solve_lp3(obj(j), &buf).map_err(|_| PileLpError::Start(j))?;
        x[3 * j..3 * j + 3].copy_from_slice(&s.x);
        let g: [[f64; 3]; 3] = core::array::from_fn(|k| rows[own[j][s.basis[k]]].g_up);
        inv.push(invert3(g).ok_or(PileLpError::Start(j))?);
        for k in 0..3 {
            w0[3 * j + k] = own[j][s.basis[k]];
        }
    }
    let mut below_of = vec![Vec::new(); n];
    for (p, &id) in w0.iter().enumerate() {
        if let Some(d) = rows[id].down {
            below_of[d].push(p);
        }
    }
    Ok((TriBase { rows, w0, inv, below_of }, x))
}

/// A block-triangular start made better, while it gets better: each item
/// again at the optimum of its own LP ([`bottom_up`]), now for its own
/// weight and the forces the items above rest on it with in the start
/// before (its multipliers, handed down from the top: `c̃ⱼ = cⱼ − Σ g_down
/// max(λ, 0)` over the rows that rest on `j`; a pull is no load). An item
/// the start leaves with a negative multiplier would tip under that load;
/// in the simplex each tip is an exchange, and in a tall pile each
/// exchange moves everything above (a stack of 10 000 cards: 409 of them
/// in its first LP, each O(N); the loads [`crate::mass::load_centers`]
/// foresees stop at 64 items above). A pass costs O(rows): block
/// Gauss–Seidel on the pile's triangular structure. Every pass is a start
/// (feasible, block-triangular); one is kept only while both its negative
/// multipliers and its objective (up to rounding) decrease: fewer negative
/// multipliers alone is no closer start where loads tip items (a pass on
/// loads that overhang puts them at their slope bounds). Measured
/// (`examples/probe`, exchanges over all rounds, seeds 1–6 at 52, 1–2 at
/// 200), refined on every pile: deals of 52 587 → 1 248 exchanges (the
/// negatives alone), 861 (the objective alone), 815 (both); fans of 52
/// 1 910 → 3 409, 1 876, 1 876. So it runs only where the start foresees
/// loads (`solve_pile_with`'s `cold`, components of 64 items or more) and
/// on a warm start there: stacks of 200 5 → 0, of 1 000 (seed 1) 32 → 0,
/// of 3 000 139 → 0, of 10 000 500 → 0; deals, fans, mixed and thick
/// piles of 200 keep the exchanges they took (2 008, 2 147, 16 350, 21 614).
fn refine_start<'a>(
    c: &[[f64; 3]],
    rows: &'a [PileRow],
    own: &[Vec<usize>],
    mut best: (TriBase<'a>, Vec<f64>),
) -> (TriBase<'a>, Vec<f64>) {
    let n = c.len();
    let cvec: Vec<f64> = c.iter().flatten().copied().collect();
    let wmax = c.iter().map(|v| v[2].abs()).fold(0.0, f64::max).max(f64::MIN_POSITIVE);
    let negatives = |lam: &[f64]| lam.iter().filter(|&&l| l < -FORCE_EPS * wmax).count();
    let objective = |x: &[f64]| x.iter().zip(&cvec).map(|(a, b)| a * b).sum::<f64>();
    let mut lam = best.0.solve_t(&cvec);
    let (mut fewest, mut obj) = (negatives(&lam), objective(&best.1));
    // Objectives this close are the same height (every item within the
    // feasibility tolerance): a flat stack's passes differ by rounding.
    let same = FEASIBILITY_TOL_M * c.iter().map(|v| v[2].abs()).sum::<f64>();
    for _ in 0..REFINE_PASSES {
        if fewest == 0 {
            break;
        }
        let loaded: Vec<[f64; 3]> = (0..n)
            .map(|j| {
                let mut v = c[j];
                for &p in &best.0.below_of[j] {
                    let g = rows[best.0.w0[p]].g_down;
                    for k in 0..3 {
                        v[k] -= g[k] * lam[p].max(0.0);
                    }
                }
                v
            })
            .collect();
        let Ok(next) = bottom_up(rows, own, &|j| loaded[j]) else { break };
        let next_lam = next.0.solve_t(&cvec);
        let (k, o) = (negatives(&next_lam), objective(&next.1));
        if k >= fewest || o > obj + same {
            break;
        }
        (best, lam, fewest, obj) = (next, next_lam, k, o);
    }
    best
}

/// Passes of [`refine_start`] at most (each O(rows)).
const REFINE_PASSES: usize = 8;

#[cfg(test)]
mod tests {
    use super::*;

    /// Plane rows for a flat card model: item j's bottom plane
    /// `y = a x + b z + e` (about the origin), top = bottom + t.
    fn table_rows(j: usize, corners: &[[f64; 2]]) -> Vec<PileRow> {
        corners
            .iter()
            .map(|c| PileRow { up: j, down: None, g_up: [c[0], c[1], 1.0], g_down: [0.0; 3], rhs: 0.0 })
            .collect()
    }

    /// Unit "cards" (1 × 1 in x and z, thickness 0.01) centred at `at`, in
    /// placement order, each centre's height the objective: the objective
    /// and rows (every card's corners over the table, the overlap with the
    /// card below's corners over it, slope bounds `±slope` to keep the
    /// start LP bounded).
    fn cards(at: &[[f64; 2]], slope: f64) -> (Vec<[f64; 3]>, Vec<PileRow>) {
        let (t, w) = (0.01, 0.5);
        let mut rows = Vec::new();
        for (j, &[x0, z0]) in at.iter().enumerate() {
            let corners = [[x0 - w, z0 - w], [x0 + w, z0 - w], [x0 + w, z0 + w], [x0 - w, z0 + w]];
            rows.extend(table_rows(j, &corners));
            if j > 0 {
                let [x1, z1] = at[j - 1];
                let (xl, xh) = ((x0 - w).max(x1 - w), (x0 + w).min(x1 + w));
                let (zl, zh) = ((z0 - w).max(z1 - w), (z0 + w).min(z1 + w));
                for &(px, pz) in &[(xl, zl), (xh, zl), (xh, zh), (xl, zh)] {
                    rows.push(PileRow {
                        up: j,
                        down: Some(j - 1),
                        g_up: [px, pz, 1.0],
                        g_down: [-px, -pz, -1.0],
                        rhs: t,
                    });
                }
            }
            for g in [[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, -1.0, 0.0]] {
                rows.push(PileRow { up: j, down: None, g_up: g, g_down: [0.0; 3], rhs: -slope });
            }
        }
        (at.iter().map(|&[x0, z0]| [x0, z0, 1.0]).collect(), rows)
    }

    /// Three cards stepped 0.6 along x ([`cards`]).
    fn staircase(slope: f64) -> (Vec<[f64; 3]>, Vec<PileRow>) {
        cards(&[[0.0, 0.0], [0.6, 0.0], [1.2, 0.0]], slope)
    }

    /// A tower of `k` cards ([`cards`], slopes up to 1), each offset from
    /// the one below by `step(j)`.
    fn tower(k: usize, step: impl Fn(usize) -> [f64; 2]) -> (Vec<[f64; 3]>, Vec<PileRow>) {
        let mut at = vec![[0.0, 0.0]; k];
        for j in 1..k {
            let d = step(j);
            at[j] = [at[j - 1][0] + d[0], at[j - 1][1] + d[1]];
        }
        cards(&at, 1.0)
    }

    #[test]
    fn a_tall_towers_refined_cold_start_rests_every_card_under_its_load() {
        // A zigzag tower of 80 cards: each card's own centre lies inside
        // the triangle of supports its own LP picks, but the loads of the
        // cards above shift its effective centre out of it, so the start
        // for each card's own weight leaves multipliers negative (a tip
        // each, and each tip an exchange that moves every card above).
        // Handed down from the top, the loads pick the right supports.
        let (c, rows) = tower(80, |j| [if j % 2 == 1 { 0.2 } else { -0.2 }, if j % 4 < 2 { 0.15 } else { -0.15 }]);
        let cvec: Vec<f64> = c.iter().flatten().copied().collect();
        let negatives = |tri: &TriBase<'_>| tri.solve_t(&cvec).iter().filter(|&&l| l < -FORCE_EPS).count();
        let (plain, _) = cold_start(&c, &c, false, &rows).unwrap();
        let (refined, x) = cold_start(&c, &c, true, &rows).unwrap();
        let before = negatives(&plain);
        assert!(before > 5, "the plain start is not wrong enough to test: {before} negative multipliers");
        let after = negatives(&refined);
        assert_eq!(after, 0, "from {before}");
        // A start: every row holds.
        for r in &rows {
            assert!(row_dot(r, &x) >= r.rhs - 1e-12, "{r:?}");
        }
        // The LP from it is optimal at once, at the plain start's optimum.
        let budget = Budget::new(10_000, u64::MAX);
        let from_plain = solve_pile_with(&c, &rows, None, budget, None).unwrap();
        let from_refined = solve_pile_with(&c, &rows, None, budget, Some(&c)).unwrap();
        assert!(from_plain.optimal && from_refined.optimal);
        assert!(from_plain.pivots >= 5 && from_refined.pivots == 0, "{} {}", from_plain.pivots, from_refined.pivots);
        let energy = |s: &PileSolution| -> f64 { s.x.iter().zip(&c).map(|(x, c)| dot3(*x, *c)).sum() };
        assert!((energy(&from_plain) - energy(&from_refined)).abs() < 1e-9);
    }

    #[test]
    fn a_warm_start_outside_a_shrunk_trust_region_walks_back_by_the_dual_simplex() {
        // Solved with slopes up to 1, then the bounds shrink to 0.002 (an
        // SLP round rejected): the old active set's point now violates
        // them, and the dual simplex must bring it back to the new optimum.
        let (c, wide) = staircase(1.0);
        let first = solve_pile(&c, &wide, 200).unwrap();
        assert!(first.optimal);
        let (_, narrow) = staircase(0.002);
        let old: Vec<f64> = first.x.iter().flatten().copied().collect();
        let violation = narrow.iter().map(|r| r.rhs - row_dot(r, &old)).fold(0.0f64, f64::max);
        assert!(violation > 100.0 * WARM_START_TOL_M, "the old point is not far outside: {violation}");
        let ids: Vec<usize> = first.active.iter().map(|&(id, _)| id).collect();
        let budget = Budget::new(200, u64::MAX);
        let warm = solve_pile_from(&c, &narrow, Some(&ids), budget).unwrap();
        let cold = solve_pile_from(&c, &narrow, None, budget).unwrap();
        assert!(warm.optimal && cold.optimal, "{warm:?} {cold:?}");
        // The walk itself: from the old active set to one whose point every
        // row accepts.
        let (order, lu, x) = active_point(&c, &narrow, &ids, 3, false).unwrap();
        assert!(narrow.iter().any(|r| row_dot(r, &x) < r.rhs - WARM_START_TOL_M));
        let mut spent = (0, 0);
        let active = restore_feasibility(&c, &narrow, order, lu, x, budget, &mut spent).unwrap();
        let exchanges = spent.0;
        assert!(exchanges >= 1);
        assert!(!warm.cold && warm.walked == exchanges, "{warm:?}");
        assert!(cold.cold && cold.walked == 0, "{cold:?}");
        let (_, _, back) = active_point(&c, &narrow, &active, 3, false).unwrap();
        for r in &narrow {
            assert!(row_dot(r, &back) >= r.rhs - 1e-12, "{r:?}");
        }
        let energy = |s: &PileSolution| -> f64 { s.x.iter().zip(&c).map(|(x, c)| dot3(*x, *c)).sum() };
        assert!((energy(&warm) - energy(&cold)).abs() < 1e-9, "{} vs {}", energy(&warm), energy(&cold));
        let flat: Vec<f64> = warm.x.iter().flatten().copied().collect();
        for r in &narrow {
            assert!(row_dot(r, &flat) >= r.rhs - FEASIBILITY_TOL_M - 2.0 * DEGENERACY_SHIFT_M, "{r:?}");
        }
        assert!(warm.active.iter().all(|&(_, l)| l >= -1e-12), "{:?}", warm.active);
    }

    #[test]
    fn an_abandoned_walk_starts_cold_and_its_exchanges_are_counted() {
        // The staircase's walk (above) takes at least one exchange; with a
        // walk budget of none it is abandoned at once for the cold start,
        // and with one too small it is abandoned after spending it: both
        // reach the cold start's optimum, and the second pays for its walk.
        let (c, wide) = staircase(0.05);
        let first = solve_pile(&c, &wide, 200).unwrap();
        let (_, narrow) = staircase(0.002);
        let ids: Vec<usize> = first.active.iter().map(|&(id, _)| id).collect();
        let cold = solve_pile_from(&c, &narrow, None, Budget::new(200, u64::MAX)).unwrap();
        let full = solve_pile_from(&c, &narrow, Some(&ids), Budget::new(200, u64::MAX)).unwrap();
        assert!(!full.cold && full.walked >= 1, "{full:?}");
        for walk in [0, full.walked - 1] {
            let cut = solve_pile_from(&c, &narrow, Some(&ids), Budget { walk, ..Budget::new(200, u64::MAX) }).unwrap();
            assert!(cut.cold && cut.optimal, "walk budget {walk}: {cut:?}");
            assert_eq!(cut.walked, walk, "walk budget {walk}");
            assert_eq!(cut.pivots, cold.pivots + walk, "walk budget {walk}");
            assert_eq!(cut.x, cold.x, "walk budget {walk}");
        }
    }

    #[test]
    fn an_exchange_on_the_explicit_inverse_matches_a_fresh_factorisation() {
        // The cold start's rows of the staircase, as an explicit inverse;
        // item 1's first row then swapped for its first pair row (on item
        // 0): the updated inverse and forces against those of the new set
        // factorised afresh. A row already in the set makes the matrix
        // singular: refused, nothing changed.
        let (c, rows) = staircase(1.0);
        let (tri, _) = cold_start(&c, &c, false, &rows).unwrap();
        let mut set = tri.w0.clone();
        let base = Base::Tri(tri);
        let cvec: Vec<f64> = c.iter().flatten().copied().collect();
        let mut inv = DenseInverse::of(&base);
        let lam = inv.solve_t(&cvec);
        let before = inv.cols.clone();
        assert!(!inv.replace_row(3, &row_vec(&rows[set[4]])), "a duplicated row must be refused");
        assert_eq!(inv.cols, before);
        let (p, s) = (3, 12);
        assert_eq!((rows[set[p]].up, rows[s].up, rows[s].down), (1, 1, Some(0)));
        assert!(inv.replace_row(p, &row_vec(&rows[s])));
        set[p] = s;
        let fresh = LuBase::factor(set.iter().map(|&id| row_vec(&rows[id])).collect(), 9).expect("regular");
        for q in 0..9 {
            let mut e = vec![0.0; 9];
            e[q] = 1.0;
            for (a, b) in inv.column(q).iter().zip(fresh.solve(&e)) {
                assert!((a - b).abs() < 1e-12, "column {q}: {a} vs {b}");
            }
        }
        for (a, b) in inv.update_forces(lam).iter().zip(fresh.solve_t(&cvec)) {
            assert!((a - b).abs() < 1e-12, "force {a} vs {b}");
        }
    }

    #[test]
    fn elimination_of_a_singular_matrix_names_the_deficient_column_and_a_null_direction() {
        // Rows 0 and 1 are parallel: column 1 finds no pivot once column 0
        // has taken row 1 (the larger), and row 0 is left over.
        let a = vec![vec![(0, 1.0), (1, 1.0)], vec![(0, 2.0), (1, 2.0)], vec![(2, 1.0)]];
        let Err(d) = LuBase::eliminate(a.clone(), 3) else { panic!("singular, yet factorised") };
        assert_eq!((d.columns.as_slice(), d.rows.as_slice()), ([1usize].as_slice(), [0usize].as_slice()));
        let null = &d.null[0];
        assert_eq!(null[1], 1.0);
        for row in &a {
            let ad: f64 = row.iter().map(|&(c, v)| v * null[c]).sum();
            assert!(ad.abs() < 1e-15, "{row:?} · {null:?} = {ad}");
        }
        // A regular matrix factorises as before.
        assert!(LuBase::eliminate(vec![vec![(0, 1.0)], vec![(1, 1.0)], vec![(2, 1.0)]], 3).is_ok());
    }

    #[test]
    fn a_singular_warm_start_is_repaired_not_dropped() {
        // Items 0 and 1 on three table corners each; item 2 on one corner
        // and both bounds of its x slope, which are parallel: singular. The
        // repair keeps the independent rows, drops the leftover and adds a
        // row that pins the free direction; the solve from it reaches the
        // cold start's optimum.
        let (c, rows) = staircase(1.0);
        let warm = [0, 1, 2, 8, 9, 10, 20, 28, 29];
        assert!(LuBase::factor(warm.iter().map(|&id| row_vec(&rows[id])).collect(), 9).is_none());
        let (set, _) = factor_repaired(&rows, &warm, 3).expect("repaired");
        assert_eq!(set.len(), 9);
        assert_eq!(set.iter().filter(|id| warm.contains(id)).count(), 8, "{set:?}");
        assert!(LuBase::factor(set.iter().map(|&id| row_vec(&rows[id])).collect(), 9).is_some());
        assert!(active_point(&c, &rows, &warm, 3, false).is_none());
        let (_, _, x) = active_point(&c, &rows, &warm, 3, true).expect("a repaired point");
        assert!(x.iter().all(|v| v.is_finite()));
        let budget = Budget::new(200, u64::MAX);
        let from = solve_pile_from(&c, &rows, Some(&warm), budget).unwrap();
        let cold = solve_pile_from(&c, &rows, None, budget).unwrap();
        assert!(from.optimal && cold.optimal, "{from:?} {cold:?}");
        let energy = |s: &PileSolution| -> f64 { s.x.iter().zip(&c).map(|(x, c)| dot3(*x, *c)).sum() };
        assert!((energy(&from) - energy(&cold)).abs() < 1e-9, "{} vs {}", energy(&from), energy(&cold));
    }

    #[test]
    fn staircase_tips_onto_the_table() {
        // Three unit-wide "cards" (1D in x, depth 1 in z) stepped 0.6: the
        // top two overhang the first. Thickness 0.01.
        let (w, xs) = (0.5, [0.0, 0.6, 1.2]);
        let (c, rows) = staircase(1.0);
        let s = solve_pile(&c, &rows, 200).unwrap();
        assert!(s.optimal, "{s:?}");
        assert!(s.pivots > 0, "the sequential start is not an equilibrium");
        assert!(s.active.iter().all(|&(_, l)| l >= -1e-12), "{:?}", s.active);
        // Every row holds, up to the documented slack: Harris's tolerance
        // plus the anti-degeneracy shift.
        let flat: Vec<f64> = s.x.iter().flatten().copied().collect();
        let slack = FEASIBILITY_TOL_M + 2.0 * DEGENERACY_SHIFT_M;
        for r in &rows {
            assert!(row_dot(r, &flat) >= r.rhs - slack, "{r:?}");
        }
        // Card 2 must now reach the table somewhere: its lowest corner at 0.
        let low = |j: usize, x0: f64| {
            let [a, b, e] = s.x[j];
            [x0 - w, x0 + w].iter().flat_map(|&px| [-0.5, 0.5].map(|pz| a * px + b * pz + e)).fold(f64::MAX, f64::min)
        };
        assert!(low(2, xs[2]).abs() < 2e-11, "card 2 lowest {}", low(2, xs[2]));
        // Sum of vertical forces on the table equals the total weight 3.
        let table: f64 = s
            .active
            .iter()
            .filter(|&&(id, _)| rows[id].down.is_none() && rows[id].g_up[2] == 1.0)
            .map(|&(_, l)| l)
            .sum();
        assert!((table - 3.0).abs() < 1e-9, "{table}");
    }
}
