//! Support planes: the seed's bounded convex hull and its QuickHull-style
//! descent (TabletopKit's `BoundedConvexHull.findSupportPlane(at:)`,
//! DESIGN §2).
//!
//! The hull's point set starts as the item's flat footprint corners at
//! height 0 (the table). Each earlier item adds its top face, clipped to the
//! footprint and lifted back onto that face's plane. The support plane under
//! a table point `c` is the upper-hull face whose 2D triangle contains `c`:
//! the plane of least height at `c` that lies on or above every point.
//!
//! ```text
//! find_support_plane(c):
//!   p ← highest point;  if p.y ≤ 0: return the table
//!   k ← the boundary edge whose triangle with p contains c
//!   T ← (p, highest point at corner k, highest point at corner k+1)   (within 1e-4)
//!   active ← all points
//!   loop:
//!     above ← points of active more than 1e-6 above plane(T)
//!     if above is empty:
//!       if active was all points: return plane(T)          (a full pass found none)
//!       active ← all points; continue                       (re-check all)
//!     q ← the point of above farthest above plane(T)
//!     T ← the one of (q,T1,T2), (T0,q,T2), (T0,T1,q) that contains c
//!     active ← above
//! ```
//!
//! Taken literally this need not terminate: when `c` lies on the line
//! through two hull points, two of the candidate triangles contain it, and
//! the descent can alternate between the faces on either side of that line
//! for ever (common: the topmost card's centre is its own footprint's
//! centre, on the diagonal between two corner points). Here every
//! "contains" test is exact and symbolically perturbed
//! ([`triangle_contains_perturbed`]): `c` is treated as `c + (δ, δ²)`,
//! `δ → 0⁺`, so it lies in exactly one triangle of any fan and every
//! replacement strictly raises the plane at `c`. The descent is also bounded
//! ([`MAX_DESCENT_STEPS_PER_POINT`]); a bounded-out result says so.

use crate::geom::{Plane, Vec2, Vec3};
use crate::polygon::ConvexPolygon;
use crate::predicates::triangle_contains_perturbed;
use crate::tolerance::{SEED_ABOVE_PLANE_M, SEED_CORNER_MATCH_M};

/// The descent makes at most `16 + this × (number of points)` replacements.
/// Each replacement raises the plane at `c`, and with exact containment a
/// face is never revisited, so the bound is only a guard: the descent
/// typically needs fewer than 10 steps.
pub const MAX_DESCENT_STEPS_PER_POINT: usize = 4;

/// And at most this many in all, whatever the number of points: each step
/// scans the points, so a bound per point would make one item's descent
/// quadratic in its points (an item on N earlier ones has up to 8 N), the
/// seed layout cubic in N. With it the layout is O(N²) in the worst case.
pub const MAX_DESCENT_STEPS: usize = 1024;

/// What an item rests on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Support {
    /// Flat on the table (`y = 0`).
    Table,
    /// On the plane through three hull points.
    Plane {
        /// The support plane, normal up.
        plane: Plane,
        /// The three hull points the plane passes through; their 2D triangle
        /// contains the centre.
        points: [Vec3; 3],
    },
}

impl Support {
    /// The plane: the table, or the support plane.
    #[must_use]
    pub fn plane(&self) -> Plane {
        match self {
            Self::Table => Plane::TABLE,
            Self::Plane { plane, .. } => *plane,
        }
    }
}

/// The result of a support-plane search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SupportSearch {
    /// What the item rests on.
    pub support: Support,
    /// Replacements the descent made.
    pub steps: u32,
    /// Full passes over all points (the seed expects at most about 3).
    pub passes: u32,
    /// False when the step bound stopped the descent before a full pass
    /// found no point above (never seen; reported rather than hidden).
    pub converged: bool,
}

/// The seed's bounded convex hull: a footprint and the candidate support
/// points inside it.
#[derive(Clone, Debug)]
pub struct BoundedConvexHull {
    boundary: ConvexPolygon,
    points: Vec<Vec3>,
}

impl BoundedConvexHull {
    /// A hull bounded by `boundary` (the item's flat footprint), holding its
    /// corners on the table.
    #[must_use]
    pub fn new(boundary: ConvexPolygon) -> Self {
        let points = boundary.corners().iter().map(|c| c.with_y(0.0)).collect();
        Self { boundary, points }
    }

    /// Empties the hull and re-bounds it, keeping the allocation.
    pub fn reset(&mut self, boundary: ConvexPolygon) {
        self.boundary = boundary;
        self.points.clear();
        self.points.extend(boundary.corners().iter().map(|c| c.with_y(0.0)));
    }

    /// The boundary.
    #[must_use]
    pub fn boundary(&self) -> &ConvexPolygon {
        &self.boundary
    }

    /// The candidate points (footprint corners first).
    #[must_use]
    pub fn points(&self) -> &[Vec3] {
        &self.points
    }

    /// Clips `polygon` (the table projection of a planar face) to the
    /// boundary, lifts each clipped corner back onto `plane`, and adds them.
    /// Returns whether anything was added (the seed's `addPlanarPolygon`):
    /// a face that only touches the boundary adds nothing.
    pub fn add_planar_polygon(&mut self, polygon: &ConvexPolygon, plane: Plane) -> bool {
        if !(plane.normal.y > 0.0) {
            return false;
        }
        match polygon.intersection(&self.boundary) {
            Some(clipped) => {
                self.points.extend(clipped.corners().iter().map(|&p| p.with_y(plane.height_at(p))));
                true
            }
            None => false,
        }
    }

    /// Adds one point as it is (for tests and other candidate sources).
    pub fn add_point(&mut self, p: Vec3) {
        self.points.push(p);
    }

    /// The support plane under the table point `centre`: the seed's
    /// QuickHull-style descent (see the module doc). `centre` should lie
    /// inside the boundary; if no fan triangle contains it the search starts
    /// from the boundary's own corners instead.
    #[must_use]
    pub fn find_support_plane(&self, centre: Vec2) -> SupportSearch {
        find_support_plane(self.boundary.corners(), &self.points, centre)
    }
}

/// The index of the highest point (first on ties).
fn highest(points: &[Vec3]) -> usize {
    let mut best = 0;
    for (i, p) in points.iter().enumerate() {
        if p.y > points[best].y {
            best = i;
        }
    }
    best
}

/// The highest point within [`SEED_CORNER_MATCH_M`] of `corner` (first on
/// ties); the corner's own table point is always a candidate.
fn highest_at(points: &[Vec3], corner: Vec2) -> usize {
    let mut best: Option<usize> = None;
    for (i, p) in points.iter().enumerate() {
        if (p.x - corner.x).abs() <= SEED_CORNER_MATCH_M && (p.z - corner.z).abs() <= SEED_CORNER_MATCH_M {
            match best {
                Some(b) if points[b].y >= p.y => {}
                _ => best = Some(i),
            }
        }
    }
    best.unwrap_or(0)
}

fn contains(points: &[Vec3], t: [usize; 3], c: Vec2) -> bool {
    triangle_contains_perturbed(points[t[0]].xz(), points[t[1]].xz(), points[t[2]].xz(), c)
}

fn plane_of(points: &[Vec3], t: [usize; 3]) -> Option<Plane> {
    Plane::through_points_upward(points[t[0]], points[t[1]], points[t[2]])
}

/// The starting triangle: the highest point and the highest points at the
/// corners of the boundary edge whose fan triangle contains `c`.
fn start_triangle(boundary: &[Vec2], points: &[Vec3], top: usize, c: Vec2) -> Option<[usize; 3]> {
    let n = boundary.len();
    let p = points[top].xz();
    for k in 0..n {
        let (a, b) = (boundary[k], boundary[(k + 1) % n]);
        if triangle_contains_perturbed(p, a, b, c) {
            let t = [top, highest_at(points, a), highest_at(points, b)];
            if contains(points, t, c) {
                return Some(t);
            }
        }
    }
    // No fan triangle holds c (c outside the boundary, or the corner matches
    // moved a vertex): start from a triangle of boundary corners.
    for k in 1..n.saturating_sub(1) {
        let t = [highest_at(points, boundary[0]), highest_at(points, boundary[k]), highest_at(points, boundary[k + 1])];
        if contains(points, t, c) {
            return Some(t);
        }
    }
    None
}

/// The seed's descent over explicit `boundary` corners and `points`.
#[must_use]
pub fn find_support_plane(boundary: &[Vec2], points: &[Vec3], c: Vec2) -> SupportSearch {
    let table = SupportSearch { support: Support::Table, steps: 0, passes: 0, converged: true };
    if points.is_empty() {
        return table;
    }
    let top = highest(points);
    if points[top].y <= 0.0 {
        return table;
    }
    let Some(mut tri) = start_triangle(boundary, points, top, c) else {
        return SupportSearch { converged: false, ..table };
    };
    let Some(mut plane) = plane_of(points, tri) else {
        return SupportSearch { converged: false, ..table };
    };
    let max_steps = (16 + MAX_DESCENT_STEPS_PER_POINT * points.len()).min(MAX_DESCENT_STEPS);
    let mut active: Vec<usize> = (0..points.len()).collect();
    let mut above: Vec<usize> = Vec::new();
    let mut active_is_all = true;
    let mut steps = 0usize;
    let mut passes = 1u32;
    let converged = loop {
        above.clear();
        let mut best: Option<(usize, f64)> = None;
        for &i in &active {
            let d = plane.distance(points[i]);
            if d > SEED_ABOVE_PLANE_M {
                above.push(i);
                if best.is_none_or(|(_, bd)| d > bd) {
                    best = Some((i, d));
                }
            }
        }
        let Some((q, _)) = best else {
            if active_is_all {
                break true;
            }
            active.clear();
            active.extend(0..points.len());
            active_is_all = true;
            passes += 1;
            continue;
        };
        if steps >= max_steps {
            break false;
        }
        steps += 1;
        let candidates = [[q, tri[1], tri[2]], [tri[0], q, tri[2]], [tri[0], tri[1], q]];
        let next = candidates.into_iter().find_map(|t| {
            if contains(points, t, c) {
                plane_of(points, t).map(|p| (t, p))
            } else {
                None
            }
        });
        let Some((t, p)) = next else {
            // No replacement holds c: rounding in a near-degenerate triangle.
            break false;
        };
        tri = t;
        plane = p;
        core::mem::swap(&mut active, &mut above);
        active_is_all = false;
    };
    SupportSearch {
        support: Support::Plane { plane, points: [points[tri[0]], points[tri[1]], points[tri[2]]] },
        steps: steps as u32,
        passes,
        converged,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(h: f64) -> (Vec<Vec2>, Vec<Vec3>) {
        let b = vec![Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.0), Vec2::new(1.0, 1.0), Vec2::new(0.0, 1.0)];
        let p = b.iter().map(|c| c.with_y(h)).collect();
        (b, p)
    }

    #[test]
    fn all_points_on_the_table_give_the_table() {
        let (b, p) = square(0.0);
        assert_eq!(find_support_plane(&b, &p, Vec2::new(0.5, 0.5)).support, Support::Table);
    }

    #[test]
    fn centre_on_the_diagonal_terminates() {
        // All four corners lifted to the same height: the centre lies on
        // both diagonals, the literal descent's worst case.
        let (b, mut p) = square(0.0);
        p.extend(b.iter().map(|c| c.with_y(0.25)));
        let s = find_support_plane(&b, &p, Vec2::new(0.5, 0.5));
        assert!(s.converged);
        let pl = s.support.plane();
        assert!((pl.height_at(Vec2::new(0.5, 0.5)) - 0.25).abs() < 1e-15);
    }
}
