//! The JSON interchange format (DESIGN §6), read with an error for every
//! bad field that names the item (index and id) and the field.
//!
//! A **scene**:
//!
//! ```json
//! { "items": [ { "id": "AS", "x": 0.0, "z": 0.0, "yaw": 0.3,
//!                "min": [-0.0315, -0.00015, -0.044],
//!                "max": [ 0.0315,  0.00015,  0.044] } ] }
//! ```
//!
//! Per item: `id` (string), `x`, `z` (numbers, metres) are required; `yaw`
//! (radians, default 0) and `mass` (default 1) are optional; the box is
//! either `min` and `max` (local corners) or `size` `[w, h, d]` (centred on
//! the local origin). At the top level, `mode` (`"believable"`, the default, or
//! `"seed"`) is optional.
//!
//! A **layout** is the same with `position` `[x, y, z]` and `rotation`
//! `[x, y, z, w]` on every item; a scene reader accepts and ignores those,
//! so a layout can be laid out again (in another mode, say). A believable
//! layout also carries the solver's `report` and, when asked for, each
//! item's `contacts` ([`write_layout_with`]); both readers accept and
//! ignore them (after checking that they are an object and an array).
//!
//! Unknown fields are errors (a typo must not be silently ignored). Inputs
//! larger than [`MAX_INPUT_BYTES`] or nested deeper than [`MAX_DEPTH`] are
//! refused before they are parsed.

use crate::error::{Error, ItemRef};
use crate::geom::{Box3, Pose2, Pose3, Quat, Vec3};
use crate::item::{Item, Pile};
use crate::layout::{Layout, Mode};
use serde_json::{Map, Value};
use std::fmt::Write as _;

/// Largest accepted input, bytes (64 MiB: about 200 000 items).
pub const MAX_INPUT_BYTES: usize = 64 << 20;

/// Deepest accepted nesting of arrays and objects (the format needs 3).
pub const MAX_DEPTH: usize = 16;

/// Largest accepted `|q|² - 1` of an input rotation.
pub const MAX_ROTATION_UNIT_ERROR: f64 = 1e-6;

/// A scene as read: the optional mode and the validated pile.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The `mode` field, if given.
    pub mode: Option<Mode>,
    /// The items, validated.
    pub pile: Pile,
}

/// A layout as read: the validated pile and one pose per item.
#[derive(Clone, Debug, PartialEq)]
pub struct LayoutFile {
    /// The `mode` field, if given.
    pub mode: Option<Mode>,
    /// The items, validated.
    pub pile: Pile,
    /// Their poses, in placement order.
    pub poses: Vec<Pose3>,
}

/// Reads a scene.
///
/// # Errors
/// The first problem found (see [`Error`]).
pub fn read_scene(text: &str) -> Result<Scene, Error> {
    let (mode, items) = read_items(text, false)?;
    let pile = Pile::new(items.into_iter().map(|(i, _)| i).collect())?;
    Ok(Scene { mode, pile })
}

/// Reads a layout (a scene with `position` and `rotation` on every item).
///
/// # Errors
/// The first problem found (see [`Error`]).
pub fn read_layout(text: &str) -> Result<LayoutFile, Error> {
    let (mode, items) = read_items(text, true)?;
    let mut poses = Vec::with_capacity(items.len());
    let mut list = Vec::with_capacity(items.len());
    for (item, pose) in items {
        // `read_items` with `need_pose` guarantees a pose.
        poses.push(pose.unwrap_or(Pose3::new(Vec3::ZERO, Quat::IDENTITY)));
        list.push(item);
    }
    Ok(LayoutFile { mode, pile: Pile::new(list)?, poses })
}

fn type_name(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// Nesting depth of the JSON text, scanning brackets outside strings; stops
/// as soon as it passes `limit`.
fn depth_exceeds(text: &str, limit: usize) -> bool {
    let (mut depth, mut in_str, mut esc) = (0usize, false, false);
    for b in text.bytes() {
        if in_str {
            if esc {
                esc = false;
            } else if b == b'\\' {
                esc = true;
            } else if b == b'"' {
                in_str = false;
            }
            continue;
        }
        match b {
            b'"' => in_str = true,
            b'[' | b'{' => {
                depth += 1;
                if depth > limit {
                    return true;
                }
            }
            b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    false
}

type ReadItems = (Option<Mode>, Vec<(Item, Option<Pose3>)>);

fn read_items(text: &str, need_pose: bool) -> Result<ReadItems, Error> {
    if text.len() > MAX_INPUT_BYTES {
        return Err(Error::InputTooLarge { bytes: text.len(), limit: MAX_INPUT_BYTES });
    }
    if depth_exceeds(text, MAX_DEPTH) {
        return Err(Error::TooDeep { limit: MAX_DEPTH });
    }
    let root: Value = serde_json::from_str(text).map_err(|e| Error::Syntax {
        line: e.line(),
        column: e.column(),
        message: strip_position(&e.to_string()),
    })?;
    let Value::Object(root) = root else {
        return Err(Error::WrongType {
            item: None,
            field: "(top level)".into(),
            expected: "an object",
            found: type_name(&root),
        });
    };
    let mut mode = None;
    let mut items_value = None;
    for (k, v) in &root {
        match k.as_str() {
            "items" => items_value = Some(v),
            "mode" => {
                let Value::String(s) = v else {
                    return Err(Error::WrongType {
                        item: None,
                        field: "mode".into(),
                        expected: "a string",
                        found: type_name(v),
                    });
                };
                mode = Some(Mode::from_name(s).ok_or_else(|| Error::InvalidValue {
                    item: None,
                    field: "mode".into(),
                    reason: format!("unknown mode {s:?} (known: {})", Mode::ALL.map(Mode::name).join(", ")),
                })?);
            }
            // A believable layout's solver report: written for the reader,
            // not read back (it describes how the poses were found).
            "report" => {
                if !v.is_object() {
                    return Err(Error::WrongType {
                        item: None,
                        field: "report".into(),
                        expected: "an object",
                        found: type_name(v),
                    });
                }
            }
            _ => return Err(Error::UnknownField { item: None, field: k.clone() }),
        }
    }
    let Some(items_value) = items_value else {
        return Err(Error::MissingField { item: None, field: "items".into() });
    };
    let Value::Array(list) = items_value else {
        return Err(Error::WrongType {
            item: None,
            field: "items".into(),
            expected: "an array",
            found: type_name(items_value),
        });
    };
    if list.len() > crate::tolerance::MAX_ITEMS {
        return Err(Error::TooManyItems { count: list.len(), limit: crate::tolerance::MAX_ITEMS });
    }
    let mut out = Vec::with_capacity(list.len());
    for (index, v) in list.iter().enumerate() {
        let Value::Object(obj) = v else {
            return Err(Error::WrongType {
                item: Some(ItemRef::index(index)),
                field: format!("items[{index}]"),
                expected: "an object",
                found: type_name(v),
            });
        };
        out.push(read_item(index, obj, need_pose)?);
    }
    Ok((mode, out))
}

/// serde_json appends " at line L column C"; the error carries those apart.
fn strip_position(msg: &str) -> String {
    match msg.rfind(" at line ") {
        Some(i) => msg[..i].to_string(),
        None => msg.to_string(),
    }
}

const ITEM_FIELDS: [&str; 11] =
    ["id", "x", "z", "yaw", "min", "max", "size", "mass", "position", "rotation", "contacts"];

fn read_item(index: usize, obj: &Map<String, Value>, need_pose: bool) -> Result<(Item, Option<Pose3>), Error> {
    // The id first, so every later error can name it.
    let id = match obj.get("id") {
        Some(Value::String(s)) => s.clone(),
        Some(v) => {
            return Err(Error::WrongType {
                item: Some(ItemRef::index(index)),
                field: "id".into(),
                expected: "a string",
                found: type_name(v),
            })
        }
        None => return Err(Error::MissingField { item: Some(ItemRef::index(index)), field: "id".into() }),
    };
    let at = || Some(ItemRef::new(index, id.clone()));
    if let Some(k) = obj.keys().find(|k| !ITEM_FIELDS.contains(&k.as_str())) {
        return Err(Error::UnknownField { item: at(), field: k.clone() });
    }
    // Written with the layout's forces (`write_layout_with`), not read back.
    if let Some(v) = obj.get("contacts") {
        if !v.is_array() {
            return Err(Error::WrongType {
                item: at(),
                field: "contacts".into(),
                expected: "an array",
                found: type_name(v),
            });
        }
    }
    let number = |field: &str, v: &Value| -> Result<f64, Error> {
        match v {
            // serde_json refuses NaN, ±inf and out-of-range literals at parse
            // time, so every number here is finite.
            Value::Number(n) => n.as_f64().ok_or_else(|| Error::InvalidValue {
                item: at(),
                field: field.to_string(),
                reason: "not representable as a 64-bit float".into(),
            }),
            _ => Err(Error::WrongType {
                item: at(),
                field: field.to_string(),
                expected: "a number",
                found: type_name(v),
            }),
        }
    };
    let required = |field: &str| -> Result<f64, Error> {
        match obj.get(field) {
            Some(v) => number(field, v),
            None => Err(Error::MissingField { item: at(), field: field.to_string() }),
        }
    };
    let array = |field: &str, n: usize| -> Result<Option<Vec<f64>>, Error> {
        let Some(v) = obj.get(field) else {
            return Ok(None);
        };
        let Value::Array(a) = v else {
            return Err(Error::WrongType {
                item: at(),
                field: field.to_string(),
                expected: "an array of numbers",
                found: type_name(v),
            });
        };
        if a.len() != n {
            return Err(Error::InvalidValue {
                item: at(),
                field: field.to_string(),
                reason: format!("has {} numbers, needs {n}", a.len()),
            });
        }
        a.iter().enumerate().map(|(k, x)| number(&format!("{field}[{k}]"), x)).collect::<Result<Vec<_>, _>>().map(Some)
    };
    let x = required("x")?;
    let z = required("z")?;
    let yaw = match obj.get("yaw") {
        Some(v) => number("yaw", v)?,
        None => 0.0,
    };
    let mass = match obj.get("mass") {
        Some(v) => number("mass", v)?,
        None => 1.0,
    };
    let (min, max, size) = (array("min", 3)?, array("max", 3)?, array("size", 3)?);
    let bbox = match (min, max, size) {
        (Some(_), _, Some(_)) => {
            return Err(Error::ConflictingFields {
                item: ItemRef::new(index, id),
                field: "min".into(),
                other: "size".into(),
            })
        }
        (_, Some(_), Some(_)) => {
            return Err(Error::ConflictingFields {
                item: ItemRef::new(index, id),
                field: "max".into(),
                other: "size".into(),
            })
        }
        (None, None, Some(s)) => {
            for (k, &v) in s.iter().enumerate() {
                if v < 0.0 {
                    return Err(Error::OutOfRange {
                        item: ItemRef::new(index, id),
                        field: format!("size[{k}]"),
                        value: v,
                        rule: "size >= 0",
                    });
                }
            }
            Box3::from_size(s[0], s[1], s[2])
        }
        (Some(lo), Some(hi), None) => Box3::new(Vec3::new(lo[0], lo[1], lo[2]), Vec3::new(hi[0], hi[1], hi[2])),
        (Some(_), None, None) => return Err(Error::MissingField { item: at(), field: "max".into() }),
        (None, Some(_), None) => return Err(Error::MissingField { item: at(), field: "min".into() }),
        (None, None, None) => return Err(Error::MissingField { item: at(), field: "size".into() }),
    };
    let position = array("position", 3)?;
    let rotation = array("rotation", 4)?;
    let pose = match (position, rotation) {
        (Some(p), Some(r)) => {
            let q = Quat::from_array([r[0], r[1], r[2], r[3]]);
            if q.unit_error().abs() > MAX_ROTATION_UNIT_ERROR {
                return Err(Error::InvalidValue {
                    item: at(),
                    field: "rotation".into(),
                    reason: "is not a unit quaternion".into(),
                });
            }
            Some(Pose3::new(Vec3::new(p[0], p[1], p[2]), q))
        }
        (Some(_), None) if need_pose => return Err(Error::MissingField { item: at(), field: "rotation".into() }),
        (None, _) if need_pose => return Err(Error::MissingField { item: at(), field: "position".into() }),
        _ => None,
    };
    if let Some(p) = pose {
        for (k, c) in p.position.to_array().into_iter().enumerate() {
            if c.abs() > crate::tolerance::MAX_COORDINATE_M {
                return Err(Error::OutOfRange {
                    item: ItemRef::new(index, id),
                    field: format!("position[{k}]"),
                    value: c,
                    rule: "|value| <= 1e7 m",
                });
            }
        }
    }
    Ok((Item { id, pose: Pose2::new(x, z, yaw), bbox, mass }, pose))
}

fn num(out: &mut String, v: f64) {
    // serde_json writes the shortest representation that reads back to the
    // same bits (Ryū), so the text is as deterministic as the numbers.
    let v = if v.is_finite() { v } else { 0.0 };
    out.push_str(&serde_json::Value::from(v).to_string());
}

fn nums(out: &mut String, vs: &[f64]) {
    out.push('[');
    for (k, &v) in vs.iter().enumerate() {
        if k > 0 {
            out.push(',');
        }
        num(out, v);
    }
    out.push(']');
}

fn write_item_fields(out: &mut String, item: &Item) {
    out.push_str("{\"id\":");
    out.push_str(&Value::from(item.id.as_str()).to_string());
    for (k, v) in [("x", item.pose.x), ("z", item.pose.z), ("yaw", item.pose.yaw)] {
        let _ = write!(out, ",\"{k}\":");
        num(out, v);
    }
    out.push_str(",\"min\":");
    nums(out, &item.bbox.min.to_array());
    out.push_str(",\"max\":");
    nums(out, &item.bbox.max.to_array());
    if item.mass != 1.0 {
        out.push_str(",\"mass\":");
        num(out, item.mass);
    }
}

/// Writes a scene, one item per line.
#[must_use]
pub fn write_scene(items: &[Item]) -> String {
    let mut out = String::from("{\"items\":[\n");
    for (k, item) in items.iter().enumerate() {
        write_item_fields(&mut out, item);
        out.push('}');
        out.push_str(if k + 1 < items.len() { ",\n" } else { "\n" });
    }
    out.push_str("]}\n");
    out
}

/// Writes a layout: the scene's items with their `position` and `rotation`,
/// one item per line; in mode `believable` also the solver's `report`
/// (see [`write_layout_with`]).
#[must_use]
pub fn write_layout(pile: &Pile, layout: &Layout) -> String {
    write_layout_with(pile, layout, false)
}

/// Writes a layout as [`write_layout`] does; with `contacts`, each item of
/// a believable layout also carries the forces that hold it up.
///
/// The `report` object (mode `believable` only) is
///
/// ```json
/// "report": { "iterations": 3, "converged": true, "optimal": true,
///             "pivots": 145, "rows": 2226, "max_lift_m": 8.6e-11,
///             "max_settle_m": 0, "unsettled": 0, "restarted": false,
///             "rebased": 0, "past_friction": ["QS"], "unbalanced": [] }
/// ```
///
/// (the fields of [`crate::believable::BelievableReport`], lengths in metres, and the
/// ids of [`Layout::past_friction`] and [`Layout::unbalanced`]). An item's `contacts` is a list of
/// `{ "below": "7H", "point": [x, y, z], "force": 0.42 }`: the item below
/// (`null`: the table), the world point, and the vertical force in units of
/// g times the unit of the items' `mass` ([`crate::believable::ContactForce`]).
/// Readers accept and ignore
/// both, so a written layout reads back as a scene or a layout.
#[must_use]
pub fn write_layout_with(pile: &Pile, layout: &Layout, contacts: bool) -> String {
    let items = pile.items();
    let mut out = String::from("{");
    let _ = write!(out, "\"mode\":\"{}\",", layout.mode.name());
    if let Some(r) = &layout.report {
        let _ = write!(
            out,
            "\"report\":{{\"iterations\":{},\"converged\":{},\"optimal\":{},\"pivots\":{},\"rows\":{},\"max_lift_m\":",
            r.iterations, r.converged, r.optimal, r.pivots, r.rows
        );
        num(&mut out, r.max_lift);
        out.push_str(",\"max_settle_m\":");
        num(&mut out, r.max_settle);
        let _ = write!(out, ",\"unsettled\":{},\"restarted\":{},\"rebased\":{}", r.unsettled, r.restarted, r.rebased);
        for (name, list) in [("past_friction", &layout.past_friction), ("unbalanced", &layout.unbalanced)] {
            let _ = write!(out, ",\"{name}\":[");
            for (k, &i) in list.iter().enumerate() {
                if k > 0 {
                    out.push(',');
                }
                out.push_str(&Value::from(items[i].id.as_str()).to_string());
            }
            out.push(']');
        }
        out.push_str("},\n");
    }
    let with_contacts = contacts && layout.report.is_some();
    write_items(&mut out, items, layout.poses(), |out, k| {
        if !with_contacts {
            return;
        }
        out.push_str(",\"contacts\":[");
        for (c, f) in layout.items[k].contacts.iter().enumerate() {
            if c > 0 {
                out.push(',');
            }
            out.push_str("{\"below\":");
            match f.below {
                Some(b) => out.push_str(&Value::from(items[b].id.as_str()).to_string()),
                None => out.push_str("null"),
            }
            out.push_str(",\"point\":");
            nums(out, &f.point.to_array());
            out.push_str(",\"force\":");
            num(out, f.force);
            out.push('}');
        }
        out.push(']');
    });
    out
}

/// The `"items"` array of a layout and the closing brace: per item its
/// fields, `position` and `rotation`, then whatever `extra` writes for it.
fn write_items(
    out: &mut String,
    items: &[Item],
    poses: impl IntoIterator<Item = Pose3>,
    mut extra: impl FnMut(&mut String, usize),
) {
    out.push_str("\"items\":[\n");
    for (k, (item, pose)) in items.iter().zip(poses).enumerate() {
        write_item_fields(out, item);
        out.push_str(",\"position\":");
        nums(out, &pose.position.to_array());
        out.push_str(",\"rotation\":");
        nums(out, &pose.rotation.to_array());
        extra(out, k);
        out.push('}');
        out.push_str(if k + 1 < items.len() { ",\n" } else { "\n" });
    }
    out.push_str("]}\n");
}

/// Writes items with given poses (from any source, e.g. a physics engine).
#[must_use]
pub fn write_poses(items: &[Item], poses: impl IntoIterator<Item = Pose3>, mode: Option<Mode>) -> String {
    let mut out = String::from("{");
    if let Some(m) = mode {
        let _ = write!(out, "\"mode\":\"{}\",", m.name());
    }
    write_items(&mut out, items, poses, |_, _| {});
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scene_round_trips() {
        let items = crate::scene::Family::Thick.generate(12, 3);
        let text = write_scene(&items);
        let back = read_scene(&text).unwrap();
        assert_eq!(back.pile.items(), &items[..]);
    }

    #[test]
    fn depth_scan_ignores_brackets_in_strings() {
        assert!(!depth_exceeds(r#"{"a":"[[[[[[[[[[[[[[[[[[[[[[[[[["}"#, 3));
        assert!(depth_exceeds("[[[[", 3));
    }
}
