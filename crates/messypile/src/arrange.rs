//! Arrangements: ways to choose the 2D poses of N items, in placement order,
//! that a player makes with real cards — a ribbon spread, a fan, a solitaire
//! column, a squared deck, a grid. The solver then gives every item its true
//! rest pose (mode `believable`: a spread lies almost flat, each card resting
//! on its neighbour and the table).
//!
//! Every function takes the item box and a seed for natural jitter (`None`
//! for none), and returns items named `card_name(i)` ready for
//! [`crate::layout()`]. Jitter comes from [`crate::scene::Rng`], so the same
//! seed gives the same bits.

use crate::geom::{Box3, Pose2};
use crate::item::Item;
use crate::scene::{card_name, Rng};

/// Natural jitter: position (metres) and yaw (radians) standard deviations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jitter {
    /// Seed of the jitter.
    pub seed: u64,
    /// Standard deviation of x and z, metres.
    pub position: f64,
    /// Standard deviation of the yaw, radians.
    pub yaw: f64,
}

impl Jitter {
    /// Sub-millimetre, sub-degree jitter (0.3 mm, 0.3°) from a seed.
    #[must_use]
    pub fn natural(seed: u64) -> Self {
        Self { seed, position: 0.0003, yaw: 0.3f64.to_radians() }
    }
}

fn items_from(poses: impl Iterator<Item = Pose2>, bbox: Box3, jitter: Option<Jitter>) -> Vec<Item> {
    let mut rng = jitter.map(|j| (Rng::new(j.seed), j));
    poses
        .enumerate()
        .map(|(i, mut p)| {
            if let Some((rng, j)) = rng.as_mut() {
                p.x += j.position * rng.normal();
                p.z += j.position * rng.normal();
                p.yaw += j.yaw * rng.normal();
            }
            Item::new(card_name(i), p, bbox)
        })
        .collect()
}

/// A ribbon spread: `count` cards along +X from `start`, each `spacing`
/// metres past the previous, all at `yaw`; with `curvature` ≠ 0 (1/radius,
/// 1/m) the ribbon bends into an arc, each card turned to follow it.
#[must_use]
pub fn spread(
    count: usize,
    bbox: Box3,
    start: Pose2,
    spacing: f64,
    curvature: f64,
    jitter: Option<Jitter>,
) -> Vec<Item> {
    let poses = (0..count).map(move |i| {
        let s = spacing * i as f64;
        if curvature == 0.0 {
            let r = start.rot().apply(crate::geom::Vec2::new(s, 0.0));
            Pose2::new(start.x + r.x, start.z + r.z, start.yaw)
        } else {
            // Arc of radius 1/κ turning toward −Z (counter-clockwise from
            // above): the angle swept is s κ.
            let a = s * curvature;
            let local = crate::geom::Vec2::new(libm::sin(a) / curvature, -(1.0 - libm::cos(a)) / curvature);
            let r = start.rot().apply(local);
            Pose2::new(start.x + r.x, start.z + r.z, start.yaw + a)
        }
    });
    items_from(poses, bbox, jitter)
}

/// A fan: cards pivoting about `pivot` (a point in each card's local frame,
/// near one corner), turned `step` radians apart, centred on `base_yaw`.
#[must_use]
pub fn fan(
    count: usize,
    bbox: Box3,
    pivot_world: crate::geom::Vec2,
    pivot_local: crate::geom::Vec2,
    base_yaw: f64,
    step: f64,
    jitter: Option<Jitter>,
) -> Vec<Item> {
    let mid = (count.max(1) - 1) as f64 * 0.5;
    let poses = (0..count).map(move |i| {
        let yaw = base_yaw + (i as f64 - mid) * step;
        // The card's origin sits where the rotated pivot offset lands the
        // local pivot on the world pivot.
        let off = crate::geom::Rot2::from_yaw(yaw).apply(pivot_local);
        Pose2::new(pivot_world.x - off.x, pivot_world.z - off.z, yaw)
    });
    items_from(poses, bbox, jitter)
}

/// A solitaire column: each card shifted by `offset` (x, z) from the one
/// before, from `start`.
#[must_use]
pub fn offset_stack(
    count: usize,
    bbox: Box3,
    start: Pose2,
    offset: crate::geom::Vec2,
    jitter: Option<Jitter>,
) -> Vec<Item> {
    let poses =
        (0..count).map(move |i| Pose2::new(start.x + offset.x * i as f64, start.z + offset.z * i as f64, start.yaw));
    items_from(poses, bbox, jitter)
}

/// A squared deck at `at`: every card on the same pose, with the small
/// misalignment of a real deck (sub-millimetre, sub-degree) from `seed`.
#[must_use]
pub fn squared(count: usize, bbox: Box3, at: Pose2, seed: u64) -> Vec<Item> {
    items_from((0..count).map(move |_| at), bbox, Some(Jitter::natural(seed)))
}

/// A grid of `columns` columns, row by row from `origin` along +X then +Z,
/// with `gap` metres between neighbouring boxes.
#[must_use]
pub fn grid(count: usize, bbox: Box3, origin: Pose2, columns: usize, gap: f64, jitter: Option<Jitter>) -> Vec<Item> {
    let size = bbox.size();
    let cols = columns.max(1);
    let poses = (0..count).map(move |i| {
        let (r, c) = ((i / cols) as f64, (i % cols) as f64);
        let local = crate::geom::Vec2::new(c * (size.x + gap), r * (size.z + gap));
        let w = origin.rot().apply(local);
        Pose2::new(origin.x + w.x, origin.z + w.z, origin.yaw)
    });
    items_from(poses, bbox, jitter)
}
