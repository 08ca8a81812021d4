#!/usr/bin/env bash
# The web tests: builds the wasm module, the TypeScript package and the demo,
# runs the Node tests of the API, then the browser tests in Debian's
# chromium. Installs what is missing, idempotently: the wasm32 target
# (build-wasm.sh), npm packages (npm ci), chromium (apt-get; never
# `playwright install`).
set -euo pipefail
cd "$(dirname "$0")/.."

if [ ! -x "${CHROMIUM_PATH:-/usr/bin/chromium}" ]; then
  echo "== installing chromium (apt-get)"
  sudo_cmd=""
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd="sudo"; fi
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq chromium >/dev/null
fi

echo "== npm ci"
npm ci --no-audit --no-fund --loglevel=error
echo "== wasm module"
bash scripts/build-wasm.sh
echo "== TypeScript (strict) and the demo build"
npm run -s typecheck
npm run -s build:lib
npm run -s build:demo
echo "== Node tests of the wasm API"
node --test test/
echo "== browser tests (Playwright, Debian chromium)"
npx playwright test
