#!/usr/bin/env bash
# Builds the wasm module (crates/messypile-wasm, profile `wasm`) and copies it
# to web/src/messypile.wasm. Installs the wasm32 target if missing
# (idempotent).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
root="$(cd "$here/.." && pwd)"
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  rustup target add wasm32-unknown-unknown
fi
cd "$root"
cargo build --locked -p messypile-wasm --target wasm32-unknown-unknown --profile wasm
cp target/wasm32-unknown-unknown/wasm/messypile_wasm.wasm "$here/src/messypile.wasm"
echo "web/src/messypile.wasm: $(wc -c < "$here/src/messypile.wasm") bytes"
