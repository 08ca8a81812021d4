//! Items and piles: the engine's input, validated once where it is built.
//!
//! An [`Item`] is one piece of equipment (id, 2D pose, local box, mass). A
//! [`Pile`] is a list of items in placement order that has passed every
//! check of DESIGN §7: finite numbers within the documented limits, boxes
//! with `min < max` on every axis, unique ids, at most
//! [`MAX_ITEMS`] items. The solvers take a
//! `Pile`, so they never see bad input.

use crate::error::{Axis, Error, ItemRef};
use crate::geom::{Box3, Pose2, Vec3};
use crate::tolerance::{MAX_COORDINATE_M, MAX_EXTENT_M, MAX_ITEMS, MAX_YAW_RAD};
use std::collections::BTreeMap;

/// One piece of equipment on the table.
#[derive(Clone, Debug, PartialEq)]
pub struct Item {
    /// The caller's id (unique within a pile).
    pub id: String,
    /// Where it was dropped: table position of its local origin and yaw.
    pub pose: Pose2,
    /// Its local bounding box.
    pub bbox: Box3,
    /// Its mass, any positive unit (only ratios matter). Default 1.
    pub mass: f64,
}

impl Item {
    /// An item of mass 1.
    #[must_use]
    pub fn new(id: impl Into<String>, pose: Pose2, bbox: Box3) -> Self {
        Self { id: id.into(), pose, bbox, mass: 1.0 }
    }

    /// The same item with another mass.
    #[must_use]
    pub fn with_mass(mut self, mass: f64) -> Self {
        self.mass = mass;
        self
    }

    /// Checks one item's numbers (everything but id uniqueness and count).
    ///
    /// # Errors
    /// The first problem found, naming `index`, the id and the field.
    pub fn validate(&self, index: usize) -> Result<(), Error> {
        let at = || ItemRef::new(index, self.id.clone());
        let finite = |field: &str, v: f64| -> Result<(), Error> {
            if v.is_finite() {
                Ok(())
            } else {
                Err(Error::NonFinite { item: at(), field: field.to_string() })
            }
        };
        finite("x", self.pose.x)?;
        finite("z", self.pose.z)?;
        finite("yaw", self.pose.yaw)?;
        for (name, v) in [("min", self.bbox.min), ("max", self.bbox.max)] {
            for (k, c) in v.to_array().into_iter().enumerate() {
                finite(&format!("{name}[{k}]"), c)?;
            }
        }
        finite("mass", self.mass)?;
        for (field, v) in [("x", self.pose.x), ("z", self.pose.z)] {
            if v.abs() > MAX_COORDINATE_M {
                return Err(Error::OutOfRange { item: at(), field: field.into(), value: v, rule: "|value| <= 1e7 m" });
            }
        }
        if self.pose.yaw.abs() > MAX_YAW_RAD {
            return Err(Error::OutOfRange {
                item: at(),
                field: "yaw".into(),
                value: self.pose.yaw,
                rule: "|yaw| <= 1e12 rad",
            });
        }
        for (name, v) in [("min", self.bbox.min), ("max", self.bbox.max)] {
            for (k, c) in v.to_array().into_iter().enumerate() {
                if c.abs() > MAX_EXTENT_M {
                    return Err(Error::OutOfRange {
                        item: at(),
                        field: format!("{name}[{k}]"),
                        value: c,
                        rule: "|value| <= 1e3 m",
                    });
                }
            }
        }
        let (lo, hi) = (self.bbox.min.to_array(), self.bbox.max.to_array());
        for axis in Axis::ALL {
            let k = axis.index();
            if lo[k] > hi[k] {
                return Err(Error::InvertedBox { item: at(), axis, min: lo[k], max: hi[k] });
            }
            if lo[k] == hi[k] {
                return Err(Error::ZeroExtent { item: at(), axis });
            }
        }
        if !(self.mass > 0.0) {
            return Err(Error::OutOfRange { item: at(), field: "mass".into(), value: self.mass, rule: "mass > 0" });
        }
        Ok(())
    }

    /// The box centre in world, under the 2D pose, at table height.
    #[must_use]
    pub fn center_2d(&self) -> crate::geom::Vec2 {
        self.bbox.center_2d(self.pose)
    }

    /// The box's thickness `max.y - min.y`.
    #[must_use]
    pub fn thickness(&self) -> f64 {
        self.bbox.max.y - self.bbox.min.y
    }
}

/// Items in placement order that passed validation (see the module doc).
/// Item `j` was placed after every `i < j`: where they overlap, `j` is on top.
#[derive(Clone, Debug, PartialEq)]
pub struct Pile {
    items: Vec<Item>,
}

impl Pile {
    /// Validates `items` and takes them as a pile.
    ///
    /// # Errors
    /// [`Error::TooManyItems`], then the first item error in index order
    /// ([`Item::validate`]), then [`Error::DuplicateId`].
    pub fn new(items: Vec<Item>) -> Result<Self, Error> {
        if items.len() > MAX_ITEMS {
            return Err(Error::TooManyItems { count: items.len(), limit: MAX_ITEMS });
        }
        // A BTreeMap, not a HashMap: which duplicate is reported must not
        // depend on hash order.
        let mut seen: BTreeMap<&str, usize> = BTreeMap::new();
        for (index, item) in items.iter().enumerate() {
            item.validate(index)?;
            if let Some(&first_index) = seen.get(item.id.as_str()) {
                return Err(Error::DuplicateId { item: ItemRef::new(index, item.id.clone()), first_index });
            }
            seen.insert(item.id.as_str(), index);
        }
        Ok(Self { items })
    }

    /// The items, in placement order.
    #[inline]
    #[must_use]
    pub fn items(&self) -> &[Item] {
        &self.items
    }

    /// How many items.
    #[inline]
    #[must_use]
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// Whether there are none.
    #[inline]
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// Gives the items back.
    #[must_use]
    pub fn into_items(self) -> Vec<Item> {
        self.items
    }
}

/// A poker card's box: 63 × 0.3 × 88 mm, centred on its origin.
#[must_use]
pub fn poker_card_box() -> Box3 {
    Box3::new(Vec3::new(-0.0315, -0.00015, -0.044), Vec3::new(0.0315, 0.00015, 0.044))
}
