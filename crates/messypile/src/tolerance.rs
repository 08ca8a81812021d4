//! Every tolerance of the engine, in one place, each a named constant with its
//! unit and the reason for its value (after Box2D v3's `constants.h`).
//!
//! Lengths are in metres. The base length is [`LINEAR_SLOP_M`], one micrometre:
//! numerically significant for a 0.3 mm playing card, visually insignificant
//! at any zoom a game uses. Tolerances of the engine's own making are
//! multiples of it. Two constants are the seed's own numbers and are kept
//! as the TabletopKit sample states them (DESIGN §2), whatever the base.

/// The base length: 1 µm. A gap or overlap smaller than this is "touching".
///
/// A poker card is 300 µm thick, so this is 1/300 of a card; f64 coordinates
/// of a 1 000 m table still resolve it a million times over.
pub const LINEAR_SLOP_M: f64 = 1.0e-6;

/// Seed constant: the support-plane descent treats a point as above the
/// current plane only when it is more than this far above it (signed normal
/// distance, metres). From the TabletopKit sample (DESIGN §2 step 3).
pub const SEED_ABOVE_PLANE_M: f64 = 1.0e-6;

/// Seed constant: a hull point "is at" a footprint corner when it lies within
/// this distance of it in the table plane (metres, per coordinate). Used to
/// find the highest points at the corners of the starting boundary edge
/// (DESIGN §2 step 2).
pub const SEED_CORNER_MATCH_M: f64 = 1.0e-4;

/// Seed constant: the centre-of-mass solver's inset. The effective centre is
/// clamped to the item's rectangle shrunk on each side by this fraction of
/// its size (dimensionless). Default of [`crate::mass::SeedMassParams`].
pub const SEED_INSET_FRACTION: f64 = 0.1;

/// Seed constant: the weight a later item contributes when its centre lies
/// outside the base rectangle (dimensionless, relative to the item's own
/// weight of 1). Default of [`crate::mass::SeedMassParams`].
pub const SEED_PARTIAL_SUPPORT_WEIGHT: f64 = 0.3;

/// Largest accepted coordinate magnitude, metres (positions and box extents).
///
/// Like Box2D's `B2_HUGE`: past this an input is treated as bad. At 1e7 m an
/// f64 still resolves about 2 nm, so [`LINEAR_SLOP_M`] keeps its meaning.
pub const MAX_COORDINATE_M: f64 = 1.0e7;

/// Largest accepted yaw magnitude, radians. `libm::sin` reduces any finite
/// argument exactly, but a yaw past 2^40 rad has no useful fraction of a turn
/// left (its ulp is far beyond 2π), so it is almost certainly a bug upstream.
pub const MAX_YAW_RAD: f64 = 1.0e12;

/// Most items one layout call accepts. Cost is near-linear in the overlaps,
/// but a single tall stack is quadratic in the seed's algorithm (every item
/// sees every earlier one), so the limit keeps the worst case bounded.
pub const MAX_ITEMS: usize = 100_000;

/// Largest accepted box extent on any axis, metres: a 100 m "card" is a bug.
pub const MAX_EXTENT_M: f64 = 1.0e3;
