//! `messypile check` and `messypile report`: the realism measures of one
//! layout, and of every scene family × count × mode side by side.

use messypile::check::{measure, Measures, CONTACT_TOLERANCE_M};
use messypile::equilibrium::{equilibrium, equilibrium_holding, Equilibrium, EquilibriumParams};
use messypile::{layout_pile, Config, Family, Item, Mode, Pile, Pose3};
use std::fmt::Write as _;
use std::time::Instant;

/// The friction coefficient the report takes as unlimited (dimensionless),
/// the layout's own ([`messypile::friction::UNLIMITED_FRICTION`]): an item
/// still out of equilibrium at μ = 1 000 (a friction angle of 89.94°)
/// rests in a pose no friction could hold, so it is the layout's own
/// failure, not the friction limit of its fixed 2D poses.
pub use messypile::friction::UNLIMITED_FRICTION;

/// All measures of one laid-out pile.
pub struct PileMeasures {
    pub measures: Measures,
    pub equilibrium: Equilibrium,
}

#[must_use]
pub fn measure_pile(items: &[Item], poses: &[Pose3], params: EquilibriumParams) -> PileMeasures {
    PileMeasures { measures: measure(items, poses), equilibrium: equilibrium(items, poses, params) }
}

fn finite(v: f64) -> f64 {
    if v.is_finite() {
        v
    } else {
        -1.0
    }
}

/// The `check --json` document.
#[must_use]
pub fn check_json(items: &[Item], m: &PileMeasures) -> String {
    let mut s = String::from("{");
    let _ = write!(
        s,
        "\"items\":{},\"max_penetration_m\":{},\"worst_pair\":{},\"below_table_m\":{},\"max_drop_m\":{},\"floating\":{},\"not_in_equilibrium\":{},\"max_tilt_deg\":{},\"mean_tilt_deg\":{},\"contacts\":{},",
        items.len(),
        serde_json::Value::from(m.measures.max_penetration),
        match m.measures.worst_pair {
            Some((a, b)) => format!("[{},{}]", serde_json::Value::from(items[a].id.as_str()), serde_json::Value::from(items[b].id.as_str())),
            None => "null".into(),
        },
        serde_json::Value::from(m.measures.below_table),
        serde_json::Value::from(m.measures.max_drop),
        m.measures.floating,
        m.equilibrium.not_in_equilibrium.len(),
        serde_json::Value::from(m.measures.max_tilt.to_degrees()),
        serde_json::Value::from(m.measures.mean_tilt.to_degrees()),
        m.equilibrium.contacts.len(),
    );
    s.push_str("\"per_item\":[\n");
    for (k, (item, im)) in items.iter().zip(&m.measures.items).enumerate() {
        let _ = write!(
            s,
            "{{\"id\":{},\"penetration_m\":{},\"below_table_m\":{},\"drop_m\":{},\"tilt_deg\":{},\"imbalance\":{}}}{}",
            serde_json::Value::from(item.id.as_str()),
            serde_json::Value::from(im.penetration),
            serde_json::Value::from(im.below_table),
            serde_json::Value::from(im.drop),
            serde_json::Value::from(im.tilt.to_degrees()),
            serde_json::Value::from(finite(m.equilibrium.imbalance[k])),
            if k + 1 < items.len() { ",\n" } else { "\n" }
        );
    }
    s.push_str("]}\n");
    s
}

/// The readable `check` table.
#[must_use]
pub fn check_text(items: &[Item], m: &PileMeasures) -> String {
    let mm = &m.measures;
    let mut s = String::new();
    let _ = writeln!(s, "items                {}", items.len());
    let worst = mm.worst_pair.map(|(a, b)| format!(" ({} / {})", items[a].id, items[b].id)).unwrap_or_default();
    let _ = writeln!(s, "max penetration      {:.3} µm{worst}", mm.max_penetration * 1e6);
    let _ = writeln!(s, "below table          {:.3} µm", mm.below_table * 1e6);
    let _ = writeln!(s, "max drop             {:.3} µm", mm.max_drop * 1e6);
    let _ = writeln!(s, "floating (> {:.0} µm)   {}", CONTACT_TOLERANCE_M * 1e6, mm.floating);
    let _ = writeln!(s, "not in equilibrium   {}", m.equilibrium.not_in_equilibrium.len());
    let _ = writeln!(s, "max tilt             {:.3}°", mm.max_tilt.to_degrees());
    let _ = writeln!(s, "mean tilt            {:.3}°", mm.mean_tilt.to_degrees());
    let _ = writeln!(s, "contacts             {}", m.equilibrium.contacts.len());
    let out: Vec<&str> = m.equilibrium.not_in_equilibrium.iter().map(|&i| items[i].id.as_str()).collect();
    if !out.is_empty() {
        let _ = writeln!(s, "out of equilibrium:  {}", out.join(" "));
    }
    s
}

/// What the report runs.
pub struct ReportPlan {
    pub families: Vec<Family>,
    pub counts: Vec<usize>,
    pub modes: Vec<Mode>,
    pub piles: u64,
    pub seed: u64,
}

#[derive(Default)]
struct Row {
    piles: usize,
    items: usize,
    max_pen: f64,
    max_below: f64,
    max_drop: f64,
    floating: usize,
    not_eq: usize,
    /// Of `not_eq`, those the layout did not report past the friction angle.
    not_eq_unreported: usize,
    /// Items not reported past the friction angle that are out of
    /// equilibrium with the reported ones held where they are
    /// ([`equilibrium_holding`]).
    not_eq_given_held: usize,
    /// Of `not_eq_given_held`, those still out with friction all but
    /// unlimited ([`UNLIMITED_FRICTION`]): poses no friction holds.
    not_eq_any_friction: usize,
    /// Items the layout lists unbalanced ([`messypile::Layout::unbalanced`]).
    unbalanced: usize,
    /// Of `not_eq_given_held`, those the layout lists unbalanced: the
    /// failures it knows of.
    unbalanced_out: usize,
    /// Items the layout lists in neither list that are out of equilibrium
    /// with every listed item held where it is (past friction and
    /// unbalanced): what the layout accepted silently.
    not_eq_unlisted: usize,
    tilts: Vec<f64>,
    times: Vec<f64>,
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return 0.0;
    }
    let k = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted[k.min(sorted.len() - 1)]
}

fn fmt_um(m: f64) -> String {
    let um = m * 1e6;
    if um == 0.0 {
        "0".into()
    } else if um < 0.001 {
        format!("{um:.1e}")
    } else {
        format!("{um:.3}")
    }
}

/// Runs the plan and renders the Markdown table.
#[must_use]
pub fn run_report(plan: &ReportPlan) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| family | mode | items | piles | max penetration (µm) | below table (µm) | max drop (µm) | floating | out of equilibrium | of them not reported past friction | out with those reported held | of those, out at μ = 1 000 | listed unbalanced / of them out | out with every listed item held | tilt p50 (°) | tilt p95 (°) | tilt max (°) | layout time / pile (µs, median) |"
    );
    let _ = writeln!(s, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    let mut total_piles = 0usize;
    for &family in &plan.families {
        for &count in &plan.counts {
            for &mode in &plan.modes {
                let mut row = Row::default();
                for k in 0..plan.piles {
                    let seed = plan.seed.wrapping_add(k).wrapping_mul(0x9E37_79B9).wrapping_add(count as u64);
                    let Ok(pile) = Pile::new(family.generate(count, seed)) else { continue };
                    let config = Config::with_mode(mode);
                    let start = Instant::now();
                    let out = layout_pile(&pile, &config);
                    row.times.push(start.elapsed().as_secs_f64() * 1e6);
                    let poses: Vec<Pose3> = out.poses().collect();
                    let m = measure_pile(pile.items(), &poses, EquilibriumParams::default());
                    row.piles += 1;
                    row.items += pile.len();
                    row.max_pen = row.max_pen.max(m.measures.max_penetration);
                    row.max_below = row.max_below.max(m.measures.below_table);
                    row.max_drop = row.max_drop.max(m.measures.max_drop);
                    row.floating += m.measures.floating;
                    row.not_eq += m.equilibrium.not_in_equilibrium.len();
                    row.not_eq_unreported +=
                        m.equilibrium.not_in_equilibrium.iter().filter(|i| !out.past_friction.contains(i)).count();
                    let held_out = if out.past_friction.is_empty() {
                        m.equilibrium.not_in_equilibrium.clone()
                    } else {
                        equilibrium_holding(pile.items(), &poses, EquilibriumParams::default(), &out.past_friction)
                            .not_in_equilibrium
                    };
                    row.not_eq_given_held += held_out.len();
                    row.unbalanced += out.unbalanced.len();
                    row.unbalanced_out += held_out.iter().filter(|i| out.unbalanced.contains(i)).count();
                    row.not_eq_unlisted += if out.unbalanced.is_empty() {
                        held_out.len()
                    } else {
                        let mut listed: Vec<usize> = out.past_friction.iter().chain(&out.unbalanced).copied().collect();
                        listed.sort_unstable();
                        listed.dedup();
                        equilibrium_holding(pile.items(), &poses, EquilibriumParams::default(), &listed)
                            .not_in_equilibrium
                            .len()
                    };
                    if !held_out.is_empty() {
                        let unlimited =
                            EquilibriumParams { friction: UNLIMITED_FRICTION, ..EquilibriumParams::default() };
                        let any = equilibrium_holding(pile.items(), &poses, unlimited, &out.past_friction);
                        row.not_eq_any_friction +=
                            any.not_in_equilibrium.iter().filter(|i| held_out.contains(i)).count();
                    }
                    row.tilts.extend(m.measures.items.iter().map(|i| i.tilt.to_degrees()));
                }
                total_piles += row.piles;
                row.tilts.sort_by(f64::total_cmp);
                row.times.sort_by(f64::total_cmp);
                let _ = writeln!(
                    s,
                    "| {family} | {mode} | {count} | {} | {} | {} | {} | {} / {} | {} / {} | {} | {} | {} | {} / {} | {} | {:.2} | {:.2} | {:.2} | {:.0} |",
                    row.piles,
                    fmt_um(row.max_pen),
                    fmt_um(row.max_below),
                    fmt_um(row.max_drop),
                    row.floating,
                    row.items,
                    row.not_eq,
                    row.items,
                    row.not_eq_unreported,
                    row.not_eq_given_held,
                    row.not_eq_any_friction,
                    row.unbalanced,
                    row.unbalanced_out,
                    row.not_eq_unlisted,
                    percentile(&row.tilts, 0.5),
                    percentile(&row.tilts, 0.95),
                    row.tilts.last().copied().unwrap_or(0.0),
                    percentile(&row.times, 0.5),
                );
            }
        }
    }
    // Every mode lays out the same piles.
    let per_mode = total_piles / plan.modes.len().max(1);
    let _ = writeln!(s, "\n{per_mode} piles per mode ({total_piles} layouts); seed {}.", plan.seed);
    s
}
