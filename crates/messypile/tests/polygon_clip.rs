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
