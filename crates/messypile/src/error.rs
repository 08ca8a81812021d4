//! The one error type of the engine (DESIGN §7): a variant per cause, each
//! naming the item (index and id) and the field.

use core::fmt;

/// Which item an error is about: its index in placement order and, when it
/// was read, its id.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ItemRef {
    /// Index in the input (placement order), from 0.
    pub index: usize,
    /// The item's id, when known.
    pub id: Option<String>,
}

impl ItemRef {
    /// An item known by index and id.
    #[must_use]
    pub fn new(index: usize, id: impl Into<String>) -> Self {
        Self { index, id: Some(id.into()) }
    }

    /// An item whose id is not (yet) known.
    #[must_use]
    pub fn index(index: usize) -> Self {
        Self { index, id: None }
    }
}

impl fmt::Display for ItemRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.id {
            Some(id) => write!(f, "item {} (id {:?})", self.index, id),
            None => write!(f, "item {}", self.index),
        }
    }
}

/// An axis of an item's local box.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// Local X (width).
    X,
    /// Local Y (thickness).
    Y,
    /// Local Z (depth).
    Z,
}

impl Axis {
    /// `0`, `1` or `2`.
    #[must_use]
    pub const fn index(self) -> usize {
        match self {
            Self::X => 0,
            Self::Y => 1,
            Self::Z => 2,
        }
    }

    /// All three, in order.
    pub const ALL: [Self; 3] = [Self::X, Self::Y, Self::Z];
}

impl fmt::Display for Axis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::X => "x",
            Self::Y => "y",
            Self::Z => "z",
        })
    }
}

/// Everything that can be wrong with an input. Nothing in the engine panics
/// on bad input: it returns one of these.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A number is NaN or infinite.
    NonFinite {
        /// The item.
        item: ItemRef,
        /// The field, e.g. `"yaw"` or `"min[1]"`.
        field: String,
    },
    /// A number is finite but past a documented limit (coordinates beyond
    /// [`crate::tolerance::MAX_COORDINATE_M`], extents beyond
    /// [`crate::tolerance::MAX_EXTENT_M`], a mass that is not positive, …).
    OutOfRange {
        /// The item.
        item: ItemRef,
        /// The field.
        field: String,
        /// The value given.
        value: f64,
        /// What the value must satisfy, e.g. `"|x| <= 1e7"`.
        rule: &'static str,
    },
    /// `min > max` on an axis of the box.
    InvertedBox {
        /// The item.
        item: ItemRef,
        /// The axis.
        axis: Axis,
        /// `min` on that axis.
        min: f64,
        /// `max` on that axis.
        max: f64,
    },
    /// `min == max` on an axis of the box: it has no extent there.
    ZeroExtent {
        /// The item.
        item: ItemRef,
        /// The axis.
        axis: Axis,
    },
    /// Two items share an id.
    DuplicateId {
        /// The later item.
        item: ItemRef,
        /// The index of the earlier item with the same id.
        first_index: usize,
    },
    /// More items than [`crate::tolerance::MAX_ITEMS`].
    TooManyItems {
        /// How many were given.
        count: usize,
        /// The limit.
        limit: usize,
    },
    /// The input is not valid JSON.
    Syntax {
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// The parser's message.
        message: String,
    },
    /// The input is larger than the reader accepts.
    InputTooLarge {
        /// Bytes given.
        bytes: usize,
        /// The limit.
        limit: usize,
    },
    /// The JSON nests deeper than the reader accepts.
    TooDeep {
        /// The limit.
        limit: usize,
    },
    /// A JSON value has the wrong type.
    WrongType {
        /// The item, when the value is inside one.
        item: Option<ItemRef>,
        /// The field (`"items"` for the top level).
        field: String,
        /// The type wanted.
        expected: &'static str,
        /// The type found.
        found: &'static str,
    },
    /// A required field is absent.
    MissingField {
        /// The item, when the field belongs to one.
        item: Option<ItemRef>,
        /// The field.
        field: String,
    },
    /// A field that the format does not have.
    UnknownField {
        /// The item, when the field is inside one.
        item: Option<ItemRef>,
        /// The field.
        field: String,
    },
    /// Two fields that exclude each other are both present (`size` with
    /// `min`/`max`).
    ConflictingFields {
        /// The item.
        item: ItemRef,
        /// One field.
        field: String,
        /// The other.
        other: String,
    },
    /// A value is of the right type but not one the format allows (an
    /// unknown mode name, an array of the wrong length).
    InvalidValue {
        /// The item, when the value belongs to one.
        item: Option<ItemRef>,
        /// The field.
        field: String,
        /// What is wrong.
        reason: String,
    },
}

fn write_at(f: &mut fmt::Formatter<'_>, item: &Option<ItemRef>, field: &str) -> fmt::Result {
    match item {
        Some(item) => write!(f, "{item}: field {field:?}"),
        None => write!(f, "field {field:?}"),
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFinite { item, field } => {
                write!(f, "{item}: field {field:?} is not a finite number")
            }
            Self::OutOfRange { item, field, value, rule } => {
                write!(f, "{item}: field {field:?} is {value}, out of range (must satisfy {rule})")
            }
            Self::InvertedBox { item, axis, min, max } => {
                write!(
                    f,
                    "{item}: field \"min[{}]\" is {min}, greater than \"max[{}]\" = {max}",
                    axis.index(),
                    axis.index()
                )
            }
            Self::ZeroExtent { item, axis } => {
                write!(
                    f,
                    "{item}: fields \"min[{i}]\" and \"max[{i}]\" are equal: the box has no extent along {axis}",
                    i = axis.index()
                )
            }
            Self::DuplicateId { item, first_index } => {
                write!(f, "{item}: field \"id\" repeats the id of item {first_index}")
            }
            Self::TooManyItems { count, limit } => {
                write!(f, "field \"items\" has {count} items, more than the limit of {limit}")
            }
            Self::Syntax { line, column, message } => {
                write!(f, "invalid JSON at line {line}, column {column}: {message}")
            }
            Self::InputTooLarge { bytes, limit } => {
                write!(f, "input is {bytes} bytes, more than the limit of {limit}")
            }
            Self::TooDeep { limit } => write!(f, "input nests deeper than {limit} levels"),
            Self::WrongType { item, field, expected, found } => {
                write_at(f, item, field)?;
                write!(f, " should be {expected}, found {found}")
            }
            Self::MissingField { item, field } => {
                write_at(f, item, field)?;
                write!(f, " is missing")
            }
            Self::UnknownField { item, field } => {
                write_at(f, item, field)?;
                write!(f, " is not a field of the format")
            }
            Self::ConflictingFields { item, field, other } => {
                write!(f, "{item}: fields {field:?} and {other:?} cannot both be given")
            }
            Self::InvalidValue { item, field, reason } => {
                write_at(f, item, field)?;
                write!(f, ": {reason}")
            }
        }
    }
}

impl std::error::Error for Error {}

impl Error {
    /// The item the error is about, if any.
    #[must_use]
    pub fn item(&self) -> Option<&ItemRef> {
        match self {
            Self::NonFinite { item, .. }
            | Self::OutOfRange { item, .. }
            | Self::InvertedBox { item, .. }
            | Self::ZeroExtent { item, .. }
            | Self::DuplicateId { item, .. }
            | Self::ConflictingFields { item, .. } => Some(item),
            Self::WrongType { item, .. }
            | Self::MissingField { item, .. }
            | Self::UnknownField { item, .. }
            | Self::InvalidValue { item, .. } => item.as_ref(),
            Self::TooManyItems { .. } | Self::Syntax { .. } | Self::InputTooLarge { .. } | Self::TooDeep { .. } => None,
        }
    }

    /// The input field the error is about, as the message names it (e.g.
    /// `"yaw"`, `"min[1]"`, `"items"`), if any: for front ends that report
    /// the field apart from the message (the wasm module, the JS error).
    #[must_use]
    pub fn field(&self) -> Option<String> {
        match self {
            Self::NonFinite { field, .. }
            | Self::OutOfRange { field, .. }
            | Self::WrongType { field, .. }
            | Self::MissingField { field, .. }
            | Self::UnknownField { field, .. }
            | Self::ConflictingFields { field, .. }
            | Self::InvalidValue { field, .. } => Some(field.clone()),
            Self::InvertedBox { axis, .. } | Self::ZeroExtent { axis, .. } => Some(format!("min[{}]", axis.index())),
            Self::DuplicateId { .. } => Some("id".to_string()),
            Self::TooManyItems { .. } => Some("items".to_string()),
            Self::Syntax { .. } | Self::InputTooLarge { .. } | Self::TooDeep { .. } => None,
        }
    }

    /// A short stable name of the cause, e.g. `"non_finite"`: for error codes
    /// across the wasm and C boundaries and for tests.
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self {
            Self::NonFinite { .. } => "non_finite",
            Self::OutOfRange { .. } => "out_of_range",
            Self::InvertedBox { .. } => "inverted_box",
            Self::ZeroExtent { .. } => "zero_extent",
            Self::DuplicateId { .. } => "duplicate_id",
            Self::TooManyItems { .. } => "too_many_items",
            Self::Syntax { .. } => "syntax",
            Self::InputTooLarge { .. } => "input_too_large",
            Self::TooDeep { .. } => "too_deep",
            Self::WrongType { .. } => "wrong_type",
            Self::MissingField { .. } => "missing_field",
            Self::UnknownField { .. } => "unknown_field",
            Self::ConflictingFields { .. } => "conflicting_fields",
            Self::InvalidValue { .. } => "invalid_value",
        }
    }
}
