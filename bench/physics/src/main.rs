//! `cargo run --release -- [--counts 52,200] [--cases default,height,stiff]`:
//! the comparison table of `messypile_physics_compare` for any counts and
//! cases.

use messypile_physics_compare::{table, Case};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let arg = |name: &str, def: &str| -> String {
        args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).cloned().unwrap_or_else(|| def.to_string())
    };
    let counts: Vec<usize> = arg("--counts", "52,200").split(',').filter_map(|s| s.parse().ok()).collect();
    let mut cases = Vec::new();
    for name in arg("--cases", "default,height").split(',') {
        let Some(case) = Case::from_name(name) else {
            eprintln!("error: --cases: unknown case `{name}` (default, height, stiff)");
            std::process::exit(2);
        };
        cases.push(case);
    }
    table(&counts, &cases, |_, _| true);
}
