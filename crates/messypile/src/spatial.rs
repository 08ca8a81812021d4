//! Broad phase in the table plane: which items can overlap which, so the
//! solvers clip and weigh only those (issue 5: cost follows the overlaps,
//! not N²).
//!
//! A sort-and-sweep over axis-aligned bounds in `(x, z)` (Baraff 1992, the
//! one-axis form): sort by the low `x`, and for each item scan forward while
//! the next low `x` is within its high `x`. O(N log N + pairs) time, O(N +
//! pairs) memory, and deterministic: ties are broken by index and the pairs
//! come out sorted. Bounds that only touch count as overlapping, so the
//! candidate sets are always supersets of what exact tests accept — the
//! index is a pure optimisation, and the layouts are bit-identical with it
//! switched off ([`crate::Config::spatial_index`], tested).

use crate::geom::Vec2;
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
#[must_use]
pub fn overlapping_pairs_2d(bounds: &[Bounds2]) -> Vec<(usize, usize)> {
    let mut pairs = Vec::new();
    sweep(bounds, |i, j| pairs.push((i, j)));
    pairs.sort_unstable();
    pairs
}

/// For each item, the earlier items (ascending) and the later items
/// (ascending) whose bounds overlap its own.
#[must_use]
pub fn neighbours(bounds: &[Bounds2]) -> (Vec<Vec<usize>>, Vec<Vec<usize>>) {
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

#[cfg(test)]
mod tests {
    use super::*;

    fn b(x0: f64, z0: f64, x1: f64, z1: f64) -> Bounds2 {
        (Vec2::new(x0, z0), Vec2::new(x1, z1))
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
}
