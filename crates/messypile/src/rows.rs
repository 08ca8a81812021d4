//! Mode `believable`'s rows at the current poses ([`crate::believable`]):
//! the table's, each overlapping pair's (the later item's lower surface on
//! or above the earlier one's upper surface over the uncovered pieces of
//! its shadow), and side contacts' (the later box beyond the earlier one
//! along a steep separating axis, at the vertices of their contact
//! manifold); what each row stands for (`RowKind`), to turn its
//! multiplier into a contact force; and the rows' connected components,
//! solved apart. The believable module's doc (Side contacts, Under an
//! earlier item, Rows between cards) says why each is as it is, with the
//! measurements.

use crate::believable::{is_thin, Theta, HEIGHT_STEP_SIZES, SLOPE_STEP};
use crate::check::{separation, Obb};
use crate::faces::{bottom_corners_linear, faces, pair_linear, pose_of, Face, Faces};
use crate::geom::{Pose3, Vec2, Vec3};
use crate::item::Item;
use crate::manifold::{manifold, ManifoldPoint, NearFeature, MAX_VERTICES as MAX_MANIFOLD};
use crate::pile_lp::PileRow;
use crate::polygon::ConvexPolygon;
use crate::spatial::{bounds_touch, polygon_bounds, Bounds2, Grid};
use crate::tolerance::LINEAR_SLOP_M;

/// What a row stands for, to turn its multiplier into a contact force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum RowKind {
    /// The bottom corner (index into `Box3::corners`).
    Table(usize),
    Pair {
        below: usize,
        point: Vec2,
        faces: (usize, usize),
    },
    /// A slope bound (0: +a, 1: −a, 2: +b, 3: −b).
    Bound(usize),
    /// The item's material point `point` (box frame) beyond the point of
    /// `below` under it along `axis` (a side contact's manifold vertex,
    /// `push_side_rows`).
    Side {
        below: usize,
        point: Vec3,
        axis: Vec3,
    },
}

impl RowKind {
    /// This kind with its item below renumbered by `map` (`None` when `map`
    /// has no number for it).
    pub(crate) fn with_below(self, map: impl Fn(usize) -> Option<usize>) -> Option<Self> {
        Some(match self {
            Self::Pair { below, point, faces } => Self::Pair { below: map(below)?, point, faces },
            Self::Side { below, point, axis } => Self::Side { below: map(below)?, point, axis },
            k @ (Self::Table(_) | Self::Bound(_)) => k,
        })
    }
}

/// Two boxes, one of them thick, closer than this (metres) across a steep
/// separating axis get side-contact rows (believable module doc, Side contacts):
/// about what one SLP step can move a die's corner (a 16 mm die tilting by
/// the initial trust region, 0.1, moves it 1.6 mm).
pub const SIDE_CONTACT_GAP_M: f64 = 0.002;

/// A separating axis closer to horizontal than this (its y component)
/// makes two boxes a side contact (believable module doc, Side contacts): a die
/// beside a die on a card tilted 15° is separated by an axis of y 0.26,
/// where the pair's faces still have rows ([`FACE_MIN_NORMAL_Y`](crate::believable::FACE_MIN_NORMAL_Y), 0.2),
/// but rows that say "the later one on top". Measured (items out of
/// equilibrium and not reported past friction, the report's seeds), 0.2,
/// 0.35, 0.5 and 0.7: thick 52 (42 piles) 225, 226, 217, 227; thick 100
/// (42) 881, –, 749, 784; thick 200 (34) 1 933, –, 1 717, –; mixed 100
/// (42) 105, –, 98, –; thick 10 (42) 12, –, 13, –.
pub const SIDE_MAX_NORMAL_Y: f64 = 0.5;

/// The corners of each box within this of its extreme along the axis take
/// part in a side contact's rows (metres): a face's four corners where the
/// face is nearly square to the axis, an edge's two. Measured (items out
/// of equilibrium and not reported past friction, the report's seeds, 42
/// piles each), 0.2, 0.5, 1 and 2 mm: thick 52 230, 225, 211, 226; mixed
/// 100 104, 105, 105, –; at 0.5 and 1 mm thick 10 12 and 12, thick 100 881
/// and 847, but thick 200 (34 piles) 1 933 and 2 132 (3 039 and 3 190 over
/// the three thick counts). The gap ([`SIDE_CONTACT_GAP_M`]) 1, 2 and 4 mm:
/// thick 52 228, 225, 244; mixed 100 105 at each. (Those with corner-pair
/// rows.) With the manifold's rows (session 25; out of equilibrium with
/// those reported past friction held, thick 52 + thick 100, 42 piles each,
/// summed over `messypile report --seed` 1, 1000 and 5000): 0.1 mm 172,
/// 0.15 mm 165, 0.25 mm 172, 0.5 mm 215, 1 mm 225 (corner-pair rows at
/// 0.5 mm: 276). A narrower band makes a
/// face that is not quite square to the axis an edge of it, which is what
/// it touches with.
pub const SIDE_CORNER_BAND_M: f64 = 0.00025;

/// Rows "j beyond i along `axis`" (the separating axis of i and j,
/// pointing from i to j), linearised in both items' θ: one at each vertex
/// of the contact manifold (`crate::manifold`) of j's corners near its
/// lowest along the axis and i's near its highest ([`SIDE_CORNER_BAND_M`]),
/// each the gap between the two boxes' material points over the vertex.
fn push_side_rows(
    items: &[Item],
    i: usize,
    j: usize,
    fs: &[Faces],
    axis: Vec3,
    rows: &mut Vec<PileRow>,
    kinds: &mut Vec<RowKind>,
) {
    // The slope gradient of a material point (box frame) along the axis.
    let grad = |it: usize, local: Vec3| {
        let proj = |k: usize| axis.dot(fs[it].poses[k].transform_point(local));
        [(proj(1) - proj(2)) / (2.0 * SLOPE_STEP), (proj(3) - proj(4)) / (2.0 * SLOPE_STEP), axis.y]
    };
    // Rows at the contact manifold's vertices, the two boxes' material
    // points over each on one line along the axis (`crate::manifold`).
    let mut m = [ManifoldPoint::default(); MAX_MANIFOLD];
    let count = side_manifold(&fs[j].world[0], &fs[i].world[0], axis, &mut m);
    let (lj, li) = (items[j].bbox.corners(), items[i].bbox.corners());
    for p in &m[..count] {
        let (local_j, local_i) = (p.upper.combine(&lj), p.lower.combine(&li));
        let (hj, hi) = (axis.dot(p.upper.combine(&fs[j].world[0])), axis.dot(p.lower.combine(&fs[i].world[0])));
        rows.push(PileRow {
            up: j,
            down: Some(i),
            g_up: grad(j, local_j),
            g_down: grad(i, local_i).map(|x| -x),
            rhs: hi - hj,
        });
        kinds.push(RowKind::Side { below: i, point: local_j, axis });
    }
}

/// The contact manifold of a side contact (`crate::manifold`) of the box
/// with world corners `upper` (the one `axis` points to) against `lower`:
/// the hull of the corners of each within [`SIDE_CORNER_BAND_M`] of its
/// extreme along the axis (`upper`'s lowest, `lower`'s highest), in the
/// plane across the axis, met. Returns how many of `out` were written (0
/// when a feature is empty).
fn side_manifold(upper: &[Vec3; 8], lower: &[Vec3; 8], axis: Vec3, out: &mut [ManifoldPoint; MAX_MANIFOLD]) -> usize {
    // Along the axis: every corner; in the plane across it, where they lie.
    let (t1, t2) = crate::check::tangents(axis);
    let across = |w: &[Vec3; 8]| w.map(|p| Vec2::new(p.dot(t1), p.dot(t2)));
    let (pu, pl) = (upper.map(|p| axis.dot(p)), lower.map(|p| axis.dot(p)));
    let lo_u = pu.iter().copied().fold(f64::INFINITY, f64::min);
    let hi_l = pl.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let near = |p: &[f64; 8], keep: &dyn Fn(f64) -> bool| {
        let mut chosen = [0usize; 8];
        let mut n = 0;
        for c in (0..8).filter(|&c| keep(p[c])) {
            chosen[n] = c;
            n += 1;
        }
        (chosen, n)
    };
    let (cu, nu) = near(&pu, &|h| h <= lo_u + SIDE_CORNER_BAND_M);
    let (cl, nl) = near(&pl, &|h| h >= hi_l - SIDE_CORNER_BAND_M);
    match (NearFeature::new(&across(upper), &cu[..nu]), NearFeature::new(&across(lower), &cl[..nl])) {
        (Some(fu), Some(fl)) => manifold(&fu, &fl, out),
        _ => 0,
    }
}

/// Where a side contact's force acts on the poses returned: the vertex of
/// the two boxes' contact manifold there ([`side_manifold`], on the row's
/// axis) nearest `at` (the upper item's material point the row was built
/// at), taken on the upper box. The rows' material points are those of the
/// poses they were built at; the last step and the exact passes move both
/// boxes, and a point carried along with the upper one slides across the
/// contact, off the lower box (measured: 15–340 µm off it, in 4 of 6 000
/// random piles of 2–23 items, `tests/believable.rs`,
/// `contact_forces_act_where_items_touch`). `at` itself when the boxes no
/// longer have a manifold on that axis. Where that vertex is off the lower
/// box by more than the contact tolerance (the boxes have turned, so that
/// they now touch across another axis: 340 µm off it, in one of those
/// piles), the same on the axis that separates them at the poses returned
/// (`separation`, pointing from `lower` to `upper`).
pub(crate) fn side_force_point(upper: &Obb, lower: &Obb, axis: Vec3, separating: Vec3, at: Vec3) -> Vec3 {
    let (wu, wl) = (upper.corners(), lower.corners());
    let nearest = |axis: Vec3| {
        let mut m = [ManifoldPoint::default(); MAX_MANIFOLD];
        let count = side_manifold(&wu, &wl, axis, &mut m);
        let mut best: Option<(f64, Vec3)> = None;
        for q in m[..count].iter().map(|p| p.upper.combine(&wu)) {
            let d = (q - at).length_squared();
            if best.is_none_or(|(b, _)| d < b) {
                best = Some((d, q));
            }
        }
        best.map(|(_, q)| q)
    };
    let on_lower = |q: &Vec3| lower.inflated(crate::check::CONTACT_TOLERANCE_M).contains(*q);
    nearest(axis)
        .filter(on_lower)
        .or_else(|| nearest(separating).filter(on_lower))
        .or_else(|| nearest(axis))
        .unwrap_or(at)
}

/// The point of a convex polygon nearest `p`: `p` inside it, else the
/// nearest point of its edges.
pub(crate) fn nearest_in(poly: &ConvexPolygon, p: Vec2) -> Vec2 {
    if poly.contains(p, 0.0) {
        return p;
    }
    let c = poly.corners();
    let mut best = (f64::INFINITY, p);
    for (k, &a) in c.iter().enumerate() {
        let (q, _) = crate::manifold::nearest_on_segment(a, c[(k + 1) % c.len()], p);
        let d = (q - p).length_squared();
        if d < best.0 {
            best = (d, q);
        }
    }
    best.1
}

/// Builds the linearised rows at `th` (in increments δθ), with pruning.
pub(crate) fn build_rows(
    items: &[Item],
    th: &[Theta],
    trust: &[f64],
    vertical: bool,
    features: bool,
    rows: &mut Vec<PileRow>,
    kinds: &mut Vec<RowKind>,
) {
    build_rows_of(items, th, trust, (vertical, features), None, rows, kinds);
}

/// [`build_rows`], of item `only`'s rows alone when it is given (the
/// items below it fixed: `rest_alone`'s single-item rounds).
pub(crate) fn build_rows_of(
    items: &[Item],
    th: &[Theta],
    trust: &[f64],
    (vertical, features): (bool, bool),
    only: Option<usize>,
    rows: &mut Vec<PileRow>,
    kinds: &mut Vec<RowKind>,
) {
    rows.clear();
    kinds.clear();
    // Feature rows (plane phase of a pile of cards, believable module doc) read every
    // box corner at all five poses; other rows only at the current one.
    let features = features && !vertical;
    // Candidate pairs: overlapping bounds of the shadows.
    // Heights do not matter for "overlap in the table plane": the boxes'
    // bounds in x and z, streamed most recent first by a grid (memory O(N);
    // the pair lists it replaces were 1.2 GB for a 10 000-card stack).
    let bounds_at = |it: &Item, pose: Pose3| {
        let (lo, hi) = Obb::new(it, pose).aabb();
        (lo.xz(), hi.xz())
    };
    let (fs, bounds): (Vec<Faces>, Vec<Bounds2>) = match only {
        None => {
            let fs: Vec<Faces> = items.iter().zip(th).map(|(it, &t)| faces(it, t, features)).collect();
            let bounds = items.iter().zip(&fs).map(|(it, f)| bounds_at(it, f.poses[0])).collect();
            (fs, bounds)
        }
        // For one item's rows, the faces of the items the grid can hand it
        // (bounds that overlap or touch its own: `bounds_touch`, the test
        // `Grid::earlier` filters by); the others' are never read, and an
        // empty stand-in saves
        // `rest_alone` building every face of the pile in each of its
        // rounds (callgrind, `examples/probe thick 200 1 0`: 17.66 →
        // 17.48 G instructions, the same bits).
        Some(o) => {
            let bounds: Vec<Bounds2> = items.iter().zip(th).map(|(it, &t)| bounds_at(it, pose_of(it, t))).collect();
            let fs = items
                .iter()
                .zip(th)
                .enumerate()
                .map(|(i, (it, &t))| {
                    if i == o || (i < o && bounds_touch(&bounds[i], &bounds[o])) {
                        faces(it, t, features)
                    } else {
                        Faces::unused()
                    }
                })
                .collect();
            (fs, bounds)
        }
    };
    let grid = Grid::new(&bounds);
    // Boxes for the side contacts' separating axes; a pile of cards alone
    // has none (believable module doc, Side contacts).
    let obbs: Vec<Obb> = if items.iter().all(is_thin) {
        Vec::new()
    } else {
        items.iter().zip(&fs).map(|(it, f)| Obb::new(it, f.poses[0])).collect()
    };
    let mut reach_sum = 0.0;
    // Per-item scratch, kept across items.
    let mut uncovered: Vec<ConvexPolygon> = Vec::new();
    let mut uncovered_bounds: Vec<Bounds2> = Vec::new();
    let mut pair_points: Vec<(usize, usize, Vec2)> = Vec::new();
    let mut next: Vec<ConvexPolygon> = Vec::new();
    let mut next_bounds: Vec<Bounds2> = Vec::new();
    for (j, item) in items.iter().enumerate() {
        if only.is_some_and(|o| o != j) {
            // (The height bound below grows along the order.)
            reach_sum += HEIGHT_STEP_SIZES * item.bbox.size().length();
            continue;
        }
        // Table: every bottom corner above y = 0.
        for (c, h, g) in bottom_corners_linear(item, &fs[j].poses) {
            rows.push(PileRow { up: j, down: None, g_up: g, g_down: [0.0; 3], rhs: -h });
            kinds.push(RowKind::Table(c));
        }
        // Slope bounds, and a bound on the height step: an item never needs
        // to rise by more than a few of its own sizes plus what the items
        // below it can rise (without a bound a steep face's linearisation
        // can throw an item far up).
        // An item may have to climb over everything placed before it (and
        // follow them when they rise): the bound grows along the order.
        reach_sum += HEIGHT_STEP_SIZES * item.bbox.size().length();
        let reach = reach_sum;
        for (slot, (g, bound)) in [
            ([1.0, 0.0, 0.0], trust[j]),
            ([-1.0, 0.0, 0.0], trust[j]),
            ([0.0, 1.0, 0.0], trust[j]),
            ([0.0, -1.0, 0.0], trust[j]),
            ([0.0, 0.0, -1.0], reach),
        ]
        .into_iter()
        .enumerate()
        {
            rows.push(PileRow { up: j, down: None, g_up: g, g_down: [0.0; 3], rhs: -bound });
            kinds.push(RowKind::Bound(slot));
        }
        let Some(sj) = fs[j].shadow else { continue };
        // What of j's shadow is not yet covered by a later-placed item
        // below it: earlier items, most recent first, can only hold j up
        // where they show through (the rest is implied, point by point, by
        // the items in between). A conservative superset when the piece
        // budget runs out.
        uncovered.clear();
        uncovered.push(sj);
        // Each piece's bounds: a piece clear of i's box is passed over
        // without a clip (`apart`).
        uncovered_bounds.clear();
        uncovered_bounds.push(polygon_bounds(sj.corners()));
        grid.earlier(&bounds, j, |i| {
            let Some(si) = &fs[i].shadow else { return true };
            let near = |b: &Bounds2| !apart(b, &bounds[i]);
            // Visible through some uncovered piece? Then i can hold j up:
            // rows at the corners of the face cells over their whole
            // overlap (cutting them to the pieces would only add
            // near-duplicate rows, which make the LP degenerate).
            // Any overlap with what is left counts, however small: a small
            // item can rest on a sliver of a larger one.
            // The boxes' exact separation, where one of them is thick (a
            // pile of cards alone has no boxes: believable module doc, Side contacts).
            let sep =
                (!obbs.is_empty() && (!is_thin(&items[i]) || !is_thin(item))).then(|| separation(&obbs[i], &obbs[j]));
            // Apart across an axis that falls from i to j: j lies under i,
            // clear of it, so i neither holds j up nor covers its shadow
            // (believable module doc, Under an earlier item).
            if sep.is_some_and(|(gap, axis)| gap > LINEAR_SLOP_M && axis.y < 0.0) {
                return true;
            }
            let touched = uncovered.iter().zip(&uncovered_bounds).any(|(p, b)| near(b) && p.intersection(si).is_some());
            // Row "j's face gj on or above i's face fi at v".
            let push_pair_row = |fi: &Face, gj: &Face, v: Vec2, rows: &mut Vec<PileRow>, kinds: &mut Vec<RowKind>| {
                // In the polish, vertical forces (believable module doc): both ends
                // alike, since a row whose two ends disagreed would push
                // one item horizontally and not the other.
                let (hf, gf) = fi.linear(&items[i], th[i], v, vertical, &fs[i].poses);
                let (hg, gg) = gj.linear(item, th[j], v, vertical, &fs[j].poses);
                // In the plane phase, the contact's feature (`pair_linear`;
                // the polish wants vertical forces there, believable module doc); its
                // gap at the current poses is the fixed point's, to
                // rounding.
                let gradients = if features { pair_linear(fi, gj, v, &fs[i].world, &fs[j].world) } else { None };
                let (g_up, g_down) = gradients.unwrap_or((gg, gf.map(|x| -x)));
                rows.push(PileRow { up: j, down: Some(i), g_up, g_down, rhs: hf - hg });
                kinds.push(RowKind::Pair { below: i, point: v, faces: (fi.id, gj.id) });
            };
            // Two boxes, one of them thick, apart (or touching) across a
            // steep axis that rises from i to j: a side contact, which the
            // shadow-overlap rows ("j over i") get wrong; rows on that axis
            // instead (believable module doc, Side contacts).
            let side = sep.and_then(|(gap, axis)| {
                (gap > -LINEAR_SLOP_M && gap < SIDE_CONTACT_GAP_M && axis.y > 0.0 && axis.y < SIDE_MAX_NORMAL_Y)
                    .then_some(axis)
            });
            if let Some(axis) = side {
                push_side_rows(items, i, j, &fs, axis, rows, kinds);
            } else if touched {
                pair_points.clear();
                let sides = fs[i].tilt + fs[j].tilt > SIDE_FACE_TILT_SUM;
                for fi in fs[i].up.iter().filter(|f| sides || !f.side) {
                    let Some(fr) = fi.poly.intersection(&sj) else { continue };
                    for gj in fs[j].down.iter().filter(|f| sides || !f.side) {
                        let Some(cell) = fr.intersection(&gj.poly) else { continue };
                        for &v in cell.corners() {
                            // Corners of neighbouring cells coincide; nearly
                            // coincident rows only make the LP degenerate.
                            if pair_points.iter().any(|&(fa, ga, p): &(usize, usize, Vec2)| {
                                fa == fi.id
                                    && ga == gj.id
                                    && (p - v).length_squared() < MERGE_DISTANCE_M * MERGE_DISTANCE_M
                            }) {
                                continue;
                            }
                            pair_points.push((fi.id, gj.id, v));
                            push_pair_row(fi, gj, v, rows, kinds);
                        }
                    }
                }
                if pair_points.is_empty() && is_thin(&items[i]) && is_thin(item) {
                    // The shadows overlap where neither the top face of i
                    // nor the bottom face of j reaches: a corner of j over
                    // the strip of i's upward-facing edge (a tilted card's
                    // is ~20 µm wide), or the reverse. The top of i there is
                    // its top plane, extended (its edge lies within
                    // thickness × sin² tilt below it), and likewise j's
                    // bottom: rows at the corners of the shadows' overlap.
                    // Without them the LP pushed such a corner microns into
                    // the edge and the exact pass lifted the card and the
                    // pile on it a card's thickness (test
                    // `deal_of_200_report_pile_8_rests_a_card_corner_on_a_cards_edge`;
                    // `messypile report --piles 34 --counts 200`, items out
                    // of equilibrium: deal 46 → 24, mixed 431 → 394, thick
                    // 4 048 → 4 042, the rest unchanged; for a thick item
                    // below, whose edge strip is millimetres wide, the
                    // extended plane floats what rests there: thick piles
                    // of 52, 42 seeds, 705 → 735).
                    let top = fs[i].up.iter().find(|f| !f.side);
                    let bottom = fs[j].down.iter().find(|f| f.bottom);
                    if let (Some(fi), Some(gj), Some(cell)) = (top, bottom, si.intersection(&sj)) {
                        for &v in cell.corners() {
                            push_pair_row(fi, gj, v, rows, kinds);
                        }
                    }
                }
            }
            if !touched || uncovered.len() > MAX_UNCOVERED_PIECES {
                return true;
            }
            next.clear();
            next_bounds.clear();
            let min_area = MIN_PIECE_FRACTION * sj.area();
            for (piece, b) in uncovered.iter().zip(&uncovered_bounds) {
                if near(b) && piece.overlaps(si) {
                    let from = next.len();
                    piece.difference_into(si, &mut next);
                    let mut kept = from;
                    for q in from..next.len() {
                        if next[q].area() >= min_area && !narrow(&next[q]) {
                            next[kept] = next[q];
                            kept += 1;
                        }
                    }
                    next.truncate(kept);
                    next_bounds.extend(next[from..].iter().map(|p| polygon_bounds(p.corners())));
                } else {
                    // Left whole: its area was kept when it was made.
                    next.push(*piece);
                    next_bounds.push(*b);
                }
            }
            core::mem::swap(&mut uncovered, &mut next);
            core::mem::swap(&mut uncovered_bounds, &mut next_bounds);
            // Covered: nothing further down can hold j up.
            !uncovered.is_empty()
        });
    }
}

/// Corners of one face pair closer than this are one row, metres (0.1 µm).
pub const MERGE_DISTANCE_M: f64 = 1e-7;

/// Bounds farther apart than this on an axis hold polygons that cannot
/// meet (metres, a thousandth of the base length): every corner a clip
/// makes lies within both polygons up to rounding (~1e-17 m at table
/// scale), so the clip of two polygons whose bounds are this far apart is
/// empty, and skipping it changes no output.
pub const APART_GAP_M: f64 = 1e-3 * crate::tolerance::LINEAR_SLOP_M;

/// Whether two bounds are more than [`APART_GAP_M`] apart on an axis.
pub(crate) fn apart((lo_a, hi_a): &Bounds2, (lo_b, hi_b): &Bounds2) -> bool {
    lo_a.x > hi_b.x + APART_GAP_M
        || lo_b.x > hi_a.x + APART_GAP_M
        || lo_a.z > hi_b.z + APART_GAP_M
        || lo_b.z > hi_a.z + APART_GAP_M
}

/// Side faces of a pair take part only when the two items' tilts add up
/// to more than this (radians, 45°). A side face is steeper than 90° minus
/// its item's tilt, and a rigid bottom face can only dip below the top
/// face's edge into it when it is steeper still; below 45° together with a
/// margin that never happens, and leaving them out keeps the LP small and
/// free of near-duplicate rows. (The exact final pass is the backstop.)
pub const SIDE_FACE_TILT_SUM: f64 = core::f64::consts::FRAC_PI_4;

/// Uncovered pieces smaller than this fraction of the item's own shadow are
/// dropped: a rigid bottom cannot dip measurably into a hole a millionth of
/// its size (and the exact final pass is the backstop).
pub const MIN_PIECE_FRACTION: f64 = 1e-6;

/// Uncovered pieces narrower than this are dropped too, metres (0.4 mm;
/// a piece's width taken as `2 · area / perimeter`, a strip's width, half
/// a square's side). Every point of such a piece lies within the width of
/// the edge of an item placed between the two, which lies on the lower
/// item there, so the upper item's rigid bottom reaches the lower item in
/// it only by dipping a covering item's thickness (a card's 0.3 mm at
/// least) within 0.4 mm: leaning over 37° on what covers it. An aligned
/// stack's jitter leaves such strips along every card's edges, and each
/// kept one let the walk go on to the cards below and gave them rows
/// (2 516 rows for the stack of 52, `examples/probe stack 52 1`; 1 019
/// with this; 18 215 for the stack of 1 000, 69 417 before). Restoration
/// and the exact final pass stay the backstop. Measured at 0.5 mm on the
/// report's seeds (42 piles; 34 at 200), medians a pile: stacks of 52, 100
/// and 200 4.2 → 2.2 ms, 9.8 → 5.5 ms, 17 → 7.0 ms; deals of 200 159 →
/// 134 ms, fans of 200 827 → 771 ms; every measure of the deals and fans
/// of 52 and 100 the same; out of equilibrium with those reported past
/// friction held, thick 52 14 → 11, thick 100 56 → 45, mixed 100 8 → 8,
/// deals of 200 2 → 1. At 0.5 mm one fan of 200 (the report's k = 31)
/// took 11 897 LP exchanges, against 2 187 without: two rounds whose walk
/// back from the warm start ran into thousands of exchanges; at 0.4 and
/// 0.6 mm 1 179 and 2 635 (the walk's trouble is a lead, BENCHMARKS.md).
pub const MIN_PIECE_WIDTH_M: f64 = 4e-4;

/// Whether a piece is narrower than [`MIN_PIECE_WIDTH_M`].
pub(crate) fn narrow(piece: &ConvexPolygon) -> bool {
    let c = piece.corners();
    let perimeter: f64 = (0..c.len()).map(|k| (c[(k + 1) % c.len()] - c[k]).length()).sum();
    2.0 * piece.area() < MIN_PIECE_WIDTH_M * perimeter
}

/// Past this many uncovered pieces the bookkeeping stops subtracting (the
/// rows then stay correct, only more numerous).
pub const MAX_UNCOVERED_PIECES: usize = 48;

/// Connected components of the pair rows (union–find, smallest index as
/// the root, so the grouping is deterministic).
pub(crate) fn components(n: usize, rows: &[PileRow]) -> Vec<usize> {
    let mut parent: Vec<usize> = (0..n).collect();
    pub(crate) fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    for r in rows {
        if let Some(d) = r.down {
            let (a, b) = (find(&mut parent, r.up), find(&mut parent, d));
            if a != b {
                parent[a.max(b)] = a.min(b);
            }
        }
    }
    (0..n).map(|i| find(&mut parent, i)).collect()
}
