//! Which items of a laid-out pile friction holds: a certificate, built top
//! down from the pile's exact contacts (DESIGN §3, Friction).
//!
//! The pile LP ([`crate::believable`]) balances each item's weight along
//! the three directions it moves in (height and the two tilts); its 2D pose
//! is fixed, so the horizontal part of its contact forces and any twist
//! about the vertical are left to friction. Whether friction can carry them
//! depends on every contact's cone, not on the item's own tilt alone.
//! Sessions 1–18 reported an item past friction when its own tilt exceeded
//! `atan μ`; measured against the exact check, that rule both missed items
//! (thick piles of 52: 120 items out with those reported held, most of
//! them standing at μ = 1 000, so friction-limited) and reported items that
//! stand (a leaning card held at both ends, as a ladder is: fans of 200
//! cards, 1 023 reported of which 654 stand).
//!
//! The certificate finds contact forces that balance the items one by one,
//! from the last placed down. Item `i` is balanced by forces at the points
//! of its contacts with earlier items and the table
//! ([`crate::check::contacts`], the contacts and points the equilibrium
//! check uses), each force
//! inside the pyramid of [`PYRAMID_SIDES`] sides inscribed in its friction
//! cone, against its weight and the reactions of the forces the later
//! items chose. That is one small LP per item ([`crate::dense_lp`]): least
//! imbalance first, then, among the balancing forces, the nearest to the
//! pile LP's own forces, so that the loads handed down are those the pile
//! LP balanced the items below with.
//!
//! When that fails, the item is re-balanced together with its neighbours
//! laid after it (at most [`REPAIR_ITEMS`], breadth first over the contact
//! graph): one LP over all their contacts that lead to the table, to an
//! item not yet balanced, or to another member, the others' forces kept,
//! so that every item balanced before stays balanced. The pile LP's
//! linearised forces and the exact ones differ by a little on every item,
//! and an item that the LP rests on a single corner under a stack cannot
//! take that little from each of the items above it (a 100-card deal:
//! 5 cards; with the repair, none).
//!
//! * An item so balanced stands: the forces found balance it exactly and
//!   lie inside the cones.
//! * An item not balanced at μ but balanced at [`UNLIMITED_FRICTION`] needs
//!   more friction than μ: [`FrictionCertificate::past_friction`].
//! * An item not balanced even then is one the layout failed to rest:
//!   [`FrictionCertificate::unbalanced`].
//!
//! An item of either list hands down the forces of its least imbalance at
//! μ, inside the cones; later repairs treat it as held (as the table is:
//! its push on its neighbours may be any force in their cones), as the
//! report's check does with the items listed past friction.
//!
//! The certificate is sufficient, not necessary: forces are chosen item by
//! item and repaired only locally, so an item may be listed though some
//! other choice of forces would balance it. Measured (the report's seeds,
//! against the exact check at μ = 1 000): fans of 200 cards list items
//! that stand (82 over the report's 34 fans of 200, session 21, every one
//! standing; `docs/report-200.md`, the column "listed unbalanced / of them
//! out"), and so do 58 of the 66 items listed on its mixed piles of 200.

use crate::believable::ContactForce;
use crate::check::{boxes, contacts, tangents, Contact, CONTACT_TOLERANCE_M};
use crate::dense_lp::solve_lex;
use crate::geom::{Pose3, Vec3};
use crate::item::Item;
use crate::predicates::{orient2d, Orientation};

/// Sides of the pyramid inscribed in each friction cone (its edges lie on
/// the cone). With 8, the pyramid admits every force within
/// `cos(π/8) ≈ 0.924` of the cone's half-angle tangent; 4 would admit only
/// `cos(π/4) ≈ 0.707` of it.
pub const PYRAMID_SIDES: usize = 8;

/// The friction coefficient taken as unlimited (a friction angle of
/// 89.94°): an item not balanced with it is not held by friction at all.
pub const UNLIMITED_FRICTION: f64 = 1000.0;

/// The largest friction coefficient the certificate takes; a larger μ
/// (or an infinite one) counts as this (a friction angle within 1e-6 rad
/// of 90°).
pub const MAX_FRICTION: f64 = 1e6;

/// An item whose largest residual (forces in units of its weight, torques in
/// units of its weight times its half-diagonal, as the equilibrium check
/// scales them) is at most this is balanced (dimensionless). The LP's
/// residuals are rounding, ~1e-14; the check's own tolerance is 1e-3.
pub const CERTIFIED_IMBALANCE: f64 = 1e-8;

/// Pivot limit of one item's LP, per row and column of it.
pub const PIVOTS_PER_ENTRY: u32 = 4;

/// `(cos, sin)` of the pyramid's edge directions, `k · π/4`.
const EDGES: [(f64, f64); PYRAMID_SIDES] = {
    let h = core::f64::consts::FRAC_1_SQRT_2;
    [(1.0, 0.0), (h, h), (0.0, 1.0), (-h, h), (-1.0, 0.0), (-h, -h), (0.0, -1.0), (h, -h)]
};

/// What the certificate found.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FrictionCertificate {
    /// Items not balanced with friction μ but balanced with
    /// [`UNLIMITED_FRICTION`]: a real table would let them slide.
    pub past_friction: Vec<usize>,
    /// Items not balanced even with [`UNLIMITED_FRICTION`].
    pub unbalanced: Vec<usize>,
    /// Per item: for a listed one, the largest residual of its own LP at μ
    /// (see [`CERTIFIED_IMBALANCE`]; `f64::INFINITY` when that LP failed);
    /// 0 for the others, which are balanced.
    pub imbalance: Vec<f64>,
}

impl FrictionCertificate {
    /// The certificate of `n` items that lists none: every item balanced.
    #[must_use]
    pub fn listing_none(n: usize) -> Self {
        Self { imbalance: vec![0.0; n], ..Self::default() }
    }
}

/// Most items a repair re-balances together (module doc).
pub const REPAIR_ITEMS: usize = 6;

/// The sizes of the repairs tried in turn: a small one first, which most
/// repairs need, then [`REPAIR_ITEMS`]. Measured over the report's seeds
/// (thick piles of 52 and mixed of 100, 42 piles each; fans of 200, 8
/// piles): items listed that the exact check finds standing, and the time
/// of all the certificates (against the layouts' ~5 s, ~7.5 s, ~8 s):
///
/// | sizes | thick 52 | mixed 100 | fans 200 |
/// |---|---|---|---|
/// | 8 | 30, 1.57 s | 13, 0.89 s | — |
/// | 3 then 8 | 20, 1.01 s | 18, 0.67 s | — |
/// | 4 | 28, 0.21 s | 26, 0.28 s | 27, 0.09 s |
/// | 6 | 19, 0.59 s | 12, 0.45 s | 25, 0.36 s |
/// | 3 then 6 (this) | 17, 0.45 s | 8, 0.34 s | 23, 0.34 s |
///
/// (32: mixed piles of 52, 4 listed standing against 8's 5, in 7.0 s
/// against 0.23 s: the LP's tableau grows with the square of the set.)
/// The items out with those listed past friction held move both ways with
/// it (thick 52: 109, 109, 94, 95, 95), since listing an item that stands
/// also holds it.
pub const REPAIR_SIZES: [usize; 2] = [3, REPAIR_ITEMS];

/// Certifies which items of a laid-out pile friction `mu` holds, with the
/// pile LP's forces `preferred` (per item, as [`crate::ItemResult::contacts`];
/// may be empty) as the loads to hand down where they balance.
#[must_use]
pub fn certify(items: &[Item], poses: &[Pose3], preferred: &[Vec<ContactForce>], mu: f64) -> FrictionCertificate {
    let n = items.len().min(poses.len());
    let b = boxes(&items[..n], &poses[..n]);
    let cs = contacts(&b, CONTACT_TOLERANCE_M);
    // NaN or negative: no friction; past `MAX_FRICTION`, that (so that
    // `1 + μ²` stays finite and the pyramid's edges unit vectors).
    let mu = if mu >= 0.0 { mu.min(MAX_FRICTION) } else { 0.0 };
    let mut supports: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut loaded_by: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (k, c) in cs.iter().enumerate() {
        supports[c.b].push(k);
        if let Some(a) = c.a {
            loaded_by[a].push(k);
        }
    }
    let lp_of = |i: usize| preferred.get(i).map_or(&[][..], Vec::as_slice);
    // Forces act at the points of the exact contact regions only, so that
    // the forces found are ones the equilibrium check may choose. (Adding
    // the pile LP's own contact points, up to ~1 µm off those regions, made
    // the LP's forces exactly reproducible but let 8 items of the report's
    // thick piles of 52 be certified that the check finds out.)
    let points: Vec<Vec<Vec3>> = cs.iter().map(|c| c.points.clone()).collect();
    let ctx = Pile {
        items: &items[..n],
        boxes: &b,
        contacts: &cs,
        points: &points,
        supports: &supports,
        loaded_by: &loaded_by,
    };
    let mut chosen: Vec<Vec<Vec3>> = points.iter().map(|p| vec![Vec3::ZERO; p.len()]).collect();
    let mut reported = vec![false; n];
    let mut out = FrictionCertificate::listing_none(n);
    for i in (0..n).rev() {
        let center = b[i].center;
        if rests_on_the_table_alone(&supports[i], &loaded_by[i], &cs, center) {
            continue;
        }
        // The pile LP's force on each support, as a resultant and its torque
        // about the item's centre.
        let mut pref: Vec<(Vec3, Vec3)> = supports[i]
            .iter()
            .map(|&k| {
                let mut acc = (Vec3::ZERO, Vec3::ZERO);
                for f in lp_of(i).iter().filter(|f| f.below == cs[k].a && f.direction.y > 1e-9) {
                    let force = f.direction * (f.force / f.direction.y);
                    acc.0 += force;
                    acc.1 += (f.point - center).cross(force);
                }
                acc
            })
            .collect();
        let own = ctx.free_contacts(i, &[i], &reported);
        if let Some(forces) = ctx.lp_forces_balance(i, &own, &chosen, mu, lp_of(i)) {
            for (&k, f) in own.iter().zip(forces) {
                chosen[k] = f;
            }
            continue;
        }
        pref.resize(own.len(), (Vec3::ZERO, Vec3::ZERO));
        // On the table alone, what it hands down is nothing: no preference.
        let on_table = own.iter().all(|&k| cs[k].a.is_none());
        let alone = ctx.balance(&[i], &own, &chosen, mu, if on_table { None } else { Some(&pref) });
        if alone.as_ref().is_some_and(|r| r.residual <= CERTIFIED_IMBALANCE) {
            ctx.apply(&own, alone, &mut chosen);
            continue;
        }
        // Re-balance it with its neighbours above, whose choices made its
        // loads: a few first, then more.
        let mut set = vec![i];
        let mut repaired = false;
        for size in REPAIR_SIZES {
            let wider = ctx.neighbourhood(i, &reported, size);
            if wider.len() == set.len() && set.len() > 1 {
                continue;
            }
            set = wider;
            if set.len() > 1 || ctx.loaded_by[i].iter().any(|&k| reported[cs[k].b]) {
                let free = ctx.free_contacts(i, &set, &reported);
                let joint = ctx.balance(&set, &free, &chosen, mu, None);
                if joint.as_ref().is_some_and(|r| r.residual <= CERTIFIED_IMBALANCE) {
                    ctx.apply(&free, joint, &mut chosen);
                    repaired = true;
                    break;
                }
            }
        }
        if repaired {
            continue;
        }
        out.imbalance[i] = alone.as_ref().map_or(f64::INFINITY, |r| r.residual);
        reported[i] = true;
        let big = UNLIMITED_FRICTION.max(mu);
        debug_assert!(big <= MAX_FRICTION);
        let stands = |set: &[usize]| {
            let free = ctx.free_contacts(i, set, &reported);
            ctx.balance(set, &free, &chosen, big, None).is_some_and(|r| r.residual <= CERTIFIED_IMBALANCE)
        };
        let stands = stands(&[i]) || (set.len() > 1 && stands(&set));
        if stands {
            out.past_friction.push(i);
        } else {
            out.unbalanced.push(i);
        }
        // What it hands down: its forces of least imbalance at μ.
        ctx.apply(&own, alone, &mut chosen);
    }
    out.past_friction.reverse();
    out.unbalanced.reverse();
    out
}

/// Whether an item stands on the table alone with nothing on it, its centre
/// over its contact region with the table (exactly, by `orient2d`): then
/// vertical forces at the region's corners balance it, inside any cone, and
/// it hands nothing down, so no LP is needed. (A scattered 52-card pile:
/// the certificate took 10.4 M instructions, as much as the layout.)
fn rests_on_the_table_alone(supports: &[usize], loaded_by: &[usize], cs: &[Contact], center: Vec3) -> bool {
    let [k] = supports else { return false };
    let c = &cs[*k];
    if c.a.is_some() || !loaded_by.is_empty() || c.points.len() < 3 {
        return false;
    }
    let o = center.xz();
    let ring = || c.points.iter().zip(c.points.iter().cycle().skip(1));
    let side = |want: Orientation| ring().all(|(p, q)| orient2d(p.xz(), q.xz(), o) != want);
    side(Orientation::Clockwise) || side(Orientation::CounterClockwise)
}

/// `cos(π/8)`: the inradius of the friction pyramid's octagon, per unit
/// of μ ([`PYRAMID_SIDES`]).
const INSCRIBED_COSINE: f64 = 0.923_879_532_511_286_7;

/// How far outside its contact region (a barycentric weight, so a fraction
/// of the region's size) a pile LP force may act and still be moved onto
/// the region's corners: rounding only (the LP's contact points lie on
/// the regions' corners and edges up to it, or ~1 µm off them, which the
/// residual test then rejects).
pub const REGION_SLACK: f64 = 1e-9;

/// Non-negative weights on the corners of a contact region (`corners`, in
/// hull order about its normal; `t1`, `t2` its tangents) that put `q`'s
/// projection at their weighted mean: one triangle of a fan from the first
/// corner, a segment's two ends, a single point's 1. `None` when `q` lies
/// outside the region by more than [`REGION_SLACK`].
fn region_weights(corners: &[Vec3], (t1, t2): (Vec3, Vec3), q: Vec3) -> Option<Vec<f64>> {
    let at = |p: Vec3| ((p - q).dot(t1), (p - q).dot(t2));
    let mut w = vec![0.0; corners.len()];
    match corners.len() {
        0 => return None,
        1 => w[0] = 1.0,
        2 => {
            let ((ax, ay), (bx, by)) = (at(corners[0]), at(corners[1]));
            let (dx, dy) = (bx - ax, by - ay);
            let len2 = dx * dx + dy * dy;
            if !(len2 > 0.0) {
                return None;
            }
            // q = a + s (b − a), s from the projection; q must be on it.
            let s = -(ax * dx + ay * dy) / len2;
            let off = (ax + s * dx) * (ax + s * dx) + (ay + s * dy) * (ay + s * dy);
            if !(-REGION_SLACK..=1.0 + REGION_SLACK).contains(&s) || off > REGION_SLACK * REGION_SLACK * len2 {
                return None;
            }
            let s = s.clamp(0.0, 1.0);
            (w[0], w[1]) = (1.0 - s, s);
        }
        n => {
            let (ax, ay) = at(corners[0]);
            let found = (1..n - 1).find_map(|m| {
                let ((bx, by), (cx, cy)) = (at(corners[m]), at(corners[m + 1]));
                // Barycentric weights of the origin (q) in triangle a b c.
                let det = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
                if det == 0.0 {
                    return None;
                }
                let wb = ((-ax) * (cy - ay) - (cx - ax) * (-ay)) / det;
                let wc = ((bx - ax) * (-ay) - (-ax) * (by - ay)) / det;
                let wa = 1.0 - wb - wc;
                (wa >= -REGION_SLACK && wb >= -REGION_SLACK && wc >= -REGION_SLACK).then_some((m, wa, wb, wc))
            });
            let (m, wa, wb, wc) = found?;
            let (wa, wb, wc) = (wa.max(0.0), wb.max(0.0), wc.max(0.0));
            let sum = wa + wb + wc;
            (w[0], w[m], w[m + 1]) = (wa / sum, wb / sum, wc / sum);
        }
    }
    Some(w)
}

/// Solves the 6 × 6 system `m y = b` (Gaussian elimination, partial
/// pivoting); `None` when a pivot is below 1e-12 of the largest entry.
fn solve6(mut m: [[f64; 6]; 6], mut b: [f64; 6]) -> Option<[f64; 6]> {
    let scale = m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
    if !(scale > 0.0) {
        return None;
    }
    for k in 0..6 {
        let p = (k..6).fold(k, |best, r| if m[r][k].abs() > m[best][k].abs() { r } else { best });
        if !(m[p][k].abs() > 1e-12 * scale) {
            return None;
        }
        m.swap(k, p);
        b.swap(k, p);
        for r in k + 1..6 {
            let f = m[r][k] / m[k][k];
            for c in k..6 {
                m[r][c] -= f * m[k][c];
            }
            b[r] -= f * b[k];
        }
    }
    let mut y = [0.0; 6];
    for k in (0..6).rev() {
        let s: f64 = (k + 1..6).map(|c| m[k][c] * y[c]).sum();
        y[k] = (b[k] - s) / m[k][k];
    }
    Some(y)
}

/// A force and a torque as the six balance rows take them: the force in
/// units of the item's weight (`sf` = 1 / weight), the torque in units of
/// its weight times its half-diagonal (`st`), as the equilibrium check
/// scales them.
fn scaled(f: Vec3, m: Vec3, (sf, st): (f64, f64)) -> [f64; 6] {
    [f.x * sf, f.y * sf, f.z * sf, m.x * st, m.y * st, m.z * st]
}

/// The pile's contacts, for the balance LPs.
struct Pile<'a> {
    items: &'a [Item],
    boxes: &'a [crate::check::Obb],
    contacts: &'a [Contact],
    points: &'a [Vec<Vec3>],
    supports: &'a [Vec<usize>],
    loaded_by: &'a [Vec<usize>],
}

/// A balance LP's answer: per free contact, per point, a force; and the
/// largest scaled residual over the items balanced.
struct Balanced {
    forces: Vec<Vec<Vec3>>,
    residual: f64,
}

impl Pile<'_> {
    /// Item `i` and the unreported items after it that touch it, or touch
    /// those (breadth first, in contact order), at most [`REPAIR_ITEMS`].
    fn neighbourhood(&self, i: usize, reported: &[bool], limit: usize) -> Vec<usize> {
        let mut set = vec![i];
        let mut next = 0;
        while next < set.len() && set.len() < limit {
            let x = set[next];
            next += 1;
            for &k in self.supports[x].iter().chain(&self.loaded_by[x]) {
                let c = &self.contacts[k];
                let y = if c.b == x { c.a } else { Some(c.b) };
                if let Some(y) = y {
                    if y > i && !reported[y] && !set.contains(&y) && set.len() < limit {
                        set.push(y);
                    }
                }
            }
        }
        set
    }

    /// The contacts a repair of `set` (item `i` first, the rest laid after
    /// it) may change: those holding up a member on the table, on an item
    /// not balanced yet (before `i`), or on another member. The others
    /// keep their forces, so every item outside the set keeps its balance.
    fn free_contacts(&self, i: usize, set: &[usize], reported: &[bool]) -> Vec<usize> {
        let mut free = Vec::new();
        for &x in set {
            for &k in &self.supports[x] {
                if self.contacts[k].a.is_none_or(|a| a < i || set.contains(&a) || reported[a]) {
                    free.push(k);
                }
            }
            // A reported item is held, as the table is: its push on a member
            // may be any force in the cone.
            for &k in &self.loaded_by[x] {
                if reported[self.contacts[k].b] {
                    free.push(k);
                }
            }
        }
        free
    }

    /// What the free contacts of item `x` must provide: its weight's
    /// balance less the forces of its other contacts (a force and its
    /// torque about the item's centre).
    fn target(&self, x: usize, free: &[usize], chosen: &[Vec<Vec3>]) -> (Vec3, Vec3) {
        let center = self.boxes[x].center;
        let (mut f, mut m) = (Vec3::new(0.0, self.items[x].mass, 0.0), Vec3::ZERO);
        for &k in self.supports[x].iter().chain(&self.loaded_by[x]) {
            if free.contains(&k) {
                continue;
            }
            let sign = if self.contacts[k].b == x { 1.0 } else { -1.0 };
            for (&p, &force) in self.points[k].iter().zip(&chosen[k]) {
                let g = force * sign;
                f = f - g;
                m = m - (p - center).cross(g);
            }
        }
        (f, m)
    }

    /// The pile LP's own forces on item `i` (`lp`), moved onto the corners
    /// of the exact contact regions they act in and corrected to balance
    /// the item, if that can be done inside the cones: each force inside
    /// its contact's friction pyramid (within the pyramid's inscribed
    /// cone, `μ cos(π/8)`) and at a point of its contact's region (its
    /// barycentric weights on a triangle of the region's corners, each at
    /// least −[`REGION_SLACK`]; a negative one counts as 0), then the least
    /// correction that zeroes the item's residual (below), every corrected
    /// force again inside its cone, the residual then at most
    /// [`CERTIFIED_IMBALANCE`]. `None` otherwise, and where the item's free
    /// contacts are not all its own supports (a reported item above pushes
    /// on it): the balance LP then decides.
    ///
    /// Forces so found are ones the balance LP may choose (the same points,
    /// inside the same pyramids, within the same residual), so an item
    /// certified here is one the LP certifies; they are the pile LP's
    /// forces up to the correction, where the LP's second objective picks
    /// the balancing forces nearest those, so the loads handed down differ
    /// by about the correction. It spares the LP on most items (callgrind,
    /// `examples/probe F N 1 0`, the certificate's instructions: a stack
    /// of 3 000 cards 559 M → 72 M, deal 52 16.2 M → 2.5 M, thick 52 34.6 M
    /// → 11.5 M).
    fn lp_forces_balance(
        &self,
        i: usize,
        own: &[usize],
        chosen: &[Vec<Vec3>],
        mu: f64,
        lp: &[ContactForce],
    ) -> Option<Vec<Vec<Vec3>>> {
        if lp.is_empty() || own.iter().any(|&k| self.contacts[k].b != i) {
            return None;
        }
        let mut forces: Vec<Vec<Vec3>> = own.iter().map(|&k| vec![Vec3::ZERO; self.points[k].len()]).collect();
        let inscribed = mu * INSCRIBED_COSINE;
        for f in lp.iter().filter(|f| f.force != 0.0) {
            if !(f.direction.y > 1e-9 && f.force > 0.0) {
                return None;
            }
            // Its contact: the one support on the item it pushes from.
            let mut on = own.iter().enumerate().filter(|(_, &k)| self.contacts[k].a == f.below);
            let (s, &k) = on.next()?;
            if on.next().is_some() {
                return None;
            }
            let c = &self.contacts[k];
            let force = f.direction * (f.force / f.direction.y);
            let (t1, t2) = tangents(c.normal);
            let fnormal = force.dot(c.normal);
            let (u, v) = (force.dot(t1), force.dot(t2));
            if fnormal < 0.0 || u * u + v * v > inscribed * inscribed * fnormal * fnormal {
                return None;
            }
            let weights = region_weights(&self.points[k], (t1, t2), f.point)?;
            for (slot, w) in forces[s].iter_mut().zip(weights) {
                *slot += force * w;
            }
        }
        let (target_f, target_m) = self.target(i, own, chosen);
        let center = self.boxes[i].center;
        let w = self.items[i].mass;
        let sc = (1.0 / w, 1.0 / (w * self.items[i].bbox.size().length() * 0.5));
        let residual = |forces: &[Vec<Vec3>]| {
            let (mut df, mut dm) = (-target_f, -target_m);
            for (&k, per_point) in own.iter().zip(forces) {
                for (&p, &g) in self.points[k].iter().zip(per_point) {
                    df += g;
                    dm += (p - center).cross(g);
                }
            }
            scaled(df, dm, sc)
        };
        let r = residual(&forces);
        if r.iter().all(|v| v.abs() <= CERTIFIED_IMBALANCE) {
            return Some(forces);
        }
        // The LP balanced the item at its linearised pose, with loads from
        // above that were the LP's too; under a tall pile the difference
        // is far above rounding in units of the item's own weight (a stack
        // of 3 000 cards: 1e-7 to 1e-5). The least correction in the
        // metric of the forces' own sizes (`δ = W Jᵀ (J W Jᵀ)⁻¹ (−r)`, W
        // each point's |force|): a point without force gets none, and each
        // force changes in proportion to itself, so it stays in its cone
        // unless the LP's was at its edge (checked again).
        let mut m = [[0.0f64; 6]; 6];
        let column = |p: Vec3, axis: Vec3| scaled(axis, (p - center).cross(axis), sc);
        let axes = [Vec3::X, Vec3::Y, Vec3::Z];
        for (&k, per_point) in own.iter().zip(&forces) {
            for (&p, &g) in self.points[k].iter().zip(per_point) {
                let wt = g.length();
                if wt == 0.0 {
                    continue;
                }
                for &axis in &axes {
                    let j = column(p, axis);
                    for a in 0..6 {
                        for b in 0..6 {
                            m[a][b] += wt * j[a] * j[b];
                        }
                    }
                }
            }
        }
        let y = solve6(m, r.map(|v| -v))?;
        for (&k, per_point) in own.iter().zip(&mut forces) {
            for (&p, g) in self.points[k].iter().zip(per_point.iter_mut()) {
                let wt = g.length();
                if wt == 0.0 {
                    continue;
                }
                let d: [f64; 3] = core::array::from_fn(|a| {
                    let j = column(p, axes[a]);
                    wt * (0..6).map(|b| j[b] * y[b]).sum::<f64>()
                });
                *g += Vec3::new(d[0], d[1], d[2]);
                let c = &self.contacts[k];
                let (t1, t2) = tangents(c.normal);
                let (fnormal, u, v) = (g.dot(c.normal), g.dot(t1), g.dot(t2));
                if !(fnormal > 0.0) || u * u + v * v > inscribed * inscribed * fnormal * fnormal {
                    return None;
                }
            }
        }
        residual(&forces).iter().all(|v| v.abs() <= CERTIFIED_IMBALANCE).then_some(forces)
    }

    /// Sets the forces of the contacts `free` from an LP's answer.
    fn apply(&self, free: &[usize], answer: Option<Balanced>, chosen: &mut [Vec<Vec3>]) {
        if let Some(answer) = answer {
            for (&k, f) in free.iter().zip(answer.forces) {
                chosen[k] = f;
            }
        }
    }

    /// The forces on the contacts `free` of least imbalance of the items
    /// `set` at friction `mu`, the other contacts' forces as `chosen`; with
    /// `preference` (per free contact, a resultant and its torque about its
    /// upper item's centre), among those the nearest it. `None` when the LP
    /// failed (never seen; the items then count as unbalanced).
    fn balance(
        &self,
        set: &[usize],
        free: &[usize],
        chosen: &[Vec<Vec3>],
        mu: f64,
        preference: Option<&[(Vec3, Vec3)]>,
    ) -> Option<Balanced> {
        let local = |i: usize| set.iter().position(|&x| x == i);
        let scale: Vec<(f64, f64)> = set
            .iter()
            .map(|&x| {
                let w = self.items[x].mass;
                (1.0 / w, 1.0 / (w * self.items[x].bbox.size().length() * 0.5))
            })
            .collect();
        let target: Vec<(Vec3, Vec3)> = set.iter().map(|&x| self.target(x, free, chosen)).collect();
        let npoints: usize = free.iter().map(|&k| self.points[k].len()).sum();
        let ngen = PYRAMID_SIDES * npoints;
        // Preference rows only where a departure from the pile LP's force
        // is handed down: on a contact with an item below, for a member
        // above. (A departure on the table hands nothing down; a contact
        // pushed by a reported item above has no LP force of the member's.)
        let mut slots = 0;
        let slot: Vec<Option<usize>> = free
            .iter()
            .map(|&k| {
                let c = &self.contacts[k];
                (preference.is_some() && c.a.is_some() && local(c.b).is_some()).then(|| {
                    slots += 1;
                    slots - 1
                })
            })
            .collect();
        let rows = 6 * set.len() + 6 * slots;
        let cols = ngen + 2 * rows;
        let mut a = vec![0.0; rows * cols];
        let mut rhs = vec![0.0; rows];
        let norm = 1.0 / (1.0 + mu * mu).sqrt();
        // Each column's edge direction `n + μ t` (its unit force times
        // 1 / norm), kept to turn the LP's answer into forces.
        let mut gens = Vec::with_capacity(ngen);
        let mut col = 0;
        for (s, &k) in free.iter().enumerate() {
            let c = &self.contacts[k];
            let (t1, t2) = tangents(c.normal);
            for &p in &self.points[k] {
                for &(cos, sin) in &EDGES {
                    let edge = c.normal + (t1 * cos + t2 * sin) * mu;
                    gens.push(edge);
                    let g = edge * norm;
                    // +g on the upper item, −g on the lower.
                    for (item, sign) in [(Some(c.b), 1.0), (c.a, -1.0)] {
                        let Some(x) = item.and_then(local) else { continue };
                        let f = g * sign;
                        let tq = (p - self.boxes[set[x]].center).cross(f);
                        let v = scaled(f, tq, scale[x]);
                        for (r, &e) in v.iter().enumerate() {
                            a[(6 * x + r) * cols + col] = e;
                            if let (true, Some(q)) = (sign > 0.0, slot[s]) {
                                a[(6 * set.len() + 6 * q + r) * cols + col] = e;
                            }
                        }
                    }
                    col += 1;
                }
            }
        }
        for (x, &(f, m)) in target.iter().enumerate() {
            rhs[6 * x..6 * x + 6].copy_from_slice(&scaled(f, m, scale[x]));
        }
        if let Some(pref) = preference {
            for ((&(f, m), q), &k) in pref.iter().zip(&slot).zip(free) {
                let (Some(q), Some(x)) = (*q, local(self.contacts[k].b)) else { continue };
                let r = 6 * set.len() + 6 * q;
                rhs[r..r + 6].copy_from_slice(&scaled(f, m, scale[x]));
            }
        }
        // A ± pair of slack columns per row: imbalance on the balance rows
        // (first objective), distance from the preference on the others
        // (second). Rows with a negative right-hand side are negated, so the
        // slack with +1 starts basic.
        let mut costs = [vec![0.0; cols], vec![0.0; cols]];
        let mut basis = vec![0; rows];
        for r in 0..rows {
            let (plus, minus) = (ngen + 2 * r, ngen + 2 * r + 1);
            a[r * cols + plus] = 1.0;
            a[r * cols + minus] = -1.0;
            let objective = usize::from(r >= 6 * set.len());
            costs[objective][plus] = 1.0;
            costs[objective][minus] = 1.0;
            if rhs[r] < 0.0 {
                rhs[r] = -rhs[r];
                for x in &mut a[r * cols..(r + 1) * cols] {
                    *x = -*x;
                }
                basis[r] = minus;
            } else {
                basis[r] = plus;
            }
        }
        let limit = PIVOTS_PER_ENTRY.saturating_mul(u32::try_from(rows + cols).unwrap_or(u32::MAX));
        let sol = solve_lex(&a, &rhs, [&costs[0], &costs[1]], &basis, limit).ok()?;
        // The forces, and the residual of the balance they give.
        let mut forces = Vec::with_capacity(free.len());
        let mut sum = target.iter().map(|&(f, m)| (-f, -m)).collect::<Vec<_>>();
        let mut col = 0;
        for &k in free {
            let c = &self.contacts[k];
            let mut per_point = Vec::with_capacity(self.points[k].len());
            for &p in &self.points[k] {
                let mut f = Vec3::ZERO;
                for _ in &EDGES {
                    let alpha = sol.x[col];
                    if alpha > 0.0 {
                        f += gens[col] * (norm * alpha);
                    }
                    col += 1;
                }
                for (item, sign) in [(Some(c.b), 1.0), (c.a, -1.0)] {
                    let Some(x) = item.and_then(local) else { continue };
                    let g = f * sign;
                    sum[x].0 += g;
                    sum[x].1 += (p - self.boxes[set[x]].center).cross(g);
                }
                per_point.push(f);
            }
            forces.push(per_point);
        }
        let residual = sum
            .iter()
            .zip(&scale)
            .fold(0.0, |acc: f64, (&(df, dm), &sc)| scaled(df, dm, sc).iter().fold(acc, |a, v| a.max(v.abs())));
        Some(Balanced { forces, residual })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::{Box3, Pose2, Quat};
    use crate::item::poker_card_box;

    fn item(id: &str, bbox: Box3) -> Item {
        Item::new(id, Pose2::new(0.0, 0.0, 0.0), bbox)
    }

    /// The pose with the box's centre at `center` and its up axis tilted by
    /// `degrees` about world X.
    fn tilted(center: Vec3, degrees: f64) -> Pose3 {
        let t = degrees.to_radians();
        let up = Vec3::new(0.0, libm::cos(t), libm::sin(t));
        Pose3::new(center, Quat::from_up_to(up).unwrap_or(Quat::IDENTITY))
    }

    /// A 40 × 10 × 40 mm tile resting on a 300 × 20 × 300 mm slab tilted by
    /// `degrees` (the slab itself floats: only the tile is asked about).
    fn tile_on_slope(degrees: f64) -> FrictionCertificate {
        let items = [item("slab", Box3::from_size(0.3, 0.02, 0.3)), item("tile", Box3::from_size(0.04, 0.01, 0.04))];
        let slab = tilted(Vec3::new(0.0, 0.5, 0.0), degrees);
        let tile = tilted(slab.position + slab.up() * 0.015, degrees);
        certify(&items, &[slab, tile], &[], 0.5)
    }

    #[test]
    fn a_card_flat_on_the_table_stands() {
        let items = [item("c", poker_card_box())];
        let c = certify(&items, &[tilted(Vec3::new(0.0, 0.00015, 0.0), 0.0)], &[], 0.5);
        assert!(c.past_friction.is_empty() && c.unbalanced.is_empty(), "{c:?}");
        assert!(c.imbalance[0] <= CERTIFIED_IMBALANCE, "{c:?}");
    }

    #[test]
    fn a_card_in_the_air_is_unbalanced() {
        let items = [item("c", poker_card_box())];
        let c = certify(&items, &[tilted(Vec3::new(0.0, 0.01, 0.0), 0.0)], &[], 0.5);
        assert_eq!(c.unbalanced, vec![0]);
    }

    #[test]
    fn a_card_standing_on_one_edge_is_unbalanced_whatever_the_friction() {
        // Tilted 30°, its lowest edge on the table: its weight acts beside
        // the edge, a torque no force along the edge can balance.
        let b = poker_card_box();
        let t = 30f64.to_radians();
        let y = b.max.y * libm::cos(t) + b.max.z * libm::sin(t);
        let items = [item("c", b)];
        let c = certify(&items, &[tilted(Vec3::new(0.0, y, 0.0), 30.0)], &[], 5.0);
        assert_eq!(c.unbalanced, vec![0], "{c:?}");
    }

    #[test]
    fn a_tile_on_a_slope_steeper_than_the_friction_angle_is_past_friction() {
        // tan 35° = 0.70 > μ = 0.5: it would slide; with unlimited friction
        // it would not.
        let c = tile_on_slope(35.0);
        assert!(c.past_friction.contains(&1) && !c.unbalanced.contains(&1), "{c:?}");
    }

    #[test]
    fn a_tile_on_a_slope_within_the_friction_angle_stands() {
        // tan 20° = 0.36, inside even the inscribed pyramid's 0.5 cos(π/8)
        // = 0.46.
        let c = tile_on_slope(20.0);
        assert!(!c.past_friction.contains(&1) && !c.unbalanced.contains(&1), "{c:?}");
        assert!(c.imbalance[1] <= CERTIFIED_IMBALANCE, "{c:?}");
    }

    #[test]
    fn an_absurd_friction_coefficient_is_no_friction_or_the_largest() {
        // NaN and negative μ count as none: the tile on a 35° slope would
        // slide (past friction); an infinite μ counts as MAX_FRICTION: it
        // stands.
        let items = [item("slab", Box3::from_size(0.3, 0.02, 0.3)), item("tile", Box3::from_size(0.04, 0.01, 0.04))];
        let slab = tilted(Vec3::new(0.0, 0.5, 0.0), 35.0);
        let poses = [slab, tilted(slab.position + slab.up() * 0.015, 35.0)];
        for mu in [f64::NAN, -1.0] {
            let c = certify(&items, &poses, &[], mu);
            assert!(c.past_friction.contains(&1), "μ {mu}: {c:?}");
        }
        let c = certify(&items, &poses, &[], f64::INFINITY);
        assert!(!c.past_friction.contains(&1) && !c.unbalanced.contains(&1), "{c:?}");
        assert!(c.imbalance.iter().all(|v| !v.is_nan()), "{c:?}");
    }

    /// Item 1 of two flat cards (the second 1 cm along x, on the first)
    /// balanced from the pile LP forces `lp` alone, as `certify` would try
    /// it first; the forces found, if any.
    fn top_card_from(lp: &dyn Fn(&[Vec3], f64) -> Vec<ContactForce>, mu: f64) -> Option<Vec<Vec<Vec3>>> {
        let items = [item("a", poker_card_box()), item("b", poker_card_box())];
        let poses = [tilted(Vec3::new(0.0, 0.00015, 0.0), 0.0), tilted(Vec3::new(0.01, 0.00045, 0.0), 0.0)];
        let b = boxes(&items, &poses);
        let cs = contacts(&b, CONTACT_TOLERANCE_M);
        let mut supports: Vec<Vec<usize>> = vec![Vec::new(); 2];
        let mut loaded_by: Vec<Vec<usize>> = vec![Vec::new(); 2];
        for (k, c) in cs.iter().enumerate() {
            supports[c.b].push(k);
            if let Some(a) = c.a {
                loaded_by[a].push(k);
            }
        }
        let points: Vec<Vec<Vec3>> = cs.iter().map(|c| c.points.clone()).collect();
        let ctx = Pile {
            items: &items,
            boxes: &b,
            contacts: &cs,
            points: &points,
            supports: &supports,
            loaded_by: &loaded_by,
        };
        let chosen: Vec<Vec<Vec3>> = points.iter().map(|p| vec![Vec3::ZERO; p.len()]).collect();
        let own = ctx.free_contacts(1, &[1], &[false, false]);
        assert_eq!(own.len(), 1, "the top card rests on the lower one only");
        let found = ctx.lp_forces_balance(1, &own, &chosen, mu, &lp(&points[own[0]], items[1].mass))?;
        // Whatever it returns balances the card: its weight up, no torque.
        let center = b[1].center;
        let (mut f, mut m) = (Vec3::ZERO, Vec3::ZERO);
        for (&p, &g) in points[own[0]].iter().zip(&found[0]) {
            f += g;
            m += (p - center).cross(g);
        }
        let w = items[1].mass;
        assert!((f - Vec3::new(0.0, w, 0.0)).length() <= 1e-8 * w, "{f:?}");
        assert!(m.length() <= 1e-8 * w * items[1].bbox.size().length(), "{m:?}");
        Some(found)
    }

    /// The LP's forces of an item of weight `w` resting on `corners`: a
    /// quarter of `w × factor` at each corner, along `direction`.
    fn quarters(corners: &[Vec3], w: f64, factor: f64, direction: Vec3) -> Vec<ContactForce> {
        corners
            .iter()
            .map(|&p| ContactForce { below: Some(0), point: p, force: 0.25 * w * factor, direction })
            .collect()
    }

    #[test]
    fn the_pile_lps_own_forces_certify_a_card_on_a_card() {
        // The LP's forces at the region's corners, exact.
        assert!(top_card_from(&|c, w| quarters(c, w, 1.0, Vec3::Y), 0.5).is_some());
        // 1 % off (the linearised pose's forces under a tall pile): the
        // correction balances it, each force still inside its cone.
        assert!(top_card_from(&|c, w| quarters(c, w, 1.01, Vec3::Y), 0.5).is_some());
    }

    #[test]
    fn the_pile_lps_forces_outside_the_region_or_the_cone_leave_it_to_the_lp() {
        // One force 1 mm outside the contact region.
        let outside = |c: &[Vec3], w: f64| {
            let mut f = quarters(c, w, 1.0, Vec3::Y);
            let mid = c.iter().fold(Vec3::ZERO, |a, &p| a + p) * (1.0 / c.len() as f64);
            f[0].point = f[0].point + (f[0].point - mid).try_normalize().unwrap() * 0.001;
            f
        };
        assert!(top_card_from(&outside, 0.5).is_none());
        // Forces leaning 30° (tan 30° = 0.58 > μ = 0.5).
        let t = 30f64.to_radians();
        let leaning = |c: &[Vec3], w: f64| quarters(c, w, 1.0, Vec3::new(libm::sin(t), libm::cos(t), 0.0));
        assert!(top_card_from(&leaning, 0.5).is_none());
        // A pull.
        assert!(top_card_from(&|c, w| quarters(c, w, -1.0, Vec3::Y), 0.5).is_none());
    }

    #[test]
    fn region_weights_of_named_points() {
        let (t1, t2) = (Vec3::X, Vec3::Z);
        let square =
            [Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(1.0, 0.0, 1.0), Vec3::new(0.0, 0.0, 1.0)];
        let mean = |w: &[f64], pts: &[Vec3]| pts.iter().zip(w).fold(Vec3::ZERO, |a, (&p, &x)| a + p * x);
        for q in [Vec3::new(0.25, 0.0, 0.5), Vec3::new(0.75, 0.0, 0.25), Vec3::new(0.5, 0.0, 0.5)] {
            let w = region_weights(&square, (t1, t2), q).unwrap();
            assert!(w.iter().all(|&x| x >= 0.0) && (w.iter().sum::<f64>() - 1.0).abs() < 1e-15, "{w:?}");
            assert!((mean(&w, &square) - q).length() < 1e-15, "{q:?}: {w:?}");
        }
        // A corner and an edge's midpoint are in; 1e-6 outside is out.
        assert_eq!(region_weights(&square, (t1, t2), square[2]).unwrap()[2], 1.0);
        assert!(region_weights(&square, (t1, t2), Vec3::new(1.0, 0.0, 0.5)).is_some());
        assert!(region_weights(&square, (t1, t2), Vec3::new(1.0 + 1e-6, 0.0, 0.5)).is_none());
        // Off the plane: its projection counts (the residual test judges
        // the torque that costs).
        assert!(region_weights(&square, (t1, t2), Vec3::new(0.5, 1e-3, 0.5)).is_some());
        // A segment: on it, past its end, beside it.
        let seg = [square[0], square[1]];
        assert_eq!(region_weights(&seg, (t1, t2), Vec3::new(0.25, 0.0, 0.0)).unwrap(), vec![0.75, 0.25]);
        assert!(region_weights(&seg, (t1, t2), Vec3::new(1.5, 0.0, 0.0)).is_none());
        assert!(region_weights(&seg, (t1, t2), Vec3::new(0.5, 0.0, 1e-3)).is_none());
        // A point: all of it there; nothing in no region.
        assert_eq!(region_weights(&seg[..1], (t1, t2), Vec3::ZERO).unwrap(), vec![1.0]);
        assert!(region_weights(&[], (t1, t2), Vec3::ZERO).is_none());
    }

    #[test]
    fn a_card_on_a_card_hands_its_weight_down() {
        // Two cards flat, the second offset by 1 cm: both stand, so the
        // lower one carries the upper one's weight inside its own contacts.
        let items = [item("a", poker_card_box()), item("b", poker_card_box())];
        let poses = [tilted(Vec3::new(0.0, 0.00015, 0.0), 0.0), tilted(Vec3::new(0.01, 0.00045, 0.0), 0.0)];
        let c = certify(&items, &poses, &[], 0.5);
        assert!(c.past_friction.is_empty() && c.unbalanced.is_empty(), "{c:?}");
        // Without the lower card's contact with the table (lifted 1 µm past
        // the contact tolerance, the upper with it) nothing stands.
        let lifted = poses.map(|p| Pose3::new(p.position + Vec3::new(0.0, 2e-6, 0.0), p.rotation));
        assert_eq!(certify(&items, &lifted, &[], 0.5).unbalanced, vec![0]);
    }
}
