//! Prints the believable solver's diagnostics for one scene family or
//! arrangement (`spread`, `offset`: 15 mm steps, as `messypile arrange`):
//! `cargo run --release --example probe -- FAMILY|ARRANGEMENT COUNT SEED [REPEATS]`
//! (REPEATS lays the pile out that many more times first, for a profiler).
use messypile::check::measure;
use messypile::{layout, Config, Family, Mode, Pose3};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let family = args.get(1).map_or("deal", String::as_str);
    let n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(20);
    let seed: u64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(3);
    let (card, o) = (messypile::poker_card_box(), messypile::Pose2::default());
    let items = match family {
        "spread" => messypile::arrange::spread(n, card, o, 0.015, 0.0, None),
        "offset" => messypile::arrange::offset_stack(n, card, o, messypile::Vec2::new(0.0, 0.015), None),
        name => Family::from_name(name).unwrap_or(Family::Deal).generate(n, seed),
    };
    let repeats: usize = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(0);
    for _ in 0..repeats {
        let _ = layout(items.clone(), &Config::with_mode(Mode::Believable));
    }
    let t = Instant::now();
    let out = layout(items.clone(), &Config::with_mode(Mode::Believable)).unwrap_or_else(|e| panic!("{e}"));
    println!("{family} n={n} seed={seed}: {:?} in {:.3} ms", out.report, t.elapsed().as_secs_f64() * 1e3);
    let poses: Vec<Pose3> = out.poses().collect();
    let m = measure(&items, &poses);
    println!("  past friction: {}", out.past_friction.len());
    for (i, im) in m.items.iter().enumerate() {
        if im.drop > 1e-6 || im.penetration > 1e-6 {
            println!(
                "  item {i} {}: drop {:.3e} penetration {:.3e} tilt {:.1}°",
                items[i].id,
                im.drop,
                im.penetration,
                im.tilt.to_degrees()
            );
        }
    }
}
