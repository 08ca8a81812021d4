//! Mode `seed`: support planes and layouts of small scenes, each number
//! computed by hand.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use messypile::layout::seed_support_hull;
use messypile::support::{find_support_plane, Support};
use messypile::{layout, poker_card_box, Config, Family, Item, Layout, Mode, Pose2, Vec2, Vec3};

const T: f64 = 0.0003; // card thickness
const HALF_T: f64 = 0.00015;

fn card(id: &str, x: f64, z: f64, yaw: f64) -> Item {
    Item::new(id, Pose2::new(x, z, yaw), poker_card_box())
}

fn seed(items: Vec<Item>) -> Layout {
    layout(items, &Config::with_mode(Mode::Seed)).unwrap()
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn flat_on_the_table() {
    let out = seed(vec![card("a", 0.1, -0.2, 0.7)]);
    let p = out.items[0].pose;
    assert_eq!(p.position, Vec3::new(0.1, HALF_T, -0.2));
    assert_eq!(p.tilt(), 0.0);
    assert_eq!(out.items[0].search.unwrap().support, Support::Table);
}

#[test]
fn one_card_over_another_is_flat_at_one_thickness() {
    let out = seed(vec![card("a", 0.0, 0.0, 0.2), card("b", 0.0, 0.0, 0.2)]);
    let p = out.items[1].pose;
    assert!(close(p.position.y, T + HALF_T, 1e-15), "{}", p.position.y);
    assert!(p.tilt() < 1e-12, "tilt {}", p.tilt());
}

#[test]
fn card_leaning_off_an_edge_onto_the_table() {
    // a spans x ∈ [-31.5, 31.5] mm; b spans [18.5, 81.5] mm. b rests on a's
    // top edge at x = 31.5 mm (height T) and on the table at its own far edge
    // x = 81.5 mm: lever arm 50 mm, tilt atan(T / 0.05).
    let out = seed(vec![card("a", 0.0, 0.0, 0.0), card("b", 0.05, 0.0, 0.0)]);
    let p = out.items[1].pose;
    let slope = T / 0.05;
    let want_tilt = libm::atan(slope);
    assert!(close(p.tilt(), want_tilt, 1e-12), "tilt {} vs {want_tilt}", p.tilt());
    // The plane's height at b's origin, then the origin lifted HALF_T along
    // the normal (sin, cos of the tilt, leaning toward -X... the normal
    // points toward +X since the plane falls toward +X).
    let h = T * (0.0815 - 0.05) / 0.05;
    let (s, c) = (libm::sin(want_tilt), libm::cos(want_tilt));
    assert!(close(p.position.x, 0.05 + s * HALF_T, 1e-15), "{}", p.position.x);
    assert!(close(p.position.y, h + c * HALF_T, 1e-15), "{}", p.position.y);
    assert!(close(p.position.z, 0.0, 1e-15));
    // The card's bottom face touches a's top edge and the table.
    let bottom_far = p.transform_point(Vec3::new(0.0315, -HALF_T, 0.0));
    // Within 4 nm: the flat footprint is 1.8e-5 longer than its tilted
    // projection, the seed's documented small-tilt approximation.
    assert!(close(bottom_far.y, 0.0, 4e-9), "{bottom_far:?}");
}

#[test]
fn card_bridging_two_cards_lies_flat_on_both() {
    let out = seed(vec![card("a", -0.05, 0.0, 0.0), card("b", 0.05, 0.0, 0.0), card("c", 0.0, 0.0, 0.0)]);
    assert_eq!(out.items[1].pose.position.y, HALF_T, "a and b do not overlap");
    let p = out.items[2].pose;
    assert!(close(p.position.y, T + HALF_T, 1e-15), "{}", p.position.y);
    assert!(p.tilt() < 1e-12);
}

#[test]
fn card_on_a_tilted_card_takes_its_tilt() {
    // b leans on a as above; c is dropped exactly on b. c's support is b's
    // top plane: the same tilt, and one thickness higher along the vertical
    // by T / cos(tilt).
    let out = seed(vec![card("a", 0.0, 0.0, 0.0), card("b", 0.05, 0.0, 0.0), card("c", 0.05, 0.0, 0.0)]);
    let (b, c) = (out.items[1].pose, out.items[2].pose);
    assert!(close(c.tilt(), b.tilt(), 1e-12), "{} vs {}", c.tilt(), b.tilt());
    let d = c.position - b.position;
    assert!(close(d.x, 0.0, 1e-15) && close(d.z, 0.0, 1e-15), "{d:?}");
    assert!(close(d.y, T / libm::cos(b.tilt()), 1e-15), "{}", d.y);
}

#[test]
fn tall_aligned_stack_all_points_coplanar() {
    // Every candidate point of card k lies on one plane per earlier card, all
    // horizontal; the centre is on both footprint diagonals.
    let n = 40;
    let out = seed((0..n).map(|i| card(&format!("c{i}"), 0.01, 0.02, 0.4)).collect());
    for (k, r) in out.items.iter().enumerate() {
        assert!(close(r.pose.position.y, k as f64 * T + HALF_T, 1e-15), "card {k}: {}", r.pose.position.y);
        assert!(r.pose.tilt() < 1e-12, "card {k} tilted {}", r.pose.tilt());
        assert!(r.search.unwrap().converged);
    }
}

#[test]
fn five_card_staircase_heights_by_hand() {
    // Cards stepped 10 mm along +X. Card k rests on card k-1's top edge
    // region: flat on earlier cards wherever its centre is covered. Card 1's
    // centre (x = 10 mm) lies over card 0 (which spans to 31.5 mm), and its
    // far edge hangs past card 0: the upper hull over its centre is card 0's
    // top (height T) out to x = 31.5 mm, then a slope to the table at
    // x = 41.5 mm. Its centre is on the flat part: flat at height T.
    let out = seed((0..5).map(|k| card(&format!("s{k}"), 0.01 * k as f64, 0.0, 0.0)).collect());
    let y: Vec<f64> = out.items.iter().map(|r| r.pose.position.y).collect();
    assert!(close(y[1], T + HALF_T, 1e-15), "{y:?}");
    for k in 1..5 {
        assert!(out.items[k].pose.tilt() < 1e-12, "card {k}: {}", out.items[k].pose.tilt());
        assert!(close(y[k], k as f64 * T + HALF_T, 1e-15), "card {k}: {y:?}");
    }
}

#[test]
fn centre_exactly_on_a_boundary_edge() {
    let boundary = [Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.0), Vec2::new(1.0, 1.0), Vec2::new(0.0, 1.0)];
    let mut points: Vec<Vec3> = boundary.iter().map(|c| c.with_y(0.0)).collect();
    points.push(Vec3::new(0.5, 1.0, 0.5));
    let c = Vec2::new(0.5, 0.0); // on the edge z = 0
    let s = find_support_plane(&boundary, &points, c);
    assert!(s.converged);
    let plane = s.support.plane();
    assert!(close(plane.height_at(c), 0.0, 1e-15), "{}", plane.height_at(c));
    for &p in &points {
        assert!(plane.distance(p) <= 1e-12, "{p:?} above the plane");
    }
}

#[test]
fn topmost_card_centre_on_the_hull_diagonal_terminates() {
    // Regression for the literal descent's endless alternation: a quarter of
    // random 52-card piles hit it. Scan many deals and demand every search
    // converged within its bound and ended under no point.
    let mut searched = 0;
    for s in 0..40 {
        let items = Family::Deal.generate(52, s);
        let out = layout(items.clone(), &Config::with_mode(Mode::Seed)).unwrap();
        let poses: Vec<_> = out.poses().collect();
        for (i, r) in out.items.iter().enumerate() {
            assert!(r.search.unwrap().converged, "deal {s}, item {i}: {:?}", r.search);
            assert!(r.search.unwrap().passes <= 8, "deal {s}, item {i}: {} passes", r.search.unwrap().passes);
            if let Some(h) = seed_support_hull(&items, &poses, i) {
                let plane = r.search.unwrap().support.plane();
                for &p in h.points() {
                    assert!(plane.distance(p) <= messypile::tolerance::SEED_ABOVE_PLANE_M, "deal {s}, item {i}");
                }
                searched += 1;
            }
        }
    }
    assert!(searched > 1000, "{searched}");
}

#[test]
fn centre_on_diagonal_of_four_equal_corner_points() {
    // The exact configuration the issue names: the footprint's four corners
    // lifted to one height (an earlier card covering the whole footprint at a
    // tilt whose plane passes through them), and the centre on both diagonals.
    let boundary = [Vec2::new(-1.0, -1.0), Vec2::new(1.0, -1.0), Vec2::new(1.0, 1.0), Vec2::new(-1.0, 1.0)];
    let mut points: Vec<Vec3> = boundary.iter().map(|c| c.with_y(0.0)).collect();
    // Two opposite corners high, two low: the upper hull has a ridge along
    // the diagonal through the high ones, and the centre lies on it.
    points.push(Vec3::new(-1.0, 0.5, -1.0));
    points.push(Vec3::new(1.0, 0.5, 1.0));
    points.push(Vec3::new(1.0, 0.1, -1.0));
    points.push(Vec3::new(-1.0, 0.1, 1.0));
    let s = find_support_plane(&boundary, &points, Vec2::ZERO);
    assert!(s.converged, "{s:?}");
    assert!(close(s.support.plane().height_at(Vec2::ZERO), 0.5, 1e-15));
}
