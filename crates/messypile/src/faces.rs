//! The faces of a posed box, for mode `believable`'s rows
//! ([`crate::believable`]): each face's polygon in the table plane and its
//! plane at the current θ and at the four slope-perturbed θ (for central
//! differences), the contact features of two faces (a corner over a face,
//! two edges crossing) and their gaps linearised in both items' θ, the
//! centre of mass's and the bottom corners' heights linearised in θ.

use crate::believable::{Theta, FACE_MIN_NORMAL_Y, SLOPE_STEP};
use crate::geom::{Plane, Pose3, Vec2, Vec3};
use crate::item::Item;
use crate::layout::pose_on_plane;
use crate::polygon::ConvexPolygon;

pub(crate) fn plane_of(item: &Item, th: Theta) -> Plane {
    let n = Vec3::new(-th[0], 1.0, -th[1]).normalize_or(Vec3::Y);
    Plane::from_point_normal(Vec3::new(item.pose.x, th[2], item.pose.z), n)
}

pub(crate) fn pose_of(item: &Item, th: Theta) -> Pose3 {
    pose_on_plane(item.pose, item.bbox.min.y, plane_of(item, th))
}

/// One face of a box at the current pose, with its plane at θ and at the
/// four slope-perturbed θ (for the central differences).
#[derive(Clone, Copy)]
pub(crate) struct Face {
    pub(crate) poly: ConvexPolygon,
    /// Planes at θ, a+δ, a−δ, b+δ, b−δ.
    pub(crate) planes: [Plane; 5],
    /// The bottom face, whose height is exactly `a dx + b dz + e`.
    pub(crate) bottom: bool,
    /// A side face (not the top or the bottom).
    pub(crate) side: bool,
    /// Which face (0..6).
    pub(crate) id: usize,
    /// The box corners (`Box3::corners` indices) at `poly`'s corners, in
    /// its order.
    pub(crate) corners: [usize; 4],
}

impl Face {
    /// Height at `v` and its gradient in θ: of the face's height at the
    /// table point `v`, or with `vertical` (the polish, believable module doc) of the
    /// height of the item's material point there (`poses`: the item's at
    /// θ, a±δ, b±δ, [`Faces::poses`]).
    pub(crate) fn linear(
        &self,
        item: &Item,
        th: Theta,
        v: Vec2,
        vertical: bool,
        poses: &[Pose3; 5],
    ) -> (f64, [f64; 3]) {
        let (dx, dz) = (v.x - item.pose.x, v.z - item.pose.z);
        let h0 = if self.bottom { th[0] * dx + th[1] * dz + th[2] } else { self.planes[0].height_at(v) };
        if vertical {
            // The material point at the contact, and how far up it moves.
            let local = poses[0].inverse_transform_point(Vec3::new(v.x, h0, v.z));
            let y = |k: usize| poses[k].transform_point(local).y;
            let ga = (y(1) - y(2)) / (2.0 * SLOPE_STEP);
            let gb = (y(3) - y(4)) / (2.0 * SLOPE_STEP);
            return (h0, [ga, gb, 1.0]);
        }
        if self.bottom {
            return (h0, [dx, dz, 1.0]);
        }
        let h = |k: usize| self.planes[k].height_at(v);
        let ga = (h(1) - h(2)) / (2.0 * SLOPE_STEP);
        let gb = (h(3) - h(4)) / (2.0 * SLOPE_STEP);
        // A vertical move of the item moves every face by the same amount.
        (h0, [ga, gb, 1.0])
    }
}

/// What a cell corner of a face pair is, geometrically: the contact's
/// feature, whose material points the row follows (see [`pair_linear`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Feature {
    /// A corner of the upper item's lower face (a box corner index), over
    /// the lower item's face.
    UpperCorner(usize),
    /// A corner of the lower item's upper face, under the upper item's face.
    LowerCorner(usize),
    /// Where an edge of the upper face (its two box corners) crosses an
    /// edge of the lower face, seen from above.
    Crossing((usize, usize), (usize, usize)),
}

/// Cell corners this close to a face corner are that corner, metres
/// (clipping copies a polygon's corners that lie inside the other exactly;
/// the rest are edge crossings).
const FEATURE_MATCH_M: f64 = 1e-12;

/// Between two cards, an edge crossing an edge at an angle whose sine is
/// below this (about 2.9°) keeps the row at the fixed table point, not the
/// crossing's: the crossing of nearly parallel edges slides along them
/// 1 / sin faster than they move, so its linearisation holds over no
/// useful step and its row is badly scaled (believable module doc, Rows between
/// cards, has the measurements).
pub const CROSSING_MIN_SINE: f64 = 0.05;

/// The feature at cell corner `v` of the upper face `gj` over the lower
/// face `fi` (`None` when `v` is none of them within reach: rounding).
fn feature_at(fi: &Face, gj: &Face, v: Vec2) -> Option<Feature> {
    let near = |p: Vec2| (p - v).length_squared() <= FEATURE_MATCH_M * FEATURE_MATCH_M;
    if let Some(k) = gj.poly.corners().iter().position(|&p| near(p)) {
        return Some(Feature::UpperCorner(gj.corners[k]));
    }
    if let Some(k) = fi.poly.corners().iter().position(|&p| near(p)) {
        return Some(Feature::LowerCorner(fi.corners[k]));
    }
    // The pair of edges that pass nearest to v.
    let off = |poly: &ConvexPolygon, k: usize| {
        let c = poly.corners();
        let (a, b) = (c[k], c[(k + 1) % c.len()]);
        let d = b - a;
        let len2 = d.length_squared();
        if !(len2 > 0.0) {
            return f64::INFINITY;
        }
        ((v - a).cross(d)).abs() / len2.sqrt()
    };
    let best = |poly: &ConvexPolygon| (0..poly.len()).map(|k| (k, off(poly, k))).min_by(|a, b| a.1.total_cmp(&b.1));
    let (kj, dj) = best(&gj.poly)?;
    let (ki, di) = best(&fi.poly)?;
    (dj.max(di) <= 1e-9).then(|| {
        let edge = |f: &Face, k: usize| (f.corners[k], f.corners[(k + 1) % 4]);
        Feature::Crossing(edge(gj, kj), edge(fi, ki))
    })
}

/// The vertical gap of a contact feature between the upper item (its box
/// corners in the world `world_j`, its face's plane `plane_j`) and the
/// lower item (`world_i`, `plane_i`), both at one of their five poses
/// ([`Faces::world`]): of its material points, which move with the poses.
fn feature_gap(
    feature: Feature,
    (world_j, plane_j): (&[Vec3; 8], Plane),
    (world_i, plane_i): (&[Vec3; 8], Plane),
) -> Option<f64> {
    match feature {
        Feature::UpperCorner(c) => {
            let p = world_j[c];
            Some(p.y - plane_i.height_at(p.xz()))
        }
        Feature::LowerCorner(c) => {
            let q = world_i[c];
            Some(plane_j.height_at(q.xz()) - q.y)
        }
        Feature::Crossing((j0, j1), (i0, i1)) => {
            let (a0, a1) = (world_j[j0], world_j[j1]);
            let (b0, b1) = (world_i[i0], world_i[i1]);
            // a0 + s (a1 − a0) = b0 + t (b1 − b0) in (x, z).
            let (da, db, w) = (a1.xz() - a0.xz(), b1.xz() - b0.xz(), b0.xz() - a0.xz());
            let den = da.cross(db);
            if !(den.abs() > 1e-12 * da.length() * db.length()) {
                return None;
            }
            let (s, t) = (w.cross(db) / den, w.cross(da) / den);
            Some((a0.y + s * (a1.y - a0.y)) - (b0.y + t * (b1.y - b0.y)))
        }
    }
}

/// The row "upper face `gj` of item `j` on or above lower face `fi` of item
/// `i`" at cell corner `v`, linearised as the gap of the contact's feature
/// ([`feature_at`]): a corner of one face over the other's face, or two
/// edges crossing. Returns `(∂gap/∂θ_j, ∂gap/∂θ_i)`, or `None` when
/// the feature cannot be told (the caller then uses the gap at the fixed
/// table point `v`).
///
/// Why, and what it measured: believable module doc, Rows between cards. As a force,
/// the fixed-point row also acts along the wrong face's normal (the upper
/// face's, where a corner on a face is pushed along that face's normal).
/// Used in the plane phase of every layout's first run (the second run a
/// pile of cards may take keeps the fixed points: believable module doc).
pub(crate) fn pair_linear(
    fi: &Face,
    gj: &Face,
    v: Vec2,
    world_i: &[[Vec3; 8]; 5],
    world_j: &[[Vec3; 8]; 5],
) -> Option<([f64; 3], [f64; 3])> {
    let feature = feature_at(fi, gj, v)?;
    if let Feature::Crossing((j0, j1), (i0, i1)) = feature {
        // Nearly parallel edges: their crossing slides 1 / sin faster than
        // the edges move, so its linearisation holds over no useful step
        // (believable module doc, Rows between cards); the fixed point's row stands.
        let (da, db) = (world_j[0][j1].xz() - world_j[0][j0].xz(), world_i[0][i1].xz() - world_i[0][i0].xz());
        if !(da.cross(db).abs() >= CROSSING_MIN_SINE * da.length() * db.length()) {
            return None;
        }
    }
    let gap = |kj: usize, ki: usize| feature_gap(feature, (&world_j[kj], gj.planes[kj]), (&world_i[ki], fi.planes[ki]));
    let g0 = gap(0, 0)?;
    let d = 2.0 * SLOPE_STEP;
    let gj_a = (gap(1, 0)? - gap(2, 0)?) / d;
    let gj_b = (gap(3, 0)? - gap(4, 0)?) / d;
    let gi_a = (gap(0, 1)? - gap(0, 2)?) / d;
    let gi_b = (gap(0, 3)? - gap(0, 4)?) / d;
    let all = [g0, gj_a, gj_b, gi_a, gi_b];
    // (The gap itself is the fixed point's, to rounding: the caller's
    // right-hand side; it is computed to refuse a feature it is not finite
    // for.)
    all.iter().all(|x| x.is_finite()).then_some(([gj_a, gj_b, 1.0], [gi_a, gi_b, -1.0]))
}

/// The 6 faces of a box: (local axis, sign). Their corners: bit patterns of
/// `Box3::corners` with that axis's bit fixed.
pub(crate) fn face_corners(axis: usize, positive: bool) -> [usize; 4] {
    let bit = 1 << axis;
    // Order the 4 corners around the face: c0, c0^b1, c0^b1^b2, c0^b2,
    // from the lowest corner index with the axis's bit as `positive` says.
    let (b1, b2) = match axis {
        0 => (2, 4),
        1 => (1, 4),
        _ => (1, 2),
    };
    let c0 = if positive { bit } else { 0 };
    [c0, c0 ^ b1, c0 ^ b1 ^ b2, c0 ^ b2]
}

pub(crate) struct Faces {
    /// The item's tilt, radians.
    pub(crate) tilt: f64,
    /// The item's poses at θ, a+δ, a−δ, b+δ, b−δ (its faces' planes').
    pub(crate) poses: [Pose3; 5],
    /// Its box corners (`Box3::corners` order) at each of those poses (at
    /// the first only, copied, unless its rows follow features).
    pub(crate) world: [[Vec3; 8]; 5],
    pub(crate) up: Vec<Face>,
    pub(crate) down: Vec<Face>,
    /// Projection of the whole box: the convex hull of its 8 corners.
    pub(crate) shadow: Option<ConvexPolygon>,
}

impl Faces {
    /// A stand-in for an item whose faces a row build never reads.
    pub(crate) fn unused() -> Self {
        Faces {
            tilt: 0.0,
            poses: [Pose3::new(Vec3::ZERO, crate::geom::Quat::IDENTITY); 5],
            world: [[Vec3::ZERO; 8]; 5],
            up: Vec::new(),
            down: Vec::new(),
            shadow: None,
        }
    }
}

pub(crate) fn faces(item: &Item, th: Theta, corners_at_all_poses: bool) -> Faces {
    let thetas = [
        th,
        [th[0] + SLOPE_STEP, th[1], th[2]],
        [th[0] - SLOPE_STEP, th[1], th[2]],
        [th[0], th[1] + SLOPE_STEP, th[2]],
        [th[0], th[1] - SLOPE_STEP, th[2]],
    ];
    let poses = thetas.map(|t| pose_of(item, t));
    let local = item.bbox.corners();
    let world: [Vec3; 8] = local.map(|c| poses[0].transform_point(c));
    let mut world5 = [world; 5];
    if corners_at_all_poses {
        for (w, p) in world5.iter_mut().zip(&poses).skip(1) {
            *w = local.map(|c| p.transform_point(c));
        }
    }
    let mut up = Vec::new();
    let mut down = Vec::new();
    for axis in 0..3 {
        for positive in [false, true] {
            let idx = face_corners(axis, positive);
            let ln = face_normal(axis, positive);
            let n = poses[0].transform_vector(ln);
            if n.y.abs() < FACE_MIN_NORMAL_Y {
                continue;
            }
            let mut pts = idx.map(|c| world[c].xz());
            let mut corners = idx;
            let area2 = (pts[1] - pts[0]).cross(pts[2] - pts[0]);
            if area2 < 0.0 {
                pts.reverse();
                corners.reverse();
            }
            let Ok(poly) = ConvexPolygon::new(&pts) else { continue };
            let planes = core::array::from_fn(|k| {
                let p = poses[k];
                Plane::from_point_normal(p.transform_point(local[idx[0]]), p.transform_vector(ln))
            });
            let face = Face {
                poly,
                planes,
                bottom: axis == 1 && !positive,
                side: axis != 1,
                id: 2 * axis + usize::from(positive),
                corners,
            };
            if n.y > 0.0 {
                up.push(face);
            } else {
                down.push(face);
            }
        }
    }
    Faces { tilt: poses[0].tilt(), poses, world: world5, up, down, shadow: shadow_of(&world) }
}

/// [`Face::id`] of the bottom face (−Y) and of the top face (+Y).
pub(crate) const BOTTOM_FACE: usize = 2;
pub(crate) const TOP_FACE: usize = 3;

/// The plane of face `id` ([`Face::id`]) of `item` at `pose`, its normal
/// the face's outward one.
pub(crate) fn face_plane(item: &Item, pose: Pose3, id: usize) -> Plane {
    let (axis, positive) = (id / 2, id % 2 == 1);
    let corner = item.bbox.corners()[face_corners(axis, positive)[0]];
    Plane::from_point_normal(pose.transform_point(corner), pose.transform_vector(face_normal(axis, positive)))
}

/// The outward normal, in the box's frame, of its face across `axis`
/// (0, 1, 2: x, y, z) on the `positive` side.
fn face_normal(axis: usize, positive: bool) -> Vec3 {
    let mut ln = Vec3::ZERO;
    match axis {
        0 => ln.x = 1.0,
        1 => ln.y = 1.0,
        _ => ln.z = 1.0,
    }
    if positive {
        ln
    } else {
        -ln
    }
}

/// Convex hull of the projected corners, as a polygon.
fn shadow_of(world: &[Vec3; 8]) -> Option<ConvexPolygon> {
    ConvexPolygon::hull(&world.map(Vec3::xz)).ok()
}

/// Height of the centre of mass and its gradient in θ.
pub(crate) fn com_linear(item: &Item, th: Theta) -> (f64, [f64; 3]) {
    let c = item.bbox.center();
    let y = |t: Theta| pose_of(item, t).transform_point(c).y;
    let ga = (y([th[0] + SLOPE_STEP, th[1], th[2]]) - y([th[0] - SLOPE_STEP, th[1], th[2]])) / (2.0 * SLOPE_STEP);
    let gb = (y([th[0], th[1] + SLOPE_STEP, th[2]]) - y([th[0], th[1] - SLOPE_STEP, th[2]])) / (2.0 * SLOPE_STEP);
    (y(th), [ga, gb, 1.0])
}

/// Bottom corners (index into `Box3::corners`), their heights and gradients
/// (`poses`: the item's at θ, a±δ, b±δ, [`Faces::poses`]).
pub(crate) fn bottom_corners_linear(item: &Item, poses: &[Pose3; 5]) -> [(usize, f64, [f64; 3]); 4] {
    let local = item.bbox.corners();
    let idx = face_corners(1, false);
    let y = |k: usize, c: usize| poses[k].transform_point(local[c]).y;
    idx.map(|c| {
        let ga = (y(1, c) - y(2, c)) / (2.0 * SLOPE_STEP);
        let gb = (y(3, c) - y(4, c)) / (2.0 * SLOPE_STEP);
        (c, y(0, c), [ga, gb, 1.0])
    })
}
