//! Arrangements laid out in mode `believable` pass the check; order and
//! determinism.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use messypile::arrange::{fan, grid, offset_stack, spread, squared, Jitter};
use messypile::check::{measure, CONTACT_TOLERANCE_M};
use messypile::equilibrium::{equilibrium, EquilibriumParams};
use messypile::json::write_scene;
use messypile::scene::card_name;
use messypile::{layout, poker_card_box, Config, Item, Mode, Pose2, Pose3, Vec2};

const T: f64 = 0.0003;

fn all(count: usize, seed: u64) -> Vec<(&'static str, Vec<Item>)> {
    let card = poker_card_box();
    let o = Pose2::default();
    let j = Some(Jitter::natural(seed));
    vec![
        ("spread", spread(count, card, o, 0.015, 0.0, j)),
        // An arc of at most half a turn: a longer ribbon on a tight circle
        // would lie on itself (500 cards on a 0.25 m radius make 4.8 laps).
        ("spread-arc", spread(count, card, o, 0.015, arc_curvature(count, 0.015), j)),
        ("fan", fan(count, card, Vec2::ZERO, Vec2::new(0.0, 0.035), 0.0, 4f64.to_radians(), j)),
        ("offset", offset_stack(count, card, o, Vec2::new(0.0, 0.018), j)),
        ("squared", squared(count, card, o, seed)),
        ("grid", grid(count, card, o, 13, 0.005, j)),
    ]
}

/// 4 /m (a 0.25 m radius), or less so that the ribbon turns at most by π.
fn arc_curvature(count: usize, spacing: f64) -> f64 {
    4f64.min(core::f64::consts::PI / (count as f64 * spacing))
}

/// Lays out in mode `believable` and asserts the check: no penetration,
/// nothing floating, every item in equilibrium, the order kept.
fn assert_passes_the_check(name: &str, items: &[Item]) {
    let count = items.len();
    // Placement order: the i-th item is the i-th card of the deck.
    for (i, item) in items.iter().enumerate() {
        assert_eq!(item.id, card_name(i), "{name} {count}: item {i} out of order");
    }
    let out = layout(items.to_vec(), &Config::with_mode(Mode::Believable)).unwrap();
    assert_eq!(out.items.len(), count);
    let poses: Vec<Pose3> = out.poses().collect();
    let m = measure(items, &poses);
    assert!(m.max_penetration <= 1e-6, "{name} {count}: penetration {}", m.max_penetration);
    assert!(m.max_drop <= CONTACT_TOLERANCE_M, "{name} {count}: drop {}", m.max_drop);
    let e = equilibrium(items, &poses, EquilibriumParams::default());
    assert!(e.not_in_equilibrium.is_empty(), "{name} {count}: {:?} out of equilibrium", e.not_in_equilibrium);
}

#[test]
fn every_arrangement_passes_the_check_in_believable() {
    for count in [1, 2, 52] {
        for (name, items) in all(count, 7) {
            assert_eq!(items.len(), count);
            assert_passes_the_check(name, &items);
        }
    }
}

#[test]
fn every_arrangement_of_500_cards_passes_the_check_in_believable() {
    for (name, items) in all(500, 3) {
        assert_eq!(items[0].id, "AS", "{name}");
        assert_eq!(items[52].id, "AS#2", "{name}");
        assert_passes_the_check(name, &items);
    }
}

#[test]
fn ribbon_spread_stays_within_a_few_card_thicknesses_however_long() {
    let mut last_heights = Vec::new();
    for count in [13, 26, 52] {
        let items = spread(count, poker_card_box(), Pose2::default(), 0.015, 0.0, None);
        let out = layout(items.clone(), &Config::with_mode(Mode::Believable)).unwrap();
        let poses: Vec<Pose3> = out.poses().collect();
        // The last card's centre: it leans on its neighbour and the table,
        // a few thicknesses up — not count × T as a fixed-offset staircase.
        let last = poses[count - 1].transform_point(items[count - 1].bbox.center()).y;
        assert!(last < 4.0 * T, "{count} cards: last card's centre at {last}");
        assert!(last > T, "{count} cards: it should lean on its neighbour: {last}");
        // Its raised edge, at a card's length: still a few thicknesses.
        let top = items
            .iter()
            .zip(&poses)
            .flat_map(|(i, p)| i.bbox.corners().map(|c| p.transform_point(c).y))
            .fold(0.0f64, f64::max);
        assert!(top < 8.0 * T, "{count} cards: top corner at {top}");
        last_heights.push(last);
    }
    // However long: the height does not grow with the count.
    let (lo, hi) = last_heights.iter().fold((f64::MAX, 0.0f64), |(a, b), &h| (a.min(h), b.max(h)));
    assert!(hi - lo < 0.1 * T, "{last_heights:?}");
}

#[test]
fn same_seed_same_bytes() {
    for ((name, a), (_, b)) in all(52, 11).into_iter().zip(all(52, 11)) {
        assert_eq!(write_scene(&a), write_scene(&b), "{name}");
    }
    let (a, b) =
        (squared(52, poker_card_box(), Pose2::default(), 1), squared(52, poker_card_box(), Pose2::default(), 2));
    assert_ne!(write_scene(&a), write_scene(&b));
}
