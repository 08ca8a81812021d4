//! Mode `believable`'s exact passes ([`crate::believable`]), which do not
//! depend on the LP: each item lifted clear of the table and the earlier
//! boxes it meets (along its normal, else straight up: the separating-axis
//! interval of [`crate::check::overlap_interval`]), then each moved
//! straight down by its exact drop ([`crate::check::drop_onto`]) so that
//! nothing is left floating. Their bounds (passes, lifts) are named
//! constants here.

use crate::check::{separation, Obb};
use crate::geom::{Pose3, Vec2, Vec3};
use crate::item::Item;
use crate::spatial::{bounds3_apart, bounds_touch, Bounds2, Grid, GrowingGrid};

/// An item under the table is lifted along its normal only if the normal
/// rises at least this fast (its y component); otherwise straight up.
pub const LIFT_MIN_ALIGNMENT: f64 = 0.2;

/// Steps of lifting along one direction (each clears every box the item
/// meets there; a step can bring it into new ones) before the next
/// direction is tried.
pub const LIFT_ROUNDS: usize = 32;

/// The settling pass: each item, in placement order, moves straight down
/// by its exact drop distance ([`crate::check::drop_onto`] against every
/// box below, and the table), so nothing is left floating. Moving down, it
/// touches first and intersects nothing. Returns the largest move.
pub(crate) fn settle_down(items: &[Item], poses: &mut [Pose3], indexed: bool) -> f64 {
    let mut boxes: Vec<Obb> = items.iter().zip(poses.iter()).map(|(it, &p)| Obb::new(it, p)).collect();
    let mut aabbs: Vec<(Vec3, Vec3)> = boxes.iter().map(Obb::aabb).collect();
    // Boxes only move down here, so their bounds in the table plane stay
    // as they are: one grid serves every pass. (The drop is a minimum over
    // the boxes, whatever order they are visited in: with the index or
    // without it, the same bits; tested.)
    let flat: Vec<Bounds2> = aabbs.iter().map(|(lo, hi)| (Vec2::new(lo.x, lo.z), Vec2::new(hi.x, hi.z))).collect();
    let grid = indexed.then(|| Grid::new(&flat));
    let mut largest = 0.0f64;
    // An earlier item can come to rest on a later one beside it (they touch
    // without overlapping in the table plane); when that later one settles,
    // the earlier one hangs again. So passes repeat until nothing moves.
    for _pass in 0..SETTLE_PASSES {
        let mut moved = false;
        for j in 0..items.len() {
            let mut drop = boxes[j].lowest().max(0.0);
            if drop <= SETTLE_TOLERANCE_M {
                continue;
            }
            let (lo_j, hi_j) = aabbs[j];
            // The earlier boxes most recent first, then the later ones:
            // what j rests on is usually just below it in the order, and
            // once the drop is within the tolerance j stays, so the stream
            // stops (j does not move whatever the rest would say: the same
            // bits in any order). Later boxes first, as until session 26,
            // walked the whole of a stack above each of its cards: O(N²).
            // A box whose top is `gap` below j's bottom stops it no sooner
            // than `gap`.
            let mut meet = |i: usize| {
                let (lo_i, hi_i) = aabbs[i];
                if overlap_xz(aabbs[i], aabbs[j]) && lo_i.y <= hi_j.y && lo_j.y - hi_i.y < drop {
                    if let Some(t) = crate::check::drop_onto(&boxes[j], &boxes[i]) {
                        drop = drop.min(t);
                    }
                }
                drop > SETTLE_TOLERANCE_M
            };
            match &grid {
                Some(g) => {
                    let mut going = true;
                    g.earlier(&flat, j, |i| {
                        going = meet(i);
                        going
                    });
                    if going {
                        g.later(&flat, j, &mut meet);
                    }
                }
                None => {
                    for i in (0..j).rev().chain(j + 1..items.len()) {
                        if !meet(i) {
                            break;
                        }
                    }
                }
            }
            if drop > SETTLE_TOLERANCE_M {
                poses[j].position.y -= drop;
                boxes[j] = Obb::new(&items[j], poses[j]);
                aabbs[j] = boxes[j].aabb();
                largest = largest.max(drop);
                moved = true;
            }
        }
        if !moved {
            break;
        }
    }
    largest
}

/// Most settling passes (each one over every item, in placement order).
pub const SETTLE_PASSES: usize = 16;

/// Drops smaller than this are left alone by the settling pass, metres: a
/// tenth of the base length, far under the 1 µm "floating" threshold.
pub const SETTLE_TOLERANCE_M: f64 = 1e-7;

/// The exact pass: each item, in placement order, is lifted along its
/// normal until it intersects neither the table nor any earlier item.
/// Returns the largest lift.
///
/// Each step moves the item by exactly what clears every box it meets
/// ([`crate::check::overlap_interval`]: the moves along the normal for
/// which the two intersect are an interval, and the step goes to its far
/// end). Thick piles, seed 5 of 52 items: a card whose edge entered a
/// die's side face by 0.2 mm (separating axis nearly horizontal) opens
/// along its normal at 0.09 of the lift, past the old per-axis rule's
/// alignment bound, so it went straight up over the die — 34 mm — and the
/// pile above it followed: 13 cm of lifts, 41 of 52 items out of
/// equilibrium after the settling pass.
pub(crate) fn lift_clear(items: &[Item], poses: &mut [Pose3], indexed: bool, along_normal: bool) -> f64 {
    let mut max_lift = 0.0f64;
    let mut boxes: Vec<Obb> = items.iter().zip(poses.iter()).map(|(it, &p)| Obb::new(it, p)).collect();
    let mut aabbs: Vec<(Vec3, Vec3)> = boxes.iter().map(Obb::aabb).collect();
    // Lifting translates a box and never turns it, so its extents are
    // those it starts with: the finished boxes join a grid sized by them.
    // (The callers below take a maximum over the candidates, whatever their
    // order: the same bits with the index or without; tested.)
    let mut grid = indexed.then(|| GrowingGrid::new(&aabbs));
    let mut near: Vec<usize> = Vec::new();
    // The finished boxes that can meet bounds `b` (`column`: at any height).
    let candidates =
        |grid: &mut Option<GrowingGrid>, b: (Vec3, Vec3), j: usize, column: bool, out: &mut Vec<usize>| match grid {
            Some(g) if column => g.near_column(&b, out),
            Some(g) => g.near(&b, out),
            None => {
                out.clear();
                out.extend(0..j);
            }
        };
    for j in 0..items.len() {
        let n = poses[j].up();
        let mut total = 0.0;
        // Along the normal first; straight up if the normal cannot clear
        // (it runs parallel to a face it overlaps); above the highest box
        // it meets as the last resort.
        let mut clear = false;
        let dirs = [n, Vec3::Y];
        for &dir in &dirs[usize::from(!along_normal)..] {
            let start = poses[j].position;
            let mut moved = 0.0;
            for _round in 0..LIFT_ROUNDS {
                candidates(&mut grid, aabbs[j], j, false, &mut near);
                match clearing_step(&boxes, &aabbs, j, &near, dir) {
                    Some(0.0) => {
                        clear = true;
                        break;
                    }
                    Some(t) => {
                        // A hair more than needed, so the separation is ≥ 0 after rounding.
                        let d = t * (1.0 + 1e-9) + 1e-15;
                        poses[j].position += dir * d;
                        moved += d;
                        boxes[j] = Obb::new(&items[j], poses[j]);
                        aabbs[j] = boxes[j].aabb();
                    }
                    None => break,
                }
            }
            if clear {
                total += moved;
                break;
            }
            poses[j].position = start;
            boxes[j] = Obb::new(&items[j], poses[j]);
            aabbs[j] = boxes[j].aabb();
        }
        if !clear {
            // Straight up above everything it meets; the settling pass
            // lowers it exactly onto the first thing below.
            let mut top = 0.0f64;
            candidates(&mut grid, aabbs[j], j, true, &mut near);
            for &i in &near {
                if overlap_xz(aabbs[i], aabbs[j]) {
                    top = top.max(aabbs[i].1.y);
                }
            }
            let d = (top - boxes[j].lowest()).max(0.0) * (1.0 + 1e-9) + 1e-12;
            poses[j].position.y += d;
            boxes[j] = Obb::new(&items[j], poses[j]);
            aabbs[j] = boxes[j].aabb();
            total += d;
        }
        if let Some(g) = grid.as_mut() {
            g.insert(j, &aabbs[j]);
        }
        max_lift = max_lift.max(total);
    }
    max_lift
}

/// Whether two axis-aligned bounds overlap or touch in the table plane.
pub(crate) fn overlap_xz((lo_a, hi_a): (Vec3, Vec3), (lo_b, hi_b): (Vec3, Vec3)) -> bool {
    bounds_touch(&(lo_a.xz(), hi_a.xz()), &(lo_b.xz(), hi_b.xz()))
}

/// How far box `j` must move along `dir` to clear the table and every
/// earlier box (of `near`, the candidates; `aabbs` the boxes' bounds) it
/// intersects now (0 when it intersects none); `None` when moving along
/// `dir` cannot clear one of them.
pub(crate) fn clearing_step(boxes: &[Obb], aabbs: &[(Vec3, Vec3)], j: usize, near: &[usize], dir: Vec3) -> Option<f64> {
    let mut need = 0.0f64;
    let low = boxes[j].lowest();
    if low < 0.0 {
        if !(dir.y > LIFT_MIN_ALIGNMENT) {
            return None;
        }
        need = -low / dir.y;
    }
    for &i in near {
        if bounds3_apart(&aabbs[i], &aabbs[j], 0.0) {
            continue;
        }
        let bi = &boxes[i];
        if separation(bi, &boxes[j]).0 >= 0.0 {
            continue;
        }
        match crate::check::overlap_interval(&boxes[j], bi, dir) {
            Some((_, hi)) if hi.is_finite() => need = need.max(hi),
            Some(_) => return None,
            // Intersecting now, so 0 is in the interval; rounding only.
            None => {}
        }
    }
    Some(need.max(0.0))
}
