//! The broad phase is a pure optimisation: both modes give bit-identical
//! layouts with the spatial index on and off, on every family (mode
//! `seed`: its clipping and centres of mass; mode `believable`: its exact
//! lift and settling passes).

#![allow(clippy::unwrap_used, clippy::expect_used)]

use messypile::arrange::spread;
use messypile::{layout, poker_card_box, Config, Family, Item, Layout, Mode, Pose2};

fn bits(out: &Layout) -> Vec<u64> {
    out.items
        .iter()
        .flat_map(|r| {
            let p = r.pose;
            p.position
                .to_array()
                .into_iter()
                .chain(p.rotation.to_array())
                .chain([r.center_of_mass.x, r.center_of_mass.z])
        })
        .map(f64::to_bits)
        .collect()
}

fn same_with_and_without(items: Vec<Item>, what: &str) {
    same_with_and_without_in(items, what, Mode::Seed);
}

fn same_with_and_without_in(items: Vec<Item>, what: &str, mode: Mode) {
    let on = layout(items.clone(), &Config { spatial_index: true, ..Config::with_mode(mode) }).unwrap();
    let off = layout(items, &Config { spatial_index: false, ..Config::with_mode(mode) }).unwrap();
    assert_eq!(bits(&on), bits(&off), "{what}: the index changed the layout");
    let searches = |l: &Layout| l.items.iter().map(|r| r.search).collect::<Vec<_>>();
    assert_eq!(searches(&on), searches(&off), "{what}: the index changed a support search");
}

#[test]
fn spatial_index_is_bit_identical_on_every_family() {
    for family in Family::ALL {
        for (n, seed) in [(2, 1), (10, 2), (52, 3), (200, 4)] {
            same_with_and_without(family.generate(n, seed), &format!("{family} {n} seed {seed}"));
        }
    }
}

#[test]
fn spatial_index_is_bit_identical_on_a_long_spread_and_far_apart_items() {
    same_with_and_without(spread(300, poker_card_box(), Pose2::default(), 0.015, 0.0, None), "spread 300");
    // Items that only touch (edge to edge) and items far apart.
    let far: Vec<Item> = (0..40)
        .map(|i| {
            Item::new(
                format!("c{i}"),
                Pose2::new(0.063 * f64::from(i % 8), 10.0 * f64::from(i / 8), 0.0),
                poker_card_box(),
            )
        })
        .collect();
    same_with_and_without(far, "touching and far");
}

#[test]
fn spatial_index_is_bit_identical_in_mode_believable() {
    // The thick and mixed piles are the ones the exact lift and the
    // settling pass move (millimetres on thick piles); the scatter of 300
    // has many far-apart groups.
    for family in Family::ALL {
        for (n, seed) in [(10, 2), (52, 3), (52, 5)] {
            same_with_and_without_in(family.generate(n, seed), &format!("{family} {n} seed {seed}"), Mode::Believable);
        }
    }
    same_with_and_without_in(Family::Scatter.generate(300, 1), "scatter 300", Mode::Believable);
}
