//! Layout and check benchmarks: `cargo bench -p messypile --bench layout`.
//! Group `layout/<mode>/<family>/<N>`; `drop/<family>/{scratch,from-state}/<N>`
//! (mode `believable`: the N items laid out from scratch, and the N-th
//! dropped on the laid-out N − 1, from their state: `layout_pile_from`);
//! `check/measure/<N>` (a deal's seed layout), `check/measure-stack/<N>` (a
//! stack's); `friction/<family>/<N>` (mode `believable`'s friction
//! certificate alone, on the believable layout of the pile: its share of
//! `layout/believable`).

#![allow(missing_docs)] // criterion_group! generates undocumented items.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use messypile::check::measure;
use messypile::friction::certify;
use messypile::{layout_pile, layout_pile_from, Config, Family, Mode, Pile, Pose3};
use std::hint::black_box;
use std::time::Duration;

fn layouts(c: &mut Criterion) {
    // Mode seed up to 1 000 items (10 000 on the sparse scatter family; the
    // dense families overlap everywhere, so their cost stays quadratic
    // until buried items are culled), and without its spatial index at 200
    // and 1 000 for the ratio; believable where it is fast enough to sample
    // today (see BENCHMARKS.md).
    let no_index = Config { spatial_index: false, ..Config::with_mode(Mode::Seed) };
    let plan: [(&str, Config, &[usize]); 3] = [
        ("seed", Config::with_mode(Mode::Seed), &[10, 52, 200, 1000]),
        ("seed-no-index", no_index, &[200, 1000]),
        ("believable", Config::with_mode(Mode::Believable), &[10, 52]),
    ];
    for (name, config, counts) in plan {
        let mut group = c.benchmark_group(format!("layout/{name}"));
        group.sample_size(10).warm_up_time(Duration::from_millis(300)).measurement_time(Duration::from_secs(2));
        for family in Family::ALL {
            let extra: &[usize] = if name == "seed" && family == Family::Scatter { &[10_000] } else { &[] };
            for &n in counts.iter().chain(extra) {
                let Ok(pile) = Pile::new(family.generate(n, 1)) else { continue };
                group.bench_with_input(BenchmarkId::new(family.name(), n), &pile, |b, pile| {
                    b.iter(|| black_box(layout_pile(black_box(pile), &config)));
                });
            }
        }
        group.finish();
    }
}

/// The interactive case: one more item dropped on a laid-out pile, laid out
/// from the previous layout's state (`layout_pile_from`), against the
/// `layout/believable` group's layout of the whole pile from scratch.
fn drops(c: &mut Criterion) {
    let config = Config::with_mode(Mode::Believable);
    let mut group = c.benchmark_group("drop");
    group.sample_size(10).warm_up_time(Duration::from_millis(300)).measurement_time(Duration::from_secs(2));
    for family in Family::ALL {
        for n in [52usize, 200] {
            let items = family.generate(n, 1);
            let (Ok(before), Ok(pile)) = (Pile::new(items[..n - 1].to_vec()), Pile::new(items)) else { continue };
            let previous = layout_pile(&before, &config);
            group.bench_with_input(BenchmarkId::new(format!("{}/scratch", family.name()), n), &pile, |b, pile| {
                b.iter(|| black_box(layout_pile(black_box(pile), &config)));
            });
            group.bench_with_input(BenchmarkId::new(format!("{}/from-state", family.name()), n), &pile, |b, pile| {
                b.iter(|| black_box(layout_pile_from(Some(&previous), black_box(pile), &config)));
            });
        }
    }
    group.finish();
}

fn checks(c: &mut Criterion) {
    let mut group = c.benchmark_group("check");
    group.sample_size(10).measurement_time(Duration::from_secs(2));
    for n in [52usize, 1000] {
        let Ok(pile) = Pile::new(Family::Deal.generate(n, 1)) else { continue };
        let poses: Vec<Pose3> = layout_pile(&pile, &Config::with_mode(Mode::Seed)).poses().collect();
        group.bench_with_input(BenchmarkId::new("measure", n), &poses, |b, poses| {
            b.iter(|| black_box(measure(pile.items(), black_box(poses))));
        });
    }
    // A stack, every card over every other: the drop's pruning by height
    // is what keeps it from being quadratic.
    for n in [52usize, 1000] {
        let Ok(pile) = Pile::new(Family::Stack.generate(n, 1)) else { continue };
        let poses: Vec<Pose3> = layout_pile(&pile, &Config::with_mode(Mode::Seed)).poses().collect();
        group.bench_with_input(BenchmarkId::new("measure-stack", n), &poses, |b, poses| {
            b.iter(|| black_box(measure(pile.items(), black_box(poses))));
        });
    }
    group.finish();
}

fn certificates(c: &mut Criterion) {
    let config = Config::with_mode(Mode::Believable);
    let mut group = c.benchmark_group("friction");
    group.sample_size(10).warm_up_time(Duration::from_millis(300)).measurement_time(Duration::from_secs(2));
    for family in Family::ALL {
        let n = 52;
        let Ok(pile) = Pile::new(family.generate(n, 1)) else { continue };
        let out = layout_pile(&pile, &config);
        let poses: Vec<Pose3> = out.poses().collect();
        let forces: Vec<_> = out.items.iter().map(|r| r.contacts.clone()).collect();
        group.bench_with_input(BenchmarkId::new(family.name(), n), &poses, |b, poses| {
            b.iter(|| black_box(certify(pile.items(), black_box(poses), &forces, config.friction)));
        });
    }
    group.finish();
}

criterion_group!(benches, layouts, drops, checks, certificates);
criterion_main!(benches);
