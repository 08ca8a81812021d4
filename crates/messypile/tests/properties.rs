//! Property tests of invariants on random inputs (proptest).

#![allow(clippy::unwrap_used, clippy::expect_used)]

use messypile::layout::seed_support_hull;
use messypile::polygon::ConvexPolygon;
use messypile::tolerance::SEED_ABOVE_PLANE_M;
use messypile::{layout, Config, Family, Mode, Pose2, Support, Vec2};
use proptest::prelude::*;

fn rectangle() -> impl Strategy<Value = ConvexPolygon> {
    (-0.1f64..0.1, -0.1f64..0.1, -4.0f64..4.0, 0.001f64..0.1, 0.001f64..0.1).prop_map(|(x, z, yaw, w, d)| {
        ConvexPolygon::rectangle(Vec2::new(-0.5 * w, -0.5 * d), Vec2::new(0.5 * w, 0.5 * d), Pose2::new(x, z, yaw))
            .unwrap()
    })
}

fn family() -> impl Strategy<Value = Family> {
    prop::sample::select(Family::ALL.to_vec())
}

/// Barycentric coordinates of `p` in triangle `(a, b, c)`.
fn barycentric(a: Vec2, b: Vec2, c: Vec2, p: Vec2) -> [f64; 3] {
    let area = (b - a).cross(c - a);
    [(b - p).cross(c - p) / area, (c - p).cross(a - p) / area, (a - p).cross(b - p) / area]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn clipped_polygon_lies_inside_both_inputs(a in rectangle(), b in rectangle()) {
        if let Some(out) = a.intersection(&b) {
            for &p in out.corners() {
                prop_assert!(a.contains(p, 1e-15), "{:?} outside a", p);
                prop_assert!(b.contains(p, 1e-15), "{:?} outside b", p);
            }
            prop_assert!(out.area() <= a.area().min(b.area()) * (1.0 + 1e-12));
            prop_assert!(a.overlaps(&b));
        }
    }

    #[test]
    fn intersection_is_symmetric_in_area(a in rectangle(), b in rectangle()) {
        let ab = a.intersection(&b).map_or(0.0, |p| p.area());
        let ba = b.intersection(&a).map_or(0.0, |p| p.area());
        prop_assert!((ab - ba).abs() <= 1e-12 * a.area().max(b.area()), "{} vs {}", ab, ba);
    }

    #[test]
    fn support_plane_is_an_upper_hull_face_over_the_centre(f in family(), n in 2usize..40, seed in 0u64..1_000_000) {
        let items = f.generate(n, seed);
        let out = layout(items.clone(), &Config::with_mode(Mode::Seed)).unwrap();
        let poses: Vec<_> = out.poses().collect();
        for (i, r) in out.items.iter().enumerate() {
            let Some(h) = seed_support_hull(&items, &poses, i) else { continue };
            prop_assert!(r.search.unwrap().converged, "item {}: {:?}", i, r.search);
            let Support::Plane { plane, points } = r.search.unwrap().support else {
                // The table: every point is at or below it.
                prop_assert!(h.points().iter().all(|p| p.y <= 0.0));
                continue;
            };
            // On or above every candidate point.
            for &p in h.points() {
                prop_assert!(plane.distance(p) <= SEED_ABOVE_PLANE_M, "item {}: point {:?} {} above", i, p, plane.distance(p));
            }
            // Through three of them.
            for p in points {
                prop_assert!(h.points().contains(&p), "item {}: {:?} is not a candidate", i, p);
                prop_assert!(plane.distance(p).abs() <= 1e-12, "item {}: {}", i, plane.distance(p));
            }
            // Its triangle contains the centre.
            let bc = barycentric(points[0].xz(), points[1].xz(), points[2].xz(), r.center_of_mass);
            prop_assert!(bc.iter().all(|&w| w >= -1e-9), "item {}: barycentric {:?}", i, bc);
        }
    }

    #[test]
    fn every_pose_is_finite_with_a_unit_quaternion(f in family(), n in 1usize..60, seed in 0u64..1_000_000) {
        let out = layout(f.generate(n, seed), &Config::with_mode(Mode::Seed)).unwrap();
        for (i, r) in out.items.iter().enumerate() {
            prop_assert!(r.pose.is_finite(), "item {}: {:?}", i, r.pose);
            prop_assert!(r.pose.rotation.unit_error().abs() <= 1e-14, "item {}: {}", i, r.pose.rotation.unit_error());
            prop_assert!(r.pose.position.y > 0.0, "item {} below the table", i);
        }
    }
}
