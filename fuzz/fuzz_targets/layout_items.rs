//! Arbitrary item arrays through validation and layout in every mode.
//! Invariants: no panic; every output finite with a unit quaternion; in mode
//! `believable`, no penetration past 1 µm and nothing floating.
#![no_main]

use libfuzzer_sys::fuzz_target;
use messypile::{layout, Config, Mode, Pose3};

#[path = "raw_items.rs"]
mod raw_items;
use raw_items::{assert_valid, items_of, RawItem};

fuzz_target!(|raw: Vec<RawItem>| {
    if raw.len() > 10 {
        return;
    }
    let items = items_of(&raw);
    for mode in Mode::ALL {
        let Ok(out) = layout(items.clone(), &Config::with_mode(mode)) else { return };
        let poses: Vec<Pose3> = out.poses().collect();
        assert_valid(&items, &poses, mode == Mode::Believable, mode.name());
    }
});
