#!/usr/bin/env bash
# Every test of the project: formatting, lints (warnings denied), the API
# docs (warnings denied), all Rust tests (unit, integration, property, end
# to end through the command), then
# the web tests (wasm module, Node tests of the TypeScript API, browser
# tests of the demo table in Debian's chromium).
# Idempotent; installs what it needs (rustfmt, clippy) when missing.
set -euo pipefail
cd "$(dirname "$0")/.."

cargo fmt --version >/dev/null 2>&1 || rustup component add rustfmt
cargo clippy --version >/dev/null 2>&1 || rustup component add clippy

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy (warnings denied)"
cargo clippy --workspace --all-targets --all-features --locked -- -D warnings
echo "== cargo doc (broken links and doc warnings denied)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --all-features --no-deps --locked --quiet
echo "== cargo test"
# The property tests (proptest) draw their cases from a fixed seed, so a
# run is the same on every machine and CI never fails on a case no one has
# seen (a random draw first found the fault behind
# `contact_forces_stay_on_both_boxes_after_the_last_step`, in about one
# run in 16). MESSYPILE_PROPTEST_RANDOM=1 draws fresh cases each run
# (proptest's own default), to look for new ones; PROPTEST_RNG_SEED=N
# replays the run of seed N.
if [ "${MESSYPILE_PROPTEST_RANDOM:-0}" != 1 ]; then
  export PROPTEST_RNG_SEED="${PROPTEST_RNG_SEED:-28}"
fi
echo "   proptest seed: ${PROPTEST_RNG_SEED:-random}"
cargo test --workspace --all-features --locked
echo "== web: wasm module, TypeScript package, Node and browser tests"
./web/scripts/test-web.sh
