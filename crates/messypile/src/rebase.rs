//! Which face a box rests on: re-basing an item that tipped over.
//!
//! Mode `believable` poses an item by its bottom plane, `y = e + a dx + b dz`
//! through the table point it was dropped at ([`crate::believable`]): the
//! slopes `(a, b)` are finite only while the item's bottom faces down, and
//! a tilt of `t` needs a slope of `tan t`. A die that tips over an edge
//! lies at rest on its side, 90° from where it started, where no slope
//! reaches: the SLP's trust regions grow the slope by a bounded step per
//! round and the die stalls a degree or two short, on its edge, its centre
//! of mass past it (the report's thick piles of 52, session 21: 9 of the
//! 33 items the certificate listed unbalanced were dice at 87.7–88.5°,
//! each on two contacts along one edge).
//!
//! A [`BottomFace`] is the quarter (or half) turn that takes another face
//! of the box to its bottom. The re-based item is the same body with its
//! box turned so that face is at −Y, dropped where that face's centre lies
//! on the table, so its slopes start near 0 and the SLP can rest it on the
//! face. The layout maps the poses back to the caller's item by the same
//! turn ([`BottomFace::to_item_pose`]), exactly as the turn is a signed
//! permutation of the box's axes.

use crate::geom::{Box3, Pose2, Pose3, Quat, Vec3};
use crate::item::Item;

/// An item tilted past this (radians, 60°) from its bottom rests closer to
/// one of its other faces, and is re-based onto it when the layout could
/// not balance it. Past 60° some side face always faces down more than
/// the bottom does (the bottom's downward component is `cos t` = 0.5, the
/// `sin t` ≈ 0.87 left over splits between the two horizontal axes, one of
/// them ≥ 0.61), so the choice is never a near tie with the bottom.
pub const REBASE_MIN_TILT: f64 = core::f64::consts::FRAC_PI_3;

/// A face of the box other than its bottom (−Y), by its outward normal in
/// the item's local frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BottomFace {
    /// The face at +X.
    PosX,
    /// The face at −X.
    NegX,
    /// The face at +Z.
    PosZ,
    /// The face at −Z.
    NegZ,
    /// The top (+Y): the item upside down.
    PosY,
}

impl BottomFace {
    /// Every face but the bottom.
    pub const ALL: [Self; 5] = [Self::PosX, Self::NegX, Self::PosZ, Self::NegZ, Self::PosY];

    /// The face's outward normal in the item's local frame.
    #[must_use]
    pub const fn normal(self) -> Vec3 {
        match self {
            Self::PosX => Vec3::new(1.0, 0.0, 0.0),
            Self::NegX => Vec3::new(-1.0, 0.0, 0.0),
            Self::PosZ => Vec3::new(0.0, 0.0, 1.0),
            Self::NegZ => Vec3::new(0.0, 0.0, -1.0),
            Self::PosY => Vec3::new(0.0, 1.0, 0.0),
        }
    }

    /// The turn `R` (local → re-based local) applied to `v`: a signed
    /// permutation, so exact. `R` takes [`normal`](Self::normal) to −Y.
    #[must_use]
    pub const fn turn(self, v: Vec3) -> Vec3 {
        match self {
            // −90° about Z: X → −Y, Y → X.
            Self::PosX => Vec3::new(v.y, -v.x, v.z),
            // +90° about Z: X → Y, Y → −X.
            Self::NegX => Vec3::new(-v.y, v.x, v.z),
            // +90° about X: Z → −Y, Y → Z.
            Self::PosZ => Vec3::new(v.x, -v.z, v.y),
            // −90° about X: Z → Y, Y → −Z.
            Self::NegZ => Vec3::new(v.x, v.z, -v.y),
            // 180° about X.
            Self::PosY => Vec3::new(v.x, -v.y, -v.z),
        }
    }

    /// The turn as a unit quaternion: `quat().rotate(v) == turn(v)` to
    /// rounding.
    #[must_use]
    pub fn quat(self) -> Quat {
        let s = core::f64::consts::FRAC_1_SQRT_2;
        Quat::from_array(match self {
            Self::PosX => [0.0, 0.0, -s, s],
            Self::NegX => [0.0, 0.0, s, s],
            Self::PosZ => [s, 0.0, 0.0, s],
            Self::NegZ => [-s, 0.0, 0.0, s],
            Self::PosY => [1.0, 0.0, 0.0, 0.0],
        })
    }

    /// The face of `item` at `pose` that faces down the most, when the item
    /// is tilted past [`REBASE_MIN_TILT`] (ties go to the first of
    /// [`ALL`](Self::ALL)); `None` below that tilt or for a pose that is
    /// not finite.
    #[must_use]
    pub fn tipped(pose: Pose3) -> Option<Self> {
        if !pose.is_finite() || !(pose.tilt() > REBASE_MIN_TILT) {
            return None;
        }
        let mut best: Option<(Self, f64)> = None;
        for f in Self::ALL {
            let down = pose.rotation.rotate(f.normal()).y;
            if best.is_none_or(|(_, d)| down < d) {
                best = Some((f, down));
            }
        }
        best.map(|(f, _)| f)
    }

    /// `item` with its box turned so that this face is its bottom, dropped
    /// where that face's centre lies at `pose` (the table point under it,
    /// and the yaw that makes the turned box's pose `pose` again), and the
    /// bottom plane of that pose as `(a, b, e)`: its slopes and its height
    /// at the new table point. `None` when the face's plane is vertical or
    /// past it at `pose` (no finite slope), or the numbers are not finite.
    #[must_use]
    pub fn rebased(self, item: &Item, pose: Pose3) -> Option<(Item, [f64; 3])> {
        let (lo, hi) = (self.turn(item.bbox.min), self.turn(item.bbox.max));
        let bbox = Box3::new(lo.min(hi), lo.max(hi));
        // The orientation of the turned frame: q' with q' R = q.
        let q = pose.rotation.mul_quat(self.quat().conjugate());
        let n = q.rotate(Vec3::Y);
        if !(n.y > 0.0) {
            return None;
        }
        // `pose_on_plane` pins the local point (0, min y, 0) at the table
        // point, on the plane through it with normal n.
        let foot = pose.position + q.rotate(Vec3::new(0.0, bbox.min.y, 0.0));
        let yaw_q = Quat::from_up_to(n)?.conjugate().mul_quat(q);
        let yaw = 2.0 * libm::atan2(yaw_q.y, yaw_q.w);
        let theta = [-n.x / n.y, -n.z / n.y, foot.y];
        let moved = Item { id: item.id.clone(), pose: Pose2::new(foot.x, foot.z, yaw), bbox, mass: item.mass };
        (theta.iter().all(|v| v.is_finite()) && yaw.is_finite() && foot.is_finite()).then_some((moved, theta))
    }

    /// The pose of the caller's item whose re-based copy is at `pose`: the
    /// same body, `pose` followed by the turn.
    #[must_use]
    pub fn to_item_pose(self, pose: Pose3) -> Pose3 {
        Pose3::new(pose.position, pose.rotation.mul_quat(self.quat()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Plane;
    use crate::layout::pose_on_plane;

    fn close(a: Vec3, b: Vec3, tol: f64) -> bool {
        (a.x - b.x).abs() <= tol && (a.y - b.y).abs() <= tol && (a.z - b.z).abs() <= tol
    }

    #[test]
    fn each_turn_takes_its_face_to_the_bottom_and_is_its_quaternion() {
        let v = Vec3::new(0.3, -0.7, 1.9);
        for f in BottomFace::ALL {
            assert_eq!(f.turn(f.normal()), Vec3::new(0.0, -1.0, 0.0), "{f:?}");
            assert!(close(f.quat().rotate(v), f.turn(v), 1e-15), "{f:?}");
            assert!(close(f.quat().rotate(f.normal()), Vec3::new(0.0, -1.0, 0.0), 1e-15), "{f:?}");
        }
    }

    #[test]
    fn an_upright_or_leaning_item_is_not_tipped() {
        assert_eq!(BottomFace::tipped(Pose3::new(Vec3::ZERO, Quat::IDENTITY)), None);
        let n = Vec3::new(0.8, 1.0, 0.0).normalize_or(Vec3::Y); // 38.7°
        let p = pose_on_plane(Pose2::new(0.0, 0.0, 0.4), -0.01, Plane::from_point_normal(Vec3::ZERO, n));
        assert_eq!(BottomFace::tipped(p), None);
    }

    #[test]
    fn a_die_tipped_88_degrees_over_its_edge_rebases_onto_the_side_that_faces_down() {
        // A 16 mm die, yawed 0.3 rad, tipped 88° over its edge toward its
        // own +X (which the yaw turns toward −Z: `Quat::from_yaw`).
        let yaw = 0.3;
        let item = Item::new("die", Pose2::new(0.1, -0.2, yaw), Box3::from_size(0.016, 0.016, 0.016));
        let t = 88f64.to_radians();
        let n = Vec3::new(libm::sin(t) * libm::cos(yaw), libm::cos(t), -libm::sin(t) * libm::sin(yaw));
        let plane = Plane::from_point_normal(Vec3::new(0.1, 0.004, -0.2), n);
        let pose = pose_on_plane(item.pose, item.bbox.min.y, plane);
        let face = BottomFace::tipped(pose).expect("tipped");
        assert_eq!(face, BottomFace::PosX);
        assert!((pose.rotation.rotate(face.normal()).y + libm::sin(t)).abs() < 1e-12);
        let (moved, th) = face.rebased(&item, pose).expect("rebased");
        // Re-posing the turned box from its new table point and plane
        // gives the same body, corner for corner.
        let plane2 = Plane::from_point_normal(
            Vec3::new(moved.pose.x, th[2], moved.pose.z),
            Vec3::new(-th[0], 1.0, -th[1]).normalize_or(Vec3::Y),
        );
        let back = face.to_item_pose(pose_on_plane(moved.pose, moved.bbox.min.y, plane2));
        for c in item.bbox.corners() {
            assert!(close(back.transform_point(c), pose.transform_point(c), 1e-15), "{c:?}");
        }
        // It now lies 2° from flat on its new bottom.
        assert!((th[0].hypot(th[1]).atan() - 2f64.to_radians()).abs() < 1e-9, "{th:?}");
    }

    #[test]
    fn a_box_upside_down_rebases_onto_its_top() {
        let item = Item::new("tile", Pose2::new(0.0, 0.0, 0.0), Box3::from_size(0.04, 0.01, 0.03));
        let q = BottomFace::PosY.quat();
        let pose = Pose3::new(Vec3::new(0.0, 0.005, 0.0), q);
        assert_eq!(BottomFace::tipped(pose), Some(BottomFace::PosY));
        let (moved, th) = BottomFace::PosY.rebased(&item, pose).expect("rebased");
        assert_eq!(moved.bbox, item.bbox);
        assert!(th[0].abs() < 1e-15 && th[1].abs() < 1e-15, "{th:?}");
    }
}
