//! The buffer ABI, natively: strides pinned (web/src/abi.ts mirrors them),
//! decoding names the bad field, and the exports round-trip a layout.

use messypile_wasm::abi::{self, decode_items, decode_poses, ERROR_KINDS, ITEM_STRIDE, POSE_STRIDE};
use messypile_wasm::*;

#[test]
fn strides_are_the_ones_web_abi_ts_mirrors() {
    let ts = include_str!("../../../web/src/abi.ts");
    for (name, v) in [
        ("ITEM_STRIDE", abi::ITEM_STRIDE),
        ("POSE_STRIDE", abi::POSE_STRIDE),
        ("DETAIL_STRIDE", abi::DETAIL_STRIDE),
        ("CONTACT_STRIDE", abi::CONTACT_STRIDE),
        ("MEASURE_STRIDE", abi::MEASURE_STRIDE),
        ("SUMMARY_LEN", abi::SUMMARY_LEN),
        ("REPORT_LEN", abi::REPORT_LEN),
        ("PARAMS_LEN", abi::PARAMS_LEN),
        ("ABI_VERSION", ABI_VERSION as usize),
    ] {
        assert!(ts.contains(&format!("export const {name} = {v};")), "{name} = {v} not in web/src/abi.ts");
    }
    for k in ERROR_KINDS {
        assert!(ts.contains(&format!("'{k}'")), "error kind {k} not in web/src/abi.ts");
    }
}

fn card_row(x: f64) -> [f64; ITEM_STRIDE] {
    [x, 0.0, 0.0, -0.0315, -0.00015, -0.044, 0.0315, 0.00015, 0.044, 1.0]
}

#[test]
fn short_item_buffer_is_an_error_not_a_panic() {
    let e = decode_items(&[0.0; 5], &[], 1).unwrap_err();
    assert_eq!(e.field().as_deref(), Some("items"));
    assert_eq!(decode_items(&[0.0; 5], &[], usize::MAX).unwrap_err().kind(), "invalid_value");
}

#[test]
fn ids_must_match_the_item_count_and_be_utf8() {
    let buf = [card_row(0.0), card_row(0.1)].concat();
    assert_eq!(decode_items(&buf, b"AS", 2).unwrap_err().field().as_deref(), Some("ids"));
    assert_eq!(decode_items(&buf, &[0xff, b'\n', b'a'], 2).unwrap_err().field().as_deref(), Some("ids"));
    let items = decode_items(&buf, b"AS\nKH", 2).unwrap();
    assert_eq!(items[1].id, "KH");
    assert_eq!(decode_items(&buf, b"", 2).unwrap()[1].id, "1");
}

#[test]
fn poses_name_the_bad_component() {
    let mut p = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    assert!(decode_poses(&p, 1).is_ok());
    p[4] = f64::NAN;
    let e = decode_poses(&p, 1).unwrap_err();
    assert_eq!((e.kind(), e.field().as_deref()), ("non_finite", Some("rotation[1]")));
    p[4] = 0.5;
    assert_eq!(decode_poses(&p, 1).unwrap_err().kind(), "out_of_range");
    assert_eq!(decode_poses(&p[..POSE_STRIDE - 1], 1).unwrap_err().field().as_deref(), Some("poses"));
}

#[test]
fn error_codes_are_stable_and_records_have_five_fields() {
    let buf = card_row(f64::NAN);
    let items = decode_items(&buf, b"bad\tid", 1).unwrap();
    let e = messypile::Pile::new(items).unwrap_err();
    assert_eq!(abi::error_code(&e), 1);
    let rec = abi::error_record(&e);
    let parts: Vec<&str> = rec.split('\t').collect();
    assert_eq!(parts.len(), 5, "{rec}");
    assert_eq!(&parts[..4], &["non_finite", "0", "bad id", "x"]);
}

/// The exports used as the host uses them, on native memory.
#[test]
fn exports_lay_out_a_pile_and_report_errors() {
    assert_eq!(mp_abi_version(), ABI_VERSION);
    assert_ne!(mp_items_buffer(2), 0);
    assert_eq!(mp_items_buffer(messypile::tolerance::MAX_ITEMS as u32 + 1), 0);
    // Fill the buffer through the scene export, then lay it out.
    assert_eq!(mp_scene(0, 5, 3.0), 0);
    assert_eq!(mp_items_len(), 5);
    assert_eq!(mp_layout(5, 1, 0.5, 24), 0);
    assert_eq!(mp_error_len(), 0);
    assert!(mp_contacts_len() >= 5);
    // A bad mode is an error with a record, and the module carries on.
    let code = mp_layout(5, 7, 0.5, 24);
    assert_eq!(ERROR_KINDS[(code - 1) as usize], "invalid_value");
    assert!(mp_error_len() > 0);
    assert_eq!(mp_scene(9, 5, 3.0), code);
    assert_eq!(mp_arrange(0, 4), 0, "spread with zero params is legal until the box is checked");
    assert_ne!(mp_layout(4, 0, 0.5, 24), 0, "a zero box is rejected by the engine");
    assert_eq!(mp_check(4), ERROR_KINDS.iter().position(|&k| k == "zero_extent").unwrap() as i32 + 1);
}
