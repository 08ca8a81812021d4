//! The flat-buffer ABI: how items, poses, contacts and measures are laid out
//! in `f64` buffers, and the pure functions that decode and encode them.
//!
//! Everything here is safe Rust on slices, so native tests and the fuzz
//! target (`fuzz/fuzz_targets/wasm_decode.rs`) run exactly the code the
//! module runs. The strides are part of the ABI: `web/src/abi.ts` mirrors
//! them, and `tests/abi.rs` pins them.

use messypile::check::{measure, Measures};
use messypile::{Box3, Error, Item, ItemRef, Layout, Pose2, Pose3, Support, Vec3};

/// `f64`s per input item: `x, z, yaw, min.x, min.y, min.z, max.x, max.y,
/// max.z, mass`.
pub const ITEM_STRIDE: usize = 10;
/// `f64`s per pose: `position.x, .y, .z, rotation.x, .y, .z, .w`.
pub const POSE_STRIDE: usize = 7;
/// `f64`s per item detail: `com.x, com.z, support, friction, p0.xyz,
/// p1.xyz, p2.xyz` — `support` is 0 for the table, 1 for a plane through
/// the three points `p0..p2` (mode `seed`), 2 for contacts (mode
/// `believable`, see the contact buffer); the points are 0 otherwise.
/// `friction` is 0, 1 when the item is in `Layout::past_friction`, 2 when
/// in `Layout::unbalanced`.
pub const DETAIL_STRIDE: usize = 13;
/// `f64`s per contact: `item, below (−1: the table), point.x, .y, .z,
/// force` (force in units of the item's weight).
pub const CONTACT_STRIDE: usize = 6;
/// `f64`s per item measure: `penetration, below_table, drop, tilt` (metres,
/// radians).
pub const MEASURE_STRIDE: usize = 4;
/// `f64`s of the pile's measure summary: `max_penetration, worst_i, worst_j
/// (−1 when none), below_table, max_drop, floating, max_tilt, mean_tilt`.
pub const SUMMARY_LEN: usize = 8;
/// `f64`s of the layout report: `mode, iterations, converged, pivots,
/// optimal, max_lift, rows, max_settle, past_friction_count, unsettled,
/// reused, restarted, unbalanced_count, rebased` (mode `seed`: only `mode`
/// and zeros).
pub const REPORT_LEN: usize = 14;
/// `f64`s of the arrangement parameters (see [`arrange`]).
pub const PARAMS_LEN: usize = 16;

/// Stable numeric error codes: `1 +` the index of [`Error::kind`] here.
/// `web/src/errors.ts` holds the same list.
pub const ERROR_KINDS: [&str; 14] = [
    "non_finite",
    "out_of_range",
    "inverted_box",
    "zero_extent",
    "duplicate_id",
    "too_many_items",
    "syntax",
    "input_too_large",
    "too_deep",
    "wrong_type",
    "missing_field",
    "unknown_field",
    "conflicting_fields",
    "invalid_value",
];

/// The numeric code of an error (never 0, which means success).
#[must_use]
pub fn error_code(e: &Error) -> i32 {
    let k = e.kind();
    ERROR_KINDS.iter().position(|&n| n == k).map_or(ERROR_KINDS.len() as i32 + 1, |i| i as i32 + 1)
}

/// The error as the module reports it: `kind \t item_index \t item_id \t
/// field \t message` (index −1 and empty strings when absent). Tabs and
/// newlines in ids are replaced by spaces, so the record always splits
/// into five fields.
#[must_use]
pub fn error_record(e: &Error) -> String {
    let clean = |s: &str| s.replace(['\t', '\n'], " ");
    let (index, id) = match e.item() {
        Some(r) => (r.index as i64, r.id.clone().unwrap_or_default()),
        None => (-1, String::new()),
    };
    format!(
        "{}\t{}\t{}\t{}\t{}",
        e.kind(),
        index,
        clean(&id),
        clean(&e.field().unwrap_or_default()),
        clean(&e.to_string())
    )
}

fn invalid(item: Option<ItemRef>, field: &str, reason: impl Into<String>) -> Error {
    Error::InvalidValue { item, field: field.to_string(), reason: reason.into() }
}

/// Splits the id buffer (UTF-8, one id per line) into exactly `count` ids.
/// An empty buffer gives the indices as ids (`"0"`, `"1"`, …).
///
/// # Errors
/// [`Error::InvalidValue`] on field `ids` when the buffer is not UTF-8 or
/// holds another number of lines.
pub fn decode_ids(bytes: &[u8], count: usize) -> Result<Vec<String>, Error> {
    if bytes.is_empty() {
        return Ok((0..count).map(|i| i.to_string()).collect());
    }
    let text = core::str::from_utf8(bytes).map_err(|e| invalid(None, "ids", format!("not UTF-8 ({e})")))?;
    let ids: Vec<String> = text.split('\n').map(str::to_string).collect();
    if ids.len() != count {
        return Err(invalid(None, "ids", format!("{} ids for {count} items", ids.len())));
    }
    Ok(ids)
}

/// Decodes `count` items from `buf` (stride [`ITEM_STRIDE`]) with the ids
/// of [`decode_ids`]. Values are taken as given: the engine's validation
/// (`Pile::new`) names the item and field of any bad one.
///
/// # Errors
/// [`Error::InvalidValue`] when the buffers are shorter than `count` items.
pub fn decode_items(buf: &[f64], ids: &[u8], count: usize) -> Result<Vec<Item>, Error> {
    let need = count.checked_mul(ITEM_STRIDE).ok_or_else(|| invalid(None, "items", "count overflows"))?;
    if buf.len() < need {
        return Err(invalid(None, "items", format!("buffer holds {} f64s, {count} items need {need}", buf.len())));
    }
    let ids = decode_ids(ids, count)?;
    Ok(buf[..need]
        .chunks_exact(ITEM_STRIDE)
        .zip(ids)
        .map(|(c, id)| {
            Item::new(
                id,
                Pose2::new(c[0], c[1], c[2]),
                Box3 { min: Vec3::new(c[3], c[4], c[5]), max: Vec3::new(c[6], c[7], c[8]) },
            )
            .with_mass(c[9])
        })
        .collect())
}

/// Writes `items` into `buf` (stride [`ITEM_STRIDE`]), ids dropped.
pub fn encode_items(items: &[Item], buf: &mut Vec<f64>) {
    buf.clear();
    for it in items {
        let (a, b) = (it.bbox.min, it.bbox.max);
        buf.extend_from_slice(&[it.pose.x, it.pose.z, it.pose.yaw, a.x, a.y, a.z, b.x, b.y, b.z, it.mass]);
    }
}

/// Decodes `count` poses (stride [`POSE_STRIDE`]), rejecting non-finite
/// numbers and rotations that are not unit quaternions (to 1e-6), naming
/// the item and field.
///
/// # Errors
/// [`Error::InvalidValue`] for a short buffer, [`Error::NonFinite`] /
/// [`Error::OutOfRange`] for a bad pose.
pub fn decode_poses(buf: &[f64], count: usize) -> Result<Vec<Pose3>, Error> {
    let need = count.checked_mul(POSE_STRIDE).ok_or_else(|| invalid(None, "poses", "count overflows"))?;
    if buf.len() < need {
        return Err(invalid(None, "poses", format!("buffer holds {} f64s, {count} poses need {need}", buf.len())));
    }
    let mut out = Vec::with_capacity(count);
    for (i, c) in buf[..need].chunks_exact(POSE_STRIDE).enumerate() {
        for (k, &v) in c.iter().enumerate() {
            if !v.is_finite() {
                let field = if k < 3 { format!("position[{k}]") } else { format!("rotation[{}]", k - 3) };
                return Err(Error::NonFinite { item: ItemRef::index(i), field });
            }
        }
        let q = messypile::Quat::from_array([c[3], c[4], c[5], c[6]]);
        let norm = (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w).sqrt();
        if !((norm - 1.0).abs() <= 1e-6) {
            return Err(Error::OutOfRange {
                item: ItemRef::index(i),
                field: "rotation".to_string(),
                value: norm,
                rule: "|rotation| = 1 (to 1e-6)",
            });
        }
        out.push(Pose3 { position: Vec3::new(c[0], c[1], c[2]), rotation: q });
    }
    Ok(out)
}

/// Writes the poses of a layout (stride [`POSE_STRIDE`]).
pub fn encode_poses(layout: &Layout, buf: &mut Vec<f64>) {
    buf.clear();
    for p in layout.poses() {
        let (t, q) = (p.position, p.rotation);
        buf.extend_from_slice(&[t.x, t.y, t.z, q.x, q.y, q.z, q.w]);
    }
}

/// Writes the per-item details of a layout (stride [`DETAIL_STRIDE`]).
pub fn encode_details(layout: &Layout, buf: &mut Vec<f64>) {
    buf.clear();
    for (i, r) in layout.items.iter().enumerate() {
        let past = if layout.past_friction.binary_search(&i).is_ok() {
            1.0
        } else if layout.unbalanced.binary_search(&i).is_ok() {
            2.0
        } else {
            0.0
        };
        let mut row = [0.0; DETAIL_STRIDE];
        row[0] = r.center_of_mass.x;
        row[1] = r.center_of_mass.z;
        row[3] = past;
        match r.search.map(|s| s.support) {
            Some(Support::Plane { points, .. }) => {
                row[2] = 1.0;
                for (k, p) in points.iter().enumerate() {
                    row[4 + 3 * k..7 + 3 * k].copy_from_slice(&[p.x, p.y, p.z]);
                }
            }
            Some(Support::Table) => row[2] = 0.0,
            None => row[2] = 2.0,
        }
        buf.extend_from_slice(&row);
    }
}

/// Writes every contact force of a layout (stride [`CONTACT_STRIDE`]);
/// returns how many.
pub fn encode_contacts(layout: &Layout, buf: &mut Vec<f64>) -> usize {
    buf.clear();
    for (i, r) in layout.items.iter().enumerate() {
        for c in &r.contacts {
            let below = c.below.map_or(-1.0, |b| b as f64);
            buf.extend_from_slice(&[i as f64, below, c.point.x, c.point.y, c.point.z, c.force]);
        }
    }
    buf.len() / CONTACT_STRIDE
}

/// The layout report (see [`REPORT_LEN`]).
#[must_use]
pub fn encode_report(layout: &Layout) -> [f64; REPORT_LEN] {
    let mode = match layout.mode {
        messypile::Mode::Seed => 0.0,
        messypile::Mode::Believable => 1.0,
    };
    let mut out = [0.0; REPORT_LEN];
    out[0] = mode;
    if let Some(r) = &layout.report {
        out[1] = f64::from(r.iterations);
        out[2] = f64::from(u8::from(r.converged));
        out[3] = f64::from(r.pivots);
        out[4] = f64::from(u8::from(r.optimal));
        out[5] = r.max_lift;
        out[6] = r.rows as f64;
        out[7] = r.max_settle;
    }
    out[8] = layout.past_friction.len() as f64;
    if let Some(r) = &layout.report {
        out[9] = f64::from(r.unsettled);
        out[10] = r.reused as f64;
        out[11] = f64::from(u8::from(r.restarted));
        out[13] = f64::from(r.rebased);
    }
    out[12] = layout.unbalanced.len() as f64;
    out
}

/// Measures a pile and writes per-item measures (stride
/// [`MEASURE_STRIDE`]); returns the summary (see [`SUMMARY_LEN`]).
pub fn encode_measures(items: &[Item], poses: &[Pose3], buf: &mut Vec<f64>) -> [f64; SUMMARY_LEN] {
    let m: Measures = measure(items, poses);
    buf.clear();
    for im in &m.items {
        buf.extend_from_slice(&[im.penetration, im.below_table, im.drop, im.tilt]);
    }
    let (wi, wj) = m.worst_pair.map_or((-1.0, -1.0), |(i, j)| (i as f64, j as f64));
    [m.max_penetration, wi, wj, m.below_table, m.max_drop, m.floating as f64, m.max_tilt, m.mean_tilt]
}

/// The mode numbered `n` (0 `seed`, 1 `believable`).
///
/// # Errors
/// [`Error::InvalidValue`] on field `mode`.
pub fn mode_from_code(n: u32) -> Result<messypile::Mode, Error> {
    match n {
        0 => Ok(messypile::Mode::Seed),
        1 => Ok(messypile::Mode::Believable),
        _ => Err(invalid(None, "mode", format!("{n} is not a mode (0 seed, 1 believable)"))),
    }
}

/// Builds the items of an arrangement from its parameters. `params`:
/// `[0..3]` the start pose `x, z, yaw`; `[3..6]` the arrangement's own
/// numbers; `[6..12]` the item box `min.xyz, max.xyz`; `[12]` the jitter
/// seed; `[13]` 1 for natural jitter (0.3 mm, 0.3°), 0 for none.
///
/// | kind | name | `[3]` | `[4]` | `[5]` |
/// |---|---|---|---|---|
/// | 0 | spread | spacing (m) | curvature (1/m) | — |
/// | 1 | fan | angle step (rad) | pivot local x (m) | pivot local z (m) |
/// | 2 | offset stack | offset x (m) | offset z (m) | — |
/// | 3 | squared deck | — | — | — |
/// | 4 | grid | columns | gap (m) | — |
///
/// For the fan, the start pose's `x, z` is the pivot on the table and its
/// yaw the fan's middle yaw.
///
/// # Errors
/// [`Error::InvalidValue`] for an unknown kind or a non-finite parameter
/// (field `params[k]`), [`Error::TooManyItems`] past the limit.
pub fn arrange(kind: u32, count: usize, params: &[f64; PARAMS_LEN]) -> Result<Vec<Item>, Error> {
    use messypile::arrange::{fan, grid, offset_stack, spread, squared, Jitter};
    use messypile::Vec2;
    if count > messypile::tolerance::MAX_ITEMS {
        return Err(Error::TooManyItems { count, limit: messypile::tolerance::MAX_ITEMS });
    }
    if let Some(k) = params.iter().position(|v| !v.is_finite()) {
        return Err(invalid(None, &format!("params[{k}]"), "not a finite number"));
    }
    let start = Pose2::new(params[0], params[1], params[2]);
    let bbox =
        Box3 { min: Vec3::new(params[6], params[7], params[8]), max: Vec3::new(params[9], params[10], params[11]) };
    // The seed is an integer carried in an f64 (exact below 2^53); the
    // saturating cast maps any other value to a valid seed.
    let seed = params[12].abs() as u64;
    let jitter = (params[13] != 0.0).then(|| Jitter::natural(seed));
    let items = match kind {
        0 => spread(count, bbox, start, params[3], params[4], jitter),
        1 => {
            fan(count, bbox, Vec2::new(start.x, start.z), Vec2::new(params[4], params[5]), start.yaw, params[3], jitter)
        }
        2 => offset_stack(count, bbox, start, Vec2::new(params[3], params[4]), jitter),
        3 => squared(count, bbox, start, seed),
        4 => {
            let columns = params[3].clamp(1.0, 1.0e6) as usize;
            grid(count, bbox, start, columns, params[4], jitter)
        }
        _ => return Err(invalid(None, "kind", format!("{kind} is not an arrangement (0..=4)"))),
    };
    Ok(items)
}
