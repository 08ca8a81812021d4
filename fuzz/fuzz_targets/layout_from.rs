//! A believable layout of an arbitrary pile's first items, then the whole
//! pile (one of its items possibly nudged) laid out from its state.
//! Invariants: no panic; the output finite, with unit quaternions, free of
//! penetration past 1 µm and of floating items; the reused count is the
//! two piles' common prefix.
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use messypile::{layout, layout_from, Config, Mode, Pose3};

#[path = "raw_items.rs"]
mod raw_items;
use raw_items::{assert_valid, items_of, RawItem};

#[derive(Arbitrary, Debug)]
struct Input {
    raw: Vec<RawItem>,
    /// How many items the first layout has (modulo the count + 1).
    split: u8,
    /// An item moved along x between the two layouts: (index, step).
    nudge: Option<(u8, i16)>,
}

fuzz_target!(|input: Input| {
    if input.raw.len() > 10 {
        return;
    }
    let config = Config::with_mode(Mode::Believable);
    let mut items = items_of(&input.raw);
    let split = usize::from(input.split) % (items.len() + 1);
    let Ok(before) = layout(items[..split].to_vec(), &config) else { return };
    let mut shared = split;
    if let Some((k, step)) = input.nudge {
        let k = usize::from(k);
        if k < items.len() && step != 0 {
            items[k].pose.x += f64::from(step) * 3e-6;
            if k < shared {
                shared = k;
            }
        }
    }
    let Ok(after) = layout_from(&before, items.clone(), &config) else { return };
    let poses: Vec<Pose3> = after.poses().collect();
    assert_valid(&items, &poses, true, "layout_from");
    let reused = after.report.as_ref().map_or(usize::MAX, |r| r.reused);
    assert_eq!(reused, shared, "reused");
});
