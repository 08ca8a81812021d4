//! Independent clusters (`messypile::clusters`): mode `believable` lays
//! out each cluster of a pile on its own, so a cluster's layout does not
//! depend on what else lies on the table — the same bits alone as in any
//! pile, whatever lies far from it and wherever it comes in the order.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use messypile::believable::layout_believable;
use messypile::check::measure;
use messypile::clusters::clusters;
use messypile::equilibrium::{equilibrium, EquilibriumParams};
use messypile::{layout, layout_from, Box3, Config, Family, Item, Layout, Mode, Pose2, Pose3, Quat, Vec3};
use proptest::prelude::*;

fn believable() -> Config {
    Config::with_mode(Mode::Believable)
}

/// Pose bits of the items `members` of `l`.
fn pose_bits(l: &Layout, members: &[usize]) -> Vec<u64> {
    members
        .iter()
        .flat_map(|&i| {
            let p = l.items[i].pose;
            let q = p.rotation.to_array();
            [p.position.x, p.position.y, p.position.z, q[0], q[1], q[2], q[3]]
        })
        .map(f64::to_bits)
        .collect()
}

/// Item `i`'s contact forces as bits, the item below renumbered by `to`.
fn force_bits(l: &Layout, i: usize, to: impl Fn(usize) -> usize) -> Vec<(Option<usize>, [u64; 7])> {
    l.items[i]
        .contacts
        .iter()
        .map(|c| {
            let v = [c.point.x, c.point.y, c.point.z, c.force, c.direction.x, c.direction.y, c.direction.z];
            (c.below.map(&to), v.map(f64::to_bits))
        })
        .collect()
}

/// Every cluster of `items` laid out alone gives its members the poses,
/// forces and friction lists they have in the layout of the whole pile.
fn assert_clusters_lay_out_alone_as_in_the_pile(items: &[Item]) -> usize {
    let whole = layout(items.to_vec(), &believable()).unwrap();
    let found = clusters(items);
    for members in found.iter() {
        let alone = layout(members.iter().map(|&i| items[i].clone()).collect(), &believable()).unwrap();
        let local: Vec<usize> = (0..members.len()).collect();
        assert_eq!(pose_bits(&alone, &local), pose_bits(&whole, members), "cluster {members:?}");
        for (k, &i) in members.iter().enumerate() {
            assert_eq!(force_bits(&alone, k, |b| members[b]), force_bits(&whole, i, |b| b), "item {i}");
        }
        let listed = |l: &[usize]| l.iter().map(|&k| members[k]).collect::<Vec<_>>();
        let mine = |l: &[usize]| l.iter().copied().filter(|i| members.contains(i)).collect::<Vec<_>>();
        assert_eq!(listed(&alone.past_friction), mine(&whole.past_friction));
        assert_eq!(listed(&alone.unbalanced), mine(&whole.unbalanced));
    }
    found.len()
}

#[test]
fn each_cluster_of_a_scatter_lays_out_alone_to_the_same_bits() {
    for seed in 1..4 {
        let n = assert_clusters_lay_out_alone_as_in_the_pile(&Family::Scatter.generate(52, seed));
        assert!(n > 10, "seed {seed}: {n} clusters");
    }
}

#[test]
fn a_thick_pile_of_two_clusters_lays_out_as_its_two_halves() {
    // The corpus's thick pile of 7 (seed 2) and mixed pile of 2 (seed 1)
    // have two clusters each.
    assert_eq!(assert_clusters_lay_out_alone_as_in_the_pile(&Family::Thick.generate(7, 2)), 2);
    assert_eq!(assert_clusters_lay_out_alone_as_in_the_pile(&Family::Mixed.generate(2, 1)), 2);
}

/// `pile` shifted by `dx` along x, its ids prefixed.
fn shifted(pile: Vec<Item>, dx: f64) -> Vec<Item> {
    pile.into_iter()
        .map(|mut it| {
            it.id = format!("far-{}", it.id);
            it.pose = Pose2::new(it.pose.x + dx, it.pose.z, it.pose.yaw);
            it
        })
        .collect()
}

#[test]
fn another_pile_far_away_changes_nothing_in_this_one_before_or_after_it() {
    // Two thick piles a metre apart; laid out as one LP, the SLP's steps
    // were judged by their sum, and each pile's rejections shrank the
    // other's trust regions.
    let pile = Family::Thick.generate(20, 4);
    let far = shifted(Family::Thick.generate(20, 5), 1.0);
    let alone = layout(pile.clone(), &believable()).unwrap();
    let all: Vec<usize> = (0..20).collect();
    // Placed after it: the pile keeps its indices.
    let mut after = pile.clone();
    after.extend(far.iter().cloned());
    let l = layout(after, &believable()).unwrap();
    assert_eq!(pose_bits(&l, &all), pose_bits(&alone, &all));
    let mine = |v: &[usize]| v.iter().copied().filter(|&i| i < 20).collect::<Vec<_>>();
    assert_eq!(mine(&l.past_friction), alone.past_friction);
    assert_eq!(mine(&l.unbalanced), alone.unbalanced);
    // Placed before it: every index of the pile moves up by 20.
    let mut before = far;
    before.extend(pile);
    let l = layout(before, &believable()).unwrap();
    let up: Vec<usize> = (20..40).collect();
    assert_eq!(pose_bits(&l, &up), pose_bits(&alone, &all));
    for i in 0..20 {
        assert_eq!(force_bits(&l, i + 20, |b| b - 20), force_bits(&alone, i, |b| b), "item {i}");
    }
    let theirs = |v: &[usize]| v.iter().filter(|&&i| i >= 20).map(|i| i - 20).collect::<Vec<_>>();
    assert_eq!(theirs(&l.past_friction), alone.past_friction);
    assert_eq!(theirs(&l.unbalanced), alone.unbalanced);
}

#[test]
fn a_card_dropped_on_a_scatter_leaves_every_cluster_it_does_not_reach_as_it_was() {
    // A 40-card scatter, then a card dropped across item 7: its cluster
    // takes the load; every other cluster is kept, bit for bit.
    let mut items = Family::Scatter.generate(40, 9);
    let before = layout(items.clone(), &believable()).unwrap();
    let p = items[7].pose;
    items.push(Item::new("drop", Pose2::new(p.x + 0.02, p.z + 0.01, p.yaw + 0.4), messypile::poker_card_box()));
    let after = layout_from(&before, items.clone(), &believable()).unwrap();
    let r = after.report.clone().unwrap();
    assert_eq!(r.reused, 40);
    let poses: Vec<_> = after.poses().collect();
    let m = measure(&items, &poses);
    assert!(m.max_penetration <= 1e-6, "penetration {}", m.max_penetration);
    assert_eq!(m.floating, 0);
    assert!(after.items[40].pose.position.y > 0.0003, "the dropped card lies on item 7");
    let found = clusters(&items);
    let hit = found.iter().find(|c| c.contains(&40)).unwrap().to_vec();
    assert!(hit.contains(&7) && hit.len() < 40, "{hit:?}");
    let others: Vec<usize> = (0..40).filter(|i| !hit.contains(i)).collect();
    assert_eq!(pose_bits(&after, &others), pose_bits(&before, &others));
    for &i in &others {
        assert_eq!(force_bits(&after, i, |b| b), force_bits(&before, i, |b| b), "item {i}");
    }
    // The dropped card's cluster was laid out again: its old cards moved.
    let old: Vec<usize> = hit.iter().copied().filter(|&i| i < 40).collect();
    assert_ne!(pose_bits(&after, &old), pose_bits(&before, &old));
}

#[test]
fn the_same_items_laid_out_again_are_the_layout_they_were() {
    for (f, n) in [(Family::Fan, 52), (Family::Thick, 30), (Family::Scatter, 30)] {
        let items = f.generate(n, 4);
        let before = layout(items.clone(), &believable()).unwrap();
        let again = layout_from(&before, items.clone(), &believable()).unwrap();
        let all: Vec<usize> = (0..n).collect();
        assert_eq!(pose_bits(&again, &all), pose_bits(&before, &all), "{f}");
        for i in 0..n {
            assert_eq!(force_bits(&again, i, |b| b), force_bits(&before, i, |b| b), "{f} item {i}");
        }
        assert_eq!((&again.past_friction, &again.unbalanced), (&before.past_friction, &before.unbalanced));
        let (a, b) = (again.report.unwrap(), before.report.unwrap());
        assert_eq!((a.iterations, a.pivots, a.reused), (0, 0, n), "{f}");
        assert_eq!((a.converged, a.optimal, a.unsettled), (b.converged, b.optimal, b.unsettled), "{f}");
        assert!(again.state == before.state, "{f}: the state it leaves is not the one it started from");
    }
}

#[test]
fn another_configuration_lays_the_pile_out_again() {
    let items = Family::Deal.generate(30, 2);
    let before = layout(items.clone(), &believable()).unwrap();
    let rougher = Config { friction: 0.8, ..believable() };
    let again = layout_from(&before, items.clone(), &rougher).unwrap();
    let r = again.report.unwrap();
    assert_eq!(r.reused, 30);
    assert!(r.iterations > 0, "{r:?}");
}

#[test]
fn a_lone_card_rests_exactly_flat_with_a_quarter_of_its_weight_on_each_corner() {
    let card = Item::new("AS", Pose2::new(0.3, -0.2, 0.7), messypile::poker_card_box()).with_mass(2.0);
    let out = layout(vec![card.clone()], &believable()).unwrap();
    let r = &out.items[0];
    assert_eq!(r.pose.position, Vec3::new(0.3, 0.00015, -0.2));
    assert_eq!(r.pose.rotation, Quat::from_yaw(0.7));
    assert_eq!(r.contacts.len(), 4);
    for c in &r.contacts {
        assert_eq!((c.below, c.point.y, c.force, c.direction), (None, 0.0, 0.5, Vec3::Y));
    }
    let report = out.report.unwrap();
    assert!(report.converged && report.optimal && report.iterations == 0, "{report:?}");
    let poses: Vec<Pose3> = out.items.iter().map(|r| r.pose).collect();
    assert!(equilibrium(&[card], &poses, EquilibriumParams::default()).not_in_equilibrium.is_empty());
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// An item alone is laid out flat without an LP; the SLP, run on it,
    /// ends at the same pose up to its rounding, for any box (off-centre
    /// too), yaw and mass.
    #[test]
    fn a_lone_item_rests_where_the_slp_would_put_it(
        x in -1.0f64..1.0, z in -1.0f64..1.0, yaw in -4.0f64..4.0,
        lo in prop::array::uniform3(-0.05f64..-0.001), hi in prop::array::uniform3(0.001f64..0.05),
        dx in -0.03f64..0.03, mass in 0.1f64..50.0,
    ) {
        let bbox = Box3::new(Vec3::new(lo[0] + dx, lo[1], lo[2]), Vec3::new(hi[0] + dx, hi[1], hi[2]));
        let item = Item::new("t", Pose2::new(x, z, yaw), bbox).with_mass(mass);
        let fast = layout(vec![item.clone()], &believable()).unwrap();
        let (slp, forces, _) = layout_believable(std::slice::from_ref(&item), &believable());
        let (a, b) = (fast.items[0].pose, slp[0]);
        prop_assert!((a.position - b.position).length() < 1e-9, "{a:?} against {b:?}");
        let q = |p: Pose3| p.rotation.to_array();
        for (u, v) in q(a).iter().zip(q(b)) {
            prop_assert!((u - v).abs() < 1e-9, "{a:?} against {b:?}");
        }
        let total = |f: &[messypile::believable::ContactForce]| f.iter().map(|c| c.force).sum::<f64>();
        prop_assert!((total(&fast.items[0].contacts) - mass).abs() <= 1e-12 * mass);
        prop_assert!((total(&forces[0]) - mass).abs() <= 1e-9 * mass);
        let m = measure(&[item], &[a]);
        prop_assert!(m.max_penetration == 0.0 && m.floating == 0, "{m:?}");
    }
}

#[test]
fn an_empty_pile_laid_out_again_from_its_layout_is_empty() {
    let empty = layout(Vec::new(), &believable()).unwrap();
    let again = layout_from(&empty, Vec::new(), &believable()).unwrap();
    assert!(again.items.is_empty());
    let one = vec![Item::new("AS", Pose2::new(0.0, 0.0, 0.0), messypile::poker_card_box())];
    let grown = layout_from(&empty, one.clone(), &believable()).unwrap();
    assert_eq!(grown.items.len(), 1);
    let kept = layout_from(&grown, one, &believable()).unwrap();
    assert_eq!(kept.items[0].pose, grown.items[0].pose);
    assert_eq!(kept.report.unwrap().reused, 1);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// A card dropped anywhere on a laid-out pile of any family: every
    /// cluster of the new pile that the card does not join, and that the
    /// old pile had as it is, keeps its poses and forces bit for bit; the
    /// pile neither intersects nor floats.
    #[test]
    fn a_dropped_card_leaves_the_clusters_it_misses_as_they_were(
        f in prop::sample::select(Family::ALL.to_vec()),
        n in 2usize..30,
        seed in 0u64..1_000_000,
        (x, z, yaw) in (-0.6f64..0.6, -0.6f64..0.6, -3.0f64..3.0),
    ) {
        let mut items = f.generate(n, seed);
        let before = layout(items.clone(), &believable()).unwrap();
        let old = clusters(&items);
        items.push(Item::new("drop", Pose2::new(x, z, yaw), messypile::poker_card_box()));
        let after = layout_from(&before, items.clone(), &believable()).unwrap();
        prop_assert_eq!(after.report.as_ref().unwrap().reused, n);
        for members in clusters(&items).iter().filter(|m| !m.contains(&n)) {
            prop_assert!(old.iter().any(|o| o == members), "{members:?} was not a cluster before");
            prop_assert_eq!(pose_bits(&after, members), pose_bits(&before, members));
            for &i in members {
                prop_assert_eq!(force_bits(&after, i, |b| b), force_bits(&before, i, |b| b));
            }
        }
        let poses: Vec<Pose3> = after.poses().collect();
        let m = measure(&items, &poses);
        prop_assert!(m.max_penetration <= 1e-6, "penetration {}", m.max_penetration);
        prop_assert_eq!(m.floating, 0);
    }
}
