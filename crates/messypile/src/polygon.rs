//! Convex polygons in the table plane, half-planes, and their intersection
//! by successive half-plane clipping (Sutherland–Hodgman, 1974; the seed's
//! `ConvexBoundary2D.clip`).
//!
//! A [`ConvexPolygon`] is checked once, where it is built: finite corners,
//! at least 3 of them, no two equal, counter-clockwise in `(x, z)`
//! (clockwise seen from above, the seed's footprint winding), convex
//! (collinear corners are allowed: clipping produces them), and positive
//! area. Everything downstream trusts these invariants.
//!
//! Corners are stored inline, up to [`MAX_CORNERS`]: clipping an n-gon by an
//! m-gon gives at most n + m corners, so two quads clip to at most 8 and no
//! clipping ever allocates.

use crate::geom::{Pose2, Vec2};
use crate::predicates::{orient2d, Orientation};

/// Most corners a [`ConvexPolygon`] holds.
pub const MAX_CORNERS: usize = 16;

/// Why a corner list is not a valid [`ConvexPolygon`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PolygonError {
    /// Fewer than 3 corners.
    TooFewCorners,
    /// More than [`MAX_CORNERS`] corners.
    TooManyCorners,
    /// A corner is NaN or infinite.
    NonFinite {
        /// Which corner.
        index: usize,
    },
    /// Two consecutive corners are equal.
    DuplicateCorner {
        /// The second of the two.
        index: usize,
    },
    /// The corners turn clockwise in `(x, z)` somewhere, or wind more than
    /// once: not convex counter-clockwise.
    NotConvex {
        /// The corner where the turn goes the wrong way.
        index: usize,
    },
    /// All corners are collinear.
    ZeroArea,
}

impl core::fmt::Display for PolygonError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::TooFewCorners => write!(f, "a polygon needs at least 3 corners"),
            Self::TooManyCorners => write!(f, "a polygon has at most {MAX_CORNERS} corners"),
            Self::NonFinite { index } => write!(f, "corner {index} is not finite"),
            Self::DuplicateCorner { index } => {
                write!(f, "corner {index} repeats the one before it")
            }
            Self::NotConvex { index } => write!(f, "the polygon is not convex and counter-clockwise at corner {index}"),
            Self::ZeroArea => write!(f, "the polygon has zero area"),
        }
    }
}

impl std::error::Error for PolygonError {}

/// A directed line in the table plane; its inside is on the left, i.e.
/// counter-clockwise of the direction in `(x, z)`. For a polygon wound
/// counter-clockwise in `(x, z)`, each edge's half-plane contains the polygon.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfPlane {
    /// A point on the boundary line.
    pub origin: Vec2,
    /// The line's direction (not normalised: distances are scaled by its
    /// length, which keeps them exact multiples of the edge's cross product).
    pub direction: Vec2,
}

impl HalfPlane {
    /// The half-plane left of the directed edge `a → b`.
    #[inline]
    #[must_use]
    pub fn from_edge(a: Vec2, b: Vec2) -> Self {
        Self { origin: a, direction: b - a }
    }

    /// Scaled signed distance of `p` from the line: positive **outside**,
    /// negative inside, zero on it (the seed's `edge.distance`, with the same
    /// sign convention).
    #[inline]
    #[must_use]
    pub fn outside_distance(self, p: Vec2) -> f64 {
        -self.direction.cross(p - self.origin)
    }
}

/// A convex polygon in the table plane; see the module doc for its
/// invariants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConvexPolygon {
    corners: [Vec2; MAX_CORNERS],
    len: u8,
}

impl ConvexPolygon {
    /// Builds a polygon from corners, counter-clockwise in `(x, z)`,
    /// checking every invariant.
    ///
    /// # Errors
    /// A [`PolygonError`] naming the first broken invariant.
    pub fn new(corners: &[Vec2]) -> Result<Self, PolygonError> {
        if corners.len() < 3 {
            return Err(PolygonError::TooFewCorners);
        }
        if corners.len() > MAX_CORNERS {
            return Err(PolygonError::TooManyCorners);
        }
        for (index, c) in corners.iter().enumerate() {
            if !c.is_finite() {
                return Err(PolygonError::NonFinite { index });
            }
        }
        let n = corners.len();
        for i in 0..n {
            if corners[i] == corners[(i + n - 1) % n] {
                return Err(PolygonError::DuplicateCorner { index: i });
            }
        }
        let mut any_turn = false;
        for i in 0..n {
            let a = corners[(i + n - 1) % n];
            let b = corners[i];
            let c = corners[(i + 1) % n];
            match orient2d(a, b, c) {
                Orientation::Clockwise => return Err(PolygonError::NotConvex { index: i }),
                Orientation::CounterClockwise => any_turn = true,
                Orientation::Collinear => {
                    // Collinear is fine only when b lies between a and c
                    // (a straight continuation), not when the edge folds back.
                    if (b - a).dot(c - b) <= 0.0 {
                        return Err(PolygonError::NotConvex { index: i });
                    }
                }
            }
        }
        if !any_turn {
            return Err(PolygonError::ZeroArea);
        }
        Self::winding_once(corners)
    }

    /// The polygon of `corners` (3 to [`MAX_CORNERS`], finite), each a
    /// strict left turn (`orient2d` counter-clockwise) from its
    /// neighbours — as a clip's result is once it has dropped every other
    /// corner ([`Clip::finish`]) — so only the winding is left to check:
    /// the same result as [`ConvexPolygon::new`] without testing every
    /// corner's turn a second time.
    fn from_left_turns(corners: &[Vec2]) -> Result<Self, PolygonError> {
        debug_assert!((3..=MAX_CORNERS).contains(&corners.len()));
        for (index, c) in corners.iter().enumerate() {
            if !c.is_finite() {
                return Err(PolygonError::NonFinite { index });
            }
        }
        Self::winding_once(corners)
    }

    /// The last of [`ConvexPolygon::new`]'s checks. Locally convex
    /// everywhere is not enough: a pentagram turns left at every corner but
    /// winds twice. The total turning of a simple convex polygon is one
    /// turn, so its edge directions are sorted by angle: count how often
    /// consecutive edges cross the +X direction.
    fn winding_once(corners: &[Vec2]) -> Result<Self, PolygonError> {
        let n = corners.len();
        let mut wraps = 0;
        for i in 0..n {
            let d0 = corners[(i + 1) % n] - corners[i];
            let d1 = corners[(i + 2) % n] - corners[(i + 1) % n];
            // An edge pair crosses angle 0 when d0 is below +X (z < 0 or on
            // it pointing away) and d1 at or above it.
            let below = |d: Vec2| d.z < 0.0 || (d.z == 0.0 && d.x < 0.0);
            if below(d0) && !below(d1) {
                wraps += 1;
            }
        }
        if wraps != 1 {
            return Err(PolygonError::NotConvex { index: 0 });
        }
        let mut poly = Self { corners: [Vec2::ZERO; MAX_CORNERS], len: n as u8 };
        poly.corners[..n].copy_from_slice(corners);
        Ok(poly)
    }

    /// The rectangle `[min.x, max.x] × [min.z, max.z]` of a box's footprint,
    /// placed by `pose`.
    ///
    /// # Errors
    /// [`PolygonError::ZeroArea`] when the rectangle is degenerate and
    /// [`PolygonError::NonFinite`] for non-finite input.
    pub fn from_quad(quad: [Vec2; 4]) -> Result<Self, PolygonError> {
        Self::new(&quad)
    }

    /// The footprint of a local rectangle `[min, max]` under `pose`.
    ///
    /// # Errors
    /// As [`ConvexPolygon::new`].
    pub fn rectangle(min: Vec2, max: Vec2, pose: Pose2) -> Result<Self, PolygonError> {
        let r = pose.rot();
        let o = pose.position();
        let local =
            [Vec2::new(min.x, min.z), Vec2::new(max.x, min.z), Vec2::new(max.x, max.z), Vec2::new(min.x, max.z)];
        Self::new(&local.map(|p| o + r.apply(p)))
    }

    /// The corners, counter-clockwise in `(x, z)`.
    #[inline]
    #[must_use]
    pub fn corners(&self) -> &[Vec2] {
        &self.corners[..self.len as usize]
    }

    /// How many corners.
    #[inline]
    #[must_use]
    pub fn len(&self) -> usize {
        self.len as usize
    }

    /// Always false: a polygon has at least 3 corners.
    #[inline]
    #[must_use]
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The half-plane of each edge (corner `i` to corner `i + 1`).
    pub fn edges(&self) -> impl Iterator<Item = HalfPlane> + '_ {
        let c = self.corners();
        (0..c.len()).map(move |i| HalfPlane::from_edge(c[i], c[(i + 1) % c.len()]))
    }

    /// The area, m² (positive, by the invariants).
    #[must_use]
    pub fn area(&self) -> f64 {
        let c = self.corners();
        // Shift to the first corner for round-off (Box2D, geo).
        let o = c[0];
        let mut twice = 0.0;
        for i in 1..c.len() - 1 {
            twice += (c[i] - o).cross(c[i + 1] - o);
        }
        0.5 * twice
    }

    /// The area centroid.
    #[must_use]
    pub fn centroid(&self) -> Vec2 {
        let c = self.corners();
        let o = c[0];
        let mut twice = 0.0;
        let mut acc = Vec2::ZERO;
        for i in 1..c.len() - 1 {
            let (p, q) = (c[i] - o, c[i + 1] - o);
            let a = p.cross(q);
            twice += a;
            acc += (p + q) * (a / 3.0);
        }
        o + acc / twice
    }

    /// Whether `p` lies inside or on the boundary, within `tolerance` metres
    /// of it (a negative tolerance demands strict interiority by that much).
    #[must_use]
    pub fn contains(&self, p: Vec2, tolerance: f64) -> bool {
        self.edges().all(|e| e.outside_distance(p) <= tolerance * e.direction.length())
    }

    /// The intersection with `other`, clipping `self` by each edge of
    /// `other` in turn. `None` when it is empty or degenerate (a shared edge,
    /// a touching corner, zero area): those carry no support.
    ///
    /// Every output corner lies inside both inputs up to rounding; corners
    /// that coincide after clipping are merged.
    #[must_use]
    pub fn intersection(&self, other: &Self) -> Option<Self> {
        let mut buf = Clip::from_polygon(self);
        for e in other.edges() {
            buf.clip(e);
            if buf.len < 3 {
                return None;
            }
        }
        buf.finish()
    }

    /// `self` minus `other`, as disjoint convex pieces appended to `out`
    /// (at most one per edge of `other`): the part outside `other`'s first
    /// edge, then the part inside it but outside the second, and so on.
    /// Degenerate pieces (zero area) are left out.
    pub fn difference_into(&self, other: &Self, out: &mut Vec<Self>) {
        let mut rest = Clip::from_polygon(self);
        let mut outside = Clip::new();
        for e in other.edges() {
            rest.clip_into(HalfPlane { origin: e.origin, direction: -e.direction }, &mut outside);
            if outside.len >= 3 {
                if let Some(p) = outside.finish() {
                    out.push(p);
                }
            }
            rest.clip(e);
            if rest.len < 3 {
                return;
            }
        }
    }

    /// The intersection with the half-plane `e` (its inside), or `None`
    /// when that is empty or degenerate.
    #[must_use]
    pub fn clip_half_plane(&self, e: HalfPlane) -> Option<Self> {
        let mut c = Clip::from_polygon(self);
        c.clip(e);
        if c.len < 3 {
            return None;
        }
        c.finish()
    }

    /// Whether the interiors of two convex polygons overlap (a positive-area
    /// intersection), by the separating axis theorem on the edge normals.
    /// Touching boundaries do not overlap.
    #[must_use]
    pub fn overlaps(&self, other: &Self) -> bool {
        !separated_by_an_edge(self, other) && !separated_by_an_edge(other, self)
    }
}

/// The convex hull of `points` (Andrew's monotone chain, 1979), as indices
/// into `points`, counter-clockwise in `(x, z)`, without collinear or
/// repeated points. Ties are broken by index, so the result is
/// deterministic. Fewer than 3 distinct points give them all (sorted).
#[must_use]
pub fn convex_hull_indices(points: &[Vec2]) -> Vec<usize> {
    let mut idx = vec![0; points.len()];
    let mut hull = vec![0; 2 * points.len()];
    let len = hull_into(points, &mut idx, &mut hull);
    hull.truncate(len);
    hull
}

/// [`convex_hull_indices`] into caller-owned scratch (`idx`: at least
/// `points.len()` entries, `hull`: at least twice that), so that a hull of
/// a few points allocates nothing; returns the hull's length in `hull`.
pub(crate) fn hull_into(points: &[Vec2], idx: &mut [usize], hull: &mut [usize]) -> usize {
    let mut m = 0;
    for (i, p) in points.iter().enumerate() {
        if p.is_finite() {
            idx[m] = i;
            m += 1;
        }
    }
    let idx = &mut idx[..m];
    // A total order (ties by index), so an unstable sort gives the one result.
    idx.sort_unstable_by(|&a, &b| {
        let (p, q) = (points[a], points[b]);
        p.x.total_cmp(&q.x).then(p.z.total_cmp(&q.z)).then(a.cmp(&b))
    });
    // Consecutive repeats of a point: the first stays.
    let mut m = 0;
    for k in 0..idx.len() {
        if m == 0 || points[idx[k]] != points[idx[m - 1]] {
            idx[m] = idx[k];
            m += 1;
        }
    }
    let idx = &idx[..m];
    if m < 3 {
        hull[..m].copy_from_slice(idx);
        return m;
    }
    let mut len = 0;
    for pass in 0..2 {
        let start = len;
        for k in 0..m {
            let i = if pass == 0 { idx[k] } else { idx[m - 1 - k] };
            while len >= start + 2
                && orient2d(points[hull[len - 2]], points[hull[len - 1]], points[i]) != Orientation::CounterClockwise
            {
                len -= 1;
            }
            hull[len] = i;
            len += 1;
        }
        len -= 1;
    }
    len
}

impl ConvexPolygon {
    /// The convex hull of at most [`MAX_CORNERS`] points
    /// ([`convex_hull_indices`]) as a polygon, without allocating: the same
    /// as [`ConvexPolygon::new`] of the hull's points.
    ///
    /// # Errors
    /// [`PolygonError::TooManyCorners`] for more than [`MAX_CORNERS`]
    /// points; otherwise [`ConvexPolygon::new`]'s (fewer than 3 distinct
    /// finite points: [`PolygonError::TooFewCorners`]).
    pub fn hull(points: &[Vec2]) -> Result<Self, PolygonError> {
        if points.len() > MAX_CORNERS {
            return Err(PolygonError::TooManyCorners);
        }
        let mut idx = [0usize; MAX_CORNERS];
        let mut hull = [0usize; 2 * MAX_CORNERS];
        let len = hull_into(points, &mut idx, &mut hull);
        if len < 3 {
            return Err(PolygonError::TooFewCorners);
        }
        let mut corners = [Vec2::ZERO; MAX_CORNERS];
        for (c, &i) in corners.iter_mut().zip(&hull[..len]) {
            *c = points[i];
        }
        // The monotone chain keeps only strict left turns.
        Self::from_left_turns(&corners[..len])
    }
}

fn separated_by_an_edge(a: &ConvexPolygon, b: &ConvexPolygon) -> bool {
    a.edges().any(|e| b.corners().iter().all(|&p| e.outside_distance(p) >= 0.0))
}

/// A clip in progress: two fixed-capacity corner buffers of twice the
/// polygon capacity (so an intermediate polygon can never overflow one),
/// the current polygon in one of them. A clip writes the other and flips
/// to it: neither a scratch buffer to clear nor a copy back per clip.
/// Measured (callgrind, `examples/probe FAMILY 52 1 0`, mode believable,
/// the same bits): deal 117.5 → 115.9 M instructions, fan 337.0 → 333.5 M,
/// thick 805.0 → 795.8 M, mixed 228.6 → 226.2 M.
struct Clip {
    bufs: [[Vec2; 2 * MAX_CORNERS]; 2],
    cur: usize,
    len: usize,
}

impl Clip {
    fn new() -> Self {
        Self { bufs: [[Vec2::ZERO; 2 * MAX_CORNERS]; 2], cur: 0, len: 0 }
    }

    fn from_polygon(p: &ConvexPolygon) -> Self {
        let mut c = Self::new();
        c.bufs[0][..p.len()].copy_from_slice(p.corners());
        c.len = p.len();
        c
    }

    /// The current polygon's corners.
    fn pts(&self) -> &[Vec2] {
        &self.bufs[self.cur][..self.len]
    }

    /// Keeps the part of the polygon inside `e` (distance ≤ 0). A corner on
    /// the line is kept and never duplicated by an intersection point.
    fn clip(&mut self, e: HalfPlane) {
        let [a, b] = &mut self.bufs;
        let (from, to) = if self.cur == 0 { (&*a, b) } else { (&*b, a) };
        if let Some(m) = clip_corners(&from[..self.len], e, to) {
            self.cur ^= 1;
            self.len = m;
        }
    }

    /// The part of the polygon inside `e`, into `out` (what `clip` leaves,
    /// without changing the polygon).
    fn clip_into(&self, e: HalfPlane, out: &mut Self) {
        out.cur = 0;
        match clip_corners(self.pts(), e, &mut out.bufs[0]) {
            Some(m) => out.len = m,
            None => {
                out.bufs[0][..self.len].copy_from_slice(self.pts());
                out.len = self.len;
            }
        }
    }

    /// The polygon (`None` when degenerate), dropping the corners that
    /// are not strict left turns in place.
    fn finish(&mut self) -> Option<ConvexPolygon> {
        // Rounding in the intersection points can leave equal corners, or a
        // corner that folds back by an ulp where a clip line runs almost
        // along an edge. Drop every corner that is not a strict left turn:
        // a dropped corner lies on (or within rounding of) the segment
        // between its neighbours, so no support point is lost.
        let pts = &mut self.bufs[self.cur];
        let mut m = self.len;
        let mut changed = true;
        while changed && m >= 3 {
            changed = false;
            let mut i = 0;
            while i < m && m >= 3 {
                let a = pts[(i + m - 1) % m];
                let b = pts[i];
                let c = pts[(i + 1) % m];
                if orient2d(a, b, c) != Orientation::CounterClockwise {
                    pts.copy_within(i + 1..m, i);
                    m -= 1;
                    changed = true;
                } else {
                    i += 1;
                }
            }
        }
        if !(3..=MAX_CORNERS).contains(&m) {
            return None;
        }
        ConvexPolygon::from_left_turns(&pts[..m]).ok()
    }
}

/// The corners of the part of the polygon `pts` inside `e`, into `out`,
/// and how many; `None` when every corner is inside (nothing to do: the
/// seed's "clipping by the previous edges may leave no corners outside").
fn clip_corners(pts: &[Vec2], e: HalfPlane, out: &mut [Vec2; 2 * MAX_CORNERS]) -> Option<usize> {
    let n = pts.len();
    let mut d = [0.0; 2 * MAX_CORNERS];
    let mut any_out = false;
    for (di, &p) in d.iter_mut().zip(pts) {
        *di = e.outside_distance(p);
        any_out |= *di > 0.0;
    }
    if !any_out {
        return None;
    }
    let mut m = 0;
    for i in 0..n {
        let j = (i + 1) % n;
        let (p, q, dp, dq) = (pts[i], pts[j], d[i], d[j]);
        if dp <= 0.0 && m < out.len() {
            out[m] = p;
            m += 1;
        }
        if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) && m < out.len() {
            // The seed's `intersection(between:and:distance1:distance2:)`.
            let t = dp / (dp - dq);
            out[m] = p.lerp(q, t);
            m += 1;
        }
    }
    Some(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sq(x0: f64, z0: f64, x1: f64, z1: f64) -> ConvexPolygon {
        ConvexPolygon::new(&[Vec2::new(x0, z0), Vec2::new(x1, z0), Vec2::new(x1, z1), Vec2::new(x0, z1)]).unwrap()
    }

    #[test]
    fn rejects_clockwise_input() {
        let cw = [Vec2::new(0.0, 0.0), Vec2::new(0.0, 1.0), Vec2::new(1.0, 1.0), Vec2::new(1.0, 0.0)];
        assert!(matches!(ConvexPolygon::new(&cw), Err(PolygonError::NotConvex { .. })));
    }

    #[test]
    fn rejects_duplicates_collinear_and_too_few() {
        let p = Vec2::new(0.0, 0.0);
        assert_eq!(ConvexPolygon::new(&[p, p]), Err(PolygonError::TooFewCorners));
        let dup = [p, Vec2::new(1.0, 0.0), Vec2::new(1.0, 0.0), Vec2::new(0.0, 1.0)];
        assert_eq!(ConvexPolygon::new(&dup), Err(PolygonError::DuplicateCorner { index: 2 }));
        let line = [p, Vec2::new(1.0, 1.0), Vec2::new(2.0, 2.0)];
        assert!(ConvexPolygon::new(&line).is_err());
        let nan = [p, Vec2::new(f64::NAN, 0.0), Vec2::new(0.0, 1.0)];
        assert_eq!(ConvexPolygon::new(&nan), Err(PolygonError::NonFinite { index: 1 }));
    }

    #[test]
    fn rejects_a_pentagram() {
        let star: Vec<Vec2> = (0..5)
            .map(|k| {
                let a = core::f64::consts::TAU * (2 * k) as f64 / 5.0;
                Vec2::new(libm::cos(a), libm::sin(a))
            })
            .collect();
        assert!(ConvexPolygon::new(&star).is_err());
    }

    #[test]
    fn difference_of_squares_tiles_the_rest() {
        let a = sq(0.0, 0.0, 2.0, 2.0);
        let b = sq(1.0, 1.0, 3.0, 3.0);
        let mut out = Vec::new();
        a.difference_into(&b, &mut out);
        let area: f64 = out.iter().map(ConvexPolygon::area).sum();
        assert!((area - 3.0).abs() < 1e-15, "{area}");
        let mut none = Vec::new();
        sq(1.5, 1.5, 2.0, 2.0).difference_into(&b, &mut none);
        assert!(none.is_empty(), "{none:?}");
    }

    #[test]
    fn area_and_centroid_of_a_rectangle() {
        let r = sq(1.0, 2.0, 4.0, 4.0);
        assert_eq!(r.area(), 6.0);
        assert_eq!(r.centroid(), Vec2::new(2.5, 3.0));
    }
}
