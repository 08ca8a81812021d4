//! Prints the believable solver's diagnostics for one scene family.
use messypile::{layout, Config, Family, Mode};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let family = Family::from_name(args.get(1).map_or("deal", String::as_str)).unwrap_or(Family::Deal);
    let n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(20);
    let seed: u64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(3);
    let items = family.generate(n, seed);
    let t = Instant::now();
    let out = layout(items, &Config::with_mode(Mode::Believable)).unwrap_or_else(|e| panic!("{e}"));
    println!("{family} n={n} seed={seed}: {:?} in {:.3} ms", out.report, t.elapsed().as_secs_f64() * 1e3);
}
