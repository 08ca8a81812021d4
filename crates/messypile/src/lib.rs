//! # messypile
//!
//! Physically believable rest poses for piles of playing cards, tiles,
//! tokens and dice, computed directly: no physics engine, no settling steps,
//! no jitter, the same bits on every platform.
//!
//! A player drops thin equipment onto a pile at a 2D table pose
//! `(x, z, yaw)`. [`layout()`] turns the pile's items, in placement order,
//! into 3D poses: every item rests on the table or on earlier items.
//!
//! ```
//! use messypile::{layout, Config, Item, Mode, Pose2, poker_card_box};
//!
//! let items = vec![
//!     Item::new("AS", Pose2::new(0.0, 0.0, 0.0), poker_card_box()),
//!     Item::new("KH", Pose2::new(0.04, 0.0, 0.3), poker_card_box()),
//! ];
//! // Mode believable, the default: no intersection, nothing floating.
//! let out = layout(items.clone(), &Config::default()).unwrap();
//! let top = out.items[1].pose;
//! assert!(top.position.y > 0.0003); // resting on the first card, tilted
//! assert_eq!(out.report.unwrap().reused, 0);
//! // Mode seed: the TabletopKit sample, faster, without those guarantees.
//! let seed = layout(items, &Config::with_mode(Mode::Seed)).unwrap();
//! assert_eq!(seed.mode, Mode::Seed);
//! ```
//!
//! Conventions (metres, Y up, table `y = 0`, yaw counter-clockwise seen from
//! above, quaternions `[x, y, z, w]`) are stated in [`geom`].
//!
//! ## Index
//!
//! | module | concept |
//! |---|---|
//! | [`geom`] | `Vec2`, `Vec3`, `Quat`, `Plane`, `Pose2`, `Rot2`, `Pose3`, `Box3` |
//! | [`predicates`] | exact `orient2d` and its symbolically perturbed form |
//! | [`polygon`] | convex polygons, half-planes, clipping |
//! | [`support`] | the seed's bounded convex hull and support-plane descent |
//! | [`arrange`] | arrangements: spread, fan, offset stack, squared deck, grid |
//! | [`believable`] | mode `believable`: the pile as one LP on real geometry |
//! | [`faces`] | a posed box's faces, their contact features and gaps, linearised in its pose |
//! | [`rows`] | the believable LP's rows: table, overlapping pairs, side contacts |
//! | [`settle`] | the exact passes: each item lifted clear, then dropped onto what is below |
//! | [`pile_lp`] | the structured active-set LP solver of the pile |
//! | [`simplex`] | the exact three-variable LP (one item's support plane) |
//! | [`friction`] | which items friction holds: a certificate from the exact contacts |
//! | [`rebase`] | which face a box rests on: re-basing one that tipped over |
//! | `manifold` (internal) | a side contact's manifold: where two boxes' near features meet along their axis |
//! | [`dense_lp`] | a small dense LP with two objectives in order (the certificate's) |
//! | [`spatial`] | broad phase: which items can overlap (sort and sweep) |
//! | [`clusters`] | independent clusters: items that can never touch, laid out apart |
//! | [`mass`] | the seed's effective centres of mass |
//! | [`layout`](mod@layout) | the pile: items → 3D poses, per [`Mode`] |
//! | [`item`] | `Item` and the validated `Pile` |
//! | [`check`] | exact measures: penetration, below table, drop, contacts, tilt |
//! | `equilibrium` (feature `equilibrium`) | static equilibrium of any layout, with friction (a cone program), some items optionally held |
//! | [`scene`] | seeded scene families (deal, scatter, stack, fan, thick, mixed) |
//! | [`error`] | the one error type, naming item and field |
//! | [`tolerance`] | every tolerance and limit, with its unit |
//! | `json` (feature `json`) | the JSON interchange format |

pub mod arrange;
pub mod believable;
pub mod check;
pub mod clusters;
pub mod dense_lp;
#[cfg(feature = "equilibrium")]
pub mod equilibrium;
pub mod error;
pub mod faces;
pub mod friction;
pub mod geom;
mod groups;
pub mod item;
#[cfg(feature = "json")]
pub mod json;
pub mod layout;
mod manifold;
pub mod mass;
pub mod pile_lp;
pub mod polygon;
pub mod predicates;
pub mod rebase;
pub mod rows;
pub mod scene;
pub mod settle;
pub mod simplex;
pub mod spatial;
pub mod support;
pub mod tolerance;

pub use believable::PileState;
pub use error::{Axis, Error, ItemRef};
pub use geom::{Box3, Plane, Pose2, Pose3, Quat, Rot2, Vec2, Vec3};
pub use item::{poker_card_box, Item, Pile};
pub use layout::{layout, layout_from, layout_pile, layout_pile_from, Config, ItemResult, Layout, Mode};
pub use mass::SeedMassParams;
pub use scene::Family;
pub use support::{Support, SupportSearch};
