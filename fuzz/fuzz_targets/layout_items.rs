//! Arbitrary item arrays through validation and layout in every mode.
//! Invariants: no panic; every output finite with a unit quaternion; in mode
//! `believable`, no penetration past 1 µm and nothing floating.
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use messypile::check::{measure, CONTACT_TOLERANCE_M};
use messypile::{layout, Box3, Config, Item, Mode, Pose2, Pose3, Vec3};

#[derive(Arbitrary, Debug)]
struct RawItem {
    x: i16,
    z: i16,
    yaw: i16,
    w: u8,
    h: u8,
    d: u8,
    off: i8,
    mass: u8,
    /// Occasionally a raw float, to reach validation's edges.
    raw: Option<f64>,
}

fuzz_target!(|raw: Vec<RawItem>| {
    if raw.len() > 10 {
        return;
    }
    // Millimetre-scale items within ±0.1 m, any yaw; sizes 0.1–25.5 mm.
    let items: Vec<Item> = raw
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let s = |v: u8| 1e-4 * (f64::from(v) + 1.0);
            let (w, h, d) = (s(r.w), s(r.h) * 0.25, s(r.d));
            let o = 1e-4 * f64::from(r.off);
            let mut it = Item::new(
                format!("i{i}"),
                Pose2::new(f64::from(r.x) * 3e-6, f64::from(r.z) * 3e-6, f64::from(r.yaw) * 1e-3),
                Box3::new(Vec3::new(-0.5 * w + o, -0.5 * h, -0.5 * d), Vec3::new(0.5 * w + o, 0.5 * h, 0.5 * d)),
            )
            .with_mass(0.5 + f64::from(r.mass) * 0.1);
            if let Some(v) = r.raw {
                it.pose.yaw = v;
            }
            it
        })
        .collect();
    for mode in Mode::ALL {
        let Ok(out) = layout(items.clone(), &Config::with_mode(mode)) else { return };
        let poses: Vec<Pose3> = out.poses().collect();
        for p in &poses {
            assert!(p.is_finite(), "{mode}: {p:?}");
            assert!(p.rotation.unit_error().abs() < 1e-9, "{mode}: {p:?}");
        }
        if mode == Mode::Believable {
            let m = measure(&items, &poses);
            assert!(m.max_penetration <= 1e-6, "penetration {} {:?}", m.max_penetration, m.worst_pair);
            assert!(m.below_table <= 1e-6, "below table {}", m.below_table);
            assert!(m.max_drop <= CONTACT_TOLERANCE_M, "floating: drop {}", m.max_drop);
        }
    }
});
