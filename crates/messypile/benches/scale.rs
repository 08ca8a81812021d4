//! Time against N, every family and mode: `cargo bench -p messypile --bench
//! scale` (a plain harness, not criterion: at 1 000–10 000 items one layout
//! takes seconds to minutes, too long to sample ten times).
//!
//! Each case is `Family::generate(N, 1)` laid out from scratch: repeated
//! until 0.5 s have passed (at most 5 runs), the median printed. A count is
//! not run (and says so) when the previous one's time, scaled by the count
//! ratio to the power of the steepest slope seen so far (at least 2),
//! exceeds 4 × the budget (`MESSYPILE_SCALE_BUDGET_S`, default 30 s);
//! nothing is extrapolated into the table.
//! Prints one Markdown table per mode with the local log-log slope
//! `log(t₂/t₁) / log(N₂/N₁)` between neighbouring counts (1: linear, 2:
//! quadratic) and t(10 000) / t(1 000).

#![allow(missing_docs, clippy::print_stdout)]

use messypile::{layout_pile, Config, Family, Mode, Pile};
use std::hint::black_box;
use std::time::Instant;

const COUNTS: [usize; 5] = [10, 52, 200, 1_000, 10_000];

fn median_seconds(pile: &Pile, config: &Config) -> f64 {
    let mut times = Vec::new();
    let start = Instant::now();
    while times.len() < 5 && (times.is_empty() || start.elapsed().as_secs_f64() < 0.5) {
        let t = Instant::now();
        black_box(layout_pile(black_box(pile), config));
        times.push(t.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

fn show(t: f64) -> String {
    if t < 1e-3 {
        format!("{:.1} µs", t * 1e6)
    } else if t < 1.0 {
        format!("{:.2} ms", t * 1e3)
    } else {
        format!("{t:.2} s")
    }
}

fn main() {
    // `cargo bench` passes `--bench`; a filter argument picks modes.
    let filter: Option<String> = std::env::args().skip(1).find(|a| !a.starts_with('-'));
    let budget: f64 = std::env::var("MESSYPILE_SCALE_BUDGET_S").ok().and_then(|s| s.parse().ok()).unwrap_or(30.0);
    for mode in Mode::ALL {
        if filter.as_deref().is_some_and(|f| !mode.name().contains(f)) {
            continue;
        }
        println!("\nmode `{}` (median of up to 5 runs; budget {budget} s per case)\n", mode.name());
        println!("| family | N = 10 | N = 52 | N = 200 | N = 1 000 | N = 10 000 | slopes | t(10 000) / t(1 000) |");
        println!("|---|---:|---:|---:|---:|---:|---|---:|");
        let config = Config::with_mode(mode);
        for family in Family::ALL {
            let mut times: Vec<Option<f64>> = Vec::new();
            let mut prev: Option<(usize, f64)> = None;
            let mut slope = 2.0f64;
            for &n in &COUNTS {
                let skip = prev.is_some_and(|(m, t)| t * (n as f64 / m as f64).powf(slope) > 4.0 * budget);
                match Pile::new(family.generate(n, 1)) {
                    Ok(pile) if !skip => {
                        let t = median_seconds(&pile, &config);
                        // Predict the next count with the steeper of the
                        // local slope and 2 (a believable deal went from
                        // 15 ms at 52 to 3 s at 200: slope 3.9).
                        if let Some((m, tm)) = prev {
                            if t > 1e-3 {
                                slope = slope.max((t / tm).ln() / (n as f64 / m as f64).ln());
                            }
                        }
                        prev = Some((n, t));
                        times.push(Some(t));
                    }
                    _ => {
                        prev = Some((n, f64::INFINITY));
                        times.push(None);
                    }
                }
            }
            let cells: Vec<String> = times.iter().map(|t| t.map_or_else(|| "not run".to_string(), show)).collect();
            let slopes: Vec<String> = (1..COUNTS.len())
                .filter_map(|k| {
                    let (a, b) = (times[k - 1]?, times[k]?);
                    Some(format!("{:.2}", (b / a).ln() / (COUNTS[k] as f64 / COUNTS[k - 1] as f64).ln()))
                })
                .collect();
            let ratio = match (times[3], times[4]) {
                (Some(a), Some(b)) => format!("{:.1}", b / a),
                _ => "—".to_string(),
            };
            println!("| {} | {} | {} | {ratio} |", family.name(), cells.join(" | "), slopes.join(", "));
        }
    }
}
