//! # messypile-wasm
//!
//! The engine as a WebAssembly module with a C-style API over flat `f64`
//! buffers: no wasm-bindgen, no JS glue generated at build time. The
//! TypeScript package in `web/` wraps it (`layoutPile`, `checkPile`, …).
//!
//! ## Protocol
//!
//! The module owns its buffers. The host asks for an input buffer of the
//! right size (`mp_items_buffer(n)` returns its address in linear memory),
//! writes into it, calls an operation (`mp_layout`, `mp_check`, …) and reads
//! the outputs at the addresses the getters return. Addresses stay valid
//! until the next call into the module; views on `memory.buffer` must be
//! re-created after any call (memory may have grown).
//!
//! Operations return 0 on success, or an error code (`1 +` the index of the
//! error kind in [`abi::ERROR_KINDS`]); the error's record (`kind, item
//! index, item id, field, message`, tab-separated) is then at
//! `mp_error_ptr()`, `mp_error_len()` bytes of UTF-8. Nothing panics across
//! the boundary: every input is validated by the engine, buffer sizes are
//! checked here, and the engine is fuzzed not to panic (`fuzz/`).
//!
//! The buffer layouts are in [`abi`]; the exports are in `exports` (see
//! `web/src/abi.ts` for the host side).

pub mod abi;

use abi::{PARAMS_LEN, REPORT_LEN, SUMMARY_LEN};
use messypile::{Config, Error, Family, Item};
use std::cell::RefCell;

/// Version of the buffer ABI; bumped whenever a stride or meaning changes.
pub const ABI_VERSION: u32 = 4;

/// The module's buffers. One instance per module (wasm32 has one thread).
#[derive(Default)]
struct State {
    items: Vec<f64>,
    ids: Vec<u8>,
    poses_in: Vec<f64>,
    poses: Vec<f64>,
    details: Vec<f64>,
    contacts: Vec<f64>,
    report: [f64; REPORT_LEN],
    measures: Vec<f64>,
    summary: [f64; SUMMARY_LEN],
    params: [f64; PARAMS_LEN],
    error: Vec<u8>,
    /// The last believable layout, for `mp_layout_from`.
    last: Option<messypile::Layout>,
}

thread_local! {
    static STATE: RefCell<State> = RefCell::new(State::default());
}

fn with<R>(f: impl FnOnce(&mut State) -> R) -> R {
    STATE.with(|s| f(&mut s.borrow_mut()))
}

/// Address of a buffer as the host sees it (a wasm32 pointer).
fn addr<T>(p: *const T) -> usize {
    p as usize
}

/// Runs an operation, recording its error; returns the status code.
fn status(state: &mut State, r: Result<(), Error>) -> i32 {
    match r {
        Ok(()) => {
            state.error.clear();
            0
        }
        Err(e) => {
            state.error = abi::error_record(&e).into_bytes();
            abi::error_code(&e)
        }
    }
}

/// Resizes `buf` to `len` zeros unless the item count is past the limit;
/// returns its address, or 0 when refused.
fn sized(buf: &mut Vec<f64>, count: usize, stride: usize) -> usize {
    if count > messypile::tolerance::MAX_ITEMS {
        return 0;
    }
    buf.clear();
    buf.resize(count * stride, 0.0);
    addr(buf.as_ptr())
}

fn items_of(state: &State, count: usize) -> Result<Vec<Item>, Error> {
    if count > messypile::tolerance::MAX_ITEMS {
        return Err(Error::TooManyItems { count, limit: messypile::tolerance::MAX_ITEMS });
    }
    abi::decode_items(&state.items, &state.ids, count)
}

fn do_layout(
    state: &mut State,
    count: usize,
    mode: u32,
    friction: f64,
    max_iterations: u32,
    from_last: bool,
) -> Result<(), Error> {
    let mode = abi::mode_from_code(mode)?;
    if !(friction.is_finite() && friction >= 0.0) {
        return Err(Error::InvalidValue {
            item: None,
            field: "friction".to_string(),
            reason: format!("{friction} is not a finite number >= 0"),
        });
    }
    let items = items_of(state, count)?;
    let config = Config { mode, friction, max_iterations: max_iterations.max(1), ..Config::default() };
    let pile = messypile::Pile::new(items)?;
    let previous = if from_last { state.last.as_ref() } else { None };
    let out = messypile::layout_pile_from(previous, &pile, &config);
    abi::encode_poses(&out, &mut state.poses);
    abi::encode_details(&out, &mut state.details);
    abi::encode_contacts(&out, &mut state.contacts);
    state.report = abi::encode_report(&out);
    state.last = out.state.is_some().then_some(out);
    Ok(())
}

fn do_check(state: &mut State, count: usize) -> Result<(), Error> {
    let items = items_of(state, count)?;
    // Validated like a layout's input, so a check never measures NaN.
    let pile = messypile::Pile::new(items)?;
    let poses = abi::decode_poses(&state.poses_in, count)?;
    state.summary = abi::encode_measures(pile.items(), &poses, &mut state.measures);
    Ok(())
}

fn do_scene(state: &mut State, family: u32, count: usize, seed: f64) -> Result<(), Error> {
    let family = Family::ALL.get(family as usize).copied().ok_or_else(|| Error::InvalidValue {
        item: None,
        field: "family".to_string(),
        reason: format!("{family} is not a family (0..={})", Family::ALL.len() - 1),
    })?;
    if count > messypile::tolerance::MAX_ITEMS {
        return Err(Error::TooManyItems { count, limit: messypile::tolerance::MAX_ITEMS });
    }
    if !seed.is_finite() {
        return Err(Error::InvalidValue { item: None, field: "seed".to_string(), reason: "not finite".to_string() });
    }
    let items = family.generate(count, seed.abs() as u64);
    store_items(state, &items);
    Ok(())
}

fn store_items(state: &mut State, items: &[Item]) {
    abi::encode_items(items, &mut state.items);
    state.ids.clear();
    let ids: Vec<&str> = items.iter().map(|i| i.id.as_str()).collect();
    state.ids.extend_from_slice(ids.join("\n").as_bytes());
}

/// The exports. `#[no_mangle]` is the only "unsafe" construct of the crate
/// (rustc's `unsafe_code` lint counts it): every function takes and returns
/// plain integers and floats, and touches memory only through the safe
/// buffers of [`State`].
#[allow(unsafe_code)]
mod exports {
    use super::{abi, addr, do_check, do_layout, do_scene, sized, status, with, ABI_VERSION};

    /// The ABI version ([`ABI_VERSION`]).
    #[no_mangle]
    pub extern "C" fn mp_abi_version() -> u32 {
        ABI_VERSION
    }

    /// The input item buffer, sized for `count` items of
    /// [`abi::ITEM_STRIDE`] `f64`s (zeroed); 0 past the item limit.
    #[no_mangle]
    pub extern "C" fn mp_items_buffer(count: u32) -> usize {
        with(|s| sized(&mut s.items, count as usize, abi::ITEM_STRIDE))
    }

    /// The id buffer, sized for `bytes` bytes of UTF-8 (one id per line;
    /// 0 bytes: ids are the indices). 0 past 64 MiB.
    #[no_mangle]
    pub extern "C" fn mp_ids_buffer(bytes: u32) -> usize {
        with(|s| {
            if bytes as usize > 64 << 20 {
                return 0;
            }
            s.ids.clear();
            s.ids.resize(bytes as usize, 0);
            addr(s.ids.as_ptr())
        })
    }

    /// The input pose buffer of [`mp_check`], sized for `count` poses.
    #[no_mangle]
    pub extern "C" fn mp_poses_buffer(count: u32) -> usize {
        with(|s| sized(&mut s.poses_in, count as usize, abi::POSE_STRIDE))
    }

    /// The arrangement parameters ([`abi::PARAMS_LEN`] `f64`s).
    #[no_mangle]
    pub extern "C" fn mp_params_ptr() -> usize {
        with(|s| addr(s.params.as_ptr()))
    }

    /// Lays out the first `count` items of the item buffer. `mode`: 0
    /// `seed`, 1 `believable`; `friction` μ ≥ 0; `max_iterations` the SLP
    /// bound (0 means 1). Returns 0 or an error code.
    #[no_mangle]
    pub extern "C" fn mp_layout(count: u32, mode: u32, friction: f64, max_iterations: u32) -> i32 {
        with(|s| {
            let r = do_layout(s, count as usize, mode, friction, max_iterations, false);
            status(s, r)
        })
    }

    /// [`mp_layout`], in mode `believable` starting from the module's last
    /// believable layout for the items the two piles share
    /// (`messypile::layout_from`: a card dropped on a laid-out pile). The
    /// same as `mp_layout` when there is none or it shares no item.
    #[no_mangle]
    pub extern "C" fn mp_layout_from(count: u32, mode: u32, friction: f64, max_iterations: u32) -> i32 {
        with(|s| {
            let r = do_layout(s, count as usize, mode, friction, max_iterations, true);
            status(s, r)
        })
    }

    /// The poses of the last layout ([`abi::POSE_STRIDE`] per item).
    #[no_mangle]
    pub extern "C" fn mp_poses_ptr() -> usize {
        with(|s| addr(s.poses.as_ptr()))
    }

    /// The details of the last layout ([`abi::DETAIL_STRIDE`] per item).
    #[no_mangle]
    pub extern "C" fn mp_details_ptr() -> usize {
        with(|s| addr(s.details.as_ptr()))
    }

    /// The contacts of the last layout ([`abi::CONTACT_STRIDE`] each).
    #[no_mangle]
    pub extern "C" fn mp_contacts_ptr() -> usize {
        with(|s| addr(s.contacts.as_ptr()))
    }

    /// How many contacts the last layout has.
    #[no_mangle]
    pub extern "C" fn mp_contacts_len() -> u32 {
        with(|s| (s.contacts.len() / abi::CONTACT_STRIDE) as u32)
    }

    /// The report of the last layout ([`abi::REPORT_LEN`] `f64`s).
    #[no_mangle]
    pub extern "C" fn mp_report_ptr() -> usize {
        with(|s| addr(s.report.as_ptr()))
    }

    /// Measures the first `count` items of the item buffer at the poses of
    /// the pose buffer. Returns 0 or an error code.
    #[no_mangle]
    pub extern "C" fn mp_check(count: u32) -> i32 {
        with(|s| {
            let r = do_check(s, count as usize);
            status(s, r)
        })
    }

    /// Per-item measures of the last check ([`abi::MEASURE_STRIDE`] each).
    #[no_mangle]
    pub extern "C" fn mp_measures_ptr() -> usize {
        with(|s| addr(s.measures.as_ptr()))
    }

    /// The summary of the last check ([`abi::SUMMARY_LEN`] `f64`s).
    #[no_mangle]
    pub extern "C" fn mp_summary_ptr() -> usize {
        with(|s| addr(s.summary.as_ptr()))
    }

    /// Fills the item and id buffers with an arrangement of `count` items
    /// (see [`abi::arrange`] for `kind` and the parameters). Returns 0 or
    /// an error code.
    #[no_mangle]
    pub extern "C" fn mp_arrange(kind: u32, count: u32) -> i32 {
        with(|s| {
            let r = abi::arrange(kind, count as usize, &s.params).map(|items| super::store_items(s, &items));
            status(s, r)
        })
    }

    /// Fills the item and id buffers with a scene of `family` (0 deal,
    /// 1 scatter, 2 stack, 3 fan, 4 thick, 5 mixed), `count` items, `seed`
    /// (an integer below 2^53). Returns 0 or an error code.
    #[no_mangle]
    pub extern "C" fn mp_scene(family: u32, count: u32, seed: f64) -> i32 {
        with(|s| {
            let r = do_scene(s, family, count as usize, seed);
            status(s, r)
        })
    }

    /// The item buffer's address (after [`mp_arrange`] / [`mp_scene`]).
    #[no_mangle]
    pub extern "C" fn mp_items_ptr() -> usize {
        with(|s| addr(s.items.as_ptr()))
    }

    /// The item buffer's length in items.
    #[no_mangle]
    pub extern "C" fn mp_items_len() -> u32 {
        with(|s| (s.items.len() / abi::ITEM_STRIDE) as u32)
    }

    /// The id buffer's address and length (after [`mp_arrange`] /
    /// [`mp_scene`]).
    #[no_mangle]
    pub extern "C" fn mp_ids_ptr() -> usize {
        with(|s| addr(s.ids.as_ptr()))
    }

    /// The id buffer's length in bytes.
    #[no_mangle]
    pub extern "C" fn mp_ids_len() -> u32 {
        with(|s| s.ids.len() as u32)
    }

    /// The last error's record (UTF-8, see the crate docs).
    #[no_mangle]
    pub extern "C" fn mp_error_ptr() -> usize {
        with(|s| addr(s.error.as_ptr()))
    }

    /// The last error's record length in bytes (0 after a success).
    #[no_mangle]
    pub extern "C" fn mp_error_len() -> u32 {
        with(|s| s.error.len() as u32)
    }
}

pub use exports::*;
