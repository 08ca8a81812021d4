//! The wasm module's buffer API on arbitrary bytes: the item, id, pose and
//! arrangement-parameter buffers decoded exactly as the exports decode them
//! (`messypile_wasm::abi`), then laid out and checked.
//! Invariants: no panic; an error always has a non-zero code and a
//! five-field record; every pose finite; a check of the module's own output
//! never fails validation.
#![no_main]

use libfuzzer_sys::fuzz_target;
use messypile::{layout, Config, Mode, Pile};
use messypile_wasm::abi;

fn f64s(bytes: &[u8]) -> Vec<f64> {
    bytes.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().unwrap_or([0; 8]))).collect()
}

fn expect_record(e: &messypile::Error) {
    assert!(abi::error_code(e) > 0);
    assert_eq!(abi::error_record(e).split('\t').count(), 5, "{e}");
}

fuzz_target!(|data: &[u8]| {
    if data.len() < 4 {
        return;
    }
    // Header: item count (claimed, may disagree with the buffer), mode,
    // split of the rest into the f64 buffer and the id bytes.
    let count = usize::from(data[0] % 12);
    let mode = u32::from(data[1] % 3);
    let split = (usize::from(data[2]) * 8).min(data.len() - 4);
    let (nums, ids) = data[4..].split_at(split.min(data.len() - 4));
    let buf = f64s(nums);
    let items = match abi::decode_items(&buf, ids, count) {
        Ok(items) => items,
        Err(e) => return expect_record(&e),
    };
    let mode = match abi::mode_from_code(mode) {
        Ok(m) => m,
        Err(e) => return expect_record(&e),
    };
    let pile = match Pile::new(items.clone()) {
        Ok(p) => p,
        Err(e) => return expect_record(&e),
    };
    // Keep layouts small and quick: the layout target covers the solver.
    if pile.items().iter().any(|it| it.bbox.size().length() > 1.0 || it.pose.x.abs() > 10.0 || it.pose.z.abs() > 10.0) {
        return;
    }
    let out = match layout(items.clone(), &Config::with_mode(mode)) {
        Ok(out) => out,
        Err(e) => return expect_record(&e),
    };
    let mut poses = Vec::new();
    abi::encode_poses(&out, &mut poses);
    assert!(poses.iter().all(|v| v.is_finite()));
    let decoded = abi::decode_poses(&poses, items.len()).unwrap_or_else(|e| panic!("own poses rejected: {e}"));
    let mut per = Vec::new();
    let summary = abi::encode_measures(pile.items(), &decoded, &mut per);
    assert!(summary.iter().all(|v| v.is_finite()));
    if mode == Mode::Believable {
        assert!(summary[0] <= 1e-6, "penetration {}", summary[0]);
    }
    // The arrangement parameters, from the same bytes.
    let mut params = [0.0; abi::PARAMS_LEN];
    for (p, v) in params.iter_mut().zip(buf.iter()) {
        *p = *v;
    }
    match abi::arrange(u32::from(data[3] % 6), count, &params) {
        Ok(items) => assert_eq!(items.len(), count),
        Err(e) => expect_record(&e),
    }
});
