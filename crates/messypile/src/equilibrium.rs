//! Static equilibrium of a laid-out pile (DESIGN §5), as a second-order
//! cone program (feature `equilibrium`, solver: Clarabel, Goulart & Chen
//! 2024).
//!
//! The pile stands if there are contact forces that balance every item's
//! weight: at every contact point a force `f = f_n n + f₁ t₁ + f₂ t₂` inside
//! Coulomb's friction cone `‖(f₁, f₂)‖ ≤ μ f_n` (exactly, as one
//! three-dimensional second-order cone per point, as DESIGN §5 states it;
//! sessions 1–3 used the 4-sided pyramid inscribed in it, which rejects
//! forces the cone admits), and on every item the forces and
//! torques about its centre of mass summing to zero with its weight. With
//! slack variables on each balance equation,
//!
//! ```text
//! minimise   Σ (s⁺ + s⁻)
//! subject to E f + s⁺ − s⁻ = w,   s⁺, s⁻ ≥ 0,   f at each point in its cone
//! ```
//!
//! gives the least total imbalance; an item is out of equilibrium when its
//! own imbalance (the largest slack of its six equations, forces in units
//! of its weight, torques in units of its weight times its half-diagonal)
//! exceeds [`BALANCE_TOLERANCE`]. Each connected component of the contact
//! graph (the table excluded) is its own problem.
//!
//! The cone can only lower the least *total* imbalance; the count of items
//! out moves both ways, because the optimum spreads what is left over the
//! items differently. Measured against the pyramid (believable layouts):
//! fans of 100 cards, seeds 0–41, 28 → 23 items out of 4 200; thick piles
//! of 52, seeds 1–4, 90 → 94 of 208; `messypile report` changed only its
//! thick rows at 52 (seed 169 → 167, believable 134 → 133 of 208).

use crate::check::{boxes, contacts, tangents, Contact, Obb, CONTACT_TOLERANCE_M};
use crate::geom::Pose3;
use crate::item::Item;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};

/// An item whose imbalance exceeds this fraction of its weight (and of its
/// weight times its half-diagonal, for torques) is out of equilibrium
/// (dimensionless). Far above the solver's accuracy (~1e-8), far below any
/// physical imbalance (a card hanging off an edge is out by ~0.1–1).
pub const BALANCE_TOLERANCE: f64 = 1e-3;

pub use crate::layout::DEFAULT_FRICTION;

/// Parameters of the equilibrium test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EquilibriumParams {
    /// Friction coefficient μ. Default [`DEFAULT_FRICTION`] = 0.5.
    pub friction: f64,
    /// Contact tolerance, metres. Default [`CONTACT_TOLERANCE_M`].
    pub contact_tolerance: f64,
    /// Imbalance past which an item is out of equilibrium. Default
    /// [`BALANCE_TOLERANCE`].
    pub balance_tolerance: f64,
}

impl Default for EquilibriumParams {
    fn default() -> Self {
        Self {
            friction: DEFAULT_FRICTION,
            contact_tolerance: CONTACT_TOLERANCE_M,
            balance_tolerance: BALANCE_TOLERANCE,
        }
    }
}

/// The result of the equilibrium test.
#[derive(Clone, Debug, PartialEq)]
pub struct Equilibrium {
    /// Per item, its imbalance (see the module doc); `f64::INFINITY` when the
    /// solver failed on its component.
    pub imbalance: Vec<f64>,
    /// Items whose imbalance exceeds the tolerance.
    pub not_in_equilibrium: Vec<usize>,
    /// The contacts the forces act at.
    pub contacts: Vec<Contact>,
}

/// Tests a laid-out pile for static equilibrium.
#[must_use]
pub fn equilibrium(items: &[Item], poses: &[Pose3], params: EquilibriumParams) -> Equilibrium {
    equilibrium_holding(items, poses, params, &[])
}

/// Tests a laid-out pile for static equilibrium with the items `held`
/// (indices; any order, out-of-range ones ignored) fixed where they are,
/// as the table is: their contacts push on the others as any support does
/// (normal forces ≥ 0, inside the friction cone), but their own balance is
/// not asked for. Their imbalance is reported as 0, and they are never in
/// [`Equilibrium::not_in_equilibrium`].
///
/// Why: a layout reports the items that friction cannot hold
/// ([`crate::Layout::past_friction`]), and the question for the rest is
/// whether they stand *given* those. [`equilibrium`] cannot answer it: it
/// minimises the total imbalance, and where a reported item's imbalance
/// can be carried by it or by a neighbour at the same cost, the
/// interior-point solver returns the centre of that optimal face, which
/// splits it between them, so the neighbour is counted out too (the
/// report's thick piles of 52: 217 items out and not reported past
/// friction, 122 with the reported ones held; `messypile report` prints
/// both).
#[must_use]
pub fn equilibrium_holding(items: &[Item], poses: &[Pose3], params: EquilibriumParams, held: &[usize]) -> Equilibrium {
    let b = boxes(items, poses);
    let cs = contacts(&b, params.contact_tolerance);
    let n = items.len();
    // Connected components of the contact graph (union–find; the table is
    // static and joins nothing).
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    for c in &cs {
        if let Some(a) = c.a {
            let (ra, rb) = (find(&mut parent, a), find(&mut parent, c.b));
            if ra != rb {
                parent[ra.max(rb)] = ra.min(rb);
            }
        }
    }
    let mut members: Vec<Vec<usize>> = vec![Vec::new(); n];
    for i in 0..n {
        let r = find(&mut parent, i);
        members[r].push(i);
    }
    let mut by_component: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (k, c) in cs.iter().enumerate() {
        by_component[find(&mut parent, c.b)].push(k);
    }
    let mut is_held = vec![false; n];
    for &i in held.iter().filter(|&&i| i < n) {
        is_held[i] = true;
    }
    let mut imbalance = vec![0.0; n];
    for root in 0..n {
        if members[root].is_empty() {
            continue;
        }
        let comp_contacts: Vec<&Contact> = by_component[root].iter().map(|&k| &cs[k]).collect();
        let r = solve_component(items, &b, &members[root], &comp_contacts, params.friction, &is_held);
        for (&i, v) in members[root].iter().zip(r) {
            imbalance[i] = if is_held[i] { 0.0 } else { v };
        }
    }
    let not_in_equilibrium = (0..n).filter(|&i| !(imbalance[i] <= params.balance_tolerance)).collect();
    Equilibrium { imbalance, not_in_equilibrium, contacts: cs }
}

/// The imbalance of each member of one component.
fn solve_component(
    items: &[Item],
    b: &[Obb],
    members: &[usize],
    cs: &[&Contact],
    mu: f64,
    is_held: &[bool],
) -> Vec<f64> {
    if cs.is_empty() {
        // Nothing touches: the weight is unbalanced entirely.
        return vec![1.0; members.len()];
    }
    let local = |i: usize| members.binary_search(&i).ok();
    let neq = 6 * members.len();
    // Each row's scale: forces per unit weight, torques per unit weight
    // times the half-diagonal.
    let scale: Vec<(f64, f64)> = members
        .iter()
        .map(|&i| {
            let w = items[i].mass;
            (1.0 / w, 1.0 / (w * items[i].bbox.size().length() * 0.5))
        })
        .collect();
    // Columns of E: three per contact point, the force's components along
    // the normal and the two tangents, (f_n, f_1, f_2), held in the cone
    // ‖(f_1, f_2)‖ ≤ μ f_n (a second-order cone row block per point).
    // Row layout: the 6 balance equations of every member, then one
    // nonnegativity row per slack, then 3 rows per contact point's cone.
    let npoints: usize = cs.iter().map(|c| c.points.len()).sum();
    let nslack = 2 * neq;
    let mut colptr = vec![0usize];
    let mut rowval = Vec::new();
    let mut nzval = Vec::new();
    let mut entries: Vec<(usize, f64)> = Vec::with_capacity(13);
    let mut push_col = |entries: &mut Vec<(usize, f64)>| {
        entries.sort_by_key(|e| e.0);
        for &(r, v) in entries.iter() {
            rowval.push(r);
            nzval.push(v);
        }
        colptr.push(rowval.len());
        entries.clear();
    };
    let mut point = 0usize;
    for c in cs {
        let (t1, t2) = tangents(c.normal);
        for &p in &c.points {
            let cone_row = neq + nslack + 3 * point;
            for (axis, dir) in [c.normal, t1, t2].into_iter().enumerate() {
                // Force +dir on b, −dir on a, with torques about their centres.
                for (item, sign) in [(Some(c.b), 1.0), (c.a, -1.0)] {
                    let Some(i) = item else { continue };
                    let Some(k) = local(i) else { continue };
                    let f = dir * sign;
                    let tq = (p - b[i].center).cross(f);
                    let (sf, st) = scale[k];
                    for (r, v) in
                        [(0, f.x * sf), (1, f.y * sf), (2, f.z * sf), (3, tq.x * st), (4, tq.y * st), (5, tq.z * st)]
                    {
                        if v != 0.0 {
                            entries.push((6 * k + r, v));
                        }
                    }
                }
                // The cone's slack is (μ f_n, f_1, f_2) = −(this row) · x.
                entries.push((cone_row + axis, if axis == 0 { -mu } else { -1.0 }));
                push_col(&mut entries);
            }
            point += 1;
        }
    }
    let nlambda = 3 * npoints;
    // Slacks s⁺ (+1) and s⁻ (−1) on every equation, each ≥ 0 (−x + s = 0).
    for r in 0..neq {
        for (k, s) in [1.0, -1.0].into_iter().enumerate() {
            entries.push((r, s));
            entries.push((neq + 2 * r + k, -1.0));
            push_col(&mut entries);
        }
    }
    let nvar = nlambda + nslack;
    let nrows = neq + nslack + 3 * npoints;
    let a = CscMatrix::new(nrows, nvar, colptr, rowval, nzval);
    let mut rhs = vec![0.0; nrows];
    for k in 0..members.len() {
        // Σ contact force / weight = +Y (it holds the weight up).
        rhs[6 * k + 1] = 1.0;
    }
    let mut q = vec![0.0; nlambda];
    q.resize(nvar, 1.0);
    // A held member's balance is free: its slacks cost nothing (the same
    // optimum as dropping its equations, which keeps the columns' layout).
    for (k, &m) in members.iter().enumerate() {
        if is_held[m] {
            q[nlambda + 12 * k..nlambda + 12 * (k + 1)].fill(0.0);
        }
    }
    let p = CscMatrix::zeros((nvar, nvar));
    let mut cones = vec![SupportedConeT::ZeroConeT(neq), SupportedConeT::NonnegativeConeT(nslack)];
    cones.extend(core::iter::repeat_n(SupportedConeT::SecondOrderConeT(3), npoints));
    let fail = vec![f64::INFINITY; members.len()];
    let Ok(settings) = DefaultSettingsBuilder::default().verbose(false).max_iter(200).build() else {
        return fail;
    };
    let Ok(mut solver) = DefaultSolver::new(&p, &q, &a, &rhs, &cones, settings) else {
        return fail;
    };
    solver.solve();
    if !matches!(solver.solution.status, SolverStatus::Solved | SolverStatus::AlmostSolved) {
        return fail;
    }
    let x = &solver.solution.x;
    (0..members.len())
        .map(|k| {
            (0..6)
                .map(|r| {
                    let row = 6 * k + r;
                    x[nlambda + 2 * row].max(0.0) + x[nlambda + 2 * row + 1].max(0.0)
                })
                .fold(0.0, f64::max)
        })
        .collect()
}
