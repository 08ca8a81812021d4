//! The realism measures on hand-made layouts with known answers.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use messypile::check::{drop_onto, measure, overlap_interval, penetration, separation, Obb};
use messypile::equilibrium::{equilibrium, equilibrium_holding, EquilibriumParams};
use messypile::{layout, poker_card_box, Box3, Config, Family, Item, Mode, Pose2, Pose3, Quat, Vec3};
use proptest::prelude::*;

const T: f64 = 0.0003;

fn cube(id: &str, half: f64) -> Item {
    Item::new(id, Pose2::default(), Box3::from_size(2.0 * half, 2.0 * half, 2.0 * half))
}

fn at(x: f64, y: f64, z: f64) -> Pose3 {
    Pose3::new(Vec3::new(x, y, z), Quat::IDENTITY)
}

fn card(id: &str) -> Item {
    Item::new(id, Pose2::default(), poker_card_box())
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn two_boxes_overlapping_by_1_mm() {
    let items = [cube("a", 0.01), cube("b", 0.01)];
    let poses = [at(0.0, 0.01, 0.0), at(0.019, 0.01, 0.003)];
    let m = measure(&items, &poses);
    assert!(close(m.max_penetration, 0.001, 1e-15), "{}", m.max_penetration);
    assert_eq!(m.worst_pair, Some((0, 1)));
}

// Binary fractions of a metre (1/64, 1/128 m) keep these sums exact, so
// "touching" is exactly zero, not a rounding residue.
const H: f64 = 1.0 / 128.0;

#[test]
fn resting_face_to_face_is_zero() {
    let items = [cube("a", H), cube("b", H)];
    let poses = [at(0.0, H, 0.0), at(H / 2.0, 3.0 * H, 0.0)];
    let m = measure(&items, &poses);
    assert_eq!(m.max_penetration, 0.0);
    assert_eq!(m.max_drop, 0.0);
    assert_eq!(m.floating, 0);
}

#[test]
fn lifted_by_2_mm_drops_2_mm() {
    let items = [cube("a", H), cube("b", H)];
    let poses = [at(0.0, H, 0.0), at(H / 2.0, 3.0 * H + 0.002, 0.0)];
    let m = measure(&items, &poses);
    assert!(close(m.items[1].drop, 0.002, 1e-15), "{}", m.items[1].drop);
    assert_eq!(m.items[0].drop, 0.0);
    assert_eq!(m.floating, 1);
    // Alone, the same box drops to the table: 2 H + 2 mm.
    let m = measure(&items[1..], &poses[1..]);
    assert!(close(m.items[0].drop, 2.0 * H + 0.002, 1e-15), "{}", m.items[0].drop);
}

#[test]
fn rotated_box_pokes_half_a_millimetre_under_the_table() {
    // A 20 mm cube turned 45° about Z: its lowest edge is 10√2 mm below the
    // centre. Centre at 10√2 - 0.5 mm.
    let r = Quat { x: 0.0, y: 0.0, z: (core::f64::consts::FRAC_PI_8).sin(), w: (core::f64::consts::FRAC_PI_8).cos() };
    let h = 0.01 * 2f64.sqrt() - 0.0005;
    let m = measure(&[cube("a", 0.01)], &[Pose3::new(Vec3::new(0.0, h, 0.0), r)]);
    assert!(close(m.below_table, 0.0005, 1e-15), "{}", m.below_table);
    assert_eq!(m.items[0].drop, 0.0);
}

/// Two square bars turned 45° about their long axes, crossing at right
/// angles, ridge over ridge: only the cross product of their long edges
/// (the vertical) separates them.
fn crossing_bars(gap: f64) -> (Obb, Obb) {
    let s = core::f64::consts::FRAC_PI_8.sin();
    let c = core::f64::consts::FRAC_PI_8.cos();
    let a_item = Item::new("a", Pose2::default(), Box3::from_size(4.0, 1.0, 1.0));
    let b_item = Item::new("b", Pose2::default(), Box3::from_size(1.0, 1.0, 4.0));
    let ridge = 0.5 * 2f64.sqrt();
    let a = Obb::new(&a_item, Pose3::new(Vec3::new(0.0, ridge, 0.0), Quat { x: s, y: 0.0, z: 0.0, w: c }));
    let b = Obb::new(&b_item, Pose3::new(Vec3::new(0.0, 3.0 * ridge + gap, 0.0), Quat { x: 0.0, y: 0.0, z: s, w: c }));
    (a, b)
}

#[test]
fn edge_to_edge_crossing_separated_only_by_a_cross_product_axis() {
    let (a, b) = crossing_bars(0.001);
    // Every face normal sees overlap; the separation is the gap on Y.
    for axis in a.axes.iter().chain(&b.axes) {
        let d = (b.center - a.center).dot(*axis).abs();
        assert!(d < a.radius(*axis) + b.radius(*axis), "face normal {axis:?} separates");
    }
    assert_eq!(penetration(&a, &b), 0.0);
    let drop = drop_onto(&b, &a).unwrap();
    assert!(close(drop, 0.001, 1e-12), "{drop}");
    let (a, b) = crossing_bars(-0.001);
    assert!(close(penetration(&a, &b), 0.001, 1e-12), "{}", penetration(&a, &b));
}

#[test]
fn overlap_interval_of_stacked_cubes_along_y() {
    // Two 2 cm cubes, b's centre 1.5 cm above a's: a moving up by t meets
    // b beyond touching for t in (−0.5 cm, 3.5 cm).
    let a = Obb::new(&cube("a", 0.01), at(0.0, 0.01, 0.0));
    let b = Obb::new(&cube("b", 0.01), at(0.0, 0.025, 0.0));
    let (lo, hi) = overlap_interval(&a, &b, Vec3::Y).unwrap();
    assert!(close(lo, -0.005, 1e-15) && close(hi, 0.035, 1e-15), "({lo}, {hi})");
    // A direction twice as long halves the parameters.
    let (lo2, hi2) = overlap_interval(&a, &b, Vec3::Y * 2.0).unwrap();
    assert!(close(lo2, lo / 2.0, 1e-15) && close(hi2, hi / 2.0, 1e-15));
}

#[test]
fn overlap_interval_never_meets_beside() {
    // Side by side 1 mm apart; moving vertically never brings them together.
    let a = Obb::new(&cube("a", 0.01), at(0.0, 0.01, 0.0));
    let b = Obb::new(&cube("b", 0.01), at(0.021, 0.01, 0.0));
    assert_eq!(overlap_interval(&a, &b, Vec3::Y), None);
    // Touching face to face is not intersecting either.
    let b = Obb::new(&cube("b", 0.01), at(0.02, 0.01, 0.0));
    assert_eq!(overlap_interval(&a, &b, Vec3::Y), None);
}

#[test]
fn overlap_interval_along_the_overlap_and_across_it() {
    // Overlapping by 1 mm in x: moving along z (parallel to the faces that
    // overlap) separates them only once they have slid past each other, a
    // whole cube (2 cm) either way; moving along x, out by 1 mm or through
    // by 3.9 cm.
    let a = Obb::new(&cube("a", 0.01), at(0.0, 0.01, 0.0));
    let b = Obb::new(&cube("b", 0.01), at(0.019, 0.01, 0.0));
    let (lo, hi) = overlap_interval(&a, &b, Vec3::Z).unwrap();
    assert!(close(lo, -0.02, 1e-15) && close(hi, 0.02, 1e-15), "({lo}, {hi})");
    let (lo, hi) = overlap_interval(&a, &b, Vec3::X).unwrap();
    assert!(close(lo, -0.001, 1e-15) && close(hi, 0.039, 1e-15), "({lo}, {hi})");
    // No direction: no move makes a difference.
    assert_eq!(overlap_interval(&a, &b, Vec3::ZERO), Some((f64::NEG_INFINITY, f64::INFINITY)));
}

fn balanced(items: &[Item], poses: &[Pose3]) -> Vec<usize> {
    equilibrium(items, poses, EquilibriumParams::default()).not_in_equilibrium
}

#[test]
fn flat_stack_balances() {
    let items: Vec<Item> = (0..5).map(|k| card(&format!("c{k}"))).collect();
    let poses: Vec<Pose3> = (0..5).map(|k| at(0.0, (k as f64 + 0.5) * T, 0.0)).collect();
    let e = equilibrium(&items, &poses, EquilibriumParams::default());
    assert!(e.not_in_equilibrium.is_empty(), "{:?}", e.imbalance);
    assert!(e.imbalance.iter().all(|&r| r < 1e-6), "{:?}", e.imbalance);
}

#[test]
fn card_leaning_from_a_card_onto_the_table_balances() {
    let items = vec![
        Item::new("a", Pose2::new(0.0, 0.0, 0.0), poker_card_box()),
        Item::new("b", Pose2::new(0.05, 0.0, 0.0), poker_card_box()),
    ];
    let out = layout(items.clone(), &Config::with_mode(Mode::Seed)).unwrap();
    let poses: Vec<Pose3> = out.poses().collect();
    assert!(poses[1].tilt() > 0.005, "it leans");
    let e = equilibrium(&items, &poses, EquilibriumParams::default());
    assert!(e.not_in_equilibrium.is_empty(), "{:?}", e.imbalance);
}

#[test]
fn overhanging_staircase_does_not_balance() {
    // Flat cards stepped 30 mm along +X: cards 1 and 2 together have their
    // centre of mass at x = 45 mm, past card 0's edge at 31.5 mm.
    let items: Vec<Item> = (0..3).map(|k| card(&format!("s{k}"))).collect();
    let poses: Vec<Pose3> = (0..3).map(|k| at(0.03 * k as f64, (k as f64 + 0.5) * T, 0.0)).collect();
    let out = balanced(&items, &poses);
    assert!(!out.is_empty(), "the staircase stood");
    // Two steps alone (centre of mass of card 1 at 30 mm < 31.5 mm) stand.
    assert!(balanced(&items[..2], &poses[..2]).is_empty());
}

#[test]
fn holding_the_top_step_of_the_staircase_lets_the_rest_stand() {
    // The staircase above: only its top card is past card 0's edge, but the
    // free check's least total imbalance need not put it all there.
    let items: Vec<Item> = (0..3).map(|k| card(&format!("s{k}"))).collect();
    let poses: Vec<Pose3> = (0..3).map(|k| at(0.03 * k as f64, (k as f64 + 0.5) * T, 0.0)).collect();
    let free = equilibrium(&items, &poses, EquilibriumParams::default());
    assert!(!free.not_in_equilibrium.is_empty(), "the staircase stood");
    let held = equilibrium_holding(&items, &poses, EquilibriumParams::default(), &[2]);
    assert!(held.not_in_equilibrium.is_empty(), "{:?}", held.imbalance);
    assert_eq!(held.imbalance[2], 0.0, "a held item is not tested");
    // Holding the bottom card instead does not hold up the overhang.
    let bottom = equilibrium_holding(&items, &poses, EquilibriumParams::default(), &[0]);
    assert!(!bottom.not_in_equilibrium.is_empty(), "{:?}", bottom.imbalance);
    assert!(!bottom.not_in_equilibrium.contains(&0));
}

#[test]
fn a_held_item_in_the_air_holds_up_what_rests_on_it_as_the_table_does() {
    let items = [card("air"), card("on")];
    let poses = [at(0.0, 0.1, 0.0), at(0.0, 0.1 + T, 0.0)];
    assert_eq!(balanced(&items, &poses), vec![0, 1]);
    let held = equilibrium_holding(&items, &poses, EquilibriumParams::default(), &[0, 7]);
    assert!(held.not_in_equilibrium.is_empty(), "{:?}", held.imbalance);
    // Holding nothing is the free check.
    assert_eq!(
        equilibrium_holding(&items, &poses, EquilibriumParams::default(), &[]),
        equilibrium(&items, &poses, EquilibriumParams::default())
    );
}

#[test]
fn card_on_one_corner_does_not_balance() {
    // Tilted 20° about the horizontal diagonal direction: one corner lowest.
    let axis = Vec3::new(1.0, 0.0, -1.0).normalize_or(Vec3::X);
    let half = 10f64.to_radians();
    let q = Quat { x: axis.x * half.sin(), y: 0.0, z: axis.z * half.sin(), w: half.cos() };
    let item = card("c");
    let pose0 = Pose3::new(Vec3::ZERO, q);
    let lowest = Obb::new(&item, pose0).lowest();
    let pose = Pose3::new(Vec3::new(0.0, -lowest, 0.0), q);
    let e = equilibrium(std::slice::from_ref(&item), &[pose], EquilibriumParams::default());
    assert_eq!(e.contacts.len(), 1);
    // The contact region is the corner's tip within the 1 µm tolerance:
    // a few points, all within 0.1 mm of the corner.
    let pts = &e.contacts[0].points;
    assert!(pts.iter().all(|p| (*p - pts[0]).length() < 1e-4), "{pts:?}");
    assert_eq!(e.not_in_equilibrium, vec![0]);
}

#[test]
fn measures_do_not_depend_on_item_order() {
    let items = Family::Thick.generate(40, 5);
    let out = layout(items.clone(), &Config::with_mode(Mode::Seed)).unwrap();
    let poses: Vec<Pose3> = out.poses().collect();
    let m = measure(&items, &poses);
    let mut perm: Vec<usize> = (0..items.len()).collect();
    perm.reverse();
    perm.swap(3, 17);
    let items2: Vec<Item> = perm.iter().map(|&i| items[i].clone()).collect();
    let poses2: Vec<Pose3> = perm.iter().map(|&i| poses[i]).collect();
    let m2 = measure(&items2, &poses2);
    for (k, &i) in perm.iter().enumerate() {
        assert_eq!(m2.items[k], m.items[i], "item {i}");
    }
    assert_eq!(m2.max_penetration, m.max_penetration);
    assert_eq!(m2.floating, m.floating);
    let e = equilibrium(&items, &poses, EquilibriumParams::default());
    let e2 = equilibrium(&items2, &poses2, EquilibriumParams::default());
    let mut a: Vec<usize> = e.not_in_equilibrium.clone();
    let mut b: Vec<usize> = e2.not_in_equilibrium.iter().map(|&k| perm[k]).collect();
    a.sort_unstable();
    b.sort_unstable();
    assert_eq!(a, b);
}

/// Each item's drop by brute force: the least of its height and its drop
/// onto every other box that reaches below its top (`drop_onto` takes the
/// closed interval of touching, so a box resting on top of it would count
/// as a drop of 0).
fn brute_force_drops(items: &[Item], poses: &[Pose3]) -> Vec<f64> {
    let b: Vec<Obb> = items.iter().zip(poses).map(|(it, &p)| Obb::new(it, p)).collect();
    (0..b.len())
        .map(|u| {
            let mut d = b[u].lowest().max(0.0);
            for v in (0..b.len()).filter(|&v| v != u && b[v].aabb().0.y < b[u].aabb().1.y) {
                if let Some(t) = drop_onto(&b[u], &b[v]) {
                    d = d.min(t);
                }
            }
            d
        })
        .collect()
}

#[test]
fn measured_drops_are_the_least_over_every_other_box() {
    // Mode seed leaves items floating over thick ones (drops > 0 to find);
    // a stack of cards lifted apart floats every card, each over all the
    // others (the pruning by height in `measure` is what keeps it linear).
    let mut scenes: Vec<(Vec<Item>, Vec<Pose3>)> = Vec::new();
    for (family, n, seed) in
        [(Family::Thick, 40, 5), (Family::Mixed, 52, 2), (Family::Stack, 60, 1), (Family::Deal, 52, 3)]
    {
        let items = family.generate(n, seed);
        let out = layout(items.clone(), &Config::with_mode(Mode::Seed)).unwrap();
        scenes.push((items, out.poses().collect()));
    }
    let cards: Vec<Item> = (0..30).map(|k| card(&format!("c{k}"))).collect();
    let lifted: Vec<Pose3> = (0..30).map(|k| at(0.0, 0.001 * k as f64 + 0.0005, 0.0)).collect();
    scenes.push((cards, lifted));
    // Past `SWEEP_PAIRS_PER_BOX` pairs per box along x the drop pass scans
    // columns by top height instead (`spatial::Columns`): a stack of 300
    // laid out, and one of 200 lifted apart with a few cards tilted.
    let items = Family::Stack.generate(300, 4);
    let out = layout(items.clone(), &Config::with_mode(Mode::Seed)).unwrap();
    scenes.push((items, out.poses().collect()));
    let cards: Vec<Item> = (0..200).map(|k| card(&format!("t{k}"))).collect();
    let lifted: Vec<Pose3> = (0..200)
        .map(|k| {
            let p = at(0.001 * (k % 7) as f64, 0.001 * k as f64 + 0.0005, 0.0);
            if k % 13 == 0 {
                Pose3::new(p.position, Quat::from_up_to(Vec3::new(0.0, 1.0, 0.02)).unwrap())
            } else {
                p
            }
        })
        .collect();
    scenes.push((cards, lifted));
    // And a column of 200 tiles tilted at random over 4 m, where a box's
    // bounds can reach higher than what it puts under the one above (a
    // mutation that ends a column's scan at half the drop found fails
    // here, not on the stacks).
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let tiles: Vec<Item> =
        (0..200).map(|k| Item::new(format!("r{k}"), Pose2::default(), Box3::from_size(0.04, 0.006, 0.03))).collect();
    let tossed: Vec<Pose3> = (0..200)
        .map(|_| {
            let up = Vec3::new(next() - 0.5, 1.0, next() - 0.5);
            let p = Vec3::new(0.03 * (next() - 0.5), 4.0 * next() + 0.02, 0.03 * (next() - 0.5));
            Pose3::new(p, Quat::from_up_to(up).unwrap())
        })
        .collect();
    scenes.push((tiles, tossed));
    let mut floating = 0;
    for (items, poses) in &scenes {
        let m = measure(items, poses);
        let brute = brute_force_drops(items, poses);
        for (k, it) in m.items.iter().enumerate() {
            assert_eq!(it.drop.to_bits(), brute[k].to_bits(), "item {k}: {} against {}", it.drop, brute[k]);
        }
        floating += m.floating;
    }
    assert!(floating >= 29 + 100, "the scenes float only {floating} items");
}

fn random_box() -> impl Strategy<Value = (Item, Pose3)> {
    (
        (0.002f64..0.05, 0.0003f64..0.03, 0.002f64..0.05),
        (-0.03f64..0.03, -0.03f64..0.03, -0.03f64..0.03),
        (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0),
    )
        .prop_filter_map("non-zero quaternion", |((w, h, d), (x, y, z), (qx, qy, qz, qw))| {
            let q = Quat { x: qx, y: qy, z: qz, w: qw }.try_normalize()?;
            Some((Item::new("r", Pose2::default(), Box3::from_size(w, h, d)), Pose3::new(Vec3::new(x, y, z), q)))
        })
}

/// Whether a grid of points over box `a` finds one strictly inside `b`.
fn sampled_shared_point(a: &Obb, b: &Obb) -> bool {
    const N: i32 = 14;
    let shrink = b.inflated(-1e-9);
    for i in 0..=N {
        for j in 0..=N {
            for k in 0..=N {
                let f = |n: i32| 2.0 * n as f64 / N as f64 - 1.0;
                let p = a.center
                    + a.axes[0] * (a.half.x * f(i))
                    + a.axes[1] * (a.half.y * f(j))
                    + a.axes[2] * (a.half.z * f(k));
                if shrink.contains(p) {
                    return true;
                }
            }
        }
    }
    false
}

/// Whether the exact clipped-edge construction finds a segment of positive
/// length in both boxes: an independent intersection test.
fn clipped_edges_intersect(a: &Obb, b: &Obb) -> bool {
    for (src, clip) in [(a, b), (b, a)] {
        let c = src.corners();
        for &(i, j) in &Obb::EDGES {
            if let Some((t0, t1)) = clip.clip_segment(c[i], c[j]) {
                if t1 > t0 {
                    return true;
                }
            }
        }
        if clip.contains(src.center) {
            return true;
        }
    }
    false
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn penetration_is_positive_exactly_when_boxes_share_a_point((ia, pa) in random_box(), (ib, pb) in random_box()) {
        let (a, b) = (Obb::new(&ia, pa), Obb::new(&ib, pb));
        let p = penetration(&a, &b);
        if sampled_shared_point(&a, &b) || sampled_shared_point(&b, &a) {
            prop_assert!(p > 0.0, "sampling found a shared point but penetration is {}", p);
        }
        prop_assert_eq!(p > 0.0, clipped_edges_intersect(&a, &b), "penetration {}", p);
    }

    #[test]
    fn moving_to_an_end_of_the_overlap_interval_touches(
        (ia, pa) in random_box(), (ib, pb) in random_box(), dx in -1.0f64..1.0, dz in -1.0f64..1.0
    ) {
        let (a, b) = (Obb::new(&ia, pa), Obb::new(&ib, pb));
        let dir = Vec3::new(dx, 1.0, dz);
        match overlap_interval(&a, &b, dir) {
            Some((lo, hi)) => {
                for t in [lo, hi] {
                    prop_assert!(t.is_finite(), "a direction with y = 1 always separates: ({}, {})", lo, hi);
                    let moved = Obb { center: a.center + dir * t, ..a };
                    prop_assert!(separation(&moved, &b).0.abs() < 1e-12, "separation at t = {}", t);
                }
                let mid = Obb { center: a.center + dir * (0.5 * (lo + hi)), ..a };
                prop_assert!(penetration(&mid, &b) > 0.0);
            }
            // Never meeting: not intersecting now.
            None => prop_assert_eq!(penetration(&a, &b), 0.0),
        }
    }

    #[test]
    fn dropping_by_the_drop_distance_touches((ia, pa) in random_box(), (ib, pb) in random_box()) {
        let (a, b) = (Obb::new(&ia, pa), Obb::new(&ib, pb));
        if let Some(t) = drop_onto(&a, &b) {
            if t > 0.0 {
                let moved = Obb { center: a.center - Vec3::Y * t, ..a };
                let (s, _) = messypile::check::separation(&moved, &b);
                prop_assert!(s.abs() < 1e-12, "separation after the drop {}", s);
                prop_assert_eq!(penetration(&a, &b), 0.0);
            }
        }
    }
}

/// Every pair whose bounds (grown by `margin`) overlap on all three axes,
/// by testing every pair: the oracle of `overlapping_pairs`.
fn brute_force_pairs(boxes: &[Obb], margin: f64) -> Vec<(usize, usize)> {
    let bounds: Vec<(Vec3, Vec3)> = boxes.iter().map(Obb::aabb).collect();
    let mut pairs = Vec::new();
    for j in 0..boxes.len() {
        for i in 0..j {
            let ((lo_i, hi_i), (lo_j, hi_j)) = (bounds[i], bounds[j]);
            let meet = |a: usize| {
                let (li, hi, lj, hj) = (lo_i.to_array()[a], hi_i.to_array()[a], lo_j.to_array()[a], hi_j.to_array()[a]);
                lj <= hi + margin && li <= hj + margin
            };
            if (0..3).all(meet) {
                pairs.push((i, j));
            }
        }
    }
    pairs.sort_unstable();
    pairs
}

#[test]
fn overlapping_pairs_are_every_pair_whatever_axis_it_sweeps() {
    // A deal (spread in the table plane: swept along x or z), a stack (its
    // boxes overlap in x and z: swept along y) and a scatter, laid out.
    for (family, count) in [(Family::Deal, 40), (Family::Stack, 40), (Family::Scatter, 40), (Family::Thick, 20)] {
        let items = family.generate(count, 7);
        let out = layout(items.clone(), &Config::with_mode(Mode::Seed)).unwrap();
        let poses: Vec<Pose3> = out.poses().collect();
        let b = messypile::check::boxes(&items, &poses);
        for margin in [0.0, 1e-3] {
            let got = messypile::check::overlapping_pairs(&b, margin);
            assert_eq!(got, brute_force_pairs(&b, margin), "{family:?} {count}, margin {margin}");
        }
    }
}
