//! `cargo bench` (from bench/physics): the same 52- and 200-card deals laid
//! out by messypile and settled by rapier3d (default settings at both
//! counts, the stiff settings at 52: at 200 they take many minutes), with
//! the time ratio per case. A plain harness: a rapier settle takes seconds,
//! so each is timed once; messypile's figure is a median of 5.

fn main() {
    let cases = ["default".to_string(), "stiff".to_string()];
    messypile_physics_compare::table(&[52, 200], &cases, |case, n| case == "default" || n <= 52);
}
