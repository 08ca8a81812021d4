//! `cargo bench` (from bench/physics): the same 52- and 200-card deals laid
//! out by messypile and settled by rapier3d (default settings at both
//! counts, the height-keeping settings at 52: at 200 they take minutes),
//! with the time ratio per case. A plain harness: a rapier settle takes
//! seconds, so each is timed once; messypile's figure is a median of 5.

use messypile_physics_compare::{table, Case};

fn main() {
    table(&[52, 200], &[Case::Default, Case::Height], |case, n| case == Case::Default || n <= 52);
}
