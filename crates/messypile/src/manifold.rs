//! The contact manifold of two boxes across a separating axis: where the
//! near feature of one (a corner, an edge or a face) meets the near
//! feature of the other, seen along the axis.
//!
//! Mode believable's side contacts ([`crate::believable`], module doc,
//! Side contacts) hold a box against the side of another along their
//! exact separating axis. Until session 25 their rows paired every near
//! corner of the one with every near corner of the other, "this corner
//! beyond that one along the axis": a correct non-penetration constraint,
//! but its multiplier pushed the upper box at its own corner and the lower
//! box at a different corner, so a die whose face leaned on another box's
//! top edge was held up at its face's four corners, as if the edge were a
//! wall as large as its face. The LP balanced it there, and the exact
//! check, which sees a line contact along the edge, found it could not
//! stand (the report's thick piles of 52, session 24: 7 of the 11 items out
//! of equilibrium and listed unbalanced leaned so: k = 8, 13, 16, 21, 35).
//!
//! Here a feature is the convex hull, in the plane perpendicular to the
//! axis, of a box's corners near its extreme along the axis: a point, a
//! segment or a polygon. The manifold is the intersection of the two
//! hulls: its vertices are the vertices of each inside the other and the
//! crossings of their edges (Ericson, *Real-Time Collision Detection*,
//! 2005, §5.1.9's clipping of the incident face against the reference
//! face, in its 2D form). At each vertex the two material points over it,
//! one of each box, lie on one line along the axis, so a force there pushes
//! both boxes at the same place. Where the hulls miss each other (boxes
//! close across the axis but offset beside it), the nearest points of the
//! two stand in: a single pair of points, offset by their distance.

use crate::geom::{Vec2, Vec3};
use crate::polygon::hull_into;

/// A point of the plane within this of a feature counts as on it, metres
/// (the base length, [`crate::tolerance::LINEAR_SLOP_M`]): a force placed
/// that far outside a feature has that much lever arm too many, a
/// millionth of a die's half-side per micrometre.
pub const ON_FEATURE_M: f64 = crate::tolerance::LINEAR_SLOP_M;

/// Two manifold vertices closer than this are one, metres (as
/// [`crate::rows::MERGE_DISTANCE_M`]: nearly coincident rows only make
/// the LP degenerate).
pub const MERGE_M: f64 = 1e-7;

/// Most vertices of a manifold: two convex quadrilaterals meet in at most
/// eight corners.
pub const MAX_VERTICES: usize = 8;

/// One box's near feature: the hull of its corners near its extreme along
/// the axis, in the plane perpendicular to it, counter-clockwise.
#[derive(Clone, Copy, Debug)]
pub struct NearFeature {
    /// Hull vertices in the plane, counter-clockwise (1 to 8).
    plane: [Vec2; 8],
    /// Their corners' indices (`Box3::corners` order).
    corner: [usize; 8],
    len: usize,
}

/// A point of a feature: the corners it is made of, with weights that sum
/// to 1 (the material point is the same combination of their positions).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FeaturePoint {
    /// Corner indices (`Box3::corners` order); the first `len` are used.
    pub corners: [usize; 3],
    /// Their weights.
    pub weights: [f64; 3],
    /// How many are used (1 to 3).
    pub len: usize,
}

impl FeaturePoint {
    /// Box corner `c` alone.
    fn corner(c: usize) -> Self {
        Self { corners: [c, 0, 0], weights: [1.0, 0.0, 0.0], len: 1 }
    }

    /// The same combination of `values` (one per box corner).
    #[must_use]
    pub fn combine(&self, values: &[Vec3; 8]) -> Vec3 {
        let mut p = Vec3::ZERO;
        for k in 0..self.len {
            p += values[self.corners[k]] * self.weights[k];
        }
        p
    }
}

/// One vertex of a manifold: the point of each feature over it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ManifoldPoint {
    /// On the first feature (of the box the axis points to).
    pub upper: FeaturePoint,
    /// On the second (of the box the axis points from).
    pub lower: FeaturePoint,
}

impl NearFeature {
    /// The hull of the corners `chosen` (indices into `plane`, the eight
    /// corners projected on the plane), or `None` when none is chosen.
    #[must_use]
    pub fn new(plane: &[Vec2; 8], chosen: &[usize]) -> Option<Self> {
        let mut pts = [Vec2::ZERO; 8];
        let n = chosen.len().min(8);
        for (p, &c) in pts.iter_mut().zip(&chosen[..n]) {
            *p = plane[c];
        }
        let (mut idx, mut hull) = ([0usize; 8], [0usize; 16]);
        let len = hull_into(&pts[..n], &mut idx, &mut hull);
        if len == 0 {
            return None;
        }
        let mut f = NearFeature { plane: [Vec2::ZERO; 8], corner: [0; 8], len };
        for k in 0..len {
            f.plane[k] = pts[hull[k]];
            f.corner[k] = chosen[hull[k]];
        }
        Some(f)
    }

    fn vertices(&self) -> &[Vec2] {
        &self.plane[..self.len]
    }

    /// The edges as pairs of vertex positions (a segment has one, a point
    /// none).
    fn edges(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        let n = self.len;
        let count = match n {
            0 | 1 => 0,
            2 => 1,
            _ => n,
        };
        (0..count).map(move |k| (k, (k + 1) % n))
    }

    /// The feature's point nearest to `q`, as a feature point.
    #[must_use]
    pub fn nearest(&self, q: Vec2) -> (Vec2, FeaturePoint) {
        let v = self.vertices();
        if v.len() >= 3 && self.contains(q) {
            return (q, self.interpolate(q));
        }
        let mut best = (v[0], FeaturePoint::corner(self.corner[0]), (q - v[0]).length_squared());
        for (a, b) in self.edges() {
            let (p, t) = nearest_on_segment(v[a], v[b], q);
            let d = (q - p).length_squared();
            if d < best.2 {
                let fp =
                    FeaturePoint { corners: [self.corner[a], self.corner[b], 0], weights: [1.0 - t, t, 0.0], len: 2 };
                best = (p, fp, d);
            }
        }
        (best.0, best.1)
    }

    /// Whether `q` lies within [`ON_FEATURE_M`] of the feature.
    fn touches(&self, q: Vec2) -> bool {
        // Inside a polygon: no need for the point's weights.
        if self.len >= 3 && self.contains(q) {
            return true;
        }
        let (p, _) = self.nearest(q);
        (q - p).length_squared() <= ON_FEATURE_M * ON_FEATURE_M
    }

    /// Whether a polygon feature holds `q` (inside or on its boundary).
    fn contains(&self, q: Vec2) -> bool {
        let v = self.vertices();
        (0..v.len()).all(|k| (v[(k + 1) % v.len()] - v[k]).cross(q - v[k]) >= 0.0)
    }

    /// `q` (inside a polygon feature, or within [`ON_FEATURE_M`] of it) as
    /// a combination of three of its vertices: the fan triangle from the
    /// first vertex whose smallest barycentric weight is largest, so a point
    /// on the boundary or just past it uses the triangle it is nearest to.
    fn interpolate(&self, q: Vec2) -> FeaturePoint {
        let v = self.vertices();
        let mut best: Option<(f64, FeaturePoint)> = None;
        for k in 1..v.len() - 1 {
            let (a, b, c) = (v[0], v[k], v[k + 1]);
            let area = (b - a).cross(c - a);
            if !(area > 0.0) {
                continue;
            }
            let wb = (q - a).cross(c - a) / area;
            let wc = (b - a).cross(q - a) / area;
            let wa = 1.0 - wb - wc;
            let worst = wa.min(wb).min(wc);
            if best.as_ref().is_none_or(|(w, _)| worst > *w) {
                let fp = FeaturePoint {
                    corners: [self.corner[0], self.corner[k], self.corner[k + 1]],
                    weights: [wa, wb, wc],
                    len: 3,
                };
                best = Some((worst, fp));
            }
        }
        best.map_or_else(|| self.nearest_vertex(q), |(_, fp)| fp)
    }

    fn nearest_vertex(&self, q: Vec2) -> FeaturePoint {
        let v = self.vertices();
        let k = (0..v.len()).min_by(|&a, &b| (q - v[a]).length_squared().total_cmp(&(q - v[b]).length_squared()));
        FeaturePoint::corner(self.corner[k.unwrap_or(0)])
    }

    /// The point of the feature over `q`, which lies on it or within
    /// [`ON_FEATURE_M`] of it.
    fn point_at(&self, q: Vec2) -> FeaturePoint {
        if self.len >= 3 {
            self.interpolate(q)
        } else {
            self.nearest(q).1
        }
    }
}

/// The point of segment `ab` nearest to `q`, and its parameter.
pub(crate) fn nearest_on_segment(a: Vec2, b: Vec2, q: Vec2) -> (Vec2, f64) {
    let d = b - a;
    let l2 = d.length_squared();
    let t = if l2 > 0.0 { ((q - a).dot(d) / l2).clamp(0.0, 1.0) } else { 0.0 };
    (a + d * t, t)
}

/// Where segments `ab` and `cd` cross properly (not parallel), with both
/// parameters in `[0, 1]`.
fn crossing(a: Vec2, b: Vec2, c: Vec2, d: Vec2) -> Option<Vec2> {
    let (r, s) = (b - a, d - c);
    let den = r.cross(s);
    // Parallel (or nearly): their overlap is found by the vertex tests.
    if !(den.abs() > 1e-12 * r.length() * s.length()) {
        return None;
    }
    let t = (c - a).cross(s) / den;
    let u = (c - a).cross(r) / den;
    ((0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u)).then(|| a + r * t)
}

/// The manifold of `upper` over `lower`: up to [`MAX_VERTICES`] points,
/// the hull of the two features' intersection (vertices of each on the
/// other, crossings of their edges), in the order found, duplicates
/// merged; where they do not meet, the one pair of nearest points.
/// Returns how many of `out` were written.
pub fn manifold(upper: &NearFeature, lower: &NearFeature, out: &mut [ManifoldPoint; MAX_VERTICES]) -> usize {
    let mut pts = [Vec2::ZERO; 3 * MAX_VERTICES + 16];
    let mut n = 0;
    let mut push = |p: Vec2, n: &mut usize| {
        if *n < pts.len() && !pts[..*n].iter().any(|&q| (q - p).length_squared() < MERGE_M * MERGE_M) {
            pts[*n] = p;
            *n += 1;
        }
    };
    for &v in upper.vertices() {
        if lower.touches(v) {
            push(v, &mut n);
        }
    }
    for &v in lower.vertices() {
        if upper.touches(v) {
            push(v, &mut n);
        }
    }
    let (pu, pl) = (upper.vertices(), lower.vertices());
    for (a, b) in upper.edges() {
        for (c, d) in lower.edges() {
            if let Some(p) = crossing(pu[a], pu[b], pl[c], pl[d]) {
                push(p, &mut n);
            }
        }
    }
    if n == 0 {
        // Apart beside the axis: the nearest pair (the upper feature's
        // point nearest to the lower, found from each side).
        let mut best: Option<(f64, Vec2, Vec2)> = None;
        let mut try_pair = |pu: Vec2, pl: Vec2| {
            let d = (pu - pl).length_squared();
            if best.is_none_or(|(b, _, _)| d < b) {
                best = Some((d, pu, pl));
            }
        };
        for &v in upper.vertices() {
            try_pair(v, lower.nearest(v).0);
        }
        for &v in lower.vertices() {
            try_pair(upper.nearest(v).0, v);
        }
        let Some((_, pu, pl)) = best else { return 0 };
        out[0] = ManifoldPoint { upper: upper.point_at(pu), lower: lower.point_at(pl) };
        return 1;
    }
    // Only the hull's vertices: points inside it add rows the others imply.
    let (mut idx, mut hull) = ([0usize; 3 * MAX_VERTICES + 16], [0usize; 2 * (3 * MAX_VERTICES + 16)]);
    let len = hull_into(&pts[..n], &mut idx, &mut hull);
    let mut written = 0;
    for &h in &hull[..len] {
        if written == MAX_VERTICES {
            break;
        }
        let q = pts[h];
        out[written] = ManifoldPoint { upper: upper.point_at(q), lower: lower.point_at(q) };
        written += 1;
    }
    written
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::polygon::ConvexPolygon;

    fn square(cx: f64, cz: f64, h: f64) -> [Vec2; 8] {
        let mut p = [Vec2::ZERO; 8];
        p[0] = Vec2::new(cx - h, cz - h);
        p[1] = Vec2::new(cx + h, cz - h);
        p[2] = Vec2::new(cx + h, cz + h);
        p[3] = Vec2::new(cx - h, cz + h);
        p
    }

    fn run(u: &NearFeature, l: &NearFeature) -> Vec<ManifoldPoint> {
        let mut out = [ManifoldPoint::default(); MAX_VERTICES];
        let n = manifold(u, l, &mut out);
        out[..n].to_vec()
    }

    fn position(f: &[Vec2; 8], p: &FeaturePoint) -> Vec2 {
        let mut q = Vec2::ZERO;
        for k in 0..p.len {
            q += f[p.corners[k]] * p.weights[k];
        }
        q
    }

    fn assert_same_place(m: &[ManifoldPoint], pu: &[Vec2; 8], pl: &[Vec2; 8]) {
        for p in m {
            let (a, b) = (position(pu, &p.upper), position(pl, &p.lower));
            assert!((a - b).length() < 1e-12, "{a:?} {b:?}");
            assert!((p.upper.weights.iter().take(p.upper.len).sum::<f64>() - 1.0).abs() < 1e-12);
            assert!((p.lower.weights.iter().take(p.lower.len).sum::<f64>() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn a_face_on_a_larger_face_touches_at_its_own_four_corners() {
        let (pu, pl) = (square(0.0, 0.0, 1.0), square(0.0, 0.0, 3.0));
        let (u, l) = (NearFeature::new(&pu, &[0, 1, 2, 3]).unwrap(), NearFeature::new(&pl, &[0, 1, 2, 3]).unwrap());
        let m = run(&u, &l);
        assert_eq!(m.len(), 4);
        for p in &m {
            let q = position(&pu, &p.upper);
            assert!((q.x.abs() - 1.0).abs() < 1e-12 && (q.z.abs() - 1.0).abs() < 1e-12, "{q:?}");
        }
        assert_same_place(&m, &pu, &pl);
    }

    #[test]
    fn a_face_on_an_edge_touches_along_the_edge_inside_the_face() {
        // The edge (lower) spans the face (upper) and runs past it.
        let pu = square(0.0, 0.0, 1.0);
        let mut pl = [Vec2::ZERO; 8];
        pl[4] = Vec2::new(-5.0, 0.25);
        pl[5] = Vec2::new(5.0, 0.25);
        let (u, l) = (NearFeature::new(&pu, &[0, 1, 2, 3]).unwrap(), NearFeature::new(&pl, &[4, 5]).unwrap());
        let m = run(&u, &l);
        assert_eq!(m.len(), 2, "{m:?}");
        for p in &m {
            let q = position(&pu, &p.upper);
            assert!((q.z - 0.25).abs() < 1e-12 && (q.x.abs() - 1.0).abs() < 1e-12, "{q:?}");
        }
        assert_same_place(&m, &pu, &pl);
    }

    #[test]
    fn crossed_edges_touch_at_one_point() {
        let mut pu = [Vec2::ZERO; 8];
        pu[0] = Vec2::new(-1.0, 0.0);
        pu[1] = Vec2::new(1.0, 0.0);
        let mut pl = [Vec2::ZERO; 8];
        pl[2] = Vec2::new(0.5, -1.0);
        pl[3] = Vec2::new(0.5, 1.0);
        let (u, l) = (NearFeature::new(&pu, &[0, 1]).unwrap(), NearFeature::new(&pl, &[2, 3]).unwrap());
        let m = run(&u, &l);
        assert_eq!(m.len(), 1);
        assert!((position(&pu, &m[0].upper) - Vec2::new(0.5, 0.0)).length() < 1e-12);
        assert_same_place(&m, &pu, &pl);
    }

    #[test]
    fn parallel_edges_touch_over_their_overlap() {
        let mut pu = [Vec2::ZERO; 8];
        pu[0] = Vec2::new(0.0, 0.0);
        pu[1] = Vec2::new(2.0, 0.0);
        let mut pl = [Vec2::ZERO; 8];
        pl[0] = Vec2::new(1.0, 0.0);
        pl[1] = Vec2::new(3.0, 0.0);
        let (u, l) = (NearFeature::new(&pu, &[0, 1]).unwrap(), NearFeature::new(&pl, &[0, 1]).unwrap());
        let m = run(&u, &l);
        assert_eq!(m.len(), 2);
        let mut xs: Vec<f64> = m.iter().map(|p| position(&pu, &p.upper).x).collect();
        xs.sort_by(f64::total_cmp);
        assert!((xs[0] - 1.0).abs() < 1e-12 && (xs[1] - 2.0).abs() < 1e-12, "{xs:?}");
        assert_same_place(&m, &pu, &pl);
    }

    #[test]
    fn a_corner_on_a_face_touches_there() {
        let mut pu = [Vec2::ZERO; 8];
        pu[6] = Vec2::new(0.3, -0.2);
        let pl = square(0.0, 0.0, 1.0);
        let (u, l) = (NearFeature::new(&pu, &[6]).unwrap(), NearFeature::new(&pl, &[0, 1, 2, 3]).unwrap());
        let m = run(&u, &l);
        assert_eq!(m.len(), 1);
        assert_eq!(m[0].upper.len, 1);
        assert_same_place(&m, &pu, &pl);
    }

    #[test]
    fn overlapping_rotated_squares_meet_in_an_octagon() {
        let pu = square(0.0, 0.0, 1.0);
        let mut pl = [Vec2::ZERO; 8];
        let r = 2f64.sqrt();
        pl[0] = Vec2::new(r, 0.0);
        pl[1] = Vec2::new(0.0, r);
        pl[2] = Vec2::new(-r, 0.0);
        pl[3] = Vec2::new(0.0, -r);
        let (u, l) = (NearFeature::new(&pu, &[0, 1, 2, 3]).unwrap(), NearFeature::new(&pl, &[0, 1, 2, 3]).unwrap());
        let m = run(&u, &l);
        assert_eq!(m.len(), 8);
        assert_same_place(&m, &pu, &pl);
    }

    #[test]
    fn features_apart_beside_the_axis_give_their_nearest_pair() {
        let pu = square(0.0, 0.0, 1.0);
        let pl = square(5.0, 0.0, 1.0);
        let (u, l) = (NearFeature::new(&pu, &[0, 1, 2, 3]).unwrap(), NearFeature::new(&pl, &[0, 1, 2, 3]).unwrap());
        let m = run(&u, &l);
        assert_eq!(m.len(), 1);
        let (a, b) = (position(&pu, &m[0].upper), position(&pl, &m[0].lower));
        assert!((a.x - 1.0).abs() < 1e-12 && (b.x - 4.0).abs() < 1e-12, "{a:?} {b:?}");
    }

    fn rectangle((cx, cz, w, h, angle): (f64, f64, f64, f64, f64)) -> [Vec2; 8] {
        // A rotation by a rational parametrisation (no trigonometry).
        let t = angle;
        let (c, s) = ((1.0 - t * t) / (1.0 + t * t), 2.0 * t / (1.0 + t * t));
        let mut p = [Vec2::ZERO; 8];
        for (k, (dx, dz)) in [(-w, -h), (w, -h), (w, h), (-w, h)].into_iter().enumerate() {
            p[k] = Vec2::new(cx + c * dx - s * dz, cz + s * dx + c * dz);
        }
        p
    }

    fn distance_to(f: &NearFeature, q: Vec2) -> f64 {
        (f.nearest(q).0 - q).length()
    }

    fn shape() -> impl Strategy<Value = (f64, f64, f64, f64, f64)> {
        (-2.0..2.0f64, -2.0..2.0f64, 0.05..1.5f64, 0.05..1.5f64, -3.0..3.0f64)
    }

    use proptest::prelude::*;

    proptest! {
        /// Every manifold point is a point of both features; where they
        /// meet, the two points over it coincide; where they do not, the
        /// one pair is no farther apart than the features' vertices are
        /// from each other; and two faces' manifold spans their
        /// intersection's area (`ConvexPolygon::intersection`).
        #[test]
        fn manifold_points_lie_on_both_features(a in shape(), b in shape(), ka in 0usize..3, kb in 0usize..3) {
            let (pu, pl) = (rectangle(a), rectangle(b));
            let pick = [&[0usize][..], &[0, 1][..], &[0, 1, 2, 3][..]];
            let (u, l) = (NearFeature::new(&pu, pick[ka]).unwrap(), NearFeature::new(&pl, pick[kb]).unwrap());
            let m = run(&u, &l);
            prop_assert!(!m.is_empty() && m.len() <= MAX_VERTICES);
            let meet = m.iter().all(|p| (position(&pu, &p.upper) - position(&pl, &p.lower)).length() < 1e-9);
            for p in &m {
                let (qu, ql) = (position(&pu, &p.upper), position(&pl, &p.lower));
                prop_assert!(distance_to(&u, qu) <= 2.0 * ON_FEATURE_M, "{qu:?} off the upper feature");
                prop_assert!(distance_to(&l, ql) <= 2.0 * ON_FEATURE_M, "{ql:?} off the lower feature");
            }
            if !meet {
                prop_assert_eq!(m.len(), 1);
                let gap = (position(&pu, &m[0].upper) - position(&pl, &m[0].lower)).length();
                prop_assert!(gap > ON_FEATURE_M, "apart by {gap} yet not meeting");
                for &v in u.vertices() {
                    prop_assert!(distance_to(&l, v) >= gap - 1e-12);
                }
                for &v in l.vertices() {
                    prop_assert!(distance_to(&u, v) >= gap - 1e-12);
                }
            }
            if ka == 2 && kb == 2 {
                let (qa, qb) = (ConvexPolygon::new(&pu[..4]).unwrap(), ConvexPolygon::new(&pl[..4]).unwrap());
                let inter = qa.intersection(&qb).map_or(0.0, |p| p.area());
                let pts: Vec<Vec2> = m.iter().map(|p| position(&pu, &p.upper)).collect();
                let hull = if pts.len() >= 3 { ConvexPolygon::hull(&pts).map_or(0.0, |p| p.area()) } else { 0.0 };
                prop_assert!((hull - inter).abs() <= 1e-9 * (1.0 + inter), "manifold area {hull}, intersection {inter}");
            }
        }
    }

    #[test]
    fn repeated_corners_make_one_point() {
        let mut pu = [Vec2::ZERO; 8];
        pu[0] = Vec2::new(0.1, 0.1);
        pu[1] = Vec2::new(0.1, 0.1);
        let pl = square(0.0, 0.0, 1.0);
        let (u, l) = (NearFeature::new(&pu, &[0, 1]).unwrap(), NearFeature::new(&pl, &[0, 1, 2, 3]).unwrap());
        assert_eq!(run(&u, &l).len(), 1);
    }
}
