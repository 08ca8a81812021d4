//! Exact geometric predicates in the table plane.
//!
//! [`orient2d`] returns the *exact* sign of the 2D orientation determinant
//! for any finite f64 inputs, using a floating-point filter and, when the
//! filter cannot decide, exact expansion arithmetic (Shewchuk, "Adaptive
//! Precision Floating-Point Arithmetic and Fast Robust Geometric
//! Predicates", 1997: Two-Sum, Two-Product by Dekker splitting, and
//! Grow-Expansion). Exactness is what keeps the seed's support-plane descent
//! consistent: a rounded determinant can call the same point left of a line
//! in one test and right of it in the next, and the descent then cycles.
//!
//! No fused multiply-add is used (Rust never contracts `a * b + c`), so the
//! result is the same on every target.

use crate::geom::Vec2;

/// Where a point lies relative to a directed line, or which way three points
/// turn, in `(x, z)` coordinates (see [`crate::geom`] for what that means
/// seen from above).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Orientation {
    /// Positive determinant: `c` lies counter-clockwise of `a → b` in
    /// `(x, z)` (clockwise seen from above).
    CounterClockwise,
    /// Negative determinant.
    Clockwise,
    /// Exactly zero: the three points are collinear (or two coincide).
    Collinear,
}

impl Orientation {
    /// `+1`, `-1` or `0`.
    #[inline]
    #[must_use]
    pub const fn signum(self) -> i32 {
        match self {
            Self::CounterClockwise => 1,
            Self::Clockwise => -1,
            Self::Collinear => 0,
        }
    }

    fn from_sign(x: f64) -> Self {
        if x > 0.0 {
            Self::CounterClockwise
        } else if x < 0.0 {
            Self::Clockwise
        } else {
            Self::Collinear
        }
    }
}

/// The exact orientation of `(a, b, c)`: the sign of
/// `(b - a) × (c - a)`, computed as `(a - c) × (b - c)`.
#[must_use]
pub fn orient2d(a: Vec2, b: Vec2, c: Vec2) -> Orientation {
    let acx = a.x - c.x;
    let bcx = b.x - c.x;
    let acz = a.z - c.z;
    let bcz = b.z - c.z;
    let left = acx * bcz;
    let right = acz * bcx;
    let det = left - right;
    // Shewchuk's first error bound, ccwerrboundA = (3 + 16ε)ε, ε = 2^-53.
    const EPS: f64 = f64::EPSILON * 0.5;
    const ERR_BOUND_A: f64 = (3.0 + 16.0 * EPS) * EPS;
    let detsum = left.abs() + right.abs();
    if det.abs() > ERR_BOUND_A * detsum || !det.is_finite() {
        return Orientation::from_sign(det);
    }
    Orientation::from_sign(orient2d_exact(a, b, c))
}

/// The orientation of `(a, b, c)` where `c` is moved by the symbolic
/// perturbation `(δ, δ²)`, `δ → 0⁺` ("simulation of simplicity",
/// Edelsbrunner & Mücke 1990). Never [`Orientation::Collinear`] unless
/// `a == b`: it breaks every tie between a point and a line the same way,
/// consistently across all tests that use it.
#[must_use]
pub fn orient2d_perturbed(a: Vec2, b: Vec2, c: Vec2) -> Orientation {
    match orient2d(a, b, c) {
        Orientation::Collinear => {}
        o => return o,
    }
    // d/dcx of (b - a) × (c - a) is -(b.z - a.z); d/dcz is (b.x - a.x).
    // Both are differences of two doubles, whose sign is exact.
    if b.z != a.z {
        return if b.z < a.z { Orientation::CounterClockwise } else { Orientation::Clockwise };
    }
    if b.x != a.x {
        return if b.x > a.x { Orientation::CounterClockwise } else { Orientation::Clockwise };
    }
    Orientation::Collinear
}

/// Whether `p` lies strictly inside triangle `(a, b, c)` once `p` is
/// symbolically perturbed (see [`orient2d_perturbed`]). A triangle collinear
/// in the table plane contains nothing. Because the perturbation is the same
/// in every call, a point on an edge shared by two triangles lies in exactly
/// one of them.
#[must_use]
pub fn triangle_contains_perturbed(a: Vec2, b: Vec2, c: Vec2, p: Vec2) -> bool {
    let o = orient2d(a, b, c);
    if o == Orientation::Collinear {
        return false;
    }
    orient2d_perturbed(a, b, p) == o && orient2d_perturbed(b, c, p) == o && orient2d_perturbed(c, a, p) == o
}

// ---- exact arithmetic (Shewchuk 1997) ---------------------------------------

#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let x = a + b;
    let bv = x - a;
    let av = x - bv;
    (x, (a - av) + (b - bv))
}

#[inline]
fn two_diff(a: f64, b: f64) -> (f64, f64) {
    let x = a - b;
    let bv = a - x;
    let av = x + bv;
    (x, (a - av) + (bv - b))
}

#[inline]
fn split(a: f64) -> (f64, f64) {
    // 2^27 + 1: splits a 53-bit significand into two 26-bit halves.
    const SPLITTER: f64 = 134_217_729.0;
    let c = SPLITTER * a;
    let abig = c - a;
    let hi = c - abig;
    (hi, a - hi)
}

#[inline]
fn two_product(a: f64, b: f64) -> (f64, f64) {
    let x = a * b;
    let (ahi, alo) = split(a);
    let (bhi, blo) = split(b);
    let err1 = x - ahi * bhi;
    let err2 = err1 - alo * bhi;
    let err3 = err2 - ahi * blo;
    (x, alo * blo - err3)
}

/// A nonoverlapping expansion, components in increasing magnitude.
struct Expansion {
    parts: [f64; 32],
    len: usize,
}

impl Expansion {
    fn new() -> Self {
        Self { parts: [0.0; 32], len: 0 }
    }

    /// Grow-Expansion with zero elimination: adds `b` exactly.
    fn grow(&mut self, b: f64) {
        let mut q = b;
        let mut out = 0;
        for i in 0..self.len {
            let (sum, err) = two_sum(q, self.parts[i]);
            q = sum;
            if err != 0.0 {
                self.parts[out] = err;
                out += 1;
            }
        }
        if q != 0.0 && out < self.parts.len() {
            self.parts[out] = q;
            out += 1;
        }
        self.len = out;
    }

    /// The sign of the exact sum: that of its largest component.
    fn sign(&self) -> f64 {
        if self.len == 0 {
            0.0
        } else {
            self.parts[self.len - 1]
        }
    }
}

/// The exact sign-carrying value of `(a - c) × (b - c)` (its largest
/// expansion component).
fn orient2d_exact(a: Vec2, b: Vec2, c: Vec2) -> f64 {
    let (acx, acx_t) = two_diff(a.x, c.x);
    let (bcx, bcx_t) = two_diff(b.x, c.x);
    let (acz, acz_t) = two_diff(a.z, c.z);
    let (bcz, bcz_t) = two_diff(b.z, c.z);
    let mut e = Expansion::new();
    // (acx + acx_t)(bcz + bcz_t) - (acz + acz_t)(bcx + bcx_t), term by term:
    // 8 exact products, each two doubles; at most 16 components in all.
    for (p, q, s) in [
        (acx, bcz, 1.0),
        (acx, bcz_t, 1.0),
        (acx_t, bcz, 1.0),
        (acx_t, bcz_t, 1.0),
        (acz, bcx, -1.0),
        (acz, bcx_t, -1.0),
        (acz_t, bcx, -1.0),
        (acz_t, bcx_t, -1.0),
    ] {
        let (hi, lo) = two_product(p, q);
        e.grow(s * lo);
        e.grow(s * hi);
    }
    e.sign()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn collinear_points_are_exactly_collinear() {
        // 0.1, 0.2, 0.3 are not representable; the points are still exactly
        // collinear as doubles on the line z = x.
        let a = Vec2::new(0.1, 0.1);
        let b = Vec2::new(0.2, 0.2);
        let c = Vec2::new(0.3, 0.3);
        assert_eq!(orient2d(a, b, c), Orientation::Collinear);
    }

    #[test]
    fn filter_failure_is_decided_exactly() {
        // A classic near-degenerate case: c is one ulp off the line a-b.
        let a = Vec2::new(0.5, 0.5);
        let b = Vec2::new(12.0, 12.0);
        let c = Vec2::new(24.0, f64::from_bits(24.0f64.to_bits() + 1));
        assert_eq!(orient2d(a, b, c), Orientation::CounterClockwise);
        assert_eq!(orient2d(b, a, c), Orientation::Clockwise);
    }

    #[test]
    fn swapping_two_points_flips_the_sign_exactly() {
        let mut s = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..2000 {
            let a = Vec2::new(next(), next());
            let b = Vec2::new(next(), next());
            // c on the segment a-b up to rounding: the hard case.
            let t = next();
            let c = a.lerp(b, t);
            let o1 = orient2d(a, b, c);
            let o2 = orient2d(b, a, c);
            let o3 = orient2d(c, a, b);
            assert_eq!(o1.signum(), -o2.signum());
            assert_eq!(o1, o3, "cyclic shift keeps the sign");
        }
    }

    #[test]
    fn perturbed_point_on_shared_edge_lies_in_exactly_one_triangle() {
        let a = Vec2::new(0.0, 0.0);
        let c = Vec2::new(1.0, 1.0);
        let b = Vec2::new(1.0, 0.0);
        let d = Vec2::new(0.0, 1.0);
        let p = Vec2::new(0.5, 0.5);
        let in1 = triangle_contains_perturbed(a, b, c, p);
        let in2 = triangle_contains_perturbed(a, c, d, p);
        assert!(in1 ^ in2, "{in1} {in2}");
        // Winding of the triangle does not matter.
        assert_eq!(triangle_contains_perturbed(a, c, b, p), in1);
    }

    #[test]
    fn degenerate_triangle_contains_nothing() {
        let a = Vec2::new(0.0, 0.0);
        let b = Vec2::new(1.0, 1.0);
        let c = Vec2::new(2.0, 2.0);
        assert!(!triangle_contains_perturbed(a, b, c, Vec2::new(1.0, 1.0)));
    }
}
