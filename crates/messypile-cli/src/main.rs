//! `messypile`: lay out, deal and draw piles from the command line.
//!
//! Exit status: 0 on success, 2 for bad input (one line on stderr naming the
//! item and field), 1 for I/O failures. Nothing is written to stdout unless
//! the whole output is ready.

mod report;
mod svg;

use clap::{Parser, Subcommand};
use messypile::json::{read_scene, write_layout_with, write_scene};
use messypile::{layout_pile, Config, Family, Mode, Pile};
use std::fmt::Write as _;
use std::io::{Read, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

#[derive(Parser)]
#[command(
    name = "messypile",
    version,
    about = "Physically believable rest poses for piles of cards, tiles, tokens and dice."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Read a scene (JSON; stdin when FILE is absent or `-`) and write its layout to stdout.
    Layout {
        /// Solver: `believable` (the default) or `seed` (the TabletopKit sample). Overrides the scene's `mode`.
        #[arg(long)]
        mode: Option<String>,
        /// Friction coefficient μ ≥ 0 (mode `believable` reports items tilted past atan μ).
        #[arg(long, default_value_t = messypile::layout::DEFAULT_FRICTION, allow_negative_numbers = true)]
        friction: f64,
        /// Most rounds of mode `believable`'s sequential LP (≥ 1).
        #[arg(long, default_value_t = messypile::layout::DEFAULT_MAX_ITERATIONS)]
        max_iterations: u32,
        /// Work of each LP round of mode `believable`, per row of its LP (≥ 1): lower caps the cost.
        #[arg(long, default_value_t = messypile::layout::DEFAULT_LP_WORK_PER_ROW)]
        lp_work_per_row: u32,
        /// Mode `believable`: write each item's contact forces (`contacts`) too.
        #[arg(long)]
        contacts: bool,
        /// Scene file, or `-` for stdin.
        file: Option<PathBuf>,
    },
    /// Lay out a built-in 52-card deal, print a summary and draw it to an SVG file.
    Demo {
        /// Solver: `believable` or `seed`.
        #[arg(long, default_value = "believable")]
        mode: String,
        /// Scene family of the built-in pile.
        #[arg(long, default_value = "deal")]
        family: String,
        /// Draw every mode side by side (intersecting items outlined in red).
        #[arg(long)]
        compare: bool,
        /// Cards to deal.
        #[arg(long, default_value_t = 52)]
        count: usize,
        /// Random seed of the deal.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Where to write the picture.
        #[arg(long, default_value = "messypile-demo.svg")]
        out: PathBuf,
    },
    /// Write a scene of a family (deal, scatter, stack, fan, thick, mixed) to stdout.
    Deal {
        /// Scene family.
        #[arg(long, default_value = "deal")]
        family: String,
        /// Number of items.
        #[arg(long, default_value_t = 52)]
        count: usize,
        /// Random seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
    },
    /// Measure a layout (JSON; stdin when FILE is absent or `-`): penetration, drop, floating, equilibrium, tilt.
    Check {
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        /// Friction coefficient of the equilibrium test.
        #[arg(long, default_value_t = messypile::equilibrium::DEFAULT_FRICTION)]
        friction: f64,
        /// Layout file, or `-` for stdin.
        file: Option<PathBuf>,
    },
    /// Lay out every family × count × mode and print the measures as a Markdown table.
    Report {
        /// Piles per family, count and mode.
        #[arg(long, default_value_t = 4)]
        piles: u64,
        /// Item counts, comma-separated.
        #[arg(long, default_value = "2,10,52", value_delimiter = ',')]
        counts: Vec<usize>,
        /// Modes, comma-separated (default: all).
        #[arg(long, value_delimiter = ',')]
        modes: Vec<String>,
        /// Families, comma-separated (default: all).
        #[arg(long, value_delimiter = ',')]
        families: Vec<String>,
        /// Base random seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
    },
    /// Write a scene of an arrangement of poker cards: spread, fan, offset, squared or grid.
    Arrange {
        /// spread | fan | offset | squared | grid
        kind: String,
        /// Number of cards.
        #[arg(long, default_value_t = 52)]
        count: usize,
        /// Spread spacing / offset step along the column, metres.
        #[arg(long, default_value_t = 0.015)]
        spacing: f64,
        /// Spread curvature, 1/m (0: a straight ribbon).
        #[arg(long, default_value_t = 0.0)]
        curvature: f64,
        /// Fan angle step, degrees.
        #[arg(long, default_value_t = 4.0)]
        step: f64,
        /// Grid columns.
        #[arg(long, default_value_t = 13)]
        columns: usize,
        /// Grid gap, metres.
        #[arg(long, default_value_t = 0.005)]
        gap: f64,
        /// Seed of the natural jitter (squared always jitters; others only with --jitter).
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Add natural sub-millimetre, sub-degree jitter.
        #[arg(long)]
        jitter: bool,
    },
    /// Draw a layout (JSON; stdin when FILE is absent or `-`) as SVG to stdout.
    Render {
        /// Layout file, or `-` for stdin.
        file: Option<PathBuf>,
    },
}

/// A failure: bad input (exit 2) or I/O (exit 1), with its one-line message.
enum Failure {
    Input(String),
    Io(String),
}

impl From<messypile::Error> for Failure {
    fn from(e: messypile::Error) -> Self {
        Self::Input(e.to_string())
    }
}

fn read_input(file: Option<&PathBuf>) -> Result<String, Failure> {
    let mut text = String::new();
    match file {
        None => std::io::stdin()
            .read_to_string(&mut text)
            .map(|_| ())
            .map_err(|e| Failure::Io(format!("reading stdin: {e}")))?,
        Some(p) if p.as_os_str() == "-" => std::io::stdin()
            .read_to_string(&mut text)
            .map(|_| ())
            .map_err(|e| Failure::Io(format!("reading stdin: {e}")))?,
        Some(p) => {
            let bytes = std::fs::read(p).map_err(|e| Failure::Io(format!("reading {}: {e}", p.display())))?;
            text = String::from_utf8(bytes)
                .map_err(|e| Failure::Input(format!("{}: not UTF-8 text ({e})", p.display())))?;
        }
    }
    Ok(text)
}

fn parse_mode(name: &str) -> Result<Mode, Failure> {
    Mode::from_name(name).ok_or_else(|| {
        Failure::Input(format!(
            "option --mode: unknown mode {name:?} (known: {})",
            Mode::ALL.map(Mode::name).join(", ")
        ))
    })
}

fn parse_family(name: &str) -> Result<Family, Failure> {
    Family::from_name(name).ok_or_else(|| {
        Failure::Input(format!(
            "option --family: unknown family {name:?} (known: {})",
            Family::ALL.map(Family::name).join(", ")
        ))
    })
}

fn run(cli: Cli) -> Result<String, Failure> {
    match cli.command {
        Command::Layout { mode, friction, max_iterations, lp_work_per_row, contacts, file } => {
            if !(friction.is_finite() && friction >= 0.0) {
                return Err(Failure::Input(format!("option --friction: {friction} is not a finite number ≥ 0")));
            }
            if max_iterations == 0 {
                return Err(Failure::Input("option --max-iterations: must be at least 1".to_string()));
            }
            if lp_work_per_row == 0 {
                return Err(Failure::Input("option --lp-work-per-row: must be at least 1".to_string()));
            }
            let text = read_input(file.as_ref())?;
            let scene = read_scene(&text)?;
            let mode = match mode {
                Some(m) => parse_mode(&m)?,
                None => scene.mode.unwrap_or_default(),
            };
            let config = Config { friction, max_iterations, lp_work_per_row, ..Config::with_mode(mode) };
            let out = layout_pile(&scene.pile, &config);
            Ok(write_layout_with(&scene.pile, &out, contacts))
        }
        Command::Deal { family, count, seed } => {
            let family = parse_family(&family)?;
            if count > messypile::tolerance::MAX_ITEMS {
                return Err(Failure::Input(format!(
                    "option --count: {count} is more than the limit of {}",
                    messypile::tolerance::MAX_ITEMS
                )));
            }
            Ok(write_scene(&family.generate(count, seed)))
        }
        Command::Demo { mode, family, compare, count, seed, out } => {
            let mode = parse_mode(&mode)?;
            let family = parse_family(&family)?;
            if count > 10_000 {
                return Err(Failure::Input(format!("option --count: {count} is more than the demo's limit of 10000")));
            }
            let pile = Pile::new(family.generate(count, seed))?;
            let modes = if compare { Mode::ALL.to_vec() } else { vec![mode] };
            let mut summary = String::new();
            let mut panels = Vec::new();
            for m in modes {
                let start = Instant::now();
                let result = layout_pile(&pile, &Config::with_mode(m));
                let elapsed = start.elapsed();
                let poses: Vec<_> = result.poses().collect();
                let height = pile
                    .items()
                    .iter()
                    .zip(&poses)
                    .flat_map(|(i, p)| i.bbox.corners().map(|c| p.transform_point(c).y))
                    .fold(0.0f64, f64::max);
                let max_tilt = poses.iter().map(|p| p.tilt().to_degrees()).fold(0.0f64, f64::max);
                let measures = messypile::check::measure(pile.items(), &poses);
                let highlight: Vec<bool> = measures.items.iter().map(|i| i.penetration > 1e-6).collect();
                let _ = write!(
                    summary,
                    "mode: {m}\nitems: {count}\npile height: {:.3} mm\nmax tilt: {:.2} deg\nmax penetration: {:.3} um\nlayout time: {:.3} ms\n",
                    height * 1000.0,
                    max_tilt,
                    measures.max_penetration * 1e6,
                    elapsed.as_secs_f64() * 1000.0,
                );
                let title = format!("{count} items, family {family} (seed {seed}), mode {m}");
                panels.push((title, poses, highlight));
            }
            let pictures: Vec<svg::Picture<'_>> = panels
                .iter()
                .map(|(title, poses, highlight)| svg::Picture {
                    title: title.clone(),
                    items: pile.items(),
                    poses,
                    highlight,
                })
                .collect();
            std::fs::write(&out, svg::render(&pictures))
                .map_err(|e| Failure::Io(format!("writing {}: {e}", out.display())))?;
            let _ = writeln!(summary, "picture: {}", out.display());
            Ok(summary)
        }
        Command::Check { json, friction, file } => {
            if !(friction.is_finite() && friction >= 0.0) {
                return Err(Failure::Input(format!("option --friction: {friction} is not a finite number >= 0")));
            }
            let text = read_input(file.as_ref())?;
            let l = messypile::json::read_layout(&text)?;
            let params = messypile::equilibrium::EquilibriumParams { friction, ..Default::default() };
            let m = report::measure_pile(l.pile.items(), &l.poses, params);
            Ok(if json { report::check_json(l.pile.items(), &m) } else { report::check_text(l.pile.items(), &m) })
        }
        Command::Report { piles, counts, modes, families, seed } => {
            let modes = if modes.is_empty() {
                Mode::ALL.to_vec()
            } else {
                modes.iter().map(|m| parse_mode(m)).collect::<Result<_, _>>()?
            };
            let families = if families.is_empty() {
                Family::ALL.to_vec()
            } else {
                families.iter().map(|f| parse_family(f)).collect::<Result<_, _>>()?
            };
            if let Some(&c) = counts.iter().find(|&&c| c > 10_000) {
                return Err(Failure::Input(format!("option --counts: {c} is more than the report's limit of 10000")));
            }
            Ok(report::run_report(&report::ReportPlan { families, counts, modes, piles, seed }))
        }
        Command::Arrange { kind, count, spacing, curvature, step, columns, gap, seed, jitter } => {
            use messypile::arrange;
            if count > messypile::tolerance::MAX_ITEMS {
                return Err(Failure::Input(format!(
                    "option --count: {count} is more than the limit of {}",
                    messypile::tolerance::MAX_ITEMS
                )));
            }
            for (name, v) in [("--spacing", spacing), ("--curvature", curvature), ("--step", step), ("--gap", gap)] {
                if !v.is_finite() || v.abs() > 1e3 {
                    return Err(Failure::Input(format!(
                        "option {name}: {v} is not a finite number of reasonable size"
                    )));
                }
            }
            let card = messypile::poker_card_box();
            let j = jitter.then(|| arrange::Jitter::natural(seed));
            let origin = messypile::Pose2::default();
            let items = match kind.as_str() {
                "spread" => arrange::spread(count, card, origin, spacing, curvature, j),
                "fan" => arrange::fan(
                    count,
                    card,
                    messypile::Vec2::ZERO,
                    messypile::Vec2::new(0.0, 0.035),
                    0.0,
                    step.to_radians(),
                    j,
                ),
                "offset" => arrange::offset_stack(count, card, origin, messypile::Vec2::new(0.0, spacing), j),
                "squared" => arrange::squared(count, card, origin, seed),
                "grid" => arrange::grid(count, card, origin, columns, gap, j),
                other => {
                    return Err(Failure::Input(format!(
                        "argument KIND: unknown arrangement {other:?} (known: spread, fan, offset, squared, grid)"
                    )))
                }
            };
            Ok(write_scene(&items))
        }
        Command::Render { file } => {
            let text = read_input(file.as_ref())?;
            let l = messypile::json::read_layout(&text)?;
            let title = format!("{} items{}", l.pile.len(), l.mode.map(|m| format!(", mode {m}")).unwrap_or_default());
            Ok(svg::render(&[svg::Picture { title, items: l.pile.items(), poses: &l.poses, highlight: &[] }]))
        }
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        // Help and version go to stdout as clap writes them; a usage error
        // is bad input like any other: one line on stderr, exit 2.
        Err(e) if !e.use_stderr() => {
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            let text = e.to_string();
            let first = text.lines().next().unwrap_or("bad arguments");
            eprintln!("messypile: {first} (see messypile --help)");
            return ExitCode::from(2);
        }
    };
    match run(cli) {
        Ok(out) => {
            let mut stdout = std::io::stdout().lock();
            match stdout.write_all(out.as_bytes()).and_then(|()| stdout.flush()) {
                Ok(()) => ExitCode::SUCCESS,
                // A closed pipe (`messypile layout | head`) is not worth a message.
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("messypile: error: writing stdout: {e}");
                    ExitCode::from(1)
                }
            }
        }
        Err(Failure::Input(msg)) => {
            eprintln!("messypile: error: {msg}");
            ExitCode::from(2)
        }
        Err(Failure::Io(msg)) => {
            eprintln!("messypile: error: {msg}");
            ExitCode::from(1)
        }
    }
}
