#!/usr/bin/env bash
# Every speed table of BENCHMARKS.md in one run, on one machine, so the
# ratios between them hold (issue 5):
#   1. criterion: layout per family and mode at N = 10, 52, 200 (and the
#      cheap cases at 1 000), a card dropped on a laid-out pile, the check's
#      measures at 52 and 1 000, the friction certificate at 52;
#   2. time against N to 10 000, every family and mode (a plain harness;
#      a case predicted past 4 × MESSYPILE_SCALE_BUDGET_S is not run, and
#      says so);
#   3. messypile against rapier3d 0.36 on the 52- and 200-card deals
#      (default settings, and the height-keeping ones at 52), with the
#      ratio per case.
# Each table goes to target/bench-tables/*.md as well as the terminal
# (criterion's medians and intervals as Markdown: scripts/criterion-table.py).
# Takes 20–30 min on the 2-core CI machine; keep the other core idle.
# `scripts/bench.sh quick` runs only the criterion cases at N = 52 and the
# rapier comparison at 52 (about 5 min).
set -euo pipefail
cd "$(dirname "$0")/.."
out=target/bench-tables
mkdir -p "$out"
quick=${1:-}
echo "== machine"
{ uname -srm; nproc; rustc --version; git rev-parse --short HEAD; date -u; } | tee "$out/machine.txt"
echo "== criterion (crates/messypile/benches/layout.rs)"
if [ "$quick" = quick ]; then
  cargo bench -p messypile --bench layout -- --noplot 'layout/(believable|seed)/[a-z]+/52$' | tee "$out/criterion.txt"
else
  cargo bench -p messypile --bench layout -- --noplot | tee "$out/criterion.txt"
  echo "== time against N (crates/messypile/benches/scale.rs)"
  MESSYPILE_SCALE_BUDGET_S="${MESSYPILE_SCALE_BUDGET_S:-20}" cargo bench -p messypile --bench scale | tee "$out/scale.md"
fi
python3 scripts/criterion-table.py target/criterion | tee "$out/criterion.md"
echo "== against rapier3d (bench/physics)"
if [ "$quick" = quick ]; then
  (cd bench/physics && cargo run --release -- --counts 52 --cases default,height) | tee "$out/rapier.md"
else
  (cd bench/physics && cargo bench) | tee "$out/rapier.md"
fi
echo "== tables in $out"
