#!/usr/bin/env bash
# Runs every cargo-fuzz target for N seconds each (default 60), from the
# checked-in seed corpus. Installs nightly and cargo-fuzz when missing.
set -euo pipefail
cd "$(dirname "$0")/../fuzz"
secs="${1:-60}"
rustup toolchain list | grep -q nightly || rustup toolchain install nightly --profile minimal
command -v cargo-fuzz >/dev/null 2>&1 || cargo install cargo-fuzz --locked
for target in json_scene layout_items layout_from wasm_decode; do
  mkdir -p "corpus/$target"
  echo "== fuzz $target for ${secs}s"
  cargo +nightly fuzz run "$target" "corpus/$target" -- -max_total_time="$secs" -max_len=4096 2>&1 | tail -n 4
done
