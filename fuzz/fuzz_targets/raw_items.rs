//! The fuzz targets' item generator and the invariants every believable
//! layout must keep (shared by `layout_items` and `layout_from`).

use arbitrary::Arbitrary;
use messypile::check::{measure, CONTACT_TOLERANCE_M};
use messypile::{Box3, Item, Pose2, Pose3, Vec3};

#[derive(Arbitrary, Debug)]
pub struct RawItem {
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

/// Millimetre-scale items within ±0.1 m, any yaw; sizes 0.1–25.5 mm.
pub fn items_of(raw: &[RawItem]) -> Vec<Item> {
    raw.iter()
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
        .collect()
}

/// Finite poses with unit quaternions; with `clean`, also no penetration
/// past 1 µm, nothing under the table, nothing floating.
pub fn assert_valid(items: &[Item], poses: &[Pose3], clean: bool, what: &str) {
    for p in poses {
        assert!(p.is_finite(), "{what}: {p:?}");
        assert!(p.rotation.unit_error().abs() < 1e-9, "{what}: {p:?}");
    }
    if clean {
        let m = measure(items, poses);
        assert!(m.max_penetration <= 1e-6, "{what}: penetration {} {:?}", m.max_penetration, m.worst_pair);
        assert!(m.below_table <= 1e-6, "{what}: below table {}", m.below_table);
        assert!(m.max_drop <= CONTACT_TOLERANCE_M, "{what}: floating: drop {}", m.max_drop);
    }
}
