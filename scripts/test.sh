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
cargo test --workspace --all-features --locked
echo "== web: wasm module, TypeScript package, Node and browser tests"
./web/scripts/test-web.sh
