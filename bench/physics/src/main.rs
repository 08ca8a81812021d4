//! `cargo run --release -- [--counts 52,200] [--cases default,stiff]`: the
//! comparison table of `messypile_physics_compare` for any counts and cases.

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let arg = |name: &str, def: &str| -> String {
        args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).cloned().unwrap_or_else(|| def.to_string())
    };
    let counts: Vec<usize> = arg("--counts", "52,200").split(',').filter_map(|s| s.parse().ok()).collect();
    let cases: Vec<String> = arg("--cases", "default,stiff").split(',').map(str::to_string).collect();
    messypile_physics_compare::table(&counts, &cases, |_, _| true);
}
