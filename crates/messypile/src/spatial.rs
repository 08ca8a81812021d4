//! Broad phase in the table plane: which items can overlap which, so the
//! solvers clip and weigh only those (issue 5: cost follows the overlaps,
//! not N²).
//!
//! The solvers use [`Grid`]: a uniform grid over axis-aligned bounds in
//! `(x, z)` that streams one item's overlapping neighbours at a time, so
//! memory stays O(N) however dense the pile; [`GrowingGrid`] is its
//! counterpart in space for a pass whose items' bounds are final one at a
//! time (mode `believable`'s exact lift). [`sweep_axis`] is a
//! sort-and-sweep (Baraff 1992, the one-axis form: sort by the low `x`, and
//! for each item scan forward while the next low `x` is within its high
//! `x`), used by [`crate::check::overlapping_pairs`], where the pairs are
//! the output. Both are deterministic (ties by index), and bounds that only
//! touch count as overlapping, so the candidate sets are always supersets
//! of what exact tests accept — the broad phase is a pure optimisation, and
//! the layouts are bit-identical with it switched off
//! ([`crate::Config::spatial_index`], tested). The pairwise sweep in 2D
//! (`neighbours`) stays as the tests' oracle for the grid.

use crate::geom::{Vec2, Vec3};
use crate::item::Item;

/// Axis-aligned bounds in the table plane: `(low, high)` corners.
pub type Bounds2 = (Vec2, Vec2);

/// Bounds of every table point item `item` can cover at any pose the
/// solvers give it over its 2D pose: a square about `(x, z)` of half-side
/// the largest distance of a box corner from the local origin plus
/// `|min.y|` ([`crate::layout::pose_on_plane`] turns the box about its local
/// origin and puts that origin `−min.y` along the support normal from the
/// support point over `(x, z)`, so no corner gets farther).
#[must_use]
pub fn reach_bounds(item: &Item) -> Bounds2 {
    let r = item.bbox.corners().iter().fold(0.0f64, |m, c| m.max(c.length())) + item.bbox.min.y.abs();
    let (x, z) = (item.pose.x, item.pose.z);
    (Vec2::new(x - r, z - r), Vec2::new(x + r, z + r))
}

/// Whether two bounds overlap or touch (the test every query of [`Grid`]
/// filters by).
#[must_use]
pub fn bounds_touch((lo_a, hi_a): &Bounds2, (lo_b, hi_b): &Bounds2) -> bool {
    lo_a.x <= hi_b.x && lo_b.x <= hi_a.x && lo_a.z <= hi_b.z && lo_b.z <= hi_a.z
}

/// Bounds of a convex polygon's corners.
#[must_use]
pub fn polygon_bounds(corners: &[Vec2]) -> Bounds2 {
    corners.iter().fold(
        (Vec2::new(f64::INFINITY, f64::INFINITY), Vec2::new(f64::NEG_INFINITY, f64::NEG_INFINITY)),
        |(lo, hi), c| (Vec2::new(lo.x.min(c.x), lo.z.min(c.z)), Vec2::new(hi.x.max(c.x), hi.z.max(c.z))),
    )
}

/// The sweep itself: sorts `0..n` by `lo(i)` (ties by index) and calls
/// `f(i, j)` for every pair whose `[lo, hi]` intervals on that axis overlap
/// or touch; the caller tests the other axes. Shared with
/// [`crate::check::overlapping_pairs`].
pub fn sweep_axis(n: usize, lo: impl Fn(usize) -> f64, hi: impl Fn(usize) -> f64, mut f: impl FnMut(usize, usize)) {
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| lo(i).total_cmp(&lo(j)).then(i.cmp(&j)));
    for (k, &i) in order.iter().enumerate() {
        let hi_i = hi(i);
        for &j in &order[k + 1..] {
            if lo(j) > hi_i {
                break;
            }
            f(i, j);
        }
    }
}

/// Calls `f(i, j)`, `i < j`, for every pair whose bounds overlap or touch
/// (in sweep order).
#[cfg(test)]
fn sweep(bounds: &[Bounds2], mut f: impl FnMut(usize, usize)) {
    sweep_axis(
        bounds.len(),
        |i| bounds[i].0.x,
        |i| bounds[i].1.x,
        |i, j| {
            let ((lo_i, hi_i), (lo_j, hi_j)) = (bounds[i], bounds[j]);
            if lo_j.z <= hi_i.z && lo_i.z <= hi_j.z {
                f(i.min(j), i.max(j));
            }
        },
    );
}

/// Every pair `(i, j)`, `i < j`, whose bounds overlap or touch, sorted.
#[cfg(test)]
fn overlapping_pairs_2d(bounds: &[Bounds2]) -> Vec<(usize, usize)> {
    let mut pairs = Vec::new();
    sweep(bounds, |i, j| pairs.push((i, j)));
    pairs.sort_unstable();
    pairs
}

/// For each item, the earlier items (ascending) and the later items
/// (ascending) whose bounds overlap its own.
#[cfg(test)]
fn neighbours(bounds: &[Bounds2]) -> (Vec<Vec<usize>>, Vec<Vec<usize>>) {
    let n = bounds.len();
    let (mut below, mut above) = (vec![Vec::new(); n], vec![Vec::new(); n]);
    sweep(bounds, |i, j| {
        below[j].push(i);
        above[i].push(j);
    });
    // Short lists, sorted apart: cheaper than sorting all pairs at once.
    for l in below.iter_mut().chain(above.iter_mut()) {
        l.sort_unstable();
    }
    (below, above)
}

/// The cells `(low corner, high corner)` that bounds `b` cover in a grid of
/// cells `cell` wide.
fn cell_span(cell: f64, (lo, hi): &Bounds2) -> ((i64, i64), (i64, i64)) {
    // |coordinates| ≤ 1e7 m (validated) and cells ≥ the largest item:
    // the cell indices are far inside i64 (the casts saturate anyway).
    let c = |v: f64| libm::floor(v / cell) as i64;
    ((c(lo.x), c(lo.z)), (c(hi.x), c(hi.z)))
}

/// The largest extent of any bounds (the cell size of both grids).
fn largest_extent(bounds: impl IntoIterator<Item = Bounds2>) -> f64 {
    bounds.into_iter().fold(0.0f64, |m, (lo, hi)| m.max(hi.x - lo.x).max(hi.z - lo.z)).max(f64::MIN_POSITIVE)
}

/// A uniform grid over the table plane whose cells are as large as the
/// largest bounds, so each item lies in at most 2 × 2 cells: memory O(N).
/// Its queries stream the items overlapping a given one, earlier ones most
/// recent first or later ones in order, so a caller that stops early (mode
/// `believable` stops once an item's shadow is covered) does work that
/// follows what it uses, not the pairs: an aligned stack of 10 000 cards
/// has 50 million. The cells are a sorted array searched by bisection
/// (no hashing, so nothing depends on a hash order).
#[derive(Clone, Debug)]
pub struct Grid {
    cell: f64,
    /// Occupied cells, sorted.
    keys: Vec<(i64, i64)>,
    /// Cell `k`'s items are `items[start[k]..start[k + 1]]`, ascending.
    start: Vec<usize>,
    items: Vec<usize>,
}

impl Grid {
    /// The grid of `bounds` (items in index order).
    #[must_use]
    pub fn new(bounds: &[Bounds2]) -> Self {
        let cell = largest_extent(bounds.iter().copied());
        let mut g = Self { cell, keys: Vec::new(), start: Vec::new(), items: Vec::new() };
        let mut entries: Vec<((i64, i64), usize)> = Vec::with_capacity(4 * bounds.len());
        for (i, b) in bounds.iter().enumerate() {
            let ((x0, z0), (x1, z1)) = g.span(b);
            for cx in x0..=x1 {
                for cz in z0..=z1 {
                    entries.push(((cx, cz), i));
                }
            }
        }
        entries.sort_unstable();
        for (k, &(key, i)) in entries.iter().enumerate() {
            if k == 0 || entries[k - 1].0 != key {
                g.keys.push(key);
                g.start.push(k);
            }
            g.items.push(i);
        }
        g.start.push(entries.len());
        g
    }

    fn cell_items(&self, key: (i64, i64)) -> Option<&[usize]> {
        let k = self.keys.binary_search(&key).ok()?;
        Some(&self.items[self.start[k]..self.start[k + 1]])
    }

    fn span(&self, b: &Bounds2) -> ((i64, i64), (i64, i64)) {
        cell_span(self.cell, b)
    }

    /// Calls `f(i)` for every `i < j` whose bounds overlap or touch those of
    /// `j`, in descending order, until `f` returns false.
    pub fn earlier(&self, bounds: &[Bounds2], j: usize, f: impl FnMut(usize) -> bool) {
        self.stream(bounds, j, false, f);
    }

    /// Calls `f(i)` for every `i > j` whose bounds overlap or touch those of
    /// `j`, in ascending order, until `f` returns false.
    pub fn later(&self, bounds: &[Bounds2], j: usize, f: impl FnMut(usize) -> bool) {
        self.stream(bounds, j, true, f);
    }

    /// The merge of the cells' index lists under `j`'s bounds, away from `j`
    /// (up: ascending past `j`; down: descending below it), deduplicated
    /// (cells share items) and filtered by the exact bounds test.
    fn stream(&self, bounds: &[Bounds2], j: usize, up: bool, mut f: impl FnMut(usize) -> bool) {
        let ((x0, z0), (x1, z1)) = self.span(&bounds[j]);
        // One cursor per cell: up, the next index to read; down, one past it.
        let mut cursors: Vec<(&[usize], usize)> = Vec::with_capacity(4);
        for cx in x0..=x1 {
            for cz in z0..=z1 {
                if let Some(list) = self.cell_items((cx, cz)) {
                    let at = if up { list.partition_point(|&i| i <= j) } else { list.partition_point(|&i| i < j) };
                    cursors.push((list, at));
                }
            }
        }
        loop {
            let head = |&(list, at): &(&[usize], usize)| {
                if up {
                    list.get(at).copied()
                } else {
                    at.checked_sub(1).map(|k| list[k])
                }
            };
            let next = cursors.iter().filter_map(head).reduce(|a, b| if up { a.min(b) } else { a.max(b) });
            let Some(i) = next else { return };
            for c in &mut cursors {
                if head(c) == Some(i) {
                    c.1 = if up { c.1 + 1 } else { c.1 - 1 };
                }
            }
            if bounds_touch(&bounds[i], &bounds[j]) && !f(i) {
                return;
            }
        }
    }
}

/// Axis-aligned bounds in space: `(low, high)` corners.
pub type Bounds3 = (Vec3, Vec3);

/// Whether two bounds in space are more than `gap` apart on some axis (so
/// the boxes they bound are too: a cheap test before the exact separation).
#[must_use]
pub fn bounds3_apart((lo_a, hi_a): &Bounds3, (lo_b, hi_b): &Bounds3, gap: f64) -> bool {
    lo_a.x > hi_b.x + gap
        || lo_b.x > hi_a.x + gap
        || lo_a.y > hi_b.y + gap
        || lo_b.y > hi_a.y + gap
        || lo_a.z > hi_b.z + gap
        || lo_b.z > hi_a.z + gap
}

/// A grid in space that items join one at a time, for a pass that finishes
/// items in order and asks, for the next one, which finished ones can meet
/// it (mode `believable`'s exact lift: a box's bounds are final only once
/// it is lifted). Its cells are, on each axis, as large as the largest
/// extent on that axis of the bounds given at the start, which must bound
/// every item's extents from then on (the lift translates boxes, it never
/// turns them), so an item lies in at most 2 × 2 × 2 cells. Cells in
/// height as well as in the table plane: in a stack every box shares the
/// table-plane cells of every other, and a query by the table plane alone
/// returned them all, O(N²) over the pass (the stack of 3 000 cards:
/// 15.9 % of its instructions in the plane grid's queries, session 26).
/// A sorted map of cells, keyed `(x, z, y)` so that a column of cells is
/// one range, not a hash map: nothing depends on a hash order.
#[derive(Clone, Debug)]
pub struct GrowingGrid {
    cell: Vec3,
    cells: std::collections::BTreeMap<(i64, i64, i64), Vec<usize>>,
    /// The last query that returned each item (so each comes once).
    seen: Vec<usize>,
    query: usize,
    joined: usize,
}

impl GrowingGrid {
    /// An empty grid for `extents.len()` items, with cells on each axis as
    /// large as the largest extent of `extents` on it.
    #[must_use]
    pub fn new(extents: &[Bounds3]) -> Self {
        let largest = |axis: fn(Vec3) -> f64| {
            extents.iter().fold(0.0f64, |m, &(lo, hi)| m.max(axis(hi) - axis(lo))).max(f64::MIN_POSITIVE)
        };
        let cell = Vec3::new(largest(|v| v.x), largest(|v| v.y), largest(|v| v.z));
        Self { cell, cells: std::collections::BTreeMap::new(), seen: vec![0; extents.len()], query: 0, joined: 0 }
    }

    /// The cells `(low, high)` that bounds `b` cover, as `(x, z, y)`.
    fn span(&self, (lo, hi): &Bounds3) -> ((i64, i64, i64), (i64, i64, i64)) {
        // Saturating casts keep the span monotone in the bounds, so it
        // covers them whatever the coordinates (a far item shares a cell
        // with more items, never with fewer).
        let c = |v: f64, cell: f64| libm::floor(v / cell) as i64;
        let key = |p: Vec3| (c(p.x, self.cell.x), c(p.z, self.cell.z), c(p.y, self.cell.y));
        (key(*lo), key(*hi))
    }

    /// Item `i` joins with bounds `b`.
    pub fn insert(&mut self, i: usize, b: &Bounds3) {
        let ((x0, z0, y0), (x1, z1, y1)) = self.span(b);
        for cx in x0..=x1 {
            for cz in z0..=z1 {
                for cy in y0..=y1 {
                    self.cells.entry((cx, cz, cy)).or_default().push(i);
                }
            }
        }
        self.joined += 1;
    }

    /// The items joined so far that share a cell with bounds `b` (a
    /// superset of those whose bounds overlap or touch `b`), into `out`, in
    /// no particular order.
    pub fn near(&mut self, b: &Bounds3, out: &mut Vec<usize>) {
        let ((x0, z0, y0), (x1, z1, y1)) = self.span(b);
        self.gather((x0, z0, x1, z1), Some((y0, y1)), out);
    }

    /// The items joined so far that share a column of cells with bounds
    /// `b` at any height (a superset of those whose bounds overlap or touch
    /// `b` in the table plane), into `out`, in no particular order.
    pub fn near_column(&mut self, b: &Bounds3, out: &mut Vec<usize>) {
        let ((x0, z0, _), (x1, z1, _)) = self.span(b);
        self.gather((x0, z0, x1, z1), None, out);
    }

    fn gather(&mut self, (x0, z0, x1, z1): (i64, i64, i64, i64), ys: Option<(i64, i64)>, out: &mut Vec<usize>) {
        out.clear();
        self.query += 1;
        let count = |a: i64, b: i64| b.saturating_sub(a) as u128 + 1;
        let cells = count(x0, x1) * count(z0, z1) * ys.map_or(1, |(y0, y1)| count(y0, y1));
        let (seen, query) = (&mut self.seen, self.query);
        let mut fresh = |i: usize| {
            let new = seen[i] != query;
            seen[i] = query;
            new
        };
        // Bounds far larger than the cells (not what the grid is for):
        // every item joined, without walking empty cells.
        if cells > self.joined as u128 {
            out.extend(self.cells.values().flatten().copied().filter(|&i| fresh(i)));
            return;
        }
        for cx in x0..=x1 {
            for cz in z0..=z1 {
                let (y0, y1) = ys.unwrap_or((i64::MIN, i64::MAX));
                for list in self.cells.range((cx, cz, y0)..=(cx, cz, y1)).map(|(_, l)| l) {
                    out.extend(list.iter().copied().filter(|&i| fresh(i)));
                }
            }
        }
    }
}

/// A grid over the table plane whose cells list their items by the height
/// of their tops, highest first, for the query "the items under these
/// bounds, from this height down, until told to stop" ([`Columns::down_from`]).
/// It serves the check's drop ([`crate::check::measure`]): a box falling
/// straight down stops no sooner than the gap to a box's top, so the scan
/// of a cell ends at the first top farther below than the drop found so
/// far. In a stack every box shares the cells of every other, and a sweep
/// over the table plane met every pair; here a card meets the one it
/// rests on next. Cells as large as the largest extent in the table plane
/// (each item in at most 2 × 2 cells), a sorted array of cells (no
/// hashing).
#[derive(Clone, Debug)]
pub struct Columns {
    cell: f64,
    keys: Vec<(i64, i64)>,
    /// Cell `k`'s entries are `entries[start[k]..start[k + 1]]`: (top, item),
    /// highest top first (ties by index).
    start: Vec<usize>,
    entries: Vec<(f64, usize)>,
}

impl Columns {
    /// The columns of `bounds` (items in index order).
    #[must_use]
    pub fn new(bounds: &[Bounds3]) -> Self {
        let cell = largest_extent(bounds.iter().map(|(lo, hi)| (lo.xz(), hi.xz())));
        let mut all: Vec<((i64, i64), f64, usize)> = Vec::with_capacity(4 * bounds.len());
        for (i, (lo, hi)) in bounds.iter().enumerate() {
            let ((x0, z0), (x1, z1)) = cell_span(cell, &(lo.xz(), hi.xz()));
            for cx in x0..=x1 {
                for cz in z0..=z1 {
                    all.push(((cx, cz), hi.y, i));
                }
            }
        }
        all.sort_by(|a, b| a.0.cmp(&b.0).then(b.1.total_cmp(&a.1)).then(a.2.cmp(&b.2)));
        let mut g = Self { cell, keys: Vec::new(), start: Vec::new(), entries: Vec::with_capacity(all.len()) };
        for (k, &(key, top, i)) in all.iter().enumerate() {
            if k == 0 || all[k - 1].0 != key {
                g.keys.push(key);
                g.start.push(k);
            }
            g.entries.push((top, i));
        }
        g.start.push(all.len());
        g
    }

    /// Calls `f(i, top)` for the items that share a cell with `b` (in the
    /// table plane) and whose tops are at most `top`, cell by cell, each
    /// cell from its highest such top down, until `f` returns false for
    /// that cell. An item in several of those cells may come more than once.
    pub fn down_from(&self, b: &Bounds2, top: f64, mut f: impl FnMut(usize, f64) -> bool) {
        let ((x0, z0), (x1, z1)) = cell_span(self.cell, b);
        for cx in x0..=x1 {
            for cz in z0..=z1 {
                let Ok(k) = self.keys.binary_search(&(cx, cz)) else { continue };
                let cell = &self.entries[self.start[k]..self.start[k + 1]];
                let from = cell.partition_point(|&(t, _)| t > top);
                for &(t, i) in &cell[from..] {
                    if !f(i, t) {
                        break;
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn b(x0: f64, z0: f64, x1: f64, z1: f64) -> Bounds2 {
        (Vec2::new(x0, z0), Vec2::new(x1, z1))
    }

    fn b3(lo: (f64, f64, f64), hi: (f64, f64, f64)) -> Bounds3 {
        (Vec3::new(lo.0, lo.1, lo.2), Vec3::new(hi.0, hi.1, hi.2))
    }

    /// A grid for `bounds` that the first `count` of them have joined.
    fn joined(bounds: &[Bounds3], count: usize) -> GrowingGrid {
        let mut g = GrowingGrid::new(bounds);
        for (i, bi) in bounds.iter().enumerate().take(count) {
            g.insert(i, bi);
        }
        g
    }

    #[test]
    fn growing_grid_returns_each_joined_neighbour_once() {
        // Cells 1 wide on every axis; item 0 spans eight cells, item 1
        // touches it, item 2 is far away, item 3 (in cell (0, 0, 0) only)
        // has not joined.
        let bounds = [
            b3((0.5, 0.5, 0.5), (1.5, 1.5, 1.5)),
            b3((1.5, 0.0, 0.0), (2.5, 1.0, 1.0)),
            b3((9.0, 9.0, 9.0), (10.0, 10.0, 10.0)),
            b3((0.0, 0.0, 0.0), (0.9, 0.9, 0.9)),
        ];
        let mut g = joined(&bounds, 3);
        let mut out = Vec::new();
        g.near(&bounds[3], &mut out);
        out.sort_unstable();
        assert_eq!(out, vec![0], "only item 0 shares a cell with item 3");
        g.near(&b3((1.2, 0.2, 0.2), (1.8, 0.8, 0.8)), &mut out);
        out.sort_unstable();
        assert_eq!(out, vec![0, 1], "both, once each, though they share cells");
        // Bounds spanning more cells than items joined: every item.
        g.near(&b3((-100.0, -100.0, -100.0), (100.0, 100.0, 100.0)), &mut out);
        out.sort_unstable();
        assert_eq!(out, vec![0, 1, 2]);
    }

    #[test]
    fn growing_grid_keeps_a_stack_apart_by_height() {
        // A stack of 100 flat boxes 0.01 high: a box meets only those a
        // cell of height from it (cells as tall as the tallest box), and a
        // column query meets every one.
        let bounds: Vec<Bounds3> =
            (0..100).map(|k| b3((0.0, 0.01 * f64::from(k), 0.0), (1.0, 0.01 * f64::from(k + 1), 1.0))).collect();
        let mut g = joined(&bounds, 99);
        let mut out = Vec::new();
        g.near(&bounds[99], &mut out);
        out.sort_unstable();
        assert!(out.contains(&98), "the box it touches: {out:?}");
        assert!(out.len() <= 3, "boxes a cell apart in height or more are not near: {out:?}");
        g.near_column(&bounds[99], &mut out);
        out.sort_unstable();
        assert_eq!(out, (0..99).collect::<Vec<_>>());
    }

    #[test]
    fn columns_scan_a_stack_from_the_top_down_and_stop() {
        // A stack of 50 flat boxes 0.01 high and one box beside it that
        // only touches the stack's bounds at x = 1.
        let mut bounds: Vec<Bounds3> =
            (0..50).map(|k| b3((0.0, 0.01 * f64::from(k), 0.0), (1.0, 0.01 * f64::from(k + 1), 1.0))).collect();
        bounds.push(b3((1.0, 0.0, 0.0), (2.0, 0.3, 1.0)));
        let g = Columns::new(&bounds);
        let mut seen = Vec::new();
        g.down_from(&(Vec2::new(0.2, 0.2), Vec2::new(0.8, 0.8)), 0.255, |i, top| {
            seen.push((i, top));
            seen.len() < 3
        });
        assert_eq!(seen.iter().map(|&(i, _)| i).collect::<Vec<_>>(), vec![24, 23, 22], "tops 0.25, 0.24, 0.23 first");
        // Every item under the bounds, each at its top, highest first.
        let mut all = Vec::new();
        g.down_from(&(Vec2::new(0.5, 0.5), Vec2::new(1.0, 0.6)), f64::INFINITY, |i, top| {
            assert_eq!(top, bounds[i].1.y);
            all.push(i);
            true
        });
        all.sort_unstable();
        all.dedup();
        assert_eq!(all, (0..51).collect::<Vec<_>>(), "the stack and the box that touches it");
    }

    #[test]
    fn disjoint_touching_and_nested() {
        let bounds = [b(0.0, 0.0, 1.0, 1.0), b(1.0, 0.0, 2.0, 1.0), b(3.0, 3.0, 4.0, 4.0), b(0.2, 0.2, 0.4, 0.4)];
        assert_eq!(overlapping_pairs_2d(&bounds), vec![(0, 1), (0, 3)]);
    }

    #[test]
    fn overlapping_in_x_only_is_no_pair() {
        let bounds = [b(0.0, 0.0, 1.0, 1.0), b(0.5, 2.0, 1.5, 3.0)];
        assert!(overlapping_pairs_2d(&bounds).is_empty());
    }

    #[test]
    fn identical_bounds_pair_every_item_in_order() {
        let bounds = vec![b(0.0, 0.0, 1.0, 1.0); 4];
        assert_eq!(overlapping_pairs_2d(&bounds), vec![(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]);
        let (below, above) = neighbours(&bounds);
        assert_eq!(below[3], vec![0, 1, 2]);
        assert_eq!(above[0], vec![1, 2, 3]);
    }

    #[test]
    fn grid_streams_the_same_pairs_most_recent_first() {
        // A small deterministic scatter, sizes 0.05–0.2 and one big item.
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut bounds: Vec<Bounds2> = (0..200)
            .map(|_| {
                let (x, z, w) = (next() - 0.5, next() - 0.5, 0.05 + 0.15 * next());
                b(x, z, x + w, z + 0.8 * w)
            })
            .collect();
        bounds.push(b(-0.2, -0.2, 0.3, 0.3));
        bounds.push(b(1.0, 1.0, 1.1, 1.1)); // touches none
        bounds.push(b(0.3, 0.3, 0.4, 0.4)); // touches the big one at a corner
        let (below, above) = neighbours(&bounds);
        let grid = Grid::new(&bounds);
        for j in 0..bounds.len() {
            let mut got = Vec::new();
            grid.earlier(&bounds, j, |i| {
                got.push(i);
                true
            });
            let mut want = below[j].clone();
            want.reverse();
            assert_eq!(got, want, "item {j}");
            let mut got = Vec::new();
            grid.later(&bounds, j, |i| {
                got.push(i);
                true
            });
            assert_eq!(got, above[j], "item {j}");
        }
        // Stopping early stops.
        let mut seen = 0;
        grid.earlier(&bounds, 202, |_| {
            seen += 1;
            false
        });
        assert_eq!(seen, 1);
    }
}
