#!/usr/bin/env bash
# End-to-end checks of the visualiser beyond `cargo test`:
#   1. web/build.sh        — toolchain (if missing) + wasm build into dist/
#   2. web/tests/          — chromium + playwright-core: canvas, slider, self-motion, no
#                            console errors; prints steps/s while drawing and the .wasm size;
#                            every step waits on the app's status (harness.mjs;
#                            harness.test.mjs tests that waiting first)
#   2b. web/tests/soak.mjs — 1-minute browser soak (FTARM_SOAK_SECONDS)
#   3. tests/native_xvfb.sh — the native binary under Xvfb renders frames through wgpu
# Usage: web/test.sh   (FTARM_SKIP_BUILD=1 reuses dist/; FTARM_BROWSER_MODES=webgl to skip WebGPU)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
log() { printf '[web/test] %s\n' "$*" >&2; }
t_all=$(date +%s)

if [ "${FTARM_SKIP_BUILD:-0}" != 1 ]; then
    t=$(date +%s); web/build.sh; log "web build: $(( $(date +%s) - t )) s"
fi

if ! dpkg-query -W -f='${Status}' chromium 2>/dev/null | grep -q "install ok installed"; then
    log "installing chromium"
    if [ "$(id -u)" = 0 ]; then SUDO=(); else SUDO=(sudo); fi
    "${SUDO[@]}" apt-get update -qq
    "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium
fi
if [ ! -d web/node_modules/playwright-core ]; then
    (cd web && npm ci --no-audit --no-fund 2>/dev/null || npm install --no-audit --no-fund)
fi
# The tests' waiting itself (harness.mjs against a simulated app; no browser, a second).
node web/tests/harness.test.mjs
t=$(date +%s)
node web/tests/browser.test.mjs
log "browser test: $(( $(date +%s) - t )) s"

# Browser soak: random drags, play/pause, locks, presets, bad file loads; no console
# errors, frames keep coming, the JS heap stays bounded. FTARM_SOAK_SECONDS=600 for the long run.
t=$(date +%s)
FTARM_SOAK_SECONDS="${FTARM_SOAK_SECONDS:-60}" node web/tests/soak.mjs
log "browser soak: $(( $(date +%s) - t )) s"

t=$(date +%s)
# FTARM_APP_BIN (e.g. the debug binary `cargo test` already built) skips the release build.
if [ -z "${FTARM_APP_BIN:-}" ]; then
    if [ ! -x target/release/ftarm-app ] || [ "${FTARM_REBUILD_NATIVE:-1}" = 1 ]; then
        cargo build --release -p ftarm-app --bin ftarm-app
    fi
fi
tests/native_xvfb.sh
log "native Xvfb test: $(( $(date +%s) - t )) s"
log "all passed in $(( $(date +%s) - t_all )) s"
