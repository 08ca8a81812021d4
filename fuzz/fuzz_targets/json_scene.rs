//! Any bytes into the JSON readers: an error or a valid pile, never a panic;
//! a scene that reads must lay out (seed mode) to finite poses.
#![no_main]

use libfuzzer_sys::fuzz_target;
use messypile::json::{read_layout, read_scene, write_layout};
use messypile::{layout_pile, Config, Mode};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let _ = read_layout(text);
    if let Ok(scene) = read_scene(text) {
        if scene.pile.len() <= 64 {
            let out = layout_pile(&scene.pile, &Config::with_mode(Mode::Seed));
            assert!(out.poses().all(|p| p.is_finite()));
            // What we write, we read back.
            let written = write_layout(&scene.pile, &out);
            assert!(read_layout(&written).is_ok(), "{written}");
        }
    }
});
