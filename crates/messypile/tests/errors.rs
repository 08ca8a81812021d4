//! Every error variant through the library (the command's end-to-end tests
//! cover them through `messypile layout`), and degenerate-but-legal inputs
//! that must lay out without error.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use messypile::json::{read_layout, read_scene, MAX_DEPTH, MAX_INPUT_BYTES};
use messypile::tolerance::MAX_ITEMS;
use messypile::{layout, poker_card_box, Axis, Box3, Config, Error, Item, ItemRef, Mode, Pile, Pose2, Vec3};

fn card(id: &str) -> Item {
    Item::new(id, Pose2::default(), poker_card_box())
}

#[test]
fn non_finite_names_item_and_field() {
    let mut it = card("AS");
    it.pose.yaw = f64::NAN;
    let e = Pile::new(vec![card("x"), it]).unwrap_err();
    assert_eq!(e, Error::NonFinite { item: ItemRef::new(1, "AS"), field: "yaw".into() });
    assert_eq!(e.to_string(), r#"item 1 (id "AS"): field "yaw" is not a finite number"#);
    let mut it = card("b");
    it.bbox.max.z = f64::INFINITY;
    assert_eq!(
        Pile::new(vec![it]).unwrap_err(),
        Error::NonFinite { item: ItemRef::new(0, "b"), field: "max[2]".into() }
    );
}

#[test]
fn inverted_and_zero_extent_boxes() {
    let it = Item::new("t", Pose2::default(), Box3::new(Vec3::new(0.0, 0.1, 0.0), Vec3::new(1.0, 0.0, 1.0)));
    assert!(matches!(Pile::new(vec![it]).unwrap_err(), Error::InvertedBox { axis: Axis::Y, .. }));
    let it = Item::new("z", Pose2::default(), Box3::from_size(0.06, 0.0, 0.09));
    assert_eq!(Pile::new(vec![it]).unwrap_err(), Error::ZeroExtent { item: ItemRef::new(0, "z"), axis: Axis::Y });
}

#[test]
fn out_of_range_values() {
    let mut it = card("far");
    it.pose.x = 2e7;
    assert!(matches!(Pile::new(vec![it]).unwrap_err(), Error::OutOfRange { ref field, .. } if field == "x"));
    let it = card("m").with_mass(0.0);
    assert!(matches!(Pile::new(vec![it]).unwrap_err(), Error::OutOfRange { ref field, .. } if field == "mass"));
    let mut it = card("y");
    it.pose.yaw = 1e13;
    assert!(matches!(Pile::new(vec![it]).unwrap_err(), Error::OutOfRange { ref field, .. } if field == "yaw"));
}

#[test]
fn duplicate_id() {
    let e = Pile::new(vec![card("a"), card("b"), card("a")]).unwrap_err();
    assert_eq!(e, Error::DuplicateId { item: ItemRef::new(2, "a"), first_index: 0 });
}

#[test]
fn too_many_items() {
    let items: Vec<Item> = (0..=MAX_ITEMS).map(|i| card(&i.to_string())).collect();
    assert_eq!(Pile::new(items).unwrap_err(), Error::TooManyItems { count: MAX_ITEMS + 1, limit: MAX_ITEMS });
}

#[test]
fn json_errors_name_item_and_field() {
    let kind = |text: &str| read_scene(text).unwrap_err().kind();
    assert_eq!(kind("{"), "syntax");
    assert_eq!(kind(&"[".repeat(MAX_DEPTH + 1)), "too_deep");
    assert_eq!(kind(r#"{"items":[{"id":"a","x":"0","z":0,"size":[1,1,1]}]}"#), "wrong_type");
    assert_eq!(kind(r#"{"items":[{"id":"a","z":0,"size":[1,1,1]}]}"#), "missing_field");
    assert_eq!(kind(r#"{"items":[{"id":"a","x":0,"z":0,"size":[1,1,1],"colour":1}]}"#), "unknown_field");
    assert_eq!(kind(r#"{"items":[{"id":"a","x":0,"z":0,"size":[1,1,1],"min":[0,0,0]}]}"#), "conflicting_fields");
    assert_eq!(kind(r#"{"items":[{"id":"a","x":0,"z":0,"size":[1,1]}]}"#), "invalid_value");
    assert_eq!(kind(r#"{"mode":"best","items":[]}"#), "invalid_value");
    let e = read_layout(r#"{"items":[{"id":"a","x":0,"z":0,"size":[1,1,1],"position":[0,0,0]}]}"#).unwrap_err();
    assert_eq!(e, Error::MissingField { item: Some(ItemRef::new(0, "a")), field: "rotation".into() });
    let e = read_layout(r#"{"items":[{"id":"a","x":0,"z":0,"size":[1,1,1],"position":[0,0,0],"rotation":[0,0,0,2]}]}"#)
        .unwrap_err();
    assert_eq!(e.kind(), "invalid_value");
}

#[test]
fn input_too_large() {
    let text = " ".repeat(MAX_INPUT_BYTES + 1);
    assert_eq!(
        read_scene(&text).unwrap_err(),
        Error::InputTooLarge { bytes: MAX_INPUT_BYTES + 1, limit: MAX_INPUT_BYTES }
    );
}

#[test]
fn degenerate_but_legal_inputs_lay_out() {
    let cases: Vec<(&str, Vec<Item>)> = vec![
        ("all identical", (0..20).map(|i| card(&format!("c{i}"))).collect()),
        (
            "yaw of 1e6 rad, 1e6 m from the origin",
            (0..10)
                .map(|i| {
                    Item::new(
                        format!("f{i}"),
                        Pose2::new(1e6 + 0.01 * i as f64, -1e6, 1e6 + i as f64),
                        poker_card_box(),
                    )
                })
                .collect(),
        ),
        (
            "zero-area overlap (edge to edge)",
            vec![
                Item::new("a", Pose2::new(0.0, 0.0, 0.0), poker_card_box()),
                Item::new("b", Pose2::new(0.063, 0.0, 0.0), poker_card_box()),
            ],
        ),
        ("a 1 000-card aligned stack", (0..1000).map(|i| card(&format!("s{i}"))).collect()),
        ("a 10 000-card aligned stack", (0..10_000).map(|i| card(&format!("s{i}"))).collect()),
    ];
    for (name, items) in cases {
        for mode in Mode::ALL {
            let out = layout(items.clone(), &Config::with_mode(mode)).unwrap_or_else(|e| panic!("{name}, {mode}: {e}"));
            for (k, p) in out.poses().enumerate() {
                assert!(p.is_finite() && p.position.y > 0.0, "{name}, {mode}, item {k}: {p:?}");
            }
            // An aligned stack is exactly a stack: item k at (k + ½) T.
            if name.ends_with("aligned stack") {
                let n = out.items.len() as f64;
                let top = out.items.last().unwrap().pose.position.y;
                // Rounding grows with the height: measured 4.3e-9 m at the
                // top of 10 000 in believable, 1.2e-12 m in seed.
                let tol = if n > 1000.0 { 1e-8 } else { 1e-9 };
                assert!((top - (n - 0.5) * 0.0003).abs() < tol, "{name}, {mode}: top at {top}");
            }
        }
    }
}

/// The LP work budget bounds the cost (`Config::lp_work_per_row`): starved
/// of work, mode `believable` still returns a pile that neither intersects
/// nor floats (the exact passes do not depend on the LP), says it is not an
/// optimum, and does less work than with the default budget.
#[test]
fn a_starved_lp_budget_still_gives_a_clean_pile() {
    use messypile::check::{measure, CONTACT_TOLERANCE_M};
    let items = messypile::Family::Deal.generate(52, 7);
    let full = layout(items.clone(), &Config::with_mode(Mode::Believable)).unwrap();
    let starved = Config { lp_work_per_row: 1, ..Config::with_mode(Mode::Believable) };
    let out = layout(items.clone(), &starved).unwrap();
    let (r, rf) = (out.report.clone().unwrap(), full.report.clone().unwrap());
    assert!(rf.optimal, "the default budget solves a 52-card deal: {rf:?}");
    assert!(!r.optimal, "{r:?}");
    assert!(r.pivots < rf.pivots, "starved {} pivots, default {}", r.pivots, rf.pivots);
    let poses: Vec<messypile::Pose3> = out.poses().collect();
    assert!(poses.iter().all(|p| p.is_finite()));
    let m = measure(&items, &poses);
    assert!(m.max_penetration <= 1e-6, "penetration {}", m.max_penetration);
    assert!(m.max_drop <= CONTACT_TOLERANCE_M, "drop {}", m.max_drop);
}
