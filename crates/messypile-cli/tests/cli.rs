//! End to end through the `messypile` command.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_messypile"))
}

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(name)
}

fn run_stdin(args: &[&str], stdin: &str) -> Output {
    let mut child =
        bin().args(args).stdin(Stdio::piped()).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
    child.stdin.take().unwrap().write_all(stdin.as_bytes()).unwrap();
    child.wait_with_output().unwrap()
}

#[test]
fn layout_matches_checked_in_expected_files() {
    for (scene, expected) in
        [("lean.scene.json", "lean.seed.layout.json"), ("deal12.scene.json", "deal12.seed.layout.json")]
    {
        let out = bin().args(["layout", "--mode", "seed"]).arg(data(scene)).output().unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let want = std::fs::read_to_string(data(expected)).unwrap();
        assert_eq!(String::from_utf8(out.stdout).unwrap(), want, "{scene}");
    }
}

#[test]
fn layout_reads_stdin_when_file_is_absent_or_dash() {
    let scene = std::fs::read_to_string(data("lean.scene.json")).unwrap();
    let want = std::fs::read_to_string(data("lean.seed.layout.json")).unwrap();
    for args in [&["layout", "--mode", "seed"][..], &["layout", "--mode", "seed", "-"][..]] {
        let out = run_stdin(args, &scene);
        assert!(out.status.success());
        assert_eq!(String::from_utf8(out.stdout).unwrap(), want);
    }
}

#[test]
fn layout_defaults_to_mode_believable() {
    // DESIGN §3: believable is the default; a scene without "mode" and no
    // --mode lays out exactly as with --mode believable.
    let scene = std::fs::read_to_string(data("deal12.scene.json")).unwrap();
    assert!(!scene.contains("\"mode\""));
    let default = run_stdin(&["layout"], &scene);
    let believable = run_stdin(&["layout", "--mode", "believable"], &scene);
    assert!(default.status.success() && believable.status.success());
    assert_eq!(default.stdout, believable.stdout);
    let text = String::from_utf8(default.stdout).unwrap();
    assert!(text.contains("\"mode\":\"believable\""), "{text}");
    let seed = run_stdin(&["layout", "--mode", "seed"], &scene);
    assert_ne!(seed.stdout, text.as_bytes());
}

#[test]
fn deal_then_layout_is_a_pipeline_and_deterministic() {
    let deal = bin().args(["deal", "--family", "thick", "--count", "30", "--seed", "9"]).output().unwrap();
    assert!(deal.status.success());
    let scene = String::from_utf8(deal.stdout).unwrap();
    let a = run_stdin(&["layout"], &scene);
    let b = run_stdin(&["layout"], &scene);
    assert!(a.status.success());
    assert_eq!(a.stdout, b.stdout);
    // A layout can be laid out again: the pose fields are accepted.
    let again = run_stdin(&["layout"], &String::from_utf8(a.stdout.clone()).unwrap());
    assert_eq!(again.stdout, a.stdout);
}

#[test]
fn demo_writes_a_picture_and_a_summary() {
    let dir = std::env::temp_dir().join(format!("messypile-demo-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("demo.svg");
    let out = bin().args(["demo", "--out"]).arg(&svg).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("items: 52"), "{text}");
    let height: f64 = text
        .lines()
        .find_map(|l| l.strip_prefix("pile height: "))
        .and_then(|v| v.trim_end_matches(" mm").parse().ok())
        .unwrap();
    // 52 cards of 0.3 mm piled around one spot: a few mm to 52 × 0.3 mm.
    assert!(height > 3.0 && height < 20.0, "{height}");
    let picture = std::fs::read_to_string(&svg).unwrap();
    assert!(picture.starts_with("<svg"));
    // Two views of 52 cards: at least 104 outlines.
    assert!(picture.matches("<polygon").count() >= 104);
    std::fs::remove_dir_all(&dir).ok();
}

/// Bad input: exit 2, one line on stderr that names the item and field,
/// nothing on stdout.
#[test]
fn bad_inputs_exit_2_naming_the_field() {
    let card = r#""size":[0.063,0.0003,0.088]"#;
    let cases: Vec<(String, &str)> = vec![
        (
            format!(r#"{{"items":[{{"id":"a","x":"1","z":0,{card}}}]}}"#),
            r#"item 0 (id "a"): field "x" should be a number, found a string"#,
        ),
        (format!(r#"{{"items":[{{"id":"a","x":0,{card}}}]}}"#), r#"item 0 (id "a"): field "z" is missing"#),
        (
            format!(r#"{{"items":[{{"id":"a","x":0,"z":0,"yaww":1,{card}}}]}}"#),
            r#"item 0 (id "a"): field "yaww" is not a field"#,
        ),
        (
            r#"{"items":[{"id":"a","x":0,"z":0,"min":[0,0.1,0],"max":[1,0,1]}]}"#.to_string(),
            r#"item 0 (id "a"): field "min[1]" is 0.1, greater than "max[1]""#,
        ),
        (
            r#"{"items":[{"id":"a","x":0,"z":0,"size":[0.06,0,0.09]}]}"#.to_string(),
            r#"item 0 (id "a"): fields "min[1]" and "max[1]" are equal"#,
        ),
        (
            format!(r#"{{"items":[{{"id":"a","x":0,"z":0,{card}}},{{"id":"a","x":0,"z":0,{card}}}]}}"#),
            r#"item 1 (id "a"): field "id" repeats the id of item 0"#,
        ),
        (
            format!(r#"{{"items":[{{"id":"a","x":0,"z":0,"mass":-1,{card}}}]}}"#),
            r#"item 0 (id "a"): field "mass" is -1"#,
        ),
        (format!(r#"{{"items":[{{"id":"a","x":1e8,"z":0,{card}}}]}}"#), r#"item 0 (id "a"): field "x" is 100000000"#),
        (format!(r#"{{"items":[{{"x":0,"z":0,{card}}}]}}"#), r#"item 0: field "id" is missing"#),
        (r#"{"items":[{"id":"a","x":0,"z":0}]}"#.to_string(), r#"item 0 (id "a"): field "size" is missing"#),
        (
            r#"{"items":[{"id":"a","x":0,"z":0,"size":[1,2]}]}"#.to_string(),
            r#"item 0 (id "a"): field "size": has 2 numbers, needs 3"#,
        ),
        (r#"{"items":[1]}"#.to_string(), r#"item 0: field "items[0]" should be an object, found a number"#),
        (r#"{"items":{}}"#.to_string(), r#"field "items" should be an array"#),
        (r#"{"itemz":[]}"#.to_string(), r#"field "itemz" is not a field"#),
        (r#"[]"#.to_string(), r#"should be an object, found an array"#),
        (r#"{"items":[}"#.to_string(), "invalid JSON at line 1, column 11"),
        (r#"{"mode":"fancy","items":[]}"#.to_string(), r#"field "mode": unknown mode "fancy""#),
        (format!("{}{}", "[".repeat(40), "]".repeat(40)), "nests deeper than 16 levels"),
    ];
    for (input, want) in cases {
        let out = run_stdin(&["layout"], &input);
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(out.status.code(), Some(2), "{input}: {err}");
        assert!(out.stdout.is_empty(), "{input}: partial stdout");
        assert_eq!(err.lines().count(), 1, "{input}: {err}");
        assert!(err.contains(want), "{input}\n  got:  {err}  want: {want}");
    }
}

#[test]
fn bad_options_exit_2() {
    let out = bin().args(["deal", "--family", "pyramid"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("option --family: unknown family \"pyramid\""));
    let out = bin().args(["layout", "--mode", "nope"]).arg(data("lean.scene.json")).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
}

#[test]
fn missing_file_is_an_io_failure_exit_1() {
    let out = bin().args(["layout", "/nonexistent/scene.json"]).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("reading /nonexistent/scene.json"), "{err}");
    assert!(out.stdout.is_empty());
}

#[test]
fn deal_layout_check_is_a_pipeline() {
    let deal = bin().args(["deal", "--family", "stack", "--count", "20", "--seed", "2"]).output().unwrap();
    let layout = run_stdin(&["layout"], &String::from_utf8(deal.stdout).unwrap());
    assert!(layout.status.success());
    let check = run_stdin(&["check", "--json"], &String::from_utf8(layout.stdout).unwrap());
    assert!(check.status.success(), "{}", String::from_utf8_lossy(&check.stderr));
    let v: serde_json::Value = serde_json::from_slice(&check.stdout).unwrap();
    for key in [
        "max_penetration_m",
        "below_table_m",
        "max_drop_m",
        "floating",
        "not_in_equilibrium",
        "max_tilt_deg",
        "mean_tilt_deg",
    ] {
        assert!(v.get(key).is_some_and(serde_json::Value::is_number), "{key} missing in {v}");
    }
    // A squared deck stands: nothing floats, nothing out of equilibrium.
    assert_eq!(v["items"], 20);
    assert_eq!(v["floating"], 0);
    assert_eq!(v["not_in_equilibrium"], 0);
    assert!(v["max_penetration_m"].as_f64().unwrap() < 1e-9);
}

#[test]
fn check_finds_the_staircase_out_of_equilibrium() {
    // Three flat cards stepped 30 mm: cards 1 and 2 overhang card 0 too far.
    let card = r#""min":[-0.0315,-0.00015,-0.044],"max":[0.0315,0.00015,0.044],"rotation":[0,0,0,1]"#;
    let layout = format!(
        r#"{{"items":[{{"id":"a","x":0,"z":0,{card},"position":[0,0.00015,0]}},{{"id":"b","x":0.03,"z":0,{card},"position":[0.03,0.00045,0]}},{{"id":"c","x":0.06,"z":0,{card},"position":[0.06,0.00075,0]}}]}}"#
    );
    let out = run_stdin(&["check", "--json"], &layout);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["not_in_equilibrium"].as_u64().unwrap() >= 1, "{v}");
    assert_eq!(v["floating"], 0);
    let text = run_stdin(&["check"], &layout);
    assert!(String::from_utf8(text.stdout).unwrap().contains("out of equilibrium:"));
}

#[test]
fn check_refuses_a_scene_without_poses() {
    let out = run_stdin(&["check"], r#"{"items":[{"id":"a","x":0,"z":0,"size":[0.06,0.0003,0.09]}]}"#);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains(r#"item 0 (id "a"): field "position" is missing"#));
}

#[test]
fn report_prints_a_row_per_family_count_and_mode() {
    let out = bin().args(["report", "--piles", "1", "--counts", "2,5"]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    let rows = text.lines().filter(|l| l.starts_with("| ") && !l.starts_with("| family")).count();
    assert_eq!(rows, 6 * 2 * messypile::Mode::ALL.len(), "{text}");
    // Every row has a cell under every heading.
    let cells = |l: &str| l.matches('|').count();
    let header = text.lines().find(|l| l.starts_with("| family")).unwrap();
    assert!(header.contains("| out with every listed item held |"), "{header}");
    for l in text.lines().filter(|l| l.starts_with('|')) {
        assert_eq!(cells(l), cells(header), "{l}");
    }
    // 6 families × 2 counts × 1 pile, each laid out in every mode.
    assert!(text.contains("\n12 piles per mode (24 layouts); seed 1."), "{text}");
}

#[test]
fn arrange_then_layout_is_a_pipeline() {
    for kind in ["spread", "fan", "offset", "squared", "grid"] {
        let scene = bin().args(["arrange", kind, "--count", "12"]).output().unwrap();
        assert!(scene.status.success(), "{kind}: {}", String::from_utf8_lossy(&scene.stderr));
        let out = run_stdin(&["layout", "--mode", "believable"], &String::from_utf8(scene.stdout).unwrap());
        assert!(out.status.success(), "{kind}");
        let check = run_stdin(&["check", "--json"], &String::from_utf8(out.stdout).unwrap());
        let v: serde_json::Value = serde_json::from_slice(&check.stdout).unwrap();
        assert_eq!(v["items"], 12, "{kind}");
        assert_eq!(v["floating"], 0, "{kind}");
        assert_eq!(v["not_in_equilibrium"], 0, "{kind}");
    }
    let bad = bin().args(["arrange", "pyramid"]).output().unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("unknown arrangement \"pyramid\""));
}

#[test]
fn layout_solver_options_are_checked_and_used() {
    let scene = data("lean.scene.json");
    for (args, message) in [
        (["--friction", "-0.5"], "option --friction: -0.5 is not a finite number ≥ 0"),
        (["--friction", "NaN"], "option --friction: NaN is not a finite number ≥ 0"),
        (["--max-iterations", "0"], "option --max-iterations: must be at least 1"),
        (["--lp-work-per-row", "0"], "option --lp-work-per-row: must be at least 1"),
    ] {
        let out = bin().arg("layout").args(args).arg(&scene).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(message), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}");
    }
    // The options reach the solver: one SLP round gives other poses than
    // the default 24 on a pile that needs several.
    let deal = bin().args(["deal", "--count", "30"]).output().unwrap();
    let text = String::from_utf8(deal.stdout).unwrap();
    let full = run_stdin(&["layout", "--mode", "believable"], &text);
    let one = run_stdin(&["layout", "--mode", "believable", "--max-iterations", "1"], &text);
    assert!(full.status.success() && one.status.success());
    assert_ne!(full.stdout, one.stdout);
    let default = run_stdin(&["layout", "--mode", "believable", "--friction", "0.5", "--max-iterations", "24"], &text);
    assert_eq!(full.stdout, default.stdout, "explicit defaults change nothing");
}

#[test]
fn usage_errors_are_one_line_exit_2() {
    for args in [&["layout", "--no-such-flag"][..], &["frobnicate"], &["deal", "--count", "many"]] {
        let out = bin().args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("messypile: error: "), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}");
    }
    let help = bin().arg("--help").output().unwrap();
    assert!(help.status.success() && !help.stdout.is_empty());
}

#[test]
fn contact_forces_are_in_units_of_the_masses_not_of_each_items_weight() {
    // Card b (mass 3) on card a (mass 2): the table holds up 5, a holds up
    // b's 3. (The docs said "in units of the item's own weight" until
    // session 16; then a's table forces would have summed to 2.5.)
    let card = r#""size":[0.063,0.0003,0.088]"#;
    let scene = format!(
        r#"{{"items":[{{"id":"a","x":0,"z":0,"mass":2,{card}}},{{"id":"b","x":0.01,"z":0,"mass":3,{card}}}]}}"#
    );
    let out = run_stdin(&["layout", "--mode", "believable", "--contacts"], &scene);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let layout: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let sum = |k: usize, below: Option<&str>| -> f64 {
        layout["items"][k]["contacts"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|c| c["below"].as_str() == below)
            .map(|c| c["force"].as_f64().unwrap())
            .sum()
    };
    assert!((sum(0, None) - 5.0).abs() < 1e-9, "the table holds up {}", sum(0, None));
    assert!((sum(1, Some("a")) - 3.0).abs() < 1e-9, "a holds up {}", sum(1, Some("a")));
}

#[test]
fn believable_layout_carries_its_report_and_contact_forces() {
    let deal = bin().args(["deal", "--count", "20", "--seed", "4"]).output().unwrap();
    let text = String::from_utf8(deal.stdout).unwrap();
    let out = run_stdin(&["layout", "--mode", "believable", "--contacts"], &text);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let layout: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let report = &layout["report"];
    assert_eq!(report["converged"], true);
    assert_eq!(report["optimal"], true);
    assert!(report["iterations"].as_u64().unwrap() >= 1);
    assert_eq!(report["unsettled"], 0);
    assert!(report["past_friction"].as_array().unwrap().is_empty());
    // The forces are an equilibrium: what the table carries (each force in
    // units of g times the masses' unit) is the whole pile's mass, and every
    // contact names an earlier item or the table.
    let items = layout["items"].as_array().unwrap();
    let ids: Vec<&str> = items.iter().map(|it| it["id"].as_str().unwrap()).collect();
    let (mut on_table, mut total) = (0.0, 0.0);
    for (k, it) in items.iter().enumerate() {
        let mass = it.get("mass").and_then(serde_json::Value::as_f64).unwrap_or(1.0);
        total += mass;
        let contacts = it["contacts"].as_array().unwrap();
        assert!(!contacts.is_empty(), "item {k} rests on nothing");
        for c in contacts {
            let f = c["force"].as_f64().unwrap();
            assert!(f > 0.0, "item {k}: force {f}");
            match c["below"].as_str() {
                None => on_table += f,
                Some(b) => assert!(ids[..k].contains(&b), "item {k} rests on {b}, not placed before it"),
            }
        }
    }
    assert!((on_table - total).abs() < 1e-9 * total, "table carries {on_table}, pile weighs {total}");
    // Readers accept and ignore both: the file checks, and lays out again.
    let check = run_stdin(&["check", "--json"], &String::from_utf8_lossy(&out.stdout));
    assert!(check.status.success(), "{}", String::from_utf8_lossy(&check.stderr));
    let again = run_stdin(&["layout", "--mode", "believable"], &String::from_utf8_lossy(&out.stdout));
    assert!(again.status.success(), "{}", String::from_utf8_lossy(&again.stderr));
    // Without --contacts, and in mode seed, none are written.
    let plain = run_stdin(&["layout", "--mode", "believable"], &text);
    assert!(!String::from_utf8_lossy(&plain.stdout).contains("\"contacts\""));
    let seed = run_stdin(&["layout", "--mode", "seed", "--contacts"], &text);
    let seed_text = String::from_utf8_lossy(&seed.stdout);
    assert!(!seed_text.contains("\"contacts\"") && !seed_text.contains("\"report\""));
    // A report or contacts of the wrong type is named.
    for (field, value, message) in [
        ("report", None, "field \"report\" should be an object, found a number".to_string()),
        (
            "contacts",
            Some(3),
            format!("item 3 (id \"{}\"): field \"contacts\" should be an array, found a number", ids[3]),
        ),
    ] {
        let mut bad = layout.clone();
        match value {
            None => bad[field] = serde_json::json!(5),
            Some(k) => bad["items"][k][field] = serde_json::json!(5),
        }
        let out = run_stdin(&["check"], &bad.to_string());
        assert_eq!(out.status.code(), Some(2), "{field}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(&message), "{field}: {err}");
    }
}
