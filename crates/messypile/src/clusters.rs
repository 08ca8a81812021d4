//! Independent clusters: a pile's items split into sets that no pose the
//! solvers can give them brings within reach of each other, so mode
//! `believable` lays each set out on its own. (DESIGN §3 has the connected
//! components of the overlap graph solved as separate LPs; the pile LP
//! does that every round, [`crate::pile_lp`]. This goes one step further:
//! separate SLPs, with their own rounds, trust regions and exact passes.)
//!
//! Every pose mode `believable` gives an item keeps its 2D pose, so the
//! item covers only table points inside its reach square
//! ([`crate::spatial::reach_bounds`]). Every row, contact and exact pass of
//! the layout joins two items whose shadows overlap, except a side contact,
//! which joins two boxes apart by less than
//! [`SIDE_CONTACT_GAP_M`](crate::rows::SIDE_CONTACT_GAP_M) (a 3D
//! distance, at least the distance of their shadows). Two items whose reach
//! squares are apart by more than [`CLUSTER_GAP_M`] therefore never share a
//! row, and a cluster is a connected component of the graph whose edges
//! join items whose squares, each grown by half of it, overlap or touch.
//!
//! Why lay them out apart: the SLP judges a step by the whole pile's merit
//! and shrinks every trust region on a rejection, so one cluster's trouble
//! slowed every other, and a pile of thousands of clusters (a scatter) ran
//! as many rounds as its slowest cluster needed, every round over all of
//! them. Apart, each cluster runs its own rounds, and a layout is local: a
//! cluster lays out to the same bits whatever else lies on the table
//! (tested). A re-based box (one that tipped onto another face,
//! [`crate::rebase`]) is dropped where that face lies, which can take it
//! out of its square; [`apart`] checks the poses a layout returns, and the
//! caller lays the pile out whole where they are not.
//!
//! The partition is exact (a set partition of `0..n`), whatever algorithm
//! finds it: [`clusters`] uses a grid whose cells are small enough that two
//! items in one cell are always joined, [`clusters_brute_force`] tests
//! every pair, and the two agree (tested).

use crate::check::{boxes, Obb};
use crate::geom::{Pose3, Vec2};
use crate::item::Item;
use crate::spatial::{bounds_touch, reach_bounds, Bounds2, Grid};

/// Reach squares apart by more than this (metres) put two items in
/// different clusters: twice the widest reach of any row
/// ([`SIDE_CONTACT_GAP_M`](crate::rows::SIDE_CONTACT_GAP_M), 2 mm),
/// so rounding never decides it.
pub const CLUSTER_GAP_M: f64 = 2.0 * crate::rows::SIDE_CONTACT_GAP_M;

/// Most grid cells a cluster search scans around each occupied cell, per
/// axis and direction: the cells are at least `1 / CELL_REACH` of the
/// largest square, so a pile of beads and boards cannot make the scan
/// quadratic in cells.
pub const CELL_REACH: i64 = 8;

/// The partition of a pile into clusters: each cluster's members in
/// ascending order, the clusters in the order of their first members.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Clusters {
    /// Member lists, concatenated.
    members: Vec<usize>,
    /// Cluster `k` is `members[start[k]..start[k + 1]]`.
    start: Vec<usize>,
}

impl Clusters {
    /// How many clusters.
    #[must_use]
    pub fn len(&self) -> usize {
        self.start.len() - 1
    }

    /// Whether there are none (an empty pile).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The members of cluster `k`, ascending.
    #[must_use]
    pub fn of(&self, k: usize) -> &[usize] {
        &self.members[self.start[k]..self.start[k + 1]]
    }

    /// Every cluster, in order.
    pub fn iter(&self) -> impl Iterator<Item = &[usize]> {
        (0..self.len()).map(|k| self.of(k))
    }

    /// The clusters of a union-find forest over `0..n`.
    fn from_parents(parent: &mut [usize]) -> Self {
        let n = parent.len();
        let roots: Vec<usize> = (0..n).map(|i| find(parent, i)).collect();
        // Each root is its cluster's least member (unions keep the lesser
        // root), so ordering clusters by root orders them by first member.
        let mut slot = vec![usize::MAX; n];
        let mut count = Vec::new();
        for (i, &r) in roots.iter().enumerate() {
            if r == i {
                slot[i] = count.len();
                count.push(0usize);
            }
        }
        for &r in &roots {
            count[slot[r]] += 1;
        }
        let mut start = vec![0usize; count.len() + 1];
        for (k, c) in count.iter().enumerate() {
            start[k + 1] = start[k] + c;
        }
        let mut fill = start.clone();
        let mut members = vec![0usize; n];
        for (i, &r) in roots.iter().enumerate() {
            members[fill[slot[r]]] = i;
            fill[slot[r]] += 1;
        }
        Self { members, start }
    }
}

fn find(parent: &mut [usize], mut i: usize) -> usize {
    while parent[i] != i {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    i
}

fn union(parent: &mut [usize], a: usize, b: usize) {
    let (ra, rb) = (find(parent, a), find(parent, b));
    if ra != rb {
        parent[ra.max(rb)] = ra.min(rb);
    }
}

/// Each item's reach square grown by half of [`CLUSTER_GAP_M`].
fn grown_reach(items: &[Item]) -> Vec<Bounds2> {
    let h = 0.5 * CLUSTER_GAP_M;
    items
        .iter()
        .map(|it| {
            let (lo, hi) = reach_bounds(it);
            (Vec2::new(lo.x - h, lo.z - h), Vec2::new(hi.x + h, hi.z + h))
        })
        .collect()
}

/// The clusters of `items`, by testing every pair (the oracle of
/// [`clusters`]; quadratic).
#[must_use]
pub fn clusters_brute_force(items: &[Item]) -> Clusters {
    let b = grown_reach(items);
    let mut parent: Vec<usize> = (0..items.len()).collect();
    for j in 0..items.len() {
        for i in 0..j {
            if bounds_touch(&b[i], &b[j]) {
                union(&mut parent, i, j);
            }
        }
    }
    Clusters::from_parents(&mut parent)
}

/// The clusters of `items` (module doc). Cost about linear in the items:
/// the grid's cells are no larger than twice the smallest grown half-side,
/// so the items of one cell are joined without a test, and two occupied
/// cells are tested pair by pair only until one pair joins them. An aligned
/// stack of 10 000 cards is one cell and no test. (Where the sizes differ
/// by more than [`CELL_REACH`], the cells are larger, and every pair of
/// items in one cell or in two nearby cells is tested.)
#[must_use]
pub fn clusters(items: &[Item]) -> Clusters {
    let n = items.len();
    let b = grown_reach(items);
    let mut parent: Vec<usize> = (0..n).collect();
    if n < 2 {
        return Clusters::from_parents(&mut parent);
    }
    // Squares are centred on the 2D poses: half-sides and centres.
    let half = |i: usize| 0.5 * (b[i].1.x - b[i].0.x);
    let (h_min, h_max) = (0..n).fold((f64::INFINITY, 0.0f64), |(lo, hi), i| (lo.min(half(i)), hi.max(half(i))));
    // Two centres in one cell differ by less than the cell per axis; with a
    // cell of at most 2 h_min that is at most the sum of any two
    // half-sides, so they touch.
    let cell = (2.0 * h_min).max(2.0 * h_max / CELL_REACH as f64);
    let free_union = cell <= 2.0 * h_min;
    let key = |i: usize| {
        let c = |v: f64| libm::floor(v / cell) as i64;
        (c(items[i].pose.x), c(items[i].pose.z))
    };
    let mut order: Vec<((i64, i64), usize)> = (0..n).map(|i| (key(i), i)).collect();
    order.sort_unstable();
    // Occupied cells: key and range in `order`.
    let mut cells: Vec<((i64, i64), usize, usize)> = Vec::new();
    for (k, &(kk, _)) in order.iter().enumerate() {
        match cells.last_mut() {
            Some(last) if last.0 == kk => last.2 = k + 1,
            _ => cells.push((kk, k, k + 1)),
        }
    }
    let touch = |i: usize, j: usize| bounds_touch(&b[i], &b[j]);
    for &(_, s, e) in &cells {
        let m = &order[s..e];
        if free_union {
            for w in m.windows(2) {
                union(&mut parent, w[0].1, w[1].1);
            }
        } else {
            for (k, &(_, j)) in m.iter().enumerate() {
                for &(_, i) in &m[..k] {
                    if find(&mut parent, i) != find(&mut parent, j) && touch(i, j) {
                        union(&mut parent, i, j);
                    }
                }
            }
        }
    }
    // Cells whose squares can touch: centres within 2 h_max per axis.
    let reach = libm::ceil(2.0 * h_max / cell) as i64;
    for (ca, &((ax, az), sa, ea)) in cells.iter().enumerate() {
        for dx in 0..=reach {
            let x = ax.saturating_add(dx);
            let z_lo = if dx == 0 { az.saturating_add(1) } else { az.saturating_sub(reach) };
            let z_hi = az.saturating_add(reach);
            // The cells of column x from z_lo on (sorted by key).
            let from = cells.partition_point(|c| c.0 < (x, z_lo));
            for &((cx, cz), sb, eb) in &cells[from.max(ca + 1)..] {
                if cx != x || cz > z_hi {
                    break;
                }
                if free_union {
                    // Each cell is joined whole: one touching pair joins
                    // the two, and two cells already joined need none.
                    if find(&mut parent, order[sa].1) == find(&mut parent, order[sb].1) {
                        continue;
                    }
                    'pairs: for &(_, i) in &order[sa..ea] {
                        for &(_, j) in &order[sb..eb] {
                            if touch(i, j) {
                                union(&mut parent, i, j);
                                break 'pairs;
                            }
                        }
                    }
                } else {
                    for &(_, i) in &order[sa..ea] {
                        for &(_, j) in &order[sb..eb] {
                            if find(&mut parent, i) != find(&mut parent, j) && touch(i, j) {
                                union(&mut parent, i, j);
                            }
                        }
                    }
                }
            }
        }
    }
    Clusters::from_parents(&mut parent)
}

/// Whether the boxes at `poses` of items in different clusters (`cluster`:
/// each item's cluster) are all apart by more than [`CLUSTER_GAP_M`] in
/// the table plane (their world bounds, each grown by half of it), so no
/// row of a layout of the whole pile could join them.
#[must_use]
pub fn apart(items: &[Item], poses: &[Pose3], cluster: &[usize]) -> bool {
    let h = 0.5 * CLUSTER_GAP_M;
    let obbs: Vec<Obb> = boxes(items, poses);
    let bounds: Vec<Bounds2> = obbs
        .iter()
        .map(|o| {
            let (lo, hi) = o.aabb();
            (Vec2::new(lo.x - h, lo.z - h), Vec2::new(hi.x + h, hi.z + h))
        })
        .collect();
    let grid = Grid::new(&bounds);
    let mut ok = true;
    for j in 0..bounds.len() {
        grid.earlier(&bounds, j, |i| {
            ok = cluster[i] == cluster[j];
            ok
        });
        if !ok {
            return false;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::{Box3, Pose2, Vec3};
    use crate::item::poker_card_box;
    use crate::scene::Family;

    fn card(x: f64, z: f64) -> Item {
        Item::new("c", Pose2::new(x, z, 0.0), poker_card_box())
    }

    #[test]
    fn empty_and_single_piles_have_as_many_clusters_as_items() {
        assert!(clusters(&[]).is_empty());
        let one = clusters(&[card(0.0, 0.0)]);
        assert_eq!(one.len(), 1);
        assert_eq!(one.of(0), &[0]);
    }

    #[test]
    fn an_aligned_stack_is_one_cluster() {
        let items: Vec<Item> = (0..100).map(|_| card(0.0, 0.0)).collect();
        let c = clusters(&items);
        assert_eq!(c.len(), 1);
        assert_eq!(c.of(0), (0..100).collect::<Vec<_>>().as_slice());
    }

    #[test]
    fn squares_apart_by_just_more_than_the_gap_are_two_clusters_and_just_less_one() {
        let r = reach_bounds(&card(0.0, 0.0)).1.x;
        for (gap, count) in [(1.01 * CLUSTER_GAP_M, 2), (0.99 * CLUSTER_GAP_M, 1)] {
            let items = [card(0.0, 0.0), card(2.0 * r + gap, 0.0)];
            assert_eq!(clusters(&items).len(), count, "gap {gap}");
            assert_eq!(clusters_brute_force(&items).len(), count, "gap {gap}");
        }
    }

    #[test]
    fn a_chain_placed_out_of_order_is_joined_through_later_items() {
        // 0 and 1 far apart, 2 between them touching both.
        let r = reach_bounds(&card(0.0, 0.0)).1.x;
        let items = [card(0.0, 0.0), card(3.5 * r, 0.0), card(1.75 * r, 0.0)];
        let c = clusters(&items);
        assert_eq!(c.len(), 1);
        assert_eq!(c.of(0), &[0, 1, 2]);
    }

    #[test]
    fn clusters_are_ordered_by_first_member() {
        let items = [card(5.0, 0.0), card(0.0, 0.0), card(5.01, 0.0), card(0.01, 0.0)];
        let c = clusters(&items);
        assert_eq!(c.iter().collect::<Vec<_>>(), vec![&[0, 2][..], &[1, 3][..]]);
    }

    #[test]
    fn beads_and_boards_agree_with_the_brute_force() {
        // Sizes 1 mm to 1 m: the cells are capped (CELL_REACH), so the
        // items of a cell are tested, not joined for free.
        let mut items = Vec::new();
        for k in 0..200 {
            let t = k as f64;
            let s = if k % 7 == 0 { 0.5 } else { 0.0005 };
            let bbox = Box3::new(Vec3::new(-s, -0.0005, -s), Vec3::new(s, 0.0005, s));
            items.push(Item::new("b", Pose2::new(libm::sin(t) * 3.0, libm::cos(1.3 * t) * 3.0, 0.0), bbox));
        }
        assert_eq!(clusters(&items), clusters_brute_force(&items));
    }

    #[test]
    fn every_family_agrees_with_the_brute_force() {
        for f in Family::ALL {
            for n in [2, 10, 52, 200] {
                let items = f.generate(n, 3);
                assert_eq!(clusters(&items), clusters_brute_force(&items), "{f} {n}");
            }
        }
    }

    #[test]
    fn apart_sees_two_clusters_whose_poses_touch() {
        let items = [card(0.0, 0.0), card(0.5, 0.0)];
        let flat = |x: f64| Pose3::new(Vec3::new(x, 0.00015, 0.0), crate::geom::Quat::IDENTITY);
        assert!(apart(&items, &[flat(0.0), flat(0.5)], &[0, 1]));
        // The second box laid out over the first (as a drifting re-based
        // box could be): no longer apart.
        assert!(!apart(&items, &[flat(0.0), flat(0.05)], &[0, 1]));
        assert!(apart(&items, &[flat(0.0), flat(0.05)], &[0, 0]));
    }
}
