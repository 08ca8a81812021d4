//! Exact realism measures of a laid-out pile (DESIGN §5), in f64, with no
//! sampling: penetration, how far below the table, drop (how far an item
//! could fall), contacts, and tilt. Static equilibrium, which needs a linear
//! program, is in [`crate::equilibrium`] (feature `equilibrium`).
//!
//! Every item is an oriented box ([`Obb`]). Two boxes intersect exactly when
//! their projections overlap on all 15 separating axes: the 3 + 3 face
//! normals and the 9 cross products of their edge directions (Gottschalk,
//! Lin & Manocha, "OBBTree", 1996; Ericson, *Real-Time Collision Detection*,
//! §4.4). The smallest projection overlap over those axes is the
//! penetration depth (the Minkowski difference of two boxes has its face
//! normals among them), and sweeping the same projections along −Y gives
//! the exact distance an item can move down before it touches another.

use crate::geom::{Pose3, Vec2, Vec3};
use crate::item::Item;
use crate::polygon::convex_hull_indices;
use crate::tolerance::LINEAR_SLOP_M;

/// Two items closer than this (or overlapping) are in contact, metres: the
/// base length, 1 µm. Also the "floating" threshold of the report.
pub const CONTACT_TOLERANCE_M: f64 = LINEAR_SLOP_M;

/// A cross product of two unit edge directions shorter than this (the sine
/// of the angle between them, dimensionless) is skipped as a separating axis:
/// the edges are parallel, the face normals already cover that direction,
/// and normalising it would amplify rounding.
pub const PARALLEL_EDGE_SINE: f64 = 1e-9;

/// An axis's vertical component smaller than this is treated as horizontal
/// by the drop sweep (dimensionless): moving down does not change the
/// projection on it.
pub const HORIZONTAL_AXIS_COMPONENT: f64 = 1e-15;

/// An item's box placed in world: centre, unit axes, half extents.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Obb {
    /// World centre, metres.
    pub center: Vec3,
    /// World directions of the local X, Y, Z axes (unit).
    pub axes: [Vec3; 3],
    /// Half extents along those axes, metres.
    pub half: Vec3,
}

impl Obb {
    /// The box of `item` under `pose`.
    #[must_use]
    pub fn new(item: &Item, pose: Pose3) -> Self {
        Self {
            center: pose.transform_point(item.bbox.center()),
            axes: [pose.transform_vector(Vec3::X), pose.transform_vector(Vec3::Y), pose.transform_vector(Vec3::Z)],
            half: item.bbox.size() * 0.5,
        }
    }

    /// Half the length of the box's projection on the unit axis `l`.
    #[inline]
    #[must_use]
    pub fn radius(&self, l: Vec3) -> f64 {
        self.half.x * l.dot(self.axes[0]).abs()
            + self.half.y * l.dot(self.axes[1]).abs()
            + self.half.z * l.dot(self.axes[2]).abs()
    }

    /// The 8 corners; bit 0 picks +X, bit 1 +Y, bit 2 +Z.
    #[must_use]
    pub fn corners(&self) -> [Vec3; 8] {
        let [ax, ay, az] = self.axes;
        core::array::from_fn(|i| {
            let sx = if i & 1 == 0 { -self.half.x } else { self.half.x };
            let sy = if i & 2 == 0 { -self.half.y } else { self.half.y };
            let sz = if i & 4 == 0 { -self.half.z } else { self.half.z };
            self.center + ax * sx + ay * sy + az * sz
        })
    }

    /// The 12 edges as corner index pairs (corners differ in one bit).
    pub const EDGES: [(usize, usize); 12] =
        [(0, 1), (2, 3), (4, 5), (6, 7), (0, 2), (1, 3), (4, 6), (5, 7), (0, 4), (1, 5), (2, 6), (3, 7)];

    /// World axis-aligned bounds `(min, max)`.
    #[must_use]
    pub fn aabb(&self) -> (Vec3, Vec3) {
        let e = Vec3::new(self.radius(Vec3::X), self.radius(Vec3::Y), self.radius(Vec3::Z));
        (self.center - e, self.center + e)
    }

    /// The lowest corner's height.
    #[must_use]
    pub fn lowest(&self) -> f64 {
        self.center.y - self.radius(Vec3::Y)
    }

    /// The same box grown by `d` on every side.
    #[must_use]
    pub fn inflated(&self, d: f64) -> Self {
        Self { half: self.half + Vec3::new(d, d, d), ..*self }
    }

    /// Whether `p` lies in the box (boundary included).
    #[must_use]
    pub fn contains(&self, p: Vec3) -> bool {
        let r = p - self.center;
        (0..3).all(|k| r.dot(self.axes[k]).abs() <= self.half.to_array()[k])
    }

    /// The part of segment `p → q` inside the box (slab clipping), as
    /// parameters `(t0, t1)` in `[0, 1]`, or `None`.
    #[must_use]
    pub fn clip_segment(&self, p: Vec3, q: Vec3) -> Option<(f64, f64)> {
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        let d = q - p;
        let r = p - self.center;
        let half = self.half.to_array();
        for (k, axis) in self.axes.iter().enumerate() {
            let (o, v) = (r.dot(*axis), d.dot(*axis));
            if v.abs() < 1e-300 {
                if o.abs() > half[k] {
                    return None;
                }
                continue;
            }
            let (a, b) = slab(o, v, half[k]);
            t0 = t0.max(a);
            t1 = t1.min(b);
            if t0 > t1 {
                return None;
            }
        }
        Some((t0, t1))
    }
}

/// The parameters `t` where `|offset + t · rate| ≤ half` (a slab test; `rate`
/// non-zero), as an ordered interval.
fn slab(offset: f64, rate: f64, half: f64) -> (f64, f64) {
    let (a, b) = ((-half - offset) / rate, (half - offset) / rate);
    if a > b {
        (b, a)
    } else {
        (a, b)
    }
}

/// The (up to) 15 separating axes of two boxes, unit length, with the
/// near-parallel edge cross products skipped.
fn axes(a: &Obb, b: &Obb) -> ([Vec3; 15], usize) {
    let mut out = [Vec3::ZERO; 15];
    let mut n = 0;
    for &ax in a.axes.iter().chain(&b.axes) {
        out[n] = ax;
        n += 1;
    }
    for &ea in &a.axes {
        for &eb in &b.axes {
            let c = ea.cross(eb);
            let len = c.length();
            if len > PARALLEL_EDGE_SINE {
                out[n] = c / len;
                n += 1;
            }
        }
    }
    (out, n)
}

/// Signed separation of two boxes: the largest, over the separating axes,
/// of the gap between their projections (negative: the smallest overlap,
/// i.e. minus the penetration depth), and that axis, pointing from `a` to
/// `b`.
#[must_use]
pub fn separation(a: &Obb, b: &Obb) -> (f64, Vec3) {
    let (ax, n) = axes(a, b);
    let d = b.center - a.center;
    let mut best = (f64::NEG_INFINITY, Vec3::Y);
    for &l in &ax[..n] {
        let dl = d.dot(l);
        // (ra + rb) summed first: the result is then the same bits with a
        // and b swapped, so measures do not depend on item order.
        let gap = dl.abs() - (a.radius(l) + b.radius(l));
        if gap > best.0 {
            best = (gap, if dl < 0.0 { -l } else { l });
        }
    }
    best
}

/// Penetration depth of two boxes: the smallest projection overlap over the
/// 15 axes, 0 when any axis separates them (or they only touch).
#[must_use]
pub fn penetration(a: &Obb, b: &Obb) -> f64 {
    (-separation(a, b).0).max(0.0)
}

/// How far `a` can move straight down before it touches `b`: `Some(0)` when
/// they already touch or intersect, `None` when moving down never reaches
/// `b`. Exact for boxes: on each axis the set of drops `t` at which the
/// projections overlap is an interval, and the boxes meet where all 15
/// intervals do.
#[must_use]
pub fn drop_onto(a: &Obb, b: &Obb) -> Option<f64> {
    let (ax, n) = axes(a, b);
    let d0 = b.center - a.center;
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for &l in &ax[..n] {
        // Moving a by -tY changes b - a by +tY: D(t) = D0 + t v.
        let (d, v) = (d0.dot(l), l.y);
        let r = a.radius(l) + b.radius(l);
        if v.abs() <= HORIZONTAL_AXIS_COMPONENT {
            if d.abs() > r {
                return None;
            }
            continue;
        }
        let (t0, t1) = slab(d, v, r);
        lo = lo.max(t0);
        hi = hi.min(t1);
        if lo > hi {
            return None;
        }
    }
    if hi < 0.0 {
        None
    } else {
        Some(lo.max(0.0))
    }
}

/// The moves `t` for which `a` translated by `t · dir` intersects `b`,
/// beyond touching: an open interval `(lo, hi)`, or `None` when no move
/// along `dir` makes them intersect. Exact for boxes, as [`drop_onto`]:
/// the boxes meet where the intervals of all 15 axes do. `dir` need not be
/// unit length; the interval is bounded unless `dir` is zero (`(−∞, +∞)`
/// when they intersect): some face normal of a box is not perpendicular
/// to it.
#[must_use]
pub fn overlap_interval(a: &Obb, b: &Obb, dir: Vec3) -> Option<(f64, f64)> {
    let (ax, n) = axes(a, b);
    let d0 = b.center - a.center;
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for &l in &ax[..n] {
        // Moving a by t dir changes b - a by -t dir: D(t) = D0 - t (dir · l).
        let (d, v) = (d0.dot(l), -dir.dot(l));
        let r = a.radius(l) + b.radius(l);
        if v.abs() <= HORIZONTAL_AXIS_COMPONENT {
            if d.abs() >= r {
                return None;
            }
            continue;
        }
        let (t0, t1) = slab(d, v, r);
        lo = lo.max(t0);
        hi = hi.min(t1);
        if lo >= hi {
            return None;
        }
    }
    Some((lo, hi))
}

/// One touching pair (or an item on the table) and where it touches.
#[derive(Clone, Debug, PartialEq)]
pub struct Contact {
    /// The item the force pushes away from (`None` for the table).
    pub a: Option<usize>,
    /// The item the normal points into.
    pub b: usize,
    /// Unit normal from `a` to `b`.
    pub normal: Vec3,
    /// Signed separation along it (negative: penetrating), metres.
    pub separation: f64,
    /// The extreme points of the contact region, world.
    pub points: Vec<Vec3>,
}

/// Candidate index pairs whose world bounds, grown by `margin`, overlap:
/// sort-and-sweep along X (Baraff 1992), so the cost follows the overlaps.
#[must_use]
pub fn overlapping_pairs(boxes: &[Obb], margin: f64) -> Vec<(usize, usize)> {
    let bounds: Vec<(Vec3, Vec3)> = boxes.iter().map(Obb::aabb).collect();
    let lo = |i: usize, axis: usize| bounds[i].0.to_array()[axis];
    let hi = |i: usize, axis: usize| bounds[i].1.to_array()[axis] + margin;
    // Swept along the axis whose intervals overlap in the fewest pairs: x
    // in a deal, y in a tall stack, whose boxes all overlap in x and z (a
    // sweep along x visited all N²/2 pairs of the stack of 10 000). The
    // pairs kept overlap on all three axes, whichever is swept, and come
    // out sorted: the same output.
    let axis = (0..3).min_by_key(|&a| overlaps_on_axis(bounds.len(), |i| lo(i, a), |i| hi(i, a))).unwrap_or(0);
    let (b, c) = ((axis + 1) % 3, (axis + 2) % 3);
    let mut pairs = Vec::new();
    crate::spatial::sweep_axis(
        boxes.len(),
        |i| lo(i, axis),
        |i| hi(i, axis),
        |i, j| {
            if lo(j, b) <= hi(i, b) && lo(i, b) <= hi(j, b) && lo(j, c) <= hi(i, c) && lo(i, c) <= hi(j, c) {
                pairs.push((i.min(j), i.max(j)));
            }
        },
    );
    pairs.sort_unstable();
    pairs
}

/// The check's drop pass sweeps the x axis while at most this many pairs
/// per box overlap along it, and scans columns by top height past that
/// (`measure`). Instructions of `examples/probe F N 1 0`'s check
/// (callgrind): a deal of 52 4.7 M by the sweep, 12.1 M
/// by the columns; a stack of 3 000 (about 1 500 pairs per box) 312.7 M
/// and 79.1 M.
pub const SWEEP_PAIRS_PER_BOX: u64 = 64;

/// How many pairs `i < j` of `0..n` have intervals `[lo, hi]` that overlap
/// or touch: all pairs less those where one interval ends before the other
/// starts, counted by bisection over the sorted ends, O(n log n).
fn overlaps_on_axis(n: usize, lo: impl Fn(usize) -> f64, hi: impl Fn(usize) -> f64) -> u64 {
    let mut ends: Vec<f64> = (0..n).map(&hi).collect();
    ends.sort_unstable_by(f64::total_cmp);
    let apart: u64 = (0..n).map(|j| ends.partition_point(|&h| h < lo(j)) as u64).sum();
    (n as u64 * n.saturating_sub(1) as u64 / 2).saturating_sub(apart)
}

/// Points of the contact region of two boxes grown by `tol`: the endpoints
/// of every edge of each clipped by the other. These include every vertex of
/// the intersection of two convex polytopes (vertices of one inside the
/// other, and edge–face crossings). Reduced to the convex hull of their
/// projection on the contact plane.
fn contact_points(a: &Obb, b: &Obb, normal: Vec3, tol: f64) -> Vec<Vec3> {
    let (ga, gb) = (a.inflated(tol), b.inflated(tol));
    let mut pts = Vec::new();
    for (src, clip) in [(&ga, &gb), (&gb, &ga)] {
        let c = src.corners();
        for &(i, j) in &Obb::EDGES {
            if let Some((t0, t1)) = clip.clip_segment(c[i], c[j]) {
                let d = c[j] - c[i];
                pts.push(c[i] + d * t0);
                pts.push(c[i] + d * t1);
            }
        }
    }
    reduce_to_hull(pts, normal)
}

/// Contact points of a box with the table: corners at most `tol` above it,
/// and where edges cross `y = tol`.
fn table_points(a: &Obb, tol: f64) -> Vec<Vec3> {
    let c = a.corners();
    let mut pts: Vec<Vec3> = c.iter().copied().filter(|p| p.y <= tol).collect();
    for &(i, j) in &Obb::EDGES {
        let (p, q) = (c[i], c[j]);
        if (p.y - tol) * (q.y - tol) < 0.0 {
            let t = (tol - p.y) / (q.y - p.y);
            pts.push(p + (q - p) * t);
        }
    }
    reduce_to_hull(pts, Vec3::Y)
}

/// An orthonormal pair spanning the plane perpendicular to the unit `n`.
#[must_use]
pub fn tangents(n: Vec3) -> (Vec3, Vec3) {
    // Duff et al., "Building an Orthonormal Basis, Revisited" (2017).
    let s = if n.z >= 0.0 { 1.0 } else { -1.0 };
    let a = -1.0 / (s + n.z);
    let b = n.x * n.y * a;
    (Vec3::new(1.0 + s * n.x * n.x * a, s * b, -s * n.x), Vec3::new(b, s + n.y * n.y * a, -n.y))
}

/// Keeps the points whose projections on the plane ⟂ `n` are corners of
/// their 2D convex hull, in hull order.
fn reduce_to_hull(pts: Vec<Vec3>, n: Vec3) -> Vec<Vec3> {
    if pts.len() <= 2 {
        return pts;
    }
    let (t1, t2) = tangents(n);
    let p2: Vec<Vec2> = pts.iter().map(|p| Vec2::new(p.dot(t1), p.dot(t2))).collect();
    convex_hull_indices(&p2).into_iter().map(|i| pts[i]).collect()
}

/// Every contact of a pile: touching or intersecting pairs (separation at
/// most `tol`), and items within `tol` of the table.
#[must_use]
pub fn contacts(boxes: &[Obb], tol: f64) -> Vec<Contact> {
    let mut out = Vec::new();
    for (i, b) in boxes.iter().enumerate() {
        if b.lowest() <= tol {
            let points = table_points(b, tol);
            if !points.is_empty() {
                out.push(Contact { a: None, b: i, normal: Vec3::Y, separation: b.lowest(), points });
            }
        }
    }
    for (i, j) in overlapping_pairs(boxes, tol) {
        let (s, n) = separation(&boxes[i], &boxes[j]);
        if s <= tol {
            let points = contact_points(&boxes[i], &boxes[j], n, tol);
            if !points.is_empty() {
                out.push(Contact { a: Some(i), b: j, normal: n, separation: s, points });
            }
        }
    }
    out
}

/// Per-item measures.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ItemMeasures {
    /// Largest penetration into any other item, metres.
    pub penetration: f64,
    /// How far its lowest corner is below the table, metres (0 if above).
    pub below_table: f64,
    /// How far it could move straight down before touching the table or
    /// another item, metres (0 when resting or intersecting).
    pub drop: f64,
    /// Angle between its up axis and +Y, radians.
    pub tilt: f64,
}

/// The measures of a whole pile.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Measures {
    /// Per item, in placement order.
    pub items: Vec<ItemMeasures>,
    /// The deepest penetration of any pair, metres.
    pub max_penetration: f64,
    /// The pair with it, if any penetrates.
    pub worst_pair: Option<(usize, usize)>,
    /// The deepest any corner is below the table, metres.
    pub below_table: f64,
    /// The largest drop, metres.
    pub max_drop: f64,
    /// Items whose drop exceeds [`CONTACT_TOLERANCE_M`].
    pub floating: usize,
    /// The largest tilt, radians.
    pub max_tilt: f64,
    /// The mean tilt, radians.
    pub mean_tilt: f64,
}

/// The boxes of a laid-out pile.
#[must_use]
pub fn boxes(items: &[Item], poses: &[Pose3]) -> Vec<Obb> {
    items.iter().zip(poses).map(|(i, &p)| Obb::new(i, p)).collect()
}

/// Per item, its deepest penetration into another item and how far it is
/// below the table — the part of [`measure`] that needs no drop distances
/// (mode `believable` weighs every candidate pose by it). O(N + pairs whose
/// boxes' bounds meet).
#[must_use]
pub fn penetrations(items: &[Item], poses: &[Pose3]) -> Vec<ItemMeasures> {
    intersections(&boxes(items, poses), poses, &mut Measures::default())
}

/// Penetration, depth below the table and tilt of each box; the deepest
/// pair into `m`. Drops are set to the height above the table (to be
/// lowered by [`measure`]).
fn intersections(b: &[Obb], poses: &[Pose3], m: &mut Measures) -> Vec<ItemMeasures> {
    let mut per: Vec<ItemMeasures> = b
        .iter()
        .zip(poses)
        .map(|(o, p)| {
            let lowest = o.lowest();
            ItemMeasures { penetration: 0.0, below_table: (-lowest).max(0.0), drop: lowest.max(0.0), tilt: p.tilt() }
        })
        .collect();
    for (i, j) in overlapping_pairs(b, 0.0) {
        let p = penetration(&b[i], &b[j]);
        if p > 0.0 {
            per[i].penetration = per[i].penetration.max(p);
            per[j].penetration = per[j].penetration.max(p);
            if p > m.max_penetration {
                m.max_penetration = p;
                m.worst_pair = Some((i, j));
            }
        }
    }
    per
}

/// Measures a pile: penetration, below-table, drop and tilt, per item and
/// in all. Pairs are pruned by bounds first, so the cost follows the
/// overlaps.
#[must_use]
pub fn measure(items: &[Item], poses: &[Pose3]) -> Measures {
    let b = boxes(items, poses);
    let mut m = Measures::default();
    let mut per = intersections(&b, poses, &mut m);
    // Drop: only boxes whose footprint bounds overlap and that reach below
    // the falling box's top can stop it, and one whose top lies `gap`
    // below the falling box's bottom stops it no sooner than `gap` (so it
    // cannot lower a drop already at most that: the minimum is the same).
    let bounds: Vec<(Vec3, Vec3)> = b.iter().map(Obb::aabb).collect();
    let lower = |u: usize, v: usize, per: &mut [ItemMeasures]| {
        let (du, gap) = (per[u].drop, bounds[u].0.y - bounds[v].1.y);
        if du > 0.0 && bounds[v].0.y < bounds[u].1.y && gap < du {
            if let Some(t) = drop_onto(&b[u], &b[v]) {
                per[u].drop = du.min(t);
            }
        }
    };
    let x_pairs = overlaps_on_axis(b.len(), |i| bounds[i].0.x, |i| bounds[i].1.x);
    if x_pairs <= SWEEP_PAIRS_PER_BOX * b.len() as u64 {
        // Few boxes overlap along x (a deal, a scatter): a sweep along it.
        crate::spatial::sweep_axis(
            b.len(),
            |i| bounds[i].0.x,
            |i| bounds[i].1.x,
            |i, j| {
                if bounds[j].0.z <= bounds[i].1.z && bounds[i].0.z <= bounds[j].1.z {
                    lower(i, j, &mut per);
                    lower(j, i, &mut per);
                }
            },
        );
    } else {
        // Many (a stack: every one over every other; the sweep met all
        // N²/2 pairs, 2.1 G instructions at 10 000 until session 26): each
        // box scans the columns under it by top height, from the tops that
        // can reach it down, and a column ends at the first top farther
        // below than the drop found so far (`spatial::Columns`).
        let tallest = bounds.iter().fold(0.0f64, |m, (lo, hi)| m.max(hi.y - lo.y));
        let columns = crate::spatial::Columns::new(&bounds);
        for u in 0..b.len() {
            let (lo_u, hi_u) = bounds[u];
            // A box whose bottom lies below u's top has its top below u's
            // top plus the tallest box's height.
            columns.down_from(&(lo_u.xz(), hi_u.xz()), hi_u.y + tallest, |v, top| {
                if !(lo_u.y - top < per[u].drop) {
                    return false;
                }
                let (lo_v, hi_v) = bounds[v];
                if v != u && lo_v.x <= hi_u.x && lo_u.x <= hi_v.x && lo_v.z <= hi_u.z && lo_u.z <= hi_v.z {
                    lower(u, v, &mut per);
                }
                per[u].drop > 0.0
            });
        }
    }
    for it in &per {
        m.below_table = m.below_table.max(it.below_table);
        m.max_drop = m.max_drop.max(it.drop);
        m.floating += usize::from(it.drop > CONTACT_TOLERANCE_M);
        m.max_tilt = m.max_tilt.max(it.tilt);
        m.mean_tilt += it.tilt;
    }
    if !per.is_empty() {
        m.mean_tilt /= per.len() as f64;
    }
    m.items = per;
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tangents_are_orthonormal() {
        for n in [Vec3::Y, Vec3::X, -Vec3::Z, Vec3::new(0.3, -0.4, 0.866).normalize_or(Vec3::Y)] {
            let (a, b) = tangents(n);
            assert!(a.dot(n).abs() < 1e-15 && b.dot(n).abs() < 1e-15 && a.dot(b).abs() < 1e-15);
            assert!((a.length() - 1.0).abs() < 1e-15 && (b.length() - 1.0).abs() < 1e-15);
        }
    }
}
