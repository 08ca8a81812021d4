//! Effective centres of mass, the seed's way (TabletopKit's
//! `CenterOfMassSolver`, DESIGN §2).
//!
//! From 2D poses only. For each item `i`, every later item `j` whose oriented
//! rectangle overlaps `i`'s contributes a load point: `j`'s 2D centre taken
//! into `i`'s local frame and clamped to `i`'s rectangle. A centre that was
//! inside contributes weight 1 there; one that had to be clamped contributes
//! the *partial support weight* at the clamped point. If any load was added,
//! the effective centre is `(own + Σ w·p) / (1 + Σ w)`, clamped to `i`'s
//! rectangle shrunk on every side by the *inset fraction* of its size.
//! Indirect (chained) overlaps are ignored, as in the sample.
//!
//! Differences from the public copy of the sample, on purpose:
//! * the clamped contact point is converted back to **world** space before it
//!   is averaged; the public copy returns it in the base item's local frame,
//!   which is a bug (it mixes frames);
//! * the garbled first code block of the seed (a `let mut`, a single
//!   averaged result) is ignored; the second block and the prose are the
//!   reference.
//!
//! Masses are not used: the seed weighs every item 1 (mode `believable`
//! uses them).

use crate::geom::Vec2;
use crate::item::Item;
use crate::polygon::ConvexPolygon;
use crate::tolerance::{SEED_INSET_FRACTION, SEED_PARTIAL_SUPPORT_WEIGHT};

/// The seed centre-of-mass solver's two parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeedMassParams {
    /// The effective centre is clamped to the rectangle shrunk on each side
    /// by this fraction of its size. Default
    /// [`SEED_INSET_FRACTION`] = 0.1.
    pub inset_fraction: f64,
    /// Weight of a later item whose centre lies outside the base rectangle.
    /// Default [`SEED_PARTIAL_SUPPORT_WEIGHT`] = 0.3.
    pub partial_support_weight: f64,
}

impl Default for SeedMassParams {
    fn default() -> Self {
        Self { inset_fraction: SEED_INSET_FRACTION, partial_support_weight: SEED_PARTIAL_SUPPORT_WEIGHT }
    }
}

/// A local rectangle in an item's frame: `[min.x, max.x] × [min.z, max.z]`.
#[derive(Clone, Copy, Debug)]
struct LocalRect {
    min: Vec2,
    max: Vec2,
}

impl LocalRect {
    fn of(item: &Item) -> Self {
        Self { min: item.bbox.min.xz(), max: item.bbox.max.xz() }
    }

    fn contains(self, p: Vec2) -> bool {
        p.x >= self.min.x && p.x <= self.max.x && p.z >= self.min.z && p.z <= self.max.z
    }

    fn clamp(self, p: Vec2) -> Vec2 {
        Vec2::new(p.x.clamp(self.min.x, self.max.x), p.z.clamp(self.min.z, self.max.z))
    }

    fn inset(self, fraction: f64) -> Self {
        let d = (self.max - self.min) * fraction;
        // A fraction ≥ 0.5 would invert the rectangle: collapse it onto the
        // centre instead.
        let c = (self.min + self.max) * 0.5;
        let min = Vec2::new((self.min.x + d.x).min(c.x), (self.min.z + d.z).min(c.z));
        let max = Vec2::new((self.max.x - d.x).max(c.x), (self.max.z - d.z).max(c.z));
        Self { min, max }
    }
}

/// One contact the seed solver assumed: where a later item loads an
/// earlier one, and with what weight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeedLoad {
    /// The later (loading) item's index.
    pub from: usize,
    /// World table point of the load.
    pub point: Vec2,
    /// Its weight: 1, or the partial support weight.
    pub weight: f64,
}

/// The item's footprint as a polygon, or `None` when rounding makes it
/// degenerate (a sub-nanometre box far from the origin): such an item
/// overlaps nothing.
pub(crate) fn footprint_polygon(item: &Item) -> Option<ConvexPolygon> {
    ConvexPolygon::new(&item.bbox.footprint(item.pose)).ok()
}

/// The effective centre of mass of every item (world table points), in
/// placement order. `overlaps(i, j)` lists, for `i`, the later items `j`
/// whose footprints overlap `i`'s; [`seed_centers_of_mass`] computes it by
/// brute force.
pub fn seed_centers_of_mass_with(
    items: &[Item],
    params: SeedMassParams,
    mut later_overlapping: impl FnMut(usize, &mut Vec<usize>),
) -> Vec<Vec2> {
    let mut out = Vec::with_capacity(items.len());
    let mut js = Vec::new();
    for (i, item) in items.iter().enumerate() {
        js.clear();
        later_overlapping(i, &mut js);
        out.push(seed_center_of_mass(item, js.iter().map(|&j| &items[j]), params));
    }
    out
}

/// [`seed_centers_of_mass_with`] with every pair of footprints tested.
#[must_use]
pub fn seed_centers_of_mass(items: &[Item], params: SeedMassParams) -> Vec<Vec2> {
    let polys: Vec<Option<ConvexPolygon>> = items.iter().map(footprint_polygon).collect();
    seed_centers_of_mass_with(items, params, |i, out| {
        if let Some(pi) = &polys[i] {
            for (j, pj) in polys.iter().enumerate().skip(i + 1) {
                if pj.as_ref().is_some_and(|pj| pi.overlaps(pj)) {
                    out.push(j);
                }
            }
        }
    })
}

/// One item's effective centre given the later items that overlap it.
#[must_use]
pub fn seed_center_of_mass<'a>(item: &Item, above: impl Iterator<Item = &'a Item>, params: SeedMassParams) -> Vec2 {
    let rect = LocalRect::of(item);
    let rot = item.pose.rot();
    let origin = item.pose.position();
    let own = item.center_2d();
    let mut weighted = Vec2::ZERO;
    let mut total = 0.0;
    for other in above {
        let local = rot.apply_inverse(other.center_2d() - origin);
        let (point, weight) =
            if rect.contains(local) { (local, 1.0) } else { (rect.clamp(local), params.partial_support_weight) };
        weighted += (origin + rot.apply(point)) * weight;
        total += weight;
    }
    if total > 0.0 {
        let center = (own + weighted) / (1.0 + total);
        let local = rot.apply_inverse(center - origin);
        let clamped = rect.inset(params.inset_fraction).clamp(local);
        origin + rot.apply(clamped)
    } else {
        own
    }
}

/// The seed's effective centre of mass ([`seed_center_of_mass`], with
/// `params`) over at most `limit` of the later items whose footprints
/// overlap each item, the nearest in placement order, streamed from a grid:
/// mode `seed` with its spatial index (`limit` unbounded: the same centres
/// as [`seed_centers_of_mass`]), and mode `believable`'s cold start
/// (`pile_lp::solve_pile_with`; a bounded `limit` makes it O(N · limit),
/// where all of them would be quadratic in an aligned stack — beyond the
/// first few the loads of a tall stack all land on its first cards).
#[must_use]
pub fn load_centers(items: &[Item], params: SeedMassParams, limit: usize) -> Vec<Vec2> {
    let polys: Vec<Option<ConvexPolygon>> = items.iter().map(footprint_polygon).collect();
    let foot: Vec<_> = polys
        .iter()
        .zip(items)
        .map(|(p, it)| {
            p.as_ref().map_or_else(|| crate::spatial::reach_bounds(it), |p| crate::spatial::polygon_bounds(p.corners()))
        })
        .collect();
    let grid = crate::spatial::Grid::new(&foot);
    seed_centers_of_mass_with(items, params, |i, out| {
        if let Some(pi) = &polys[i] {
            grid.later(&foot, i, |j| {
                if polys[j].as_ref().is_some_and(|pj| pi.overlaps(pj)) {
                    out.push(j);
                }
                out.len() < limit
            });
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::{Box3, Pose2};

    fn card(x: f64, z: f64) -> Item {
        Item::new("c", Pose2::new(x, z, 0.0), Box3::from_size(2.0, 0.01, 1.0))
    }

    #[test]
    fn no_load_keeps_own_centre() {
        let items = [card(1.0, 2.0)];
        assert_eq!(seed_centers_of_mass(&items, SeedMassParams::default()), vec![Vec2::new(1.0, 2.0)]);
    }

    #[test]
    fn full_weight_inside() {
        // Base at 0, card on top centred at x = 0.5 (inside): weight 1.
        // (0 + 0.5) / 2 = 0.25, inside the inset [-0.8, 0.8].
        let items = [card(0.0, 0.0), card(0.5, 0.0)];
        let c = seed_centers_of_mass(&items, SeedMassParams::default());
        assert_eq!(c[0], Vec2::new(0.25, 0.0));
    }

    #[test]
    fn partial_weight_outside_is_clamped_to_edge() {
        // Top card centred at x = 1.5, outside the base [-1, 1]: clamped to
        // x = 1 with weight 0.3. Centre (0 + 0.3 * 1) / 1.3.
        let items = [card(0.0, 0.0), card(1.5, 0.0)];
        let c = seed_centers_of_mass(&items, SeedMassParams::default());
        assert!((c[0].x - 0.3 / 1.3).abs() < 1e-15, "{:?}", c[0]);
        assert_eq!(c[0].z, 0.0);
    }

    #[test]
    fn inset_clamp_limits_the_shift() {
        // Three cards piled at x = 0.95 on a base at 0: (0 + 3·0.95) / 4 =
        // 0.7125, inside; with inset 0.3 the limit is 1 - 0.6 = 0.4.
        let items = [card(0.0, 0.0), card(0.95, 0.0), card(0.95, 0.0), card(0.95, 0.0)];
        let p = SeedMassParams { inset_fraction: 0.3, ..SeedMassParams::default() };
        let c = seed_centers_of_mass(&items, p);
        assert!((c[0].x - 0.4).abs() < 1e-15, "{:?}", c[0]);
        let c = seed_centers_of_mass(&items, SeedMassParams::default());
        assert!((c[0].x - 0.7125).abs() < 1e-15, "{:?}", c[0]);
    }

    #[test]
    fn contact_point_is_in_world_space_for_a_rotated_base() {
        // The sample's local-space bug would put the load at local (1, 0),
        // i.e. world (1, 0) for an unrotated frame, but here the base is
        // yawed 90° (local +X is world -Z) and moved to (5, 5).
        let mut base = card(5.0, 5.0);
        base.pose.yaw = core::f64::consts::FRAC_PI_2;
        let top = card(5.0, 3.5); // centre 1.5 along local +X: clamped to 1.
        let c = seed_center_of_mass(&base, [&top].into_iter(), SeedMassParams::default());
        assert!((c.x - 5.0).abs() < 1e-12 && (c.z - (5.0 - 0.3 / 1.3)).abs() < 1e-12, "{c:?}");
    }
}
