//! Scene families for tests, benches and the report (DESIGN §5): seeded,
//! deterministic generators of items in placement order, with real sizes.
//!
//! | family  | what a player does |
//! |---------|--------------------|
//! | `deal`  | drops cards around one spot, random yaw |
//! | `scatter` | tosses cards sparsely over a large table |
//! | `stack` | squares a tall deck: aligned, sub-millimetre jitter |
//! | `fan`   | spreads cards in an overlapping arc |
//! | `thick` | drops tiles, dice and tokens among cards |
//! | `mixed` | piles cards of several sizes and tokens |
//!
//! The generator is SplitMix64 (Steele, Lea & Flood 2014) and the
//! transcendental functions are `libm`'s, so a family, count and seed give
//! the same bits on every target.

use crate::geom::{Box3, Pose2, Vec3};
use crate::item::{poker_card_box, Item};
use core::f64::consts::{PI, TAU};

/// A small deterministic random number generator (SplitMix64).
#[derive(Clone, Debug)]
pub struct Rng {
    state: u64,
}

impl Rng {
    /// A generator from a seed.
    #[must_use]
    pub const fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`, 53 random bits.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in `[lo, hi)`.
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Standard normal (Box–Muller).
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.unit(); // (0, 1]
        let u2 = self.unit();
        libm::sqrt(-2.0 * libm::log(u1)) * libm::cos(TAU * u2)
    }

    /// Uniform integer in `[0, n)` (`n > 0`).
    pub fn below(&mut self, n: u64) -> u64 {
        // Lemire's multiply-shift; the tiny bias is irrelevant here.
        ((u128::from(self.next_u64()) * u128::from(n)) >> 64) as u64
    }
}

/// A scene family (see the module doc).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Family {
    /// Cards dropped around a centre with random yaw.
    Deal,
    /// Cards sparse over a large table.
    Scatter,
    /// An aligned, tall stack.
    Stack,
    /// An overlapping arc.
    Fan,
    /// Tiles, dice and tokens mixed with cards.
    Thick,
    /// Cards of several sizes, and tokens.
    Mixed,
}

impl Family {
    /// Every family, in report order.
    pub const ALL: [Self; 6] = [Self::Deal, Self::Scatter, Self::Stack, Self::Fan, Self::Thick, Self::Mixed];

    /// Its name on the command line.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Deal => "deal",
            Self::Scatter => "scatter",
            Self::Stack => "stack",
            Self::Fan => "fan",
            Self::Thick => "thick",
            Self::Mixed => "mixed",
        }
    }

    /// The family named `name`.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|f| f.name() == name)
    }

    /// `count` items of this family from `seed`, in placement order.
    #[must_use]
    pub fn generate(self, count: usize, seed: u64) -> Vec<Item> {
        // Mix the family into the seed so families with one seed differ.
        let mut rng = Rng::new(seed ^ (0xA076_1D64_78BD_642F_u64.wrapping_mul(self as u64 + 1)));
        match self {
            Self::Deal => deal(count, &mut rng),
            Self::Scatter => scatter(count, &mut rng),
            Self::Stack => stack(count, &mut rng),
            Self::Fan => fan(count, &mut rng),
            Self::Thick => thick(count, &mut rng),
            Self::Mixed => mixed(count, &mut rng),
        }
    }
}

impl core::fmt::Display for Family {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

/// Size constants of the equipment the families use, metres.
pub mod sizes {
    /// Poker card width (63 mm).
    pub const POKER_W: f64 = 0.063;
    /// Poker card depth (88 mm).
    pub const POKER_D: f64 = 0.088;
    /// Card thickness (0.3 mm).
    pub const CARD_T: f64 = 0.0003;
    /// Bridge card 57 × 88 mm.
    pub const BRIDGE: (f64, f64) = (0.057, 0.088);
    /// Tarot card 70 × 120 mm.
    pub const TAROT: (f64, f64) = (0.070, 0.120);
    /// Mini card 44 × 63 mm.
    pub const MINI: (f64, f64) = (0.044, 0.063);
    /// A die's edge (16 mm).
    pub const DIE: f64 = 0.016;
    /// A game tile: 40 × 6 × 30 mm (a Scrabble-like tile laid flat is thinner;
    /// this is a domino/mahjong-sized tile).
    pub const TILE: (f64, f64, f64) = (0.040, 0.006, 0.030);
    /// A token: 25 mm across, 3 mm thick (its bounding box).
    pub const TOKEN: (f64, f64) = (0.025, 0.003);
}

/// The name of card `i` of a deck: rank and suit (`"AS"`, `"TH"`, …), with a
/// `#k` suffix past the first deck.
#[must_use]
pub fn card_name(i: usize) -> String {
    const RANKS: [&str; 13] = ["A", "2", "3", "4", "5", "6", "7", "8", "9", "T", "J", "Q", "K"];
    const SUITS: [&str; 4] = ["S", "H", "D", "C"];
    let base = format!("{}{}", RANKS[i % 13], SUITS[(i / 13) % 4]);
    if i < 52 {
        base
    } else {
        format!("{base}#{}", i / 52 + 1)
    }
}

fn card(i: usize, x: f64, z: f64, yaw: f64) -> Item {
    Item::new(card_name(i), Pose2::new(x, z, yaw), poker_card_box())
}

fn deal(count: usize, rng: &mut Rng) -> Vec<Item> {
    // Dropped around one spot: ~2.5 cm spread, any yaw.
    (0..count)
        .map(|i| {
            let (x, z) = (0.025 * rng.normal(), 0.025 * rng.normal());
            card(i, x, z, rng.range(-PI, PI))
        })
        .collect()
}

fn scatter(count: usize, rng: &mut Rng) -> Vec<Item> {
    // About one card area per 0.04 m²: a few overlaps, mostly singles.
    let side = 0.2 * (count.max(1) as f64).sqrt();
    (0..count)
        .map(|i| card(i, rng.range(-0.5 * side, 0.5 * side), rng.range(-0.5 * side, 0.5 * side), rng.range(-PI, PI)))
        .collect()
}

fn stack(count: usize, rng: &mut Rng) -> Vec<Item> {
    // A squared deck: 0.3 mm and 0.3° of jitter.
    (0..count).map(|i| card(i, 0.0003 * rng.normal(), 0.0003 * rng.normal(), 0.005 * rng.normal())).collect()
}

fn fan(count: usize, rng: &mut Rng) -> Vec<Item> {
    // Cards pivot about a point 70 mm below their centres, 4° apart, in
    // arcs of 25 cards stacked on one another.
    let step = 4.0f64.to_radians();
    (0..count)
        .map(|i| {
            let k = (i % 25) as f64 - 12.0;
            let a = k * step + 0.002 * rng.normal();
            let r = 0.07;
            // Rotate the offset (0, -r) by a: the card's centre moves on a
            // circle about the pivot at the origin.
            let (s, c) = (libm::sin(a), libm::cos(a));
            let (x, z) = (-r * s, -r * c);
            card(i, x + 0.0005 * rng.normal(), z + 0.0005 * rng.normal(), a)
        })
        .collect()
}

fn box_item(id: String, x: f64, z: f64, yaw: f64, (w, h, d): (f64, f64, f64), mass: f64) -> Item {
    Item::new(
        id,
        Pose2::new(x, z, yaw),
        Box3::new(Vec3::new(-0.5 * w, -0.5 * h, -0.5 * d), Vec3::new(0.5 * w, 0.5 * h, 0.5 * d)),
    )
    .with_mass(mass)
}

fn thick(count: usize, rng: &mut Rng) -> Vec<Item> {
    use sizes::*;
    // Roughly: half cards, then tiles, dice and tokens. Masses in grams.
    (0..count)
        .map(|i| {
            let (x, z, yaw) = (0.03 * rng.normal(), 0.03 * rng.normal(), rng.range(-PI, PI));
            match rng.below(8) {
                0..=3 => card(i, x, z, yaw).with_mass(1.8),
                4 | 5 => box_item(format!("tile{i}"), x, z, yaw, TILE, 12.0),
                6 => box_item(format!("die{i}"), x, z, yaw, (DIE, DIE, DIE), 4.5),
                _ => box_item(format!("token{i}"), x, z, yaw, (TOKEN.0, TOKEN.1, TOKEN.0), 2.5),
            }
        })
        .collect()
}

fn mixed(count: usize, rng: &mut Rng) -> Vec<Item> {
    use sizes::*;
    (0..count)
        .map(|i| {
            let (x, z, yaw) = (0.035 * rng.normal(), 0.035 * rng.normal(), rng.range(-PI, PI));
            let (w, d, id) = match rng.below(5) {
                0 => (POKER_W, POKER_D, format!("poker{i}")),
                1 => (BRIDGE.0, BRIDGE.1, format!("bridge{i}")),
                2 => (TAROT.0, TAROT.1, format!("tarot{i}")),
                3 => (MINI.0, MINI.1, format!("mini{i}")),
                _ => return box_item(format!("token{i}"), x, z, yaw, (TOKEN.0, TOKEN.1, TOKEN.0), 2.5),
            };
            box_item(id, x, z, yaw, (w, CARD_T, d), 1.8 * w * d / (POKER_W * POKER_D))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn families_are_deterministic_and_sized() {
        for f in Family::ALL {
            let a = f.generate(40, 7);
            let b = f.generate(40, 7);
            assert_eq!(a, b, "{f}");
            assert_eq!(a.len(), 40);
            assert_ne!(a, f.generate(40, 8), "{f}: another seed differs");
            let pile = crate::item::Pile::new(a);
            assert!(pile.is_ok(), "{f}: {pile:?}");
        }
    }

    #[test]
    fn rng_is_uniform_enough() {
        let mut r = Rng::new(1);
        // 100 000 samples: the mean's standard deviation is 0.0009.
        let mean: f64 = (0..100_000).map(|_| r.unit()).sum::<f64>() / 100_000.0;
        assert!((mean - 0.5).abs() < 0.005, "{mean}");
        let mut r = Rng::new(2);
        let v: f64 = (0..10_000).map(|_| r.normal().powi(2)).sum::<f64>() / 10_000.0;
        assert!((v - 1.0).abs() < 0.05, "{v}");
    }

    #[test]
    fn card_names() {
        assert_eq!(card_name(0), "AS");
        assert_eq!(card_name(12), "KS");
        assert_eq!(card_name(13), "AH");
        assert_eq!(card_name(51), "KC");
        assert_eq!(card_name(52), "AS#2");
    }
}
