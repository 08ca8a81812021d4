//! Convex polygon intersection: one named test per case (after geo's
//! `convex_hull/test.rs`).

#![allow(clippy::unwrap_used, clippy::expect_used)]

use messypile::polygon::{ConvexPolygon, PolygonError};
use messypile::{Pose2, Vec2};

fn rect(x0: f64, z0: f64, x1: f64, z1: f64) -> ConvexPolygon {
    ConvexPolygon::new(&[Vec2::new(x0, z0), Vec2::new(x1, z0), Vec2::new(x1, z1), Vec2::new(x0, z1)]).unwrap()
}

fn assert_inside_both(out: &ConvexPolygon, a: &ConvexPolygon, b: &ConvexPolygon) {
    for &p in out.corners() {
        assert!(a.contains(p, 1e-12), "{p:?} outside a");
        assert!(b.contains(p, 1e-12), "{p:?} outside b");
    }
}

#[test]
fn disjoint() {
    let a = rect(0.0, 0.0, 1.0, 1.0);
    let b = rect(2.0, 0.0, 3.0, 1.0);
    assert_eq!(a.intersection(&b), None);
    assert!(!a.overlaps(&b));
}

#[test]
fn one_inside_the_other() {
    let outer = rect(0.0, 0.0, 4.0, 4.0);
    let inner = rect(1.0, 1.0, 2.0, 3.0);
    let out = outer.intersection(&inner).unwrap();
    assert_eq!(out.area(), 2.0);
    assert_eq!(inner.intersection(&outer).unwrap().area(), 2.0);
    // Clipping `inner` by `outer` leaves it untouched, corner for corner.
    assert_eq!(inner.intersection(&outer).unwrap().corners(), inner.corners());
    assert!(outer.overlaps(&inner));
}

#[test]
fn identical() {
    let a = rect(0.0, 0.0, 1.0, 2.0);
    let out = a.intersection(&a).unwrap();
    assert_eq!(out.corners(), a.corners());
}

#[test]
fn sharing_an_edge() {
    let a = rect(0.0, 0.0, 1.0, 1.0);
    let b = rect(1.0, 0.0, 2.0, 1.0);
    assert_eq!(a.intersection(&b), None, "a shared edge has zero area: no support");
    assert!(!a.overlaps(&b));
}

#[test]
fn touching_at_a_corner() {
    let a = rect(0.0, 0.0, 1.0, 1.0);
    let b = rect(1.0, 1.0, 2.0, 2.0);
    assert_eq!(a.intersection(&b), None);
    assert!(!a.overlaps(&b));
}

#[test]
fn overlapping_at_an_angle() {
    // A unit square and the same square turned 45° about its centre: the
    // intersection is a regular octagon of area 2(√2 - 1).
    let a = ConvexPolygon::rectangle(Vec2::new(-0.5, -0.5), Vec2::new(0.5, 0.5), Pose2::new(0.0, 0.0, 0.0)).unwrap();
    let b = ConvexPolygon::rectangle(
        Vec2::new(-0.5, -0.5),
        Vec2::new(0.5, 0.5),
        Pose2::new(0.0, 0.0, core::f64::consts::FRAC_PI_4),
    )
    .unwrap();
    let out = a.intersection(&b).unwrap();
    assert_eq!(out.len(), 8);
    let want = 2.0 * (2f64.sqrt() - 1.0);
    assert!((out.area() - want).abs() < 1e-15, "{} vs {want}", out.area());
    assert_inside_both(&out, &a, &b);
}

#[test]
fn clockwise_input_is_rejected_counter_clockwise_accepted() {
    let ccw = [Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.0), Vec2::new(1.0, 1.0), Vec2::new(0.0, 1.0)];
    let mut cw = ccw;
    cw.reverse();
    assert!(ConvexPolygon::new(&ccw).is_ok());
    assert!(matches!(ConvexPolygon::new(&cw), Err(PolygonError::NotConvex { .. })));
}

#[test]
fn near_degenerate_sliver() {
    // b overlaps a by 1e-12 m along one edge: a valid, thin intersection.
    let a = rect(0.0, 0.0, 1.0, 1.0);
    let x0 = 1.0 - 1e-12;
    let b = rect(x0, 0.25, 2.0, 0.75);
    let out = a.intersection(&b).unwrap();
    // The exact width is 1 - x0 (x0 is 1 - 1e-12 rounded): area 0.5 (1 - x0).
    let want = 0.5 * (1.0 - x0);
    assert!((out.area() - want).abs() < 1e-13 * want, "{} vs {want}", out.area());
    assert_inside_both(&out, &a, &b);
    // Turned by a hair, the sliver becomes a triangle-ish shape, still inside.
    let c =
        ConvexPolygon::rectangle(Vec2::new(0.0, 0.0), Vec2::new(1.0, 1.0), Pose2::new(1.0 - 1e-9, 0.2, 1e-9)).unwrap();
    if let Some(out) = a.intersection(&c) {
        assert_inside_both(&out, &a, &c);
        assert!(out.area() < 1e-8);
    }
}

#[test]
fn two_quads_never_exceed_eight_corners() {
    for k in 0..90 {
        let yaw = (k as f64).to_radians();
        let a =
            ConvexPolygon::rectangle(Vec2::new(-1.0, -0.3), Vec2::new(1.0, 0.3), Pose2::new(0.0, 0.0, 0.0)).unwrap();
        let b = ConvexPolygon::rectangle(Vec2::new(-0.9, -0.35), Vec2::new(0.9, 0.35), Pose2::new(0.05, 0.01, yaw))
            .unwrap();
        let out = a.intersection(&b).unwrap();
        assert!(out.len() <= 8, "{} corners at {k}°", out.len());
        assert_inside_both(&out, &a, &b);
    }
}

/// `ConvexPolygon::hull` (allocation-free) against the hull by indices
/// made a polygon with every check: the same corners, or both errors.
fn hull_agrees(points: &[Vec2]) -> Result<ConvexPolygon, PolygonError> {
    let by_index: Vec<Vec2> = messypile::polygon::convex_hull_indices(points).into_iter().map(|i| points[i]).collect();
    let hull = ConvexPolygon::hull(points);
    assert_eq!(hull, ConvexPolygon::new(&by_index), "{points:?}");
    hull
}

#[test]
fn hull_of_a_box_shadow_is_its_six_outer_corners() {
    // Two offset squares: a tilted box's top and bottom seen from above.
    let mut pts: Vec<Vec2> = rect(0.0, 0.0, 1.0, 1.0).corners().to_vec();
    pts.extend(rect(0.2, 0.1, 1.2, 1.1).corners());
    let h = hull_agrees(&pts).unwrap();
    assert_eq!(h.len(), 6);
    // The square swept by the offset (0.2, 0.1): 1 + 0.2 + 0.1.
    assert!((h.area() - 1.3).abs() < 1e-12, "{}", h.area());
}

#[test]
fn hull_of_duplicated_points() {
    let sq = rect(0.0, 0.0, 1.0, 1.0);
    let pts: Vec<Vec2> = sq.corners().iter().chain(sq.corners()).copied().collect();
    assert_eq!(
        hull_agrees(&pts).unwrap().corners(),
        &[Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.0), Vec2::new(1.0, 1.0), Vec2::new(0.0, 1.0)]
    );
}

#[test]
fn hull_drops_collinear_points() {
    let pts = [Vec2::new(0.0, 0.0), Vec2::new(0.5, 0.0), Vec2::new(1.0, 0.0), Vec2::new(1.0, 1.0), Vec2::new(0.0, 1.0)];
    assert_eq!(hull_agrees(&pts).unwrap().len(), 4);
}

#[test]
fn hull_of_clockwise_and_counter_clockwise_input_is_the_same() {
    let ccw = [Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.0), Vec2::new(1.0, 1.0), Vec2::new(0.0, 1.0)];
    let mut cw = ccw;
    cw.reverse();
    assert_eq!(hull_agrees(&ccw).unwrap(), hull_agrees(&cw).unwrap());
}

#[test]
fn hull_of_degenerate_sets_is_an_error() {
    let p = Vec2::new(0.3, 0.4);
    assert_eq!(hull_agrees(&[p, p, p]), Err(PolygonError::TooFewCorners));
    let line = [Vec2::new(0.0, 0.0), Vec2::new(1.0, 1.0), Vec2::new(2.0, 2.0), Vec2::new(0.5, 0.5)];
    assert_eq!(hull_agrees(&line), Err(PolygonError::TooFewCorners));
    let nan = [Vec2::new(f64::NAN, 0.0), Vec2::new(1.0, 0.0), Vec2::new(0.0, 1.0), Vec2::new(1.0, 1.0)];
    assert_eq!(hull_agrees(&nan).unwrap().len(), 3, "a non-finite point is left out");
    let many = [Vec2::new(0.0, 0.0); 17];
    assert_eq!(ConvexPolygon::hull(&many), Err(PolygonError::TooManyCorners));
}

proptest::proptest! {
    #[test]
    fn hull_matches_the_hull_by_indices(pts in proptest::collection::vec((-3i32..4, -3i32..4), 0..16)) {
        // A small integer grid: many duplicates and collinear triples.
        let pts: Vec<Vec2> = pts.into_iter().map(|(x, z)| Vec2::new(f64::from(x) * 0.25, f64::from(z) * 0.5)).collect();
        let _ = hull_agrees(&pts);
    }
}
