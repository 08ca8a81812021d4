//! Settles the same 52- and 200-card deals with rapier3d, one card at a time
//! until asleep (as a player drops them) and all at once, with default
//! settings and with settings that keep the pile's height (`height`, see
//! [`world`]); then measures the final poses with `messypile::check` and
//! compares the time with messypile's own layout of the same scene.
//!
//! `cargo bench` (from bench/physics: 52 and 200 cards with default
//! settings, 52 with the height-keeping ones) or `cargo run --release --
//! [--counts 52,200] [--cases default,height,stiff]`. Prints a Markdown
//! table. Cards are 63 × 0.3 × 88 mm, friction 0.5, the scene is
//! `Family::Deal.generate(N, 1)`; a run ends when every body sleeps (or a
//! step bound: 4 000 per card, 40 000 at once).

use messypile::check::measure;
use messypile::{layout, layout_from, Config, Family, Item, Mode, Pose3, Quat, Vec3};
use rapier3d::prelude::*;
use std::time::Instant;

/// Rapier's settings, by the name a table row shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Case {
    /// `IntegrationParameters::default()`: 60 Hz, contacts as springs of
    /// 30 Hz (60 Hz against the fixed table), 4 solver iterations.
    Default,
    /// Settings that keep the pile's height (issue 5), found by search
    /// (BENCHMARKS.md, session 10): 1 200 Hz steps, contacts at 2 kHz
    /// (dynamic and static), 8 solver iterations. A contact is a spring, so
    /// a load of k cards sinks it by about k g / (2π f)²: 30 Hz sinks a
    /// card on the table by a third of its thickness; 2 kHz needs steps
    /// short enough to stay stable (at 60 or 600 Hz the 52-card pile
    /// jitters and never sleeps).
    Height,
    /// Sessions 3–9's attempt (dt = 1/(60·128) s, 2 kHz dynamic contacts,
    /// `length_unit` 1 mm): the pile ends at about half its height — the
    /// table contact keeps its soft 60 Hz and the millimetre length unit
    /// shrinks the contact prediction distance to 20 µm.
    Stiff,
}

impl Case {
    /// The case named `name` (`default`, `height`, `stiff`).
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "default" => Some(Self::Default),
            "height" => Some(Self::Height),
            "stiff" => Some(Self::Stiff),
            _ => None,
        }
    }

    /// The name [`Case::from_name`] reads.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Default => "default",
            Self::Height => "height",
            Self::Stiff => "stiff",
        }
    }
}

/// A rapier world for the cards of `items`, with a fixed table at y = 0.
fn world(case: Case) -> PhysicsWorld {
    let mut w = PhysicsWorld::default();
    let p = &mut w.integration_parameters;
    match case {
        Case::Default => {}
        Case::Height => {
            p.dt = 1.0 / 1200.0;
            p.contact_softness.natural_frequency = 2000.0;
            p.static_contact_softness.natural_frequency = 2000.0;
            p.num_solver_iterations = 8;
        }
        Case::Stiff => {
            p.dt = 1.0 / (60.0 * 128.0);
            p.contact_softness.natural_frequency = 2000.0;
            p.length_unit = 0.001;
        }
    }
    w.insert(
        RigidBodyBuilder::fixed().translation(Vector::new(0.0, -0.05, 0.0)),
        ColliderBuilder::cuboid(2.0, 0.05, 2.0).friction(0.5),
    );
    w
}

fn card_body(item: &Item, y: f64) -> (RigidBodyBuilder, ColliderBuilder) {
    let h = item.bbox.size() * 0.5;
    let body = RigidBodyBuilder::dynamic()
        .translation(Vector::new(item.pose.x as f32, y as f32, item.pose.z as f32))
        .rotation(Vector::new(0.0, item.pose.yaw as f32, 0.0));
    let collider = ColliderBuilder::cuboid(h.x as f32, h.y as f32, h.z as f32).friction(0.5).density(700.0);
    (body, collider)
}

fn asleep(w: &PhysicsWorld) -> bool {
    w.bodies.iter().all(|(_, b)| !b.is_dynamic() || b.is_sleeping())
}

/// Steps until every body sleeps or `max` steps; returns the steps taken.
fn settle(w: &mut PhysicsWorld, max: u32) -> u32 {
    for k in 0..max {
        w.step();
        if asleep(w) {
            return k + 1;
        }
    }
    max
}

fn poses(w: &PhysicsWorld, handles: &[RigidBodyHandle]) -> Vec<Pose3> {
    handles
        .iter()
        .map(|&h| {
            let b = &w.bodies[h];
            let t = b.translation();
            let q = b.rotation();
            Pose3 {
                position: Vec3::new(f64::from(t.x), f64::from(t.y), f64::from(t.z)),
                rotation: Quat::from_array([f64::from(q.x), f64::from(q.y), f64::from(q.z), f64::from(q.w)])
                    .try_normalize()
                    .unwrap_or(Quat::IDENTITY),
            }
        })
        .collect()
}

struct Run {
    seconds: f64,
    steps: u32,
    poses: Vec<Pose3>,
    /// One by one: the time and steps of the last card alone (dropped on
    /// the settled pile of the others).
    last: Option<(f64, u32)>,
}

/// One card at a time: each dropped 1 cm above the pile's current top.
fn one_by_one(items: &[Item], case: Case) -> Run {
    let mut w = world(case);
    let mut handles = Vec::new();
    let t = Instant::now();
    let mut steps = 0;
    let mut top = 0.0f64;
    let mut last = None;
    for item in items {
        let t_card = Instant::now();
        let (b, c) = card_body(item, top + 0.01);
        let (h, _) = w.insert(b, c);
        handles.push(h);
        let card_steps = settle(&mut w, 4000);
        steps += card_steps;
        last = Some((t_card.elapsed().as_secs_f64(), card_steps));
        top = handles.iter().map(|&h| f64::from(w.bodies[h].translation().y)).fold(0.0, f64::max);
    }
    Run { seconds: t.elapsed().as_secs_f64(), steps, poses: poses(&w, &handles), last }
}

/// All at once: every card released from its own height, 1 mm apart.
fn all_at_once(items: &[Item], case: Case) -> Run {
    let mut w = world(case);
    let t = Instant::now();
    let handles: Vec<_> = items
        .iter()
        .enumerate()
        .map(|(k, item)| {
            let (b, c) = card_body(item, 0.005 + 0.0013 * k as f64);
            w.insert(b, c).0
        })
        .collect();
    let steps = settle(&mut w, 40_000);
    Run { seconds: t.elapsed().as_secs_f64(), steps, poses: poses(&w, &handles), last: None }
}

/// The last card dropped on the laid-out others, from their layout's state
/// (`layout_from`, mode believable): median of 5.
fn median_drop(items: &[Item]) -> (f64, Vec<Pose3>) {
    let config = Config::with_mode(Mode::Believable);
    let before = layout(items[..items.len() - 1].to_vec(), &config).unwrap_or_else(|e| panic!("{e}"));
    let mut times = Vec::new();
    let mut out = Vec::new();
    for _ in 0..5 {
        let t = Instant::now();
        let l = layout_from(&before, items.to_vec(), &config).unwrap_or_else(|e| panic!("{e}"));
        times.push(t.elapsed().as_secs_f64());
        out = l.poses().collect();
    }
    times.sort_by(f64::total_cmp);
    (times[2], out)
}

fn median_layout(items: &[Item], mode: Mode) -> (f64, Vec<Pose3>) {
    let mut times = Vec::new();
    let mut out = Vec::new();
    for _ in 0..5 {
        let t = Instant::now();
        let l = layout(items.to_vec(), &Config::with_mode(mode)).unwrap_or_else(|e| panic!("{e}"));
        times.push(t.elapsed().as_secs_f64());
        out = l.poses().collect();
    }
    times.sort_by(f64::total_cmp);
    (times[2], out)
}

/// Pairs placed i < j that overlap in the table plane where j's centre ends
/// lower than i's: the engine changed the placement order.
fn reordered(items: &[Item], poses: &[Pose3]) -> usize {
    let boxes = messypile::check::boxes(items, poses);
    let flat: Vec<_> =
        boxes.iter().map(|b| messypile::check::Obb { center: Vec3::new(b.center.x, 0.0, b.center.z), ..*b }).collect();
    messypile::check::overlapping_pairs(&flat, 0.0)
        .into_iter()
        .filter(|&(i, j)| {
            messypile::check::penetration(&flat[i], &flat[j]) > 0.01 && poses[j].position.y + 1e-4 < poses[i].position.y
        })
        .count()
}

/// Prints the comparison table for deals of `counts` cards, rapier run with
/// each of `cases` at the counts `case_counts` allows.
pub fn table(counts: &[usize], cases: &[Case], case_counts: impl Fn(Case, usize) -> bool) {
    println!("| N | engine | how | time | steps | max penetration | floating | pile top / deck thickness | reordered pairs | time / messypile believable |");
    println!("|---:|---|---|---:|---:|---:|---:|---:|---:|---:|");
    for &n in counts {
        let items = Family::Deal.generate(n, 1);
        let deck = n as f64 * items[0].bbox.size().y;
        let (tb, pb) = median_layout(&items, Mode::Believable);
        let (ts, ps) = median_layout(&items, Mode::Seed);
        let (td, pd) = median_drop(&items);
        for (name, how, t, p) in [
            ("messypile believable", "layout", tb, &pb),
            ("messypile seed", "layout", ts, &ps),
            ("messypile believable", "last card (layout_from)", td, &pd),
        ] {
            let m = measure(&items, p);
            let top = p.iter().map(|q| q.position.y).fold(0.0, f64::max) + items[0].bbox.size().y / 2.0;
            println!(
                "| {n} | {name} | {how} | {:.3} ms | — | {:.1} µm | {} | {:.2} | {} | {:.2} |",
                t * 1e3,
                m.max_penetration * 1e6,
                m.floating,
                top / deck,
                reordered(&items, p),
                t / tb
            );
        }
        for &case in cases.iter().filter(|&&c| case_counts(c, n)) {
            for (how, run) in [("one by one", one_by_one(&items, case)), ("all at once", all_at_once(&items, case))] {
                let m = measure(&items, &run.poses);
                let top = run.poses.iter().map(|q| q.position.y).fold(0.0, f64::max) + items[0].bbox.size().y / 2.0;
                println!(
                    "| {n} | rapier3d 0.36 {} | {how} | {:.3} s | {} | {:.1} µm | {} | {:.2} | {} | {:.2} |",
                    case.name(),
                    run.seconds,
                    run.steps,
                    m.max_penetration * 1e6,
                    m.floating,
                    top / deck,
                    reordered(&items, &run.poses),
                    run.seconds / tb
                );
                if let Some((seconds, steps)) = run.last {
                    // The interactive case: one card dropped on the settled
                    // pile, against messypile's `layout_from` of it.
                    println!(
                        "| {n} | rapier3d 0.36 {} | last card | {:.3} s | {steps} | (the pile above) | | | | {:.2} (/ last card) |",
                        case.name(),
                        seconds,
                        seconds / td
                    );
                }
            }
        }
    }
}
