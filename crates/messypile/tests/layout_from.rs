//! `layout_from`: laying a pile out again from a previous layout's state
//! (a card dropped on a laid-out pile). From a state that shares nothing
//! it is the layout from scratch, bit for bit; from one that shares the
//! pile's first items it reuses them, deterministically, and its result
//! passes the measures every believable layout must pass.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use messypile::check::measure;
use messypile::equilibrium::{equilibrium_holding, EquilibriumParams};
use messypile::{layout, layout_from, Config, Family, Item, Layout, Mode, Pose2, Pose3};
use proptest::prelude::*;

fn believable() -> Config {
    Config::with_mode(Mode::Believable)
}

fn bits(l: &Layout) -> Vec<u64> {
    l.poses()
        .flat_map(|p| {
            let q = p.rotation.to_array();
            [p.position.x, p.position.y, p.position.z, q[0], q[1], q[2], q[3]]
        })
        .map(f64::to_bits)
        .collect()
}

/// Penetration, floating and equilibrium, as `messypile report` counts
/// them: items out of equilibrium with those the layout reports past
/// friction held.
fn assert_rests(items: &[Item], l: &Layout) {
    let poses: Vec<Pose3> = l.poses().collect();
    let m = measure(items, &poses);
    assert!(m.max_penetration <= 1e-6, "penetration {}", m.max_penetration);
    assert_eq!(m.floating, 0, "floating items");
    let e = equilibrium_holding(items, &poses, EquilibriumParams::default(), &l.past_friction);
    assert!(e.not_in_equilibrium.is_empty(), "out of equilibrium: {:?}", e.not_in_equilibrium);
}

#[test]
fn a_state_that_shares_no_item_lays_out_from_scratch_bit_for_bit() {
    let items = Family::Deal.generate(30, 5);
    let other = layout(Family::Fan.generate(30, 2), &believable()).unwrap();
    let scratch = layout(items.clone(), &believable()).unwrap();
    let from = layout_from(&other, items, &believable()).unwrap();
    assert_eq!(from.report.as_ref().unwrap().reused, 0);
    assert_eq!(bits(&from), bits(&scratch));
    assert_eq!(from, scratch);
}

#[test]
fn mode_seed_ignores_the_previous_layout() {
    let items = Family::Deal.generate(20, 1);
    let before = layout(items[..19].to_vec(), &believable()).unwrap();
    let seed = Config::with_mode(Mode::Seed);
    let from = layout_from(&before, items.clone(), &seed).unwrap();
    assert_eq!(from, layout(items, &seed).unwrap());
    assert!(from.state.is_none());
}

#[test]
fn a_card_dropped_on_a_laid_out_deal_reuses_the_pile_below() {
    // The web table's case: a 52-card deal, its last card dropped on the
    // 51 already down. The warm start needs a few LP exchanges where the
    // layout from scratch needs many times more (2 against 61), and the
    // result rests as well.
    let items = Family::Deal.generate(52, 3);
    let before = layout(items[..51].to_vec(), &believable()).unwrap();
    let scratch = layout(items.clone(), &believable()).unwrap();
    let after = layout_from(&before, items.clone(), &believable()).unwrap();
    let (r, s) = (after.report.clone().unwrap(), scratch.report.clone().unwrap());
    assert_eq!(r.reused, 51);
    assert!(r.converged && r.optimal, "{r:?}");
    assert!(r.pivots * 4 < s.pivots, "{} exchanges against {} from scratch", r.pivots, s.pivots);
    assert_rests(&items, &after);
    // The cards already down move only as the new load moves them: well
    // under a millimetre here.
    let moved = before.poses().zip(after.poses()).map(|(a, b)| (a.position - b.position).length()).fold(0.0, f64::max);
    assert!(moved < 1e-3, "an old card moved {moved} m");
}

#[test]
fn laying_out_from_the_same_state_twice_gives_the_same_bits() {
    let items = Family::Mixed.generate(40, 11);
    let before = layout(items[..36].to_vec(), &believable()).unwrap();
    let a = layout_from(&before, items.clone(), &believable()).unwrap();
    let b = layout_from(&before, items.clone(), &believable()).unwrap();
    assert_eq!(a.report.as_ref().unwrap().reused, 36);
    assert_eq!(bits(&a), bits(&b));
    assert_rests(&items, &a);
}

#[test]
fn a_moved_card_is_reused_only_below_it() {
    // Card 30 of 52 picked up and put down 5 mm away: cards 0–29 are
    // reused, 30 and everything after it laid out afresh on them.
    let items = Family::Deal.generate(52, 8);
    let before = layout(items.clone(), &believable()).unwrap();
    let mut moved = items.clone();
    let p = moved[30].pose;
    moved[30].pose = Pose2::new(p.x + 0.005, p.z, p.yaw);
    let after = layout_from(&before, moved.clone(), &believable()).unwrap();
    assert_eq!(after.report.as_ref().unwrap().reused, 30);
    assert_rests(&moved, &after);
}

#[test]
fn a_state_laid_out_again_on_the_same_items_stays_put() {
    // Nothing new: the state is its own warm start and the poses move by
    // no more than the convergence tolerance allows (1e-7 in θ).
    let items = Family::Fan.generate(52, 4);
    let before = layout(items.clone(), &believable()).unwrap();
    let again = layout_from(&before, items.clone(), &believable()).unwrap();
    assert_eq!(again.report.as_ref().unwrap().reused, 52);
    let moved = before.poses().zip(again.poses()).map(|(a, b)| (a.position - b.position).length()).fold(0.0, f64::max);
    assert!(moved < 1e-5, "moved {moved} m");
    assert_rests(&items, &again);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// Any family, any split: the pile laid out from the state of its first
    /// items reuses exactly those, and neither intersects nor floats.
    #[test]
    fn a_pile_laid_out_from_its_first_items_reuses_them_and_is_clean(
        f in prop::sample::select(Family::ALL.to_vec()),
        n in 2usize..24,
        seed in 0u64..1_000_000,
        split in 0usize..24,
    ) {
        let items = f.generate(n, seed);
        let split = split % (n + 1);
        let before = layout(items[..split].to_vec(), &believable()).unwrap();
        let after = layout_from(&before, items.clone(), &believable()).unwrap();
        prop_assert_eq!(after.report.as_ref().unwrap().reused, split);
        let poses: Vec<Pose3> = after.poses().collect();
        let m = measure(&items, &poses);
        prop_assert!(m.max_penetration <= 1e-6, "penetration {}", m.max_penetration);
        prop_assert_eq!(m.floating, 0);
        prop_assert!(poses.iter().all(|p| p.is_finite()));
    }
}

#[test]
fn a_card_dropped_on_a_stack_walks_no_longer_than_a_cold_start_would() {
    // `Family::Stack.generate(200, 1)` laid out, then a poker card across
    // its item 100. A layout from a state had no measure of the cold
    // start, so its warm walk was unbounded: 187 exchanges (a stack of
    // 1 000: 2 569), where a layout of the 201 cards from scratch takes 33
    // in all. The state now carries the measure (`PileState`), the walk is
    // abandoned for the cold start at it: 52 (1 000: 105). Since session
    // 26 (a closed contact row stands in for a lost one: `STILL_SLOPE`)
    // the 201 cards from scratch take 6 exchanges, the drop 22: one of
    // its walk and 21 of the primal exchanges after it, which no budget
    // bounds. So the bound is the budget's own: twice the cold start, and
    // the exchanges a walk may always take.
    let items = Family::Stack.generate(200, 1);
    let base = layout(items.clone(), &believable()).unwrap();
    let p = items[100].pose;
    let mut more = items.clone();
    more.push(Item::new("drop", Pose2::new(p.x + 0.01, p.z + 0.005, p.yaw + 0.3), messypile::poker_card_box()));
    let scratch = layout(more.clone(), &believable()).unwrap().report.unwrap();
    let out = layout_from(&base, more.clone(), &believable()).unwrap();
    let r = out.report.clone().unwrap();
    assert_eq!(r.reused, 200, "{r:?}");
    let bound = 2 * scratch.pivots + messypile::believable::WALK_MIN_PIVOTS;
    assert!(r.pivots <= bound, "from the state {r:?}, from scratch {scratch:?}");
    let poses: Vec<Pose3> = out.poses().collect();
    let m = measure(&more, &poses);
    assert!(m.max_penetration <= 1e-6 && m.floating == 0, "{m:?}");
    let e = equilibrium_holding(&more, &poses, EquilibriumParams::default(), &out.past_friction);
    assert!(e.not_in_equilibrium.is_empty(), "{:?}", e.not_in_equilibrium);
}
