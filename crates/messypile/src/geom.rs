//! Small `Copy` geometry types, passed by value (after glam).
//!
//! # Conventions (DESIGN §1)
//!
//! * Units are metres and radians. Right-handed, **Y up**; the table is the
//!   plane `y = 0` and the table's 2D plane is XZ.
//! * [`Vec2`] is a point or vector *in the table plane*: its fields are `x`
//!   and `z`, the world axes they stand for.
//! * Orientation in the table plane is stated in `(x, z)` coordinates: a
//!   positive [`Vec2::cross`] turns +X toward +Z. Seen from above (from +Y,
//!   +X to the right) +Z points *down* the screen, so "counter-clockwise in
//!   `(x, z)`" is **clockwise seen from above** — the winding the seed gives
//!   its footprints.
//! * A [`Pose2`] `(x, z, yaw)` rotates by `yaw` about +Y: counter-clockwise
//!   seen from above, +X turning toward −Z.
//! * A [`Quat`] is `[x, y, z, w]` (glTF and three.js order) and a [`Pose3`]
//!   maps local to world: `world = position + rotation * local`.
//!
//! Transcendental functions come from the `libm` crate, never the platform's,
//! so every target computes the same bits.

use core::ops::{Add, AddAssign, Div, Mul, Neg, Sub};

/// A point or vector in the table plane (world X and Z).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Vec2 {
    /// World X, metres.
    pub x: f64,
    /// World Z, metres.
    pub z: f64,
}

impl Vec2 {
    /// `(0, 0)`.
    pub const ZERO: Self = Self { x: 0.0, z: 0.0 };

    /// A vector from its components.
    #[inline]
    #[must_use]
    pub const fn new(x: f64, z: f64) -> Self {
        Self { x, z }
    }

    /// Dot product.
    #[inline]
    #[must_use]
    pub fn dot(self, o: Self) -> f64 {
        self.x * o.x + self.z * o.z
    }

    /// The 2D cross product `self.x * o.z - self.z * o.x`: positive when `o`
    /// lies counter-clockwise of `self` in `(x, z)` coordinates (clockwise
    /// seen from above).
    #[doc(alias = "perp_dot")]
    #[doc(alias = "wedge")]
    #[inline]
    #[must_use]
    pub fn cross(self, o: Self) -> f64 {
        self.x * o.z - self.z * o.x
    }

    /// Squared length.
    #[inline]
    #[must_use]
    pub fn length_squared(self) -> f64 {
        self.dot(self)
    }

    /// Length.
    #[inline]
    #[must_use]
    pub fn length(self) -> f64 {
        self.length_squared().sqrt()
    }

    /// Whether both components are finite.
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.z.is_finite()
    }

    /// Lifts the point to 3D at height `y`.
    #[inline]
    #[must_use]
    pub const fn with_y(self, y: f64) -> Vec3 {
        Vec3 { x: self.x, y, z: self.z }
    }

    /// Linear interpolation `self + (o - self) * t`.
    #[inline]
    #[must_use]
    pub fn lerp(self, o: Self, t: f64) -> Self {
        self + (o - self) * t
    }
}

impl Add for Vec2 {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.z + o.z)
    }
}
impl AddAssign for Vec2 {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}
impl Sub for Vec2 {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.z - o.z)
    }
}
impl Mul<f64> for Vec2 {
    type Output = Self;
    #[inline]
    fn mul(self, s: f64) -> Self {
        Self::new(self.x * s, self.z * s)
    }
}
impl Div<f64> for Vec2 {
    type Output = Self;
    #[inline]
    fn div(self, s: f64) -> Self {
        Self::new(self.x / s, self.z / s)
    }
}
impl Neg for Vec2 {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.z)
    }
}

/// A point or vector in 3D world or local space.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Vec3 {
    /// X, metres.
    pub x: f64,
    /// Y (up), metres.
    pub y: f64,
    /// Z, metres.
    pub z: f64,
}

impl Vec3 {
    /// `(0, 0, 0)`.
    pub const ZERO: Self = Self { x: 0.0, y: 0.0, z: 0.0 };
    /// `+X`.
    pub const X: Self = Self { x: 1.0, y: 0.0, z: 0.0 };
    /// `+Y`, up.
    pub const Y: Self = Self { x: 0.0, y: 1.0, z: 0.0 };
    /// `+Z`.
    pub const Z: Self = Self { x: 0.0, y: 0.0, z: 1.0 };

    /// A vector from its components.
    #[inline]
    #[must_use]
    pub const fn new(x: f64, y: f64, z: f64) -> Self {
        Self { x, y, z }
    }

    /// From `[x, y, z]`.
    #[inline]
    #[must_use]
    pub const fn from_array(a: [f64; 3]) -> Self {
        Self::new(a[0], a[1], a[2])
    }

    /// To `[x, y, z]`.
    #[inline]
    #[must_use]
    pub const fn to_array(self) -> [f64; 3] {
        [self.x, self.y, self.z]
    }

    /// Dot product.
    #[inline]
    #[must_use]
    pub fn dot(self, o: Self) -> f64 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Cross product (right-handed).
    #[inline]
    #[must_use]
    pub fn cross(self, o: Self) -> Self {
        Self::new(self.y * o.z - self.z * o.y, self.z * o.x - self.x * o.z, self.x * o.y - self.y * o.x)
    }

    /// Squared length.
    #[inline]
    #[must_use]
    pub fn length_squared(self) -> f64 {
        self.dot(self)
    }

    /// Length.
    #[inline]
    #[must_use]
    pub fn length(self) -> f64 {
        self.length_squared().sqrt()
    }

    /// The unit vector in this direction, or `None` when the length is zero,
    /// subnormal or not finite. See also [`Vec3::normalize_or`].
    #[inline]
    #[must_use]
    pub fn try_normalize(self) -> Option<Self> {
        let len = self.length();
        if len.is_finite() && len > f64::MIN_POSITIVE {
            Some(self / len)
        } else {
            None
        }
    }

    /// The unit vector in this direction, or `fallback` where
    /// [`Vec3::try_normalize`] gives `None`.
    #[inline]
    #[must_use]
    pub fn normalize_or(self, fallback: Self) -> Self {
        self.try_normalize().unwrap_or(fallback)
    }

    /// Whether every component is finite.
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// Drops Y: the projection onto the table plane.
    #[inline]
    #[must_use]
    pub const fn xz(self) -> Vec2 {
        Vec2 { x: self.x, z: self.z }
    }

    /// Component-wise minimum.
    #[inline]
    #[must_use]
    pub fn min(self, o: Self) -> Self {
        Self::new(self.x.min(o.x), self.y.min(o.y), self.z.min(o.z))
    }

    /// Component-wise maximum.
    #[inline]
    #[must_use]
    pub fn max(self, o: Self) -> Self {
        Self::new(self.x.max(o.x), self.y.max(o.y), self.z.max(o.z))
    }
}

impl Add for Vec3 {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}
impl AddAssign for Vec3 {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}
impl Sub for Vec3 {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}
impl Mul<f64> for Vec3 {
    type Output = Self;
    #[inline]
    fn mul(self, s: f64) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s)
    }
}
impl Div<f64> for Vec3 {
    type Output = Self;
    #[inline]
    fn div(self, s: f64) -> Self {
        Self::new(self.x / s, self.y / s, self.z / s)
    }
}
impl Neg for Vec3 {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z)
    }
}

/// A rotation as a unit quaternion `[x, y, z, w]` (glTF and three.js order).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Quat {
    /// Vector part, X.
    pub x: f64,
    /// Vector part, Y.
    pub y: f64,
    /// Vector part, Z.
    pub z: f64,
    /// Scalar part.
    pub w: f64,
}

impl Default for Quat {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Quat {
    /// No rotation.
    pub const IDENTITY: Self = Self { x: 0.0, y: 0.0, z: 0.0, w: 1.0 };

    /// From `[x, y, z, w]`; not normalised.
    #[inline]
    #[must_use]
    pub const fn from_array(a: [f64; 4]) -> Self {
        Self { x: a[0], y: a[1], z: a[2], w: a[3] }
    }

    /// To `[x, y, z, w]`.
    #[inline]
    #[must_use]
    pub const fn to_array(self) -> [f64; 4] {
        [self.x, self.y, self.z, self.w]
    }

    /// The rotation by `yaw` radians about +Y (counter-clockwise seen from
    /// above: +X turns toward −Z).
    #[must_use]
    pub fn from_yaw(yaw: f64) -> Self {
        let (s, c) = (libm::sin(0.5 * yaw), libm::cos(0.5 * yaw));
        Self { x: 0.0, y: s, z: 0.0, w: c }
    }

    /// The shortest-arc rotation taking +Y onto the unit vector `n` (about
    /// the horizontal axis `Y × n`). Needs only a square root, so it is
    /// exactly reproducible. Returns `None` when `n` is (near) −Y, where the
    /// axis is undefined, or not finite.
    #[must_use]
    pub fn from_up_to(n: Vec3) -> Option<Self> {
        // q = normalise(1 + Y·n, Y × n), with Y × n = (n.z, 0, -n.x).
        let w = 1.0 + n.y;
        let q = Self { x: n.z, y: 0.0, z: -n.x, w };
        if !(w > 1e-12) {
            return None;
        }
        q.try_normalize()
    }

    /// This quaternion scaled to unit length, or `None` when its length is
    /// zero or not finite.
    #[must_use]
    pub fn try_normalize(self) -> Option<Self> {
        let len = (self.x * self.x + self.y * self.y + self.z * self.z + self.w * self.w).sqrt();
        if len.is_finite() && len > f64::MIN_POSITIVE {
            Some(Self { x: self.x / len, y: self.y / len, z: self.z / len, w: self.w / len })
        } else {
            None
        }
    }

    /// Hamilton product `self * o`: the rotation `o` followed by `self`.
    #[inline]
    #[must_use]
    pub fn mul_quat(self, o: Self) -> Self {
        Self {
            x: self.w * o.x + self.x * o.w + self.y * o.z - self.z * o.y,
            y: self.w * o.y - self.x * o.z + self.y * o.w + self.z * o.x,
            z: self.w * o.z + self.x * o.y - self.y * o.x + self.z * o.w,
            w: self.w * o.w - self.x * o.x - self.y * o.y - self.z * o.z,
        }
    }

    /// The inverse rotation (the conjugate of a unit quaternion).
    #[inline]
    #[must_use]
    pub fn conjugate(self) -> Self {
        Self { x: -self.x, y: -self.y, z: -self.z, w: self.w }
    }

    /// Rotates a vector.
    #[inline]
    #[must_use]
    pub fn rotate(self, v: Vec3) -> Vec3 {
        // v' = v + 2w (u × v) + 2 u × (u × v), u the vector part.
        let u = Vec3::new(self.x, self.y, self.z);
        let t = u.cross(v) * 2.0;
        v + t * self.w + u.cross(t)
    }

    /// Whether every component is finite.
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite() && self.w.is_finite()
    }

    /// `|q|² - 1`: how far from unit length (0 for a rotation).
    #[inline]
    #[must_use]
    pub fn unit_error(self) -> f64 {
        self.x * self.x + self.y * self.y + self.z * self.z + self.w * self.w - 1.0
    }
}

/// A plane `normal · p = offset` with a unit `normal` (after Box2D's
/// `b2Plane`): `normal · p - offset` is the signed distance of `p`, positive
/// on the side the normal points to.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Plane {
    /// Unit normal.
    pub normal: Vec3,
    /// `normal · p` for every point `p` of the plane, metres.
    pub offset: f64,
}

impl Plane {
    /// The table, `y = 0`, normal +Y.
    pub const TABLE: Self = Self { normal: Vec3::Y, offset: 0.0 };

    /// The plane through `p` with unit normal `normal`.
    #[inline]
    #[must_use]
    pub fn from_point_normal(p: Vec3, normal: Vec3) -> Self {
        Self { normal, offset: normal.dot(p) }
    }

    /// The plane through three points, normal pointing up (`normal.y >= 0`).
    /// `None` when the points are collinear in the table plane (the plane
    /// would be vertical or undefined).
    #[must_use]
    pub fn through_points_upward(a: Vec3, b: Vec3, c: Vec3) -> Option<Self> {
        let n = (b - a).cross(c - a);
        let n = if n.y < 0.0 { -n } else { n };
        if !(n.y > 0.0) {
            return None;
        }
        let n = n.try_normalize()?;
        // Anchor the offset at the centroid: the rounding of `n · p` is then
        // shared evenly by the three points.
        let centroid = (a + b + c) / 3.0;
        Some(Self::from_point_normal(centroid, n))
    }

    /// Signed distance of `p` from the plane (positive above for an upward
    /// normal).
    #[inline]
    #[must_use]
    pub fn distance(self, p: Vec3) -> f64 {
        self.normal.dot(p) - self.offset
    }

    /// Height of the plane over the table point `p`. The plane must not be
    /// vertical (`normal.y > 0`), which every support plane satisfies.
    #[inline]
    #[must_use]
    pub fn height_at(self, p: Vec2) -> f64 {
        (self.offset - self.normal.x * p.x - self.normal.z * p.z) / self.normal.y
    }
}

/// A 2D table pose `(x, z, yaw)`: the item's local origin projected on the
/// table, and its rotation about +Y (radians, counter-clockwise seen from
/// above).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Pose2 {
    /// World X of the local origin, metres.
    pub x: f64,
    /// World Z of the local origin, metres.
    pub z: f64,
    /// Rotation about +Y, radians.
    pub yaw: f64,
}

impl Pose2 {
    /// A pose from its components.
    #[inline]
    #[must_use]
    pub const fn new(x: f64, z: f64, yaw: f64) -> Self {
        Self { x, z, yaw }
    }

    /// The pose's position in the table plane.
    #[inline]
    #[must_use]
    pub const fn position(self) -> Vec2 {
        Vec2 { x: self.x, z: self.z }
    }

    /// The pose's rotation as a 2D frame (cosine and sine of the yaw).
    #[inline]
    #[must_use]
    pub fn rot(self) -> Rot2 {
        Rot2::from_yaw(self.yaw)
    }
}

/// A rotation about +Y stored as its cosine and sine (after Box2D's `b2Rot`),
/// so a frame is evaluated once and applied to many points.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Rot2 {
    /// `cos(yaw)`.
    pub c: f64,
    /// `sin(yaw)`.
    pub s: f64,
}

impl Rot2 {
    /// From a yaw in radians.
    #[inline]
    #[must_use]
    pub fn from_yaw(yaw: f64) -> Self {
        Self { c: libm::cos(yaw), s: libm::sin(yaw) }
    }

    /// Rotates a local table-plane vector to world: the XZ part of
    /// `R_y(yaw) * (x, 0, z)`, i.e. `(x c + z s, -x s + z c)`.
    #[inline]
    #[must_use]
    pub fn apply(self, v: Vec2) -> Vec2 {
        Vec2::new(v.x * self.c + v.z * self.s, -v.x * self.s + v.z * self.c)
    }

    /// The inverse of [`Rot2::apply`].
    #[inline]
    #[must_use]
    pub fn apply_inverse(self, v: Vec2) -> Vec2 {
        Vec2::new(v.x * self.c - v.z * self.s, v.x * self.s + v.z * self.c)
    }
}

/// A rigid 3D pose mapping local to world: `world = position + rotation * local`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Pose3 {
    /// World position of the local origin, metres.
    pub position: Vec3,
    /// Unit rotation.
    pub rotation: Quat,
}

impl Pose3 {
    /// A pose from its parts.
    #[inline]
    #[must_use]
    pub const fn new(position: Vec3, rotation: Quat) -> Self {
        Self { position, rotation }
    }

    /// Local point to world.
    #[inline]
    #[must_use]
    pub fn transform_point(self, p: Vec3) -> Vec3 {
        self.position + self.rotation.rotate(p)
    }

    /// Local direction to world.
    #[inline]
    #[must_use]
    pub fn transform_vector(self, v: Vec3) -> Vec3 {
        self.rotation.rotate(v)
    }

    /// World point to local.
    #[inline]
    #[must_use]
    pub fn inverse_transform_point(self, p: Vec3) -> Vec3 {
        self.rotation.conjugate().rotate(p - self.position)
    }

    /// The item's local +Y in world: the normal of its top face.
    #[inline]
    #[must_use]
    pub fn up(self) -> Vec3 {
        self.rotation.rotate(Vec3::Y)
    }

    /// Whether every component is finite.
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.position.is_finite() && self.rotation.is_finite()
    }

    /// The tilt, radians: the angle between the item's up axis and +Y, in
    /// `[0, π]` (`atan2` of the horizontal and vertical parts, which stays
    /// accurate near 0 where `acos` would not).
    #[must_use]
    pub fn tilt(self) -> f64 {
        let up = self.up();
        libm::atan2(up.xz().length(), up.y)
    }
}

/// An axis-aligned box in an item's local frame, `min <= max` on each axis.
/// The local origin need not be its centre.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Box3 {
    /// Lowest corner, local metres.
    pub min: Vec3,
    /// Highest corner, local metres.
    pub max: Vec3,
}

impl Box3 {
    /// A box from its corners (not validated: see [`crate::Item::new`]).
    #[inline]
    #[must_use]
    pub const fn new(min: Vec3, max: Vec3) -> Self {
        Self { min, max }
    }

    /// A box of `size = [w, h, d]` centred on the local origin.
    #[inline]
    #[must_use]
    pub fn from_size(w: f64, h: f64, d: f64) -> Self {
        let half = Vec3::new(0.5 * w, 0.5 * h, 0.5 * d);
        Self { min: -half, max: half }
    }

    /// Its centre, local.
    #[inline]
    #[must_use]
    pub fn center(self) -> Vec3 {
        (self.min + self.max) * 0.5
    }

    /// Its size `max - min`.
    #[inline]
    #[must_use]
    pub fn size(self) -> Vec3 {
        self.max - self.min
    }

    /// Its 8 corners, local: bit 0 picks max.x, bit 1 max.y, bit 2 max.z.
    #[must_use]
    pub fn corners(self) -> [Vec3; 8] {
        core::array::from_fn(|i| {
            Vec3::new(
                if i & 1 == 0 { self.min.x } else { self.max.x },
                if i & 2 == 0 { self.min.y } else { self.max.y },
                if i & 4 == 0 { self.min.z } else { self.max.z },
            )
        })
    }

    /// The 4 corners of its XZ rectangle, local, counter-clockwise in
    /// `(x, z)` (clockwise seen from above).
    #[must_use]
    pub fn footprint_local(self) -> [Vec2; 4] {
        [
            Vec2::new(self.min.x, self.min.z),
            Vec2::new(self.max.x, self.min.z),
            Vec2::new(self.max.x, self.max.z),
            Vec2::new(self.min.x, self.max.z),
        ]
    }

    /// The 4 corners of its XZ rectangle placed on the table by `pose`,
    /// counter-clockwise in `(x, z)` (a rotation keeps the winding).
    #[must_use]
    pub fn footprint(self, pose: Pose2) -> [Vec2; 4] {
        let r = pose.rot();
        let o = pose.position();
        self.footprint_local().map(|p| o + r.apply(p))
    }

    /// The world table-plane centre of its XZ rectangle under `pose`.
    #[must_use]
    pub fn center_2d(self, pose: Pose2) -> Vec2 {
        pose.position() + pose.rot().apply(self.center().xz())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn yaw_turns_x_toward_minus_z() {
        let r = Rot2::from_yaw(core::f64::consts::FRAC_PI_2);
        let v = r.apply(Vec2::new(1.0, 0.0));
        assert!(close(v.x, 0.0) && close(v.z, -1.0), "{v:?}");
        let q = Quat::from_yaw(core::f64::consts::FRAC_PI_2);
        let v3 = q.rotate(Vec3::X);
        assert!(close(v3.x, 0.0) && close(v3.z, -1.0), "{v3:?}");
    }

    #[test]
    fn rot2_matches_quaternion_for_any_yaw() {
        for k in 0..64 {
            let yaw = -7.0 + 0.23 * k as f64;
            let p = Vec2::new(0.3, -1.7);
            let a = Rot2::from_yaw(yaw).apply(p);
            let b = Quat::from_yaw(yaw).rotate(p.with_y(0.0));
            assert!(close(a.x, b.x) && close(a.z, b.z), "yaw {yaw}: {a:?} vs {b:?}");
        }
    }

    #[test]
    fn up_to_maps_y_onto_normal() {
        let n = Vec3::new(0.3, 0.9, -0.2).try_normalize().unwrap();
        let q = Quat::from_up_to(n).unwrap();
        let m = q.rotate(Vec3::Y);
        assert!((m - n).length() < 1e-15, "{m:?}");
        assert!(q.unit_error().abs() < 1e-15);
        assert!(Quat::from_up_to(-Vec3::Y).is_none());
    }

    #[test]
    fn plane_through_points_has_upward_normal_and_contains_them() {
        let a = Vec3::new(0.0, 1.0, 0.0);
        let b = Vec3::new(1.0, 1.5, 0.0);
        let c = Vec3::new(0.0, 0.5, 1.0);
        for (p, q, r) in [(a, b, c), (a, c, b)] {
            let pl = Plane::through_points_upward(p, q, r).unwrap();
            assert!(pl.normal.y > 0.0);
            for x in [a, b, c] {
                assert!(pl.distance(x).abs() < 1e-15);
                assert!(close(pl.height_at(x.xz()), x.y));
            }
        }
        assert!(Plane::through_points_upward(a, a, c).is_none());
    }

    #[test]
    fn footprint_is_counter_clockwise_in_xz() {
        let b = Box3::from_size(2.0, 0.1, 1.0);
        let f = b.footprint(Pose2::new(5.0, 1.0, 2.5));
        let mut area2 = 0.0;
        for i in 0..4 {
            area2 += f[i].cross(f[(i + 1) % 4]);
        }
        assert!(close(area2, 4.0), "twice the area {area2}");
    }

    #[test]
    fn pose3_inverse_round_trips() {
        let pose = Pose3::new(Vec3::new(1.0, 2.0, 3.0), Quat::from_yaw(0.7));
        let p = Vec3::new(-0.3, 0.2, 0.9);
        let back = pose.inverse_transform_point(pose.transform_point(p));
        assert!((back - p).length() < 1e-15);
    }
}
