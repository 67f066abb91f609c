#!/usr/bin/env bash
# Builds the ftarm web app into dist/ (index.html, JS glue, .wasm, assets).
#
# Installs the toolchain when missing (idempotent; see ../shared/notes/wasm-toolchain.md):
#   * Debian's rustc-web 1.96 (knows wasm32-unknown-unknown), its std source and LLVM's lld,
#     used with cargo's -Zbuild-std (RUSTC_BOOTSTRAP=1) because rustup has no wasm32 std here;
#   * wasm-bindgen-cli at exactly the wasm-bindgen version of Cargo.lock.
# The wasm build uses its own target dir (target-wasm/) and the same environment every time:
# changing any variable rebuilds std and every dependency (~10 CPU-minutes).
# It targets wasm SIMD (-C target-feature=+simd128; Chrome 91, Firefox 89, Safari 16.4 and
# later): K 1.13-1.29x, K > 0.2 1.4-1.5x, stepper steps 1.04-1.14x faster than baseline
# wasm32 in headless Chromium (docs/benchmarks.md).
#
# Usage: web/build.sh            (release build into dist/)
#        web/build.sh --core     (only the headless core crate `ftarm` for wasm32, same
#                                 environment and target dir: the check that it stays portable)
#        FTARM_WASM_KEEP_NAMES=1 web/build.sh   (keep the name section for readable traces)
#        FTARM_WASM_SIMD=0 web/build.sh   (baseline wasm32 without SIMD, for older browsers;
#                                          its own target dir, target-wasm-nosimd/)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
DIST="$ROOT/dist"
TARGET_DIR="$ROOT/target-wasm"
WASM_RUSTFLAGS="-C target-feature=+simd128"
if [ "${FTARM_WASM_SIMD:-1}" = 0 ]; then
    TARGET_DIR="$ROOT/target-wasm-nosimd"
    WASM_RUSTFLAGS=""
fi
BIN=ftarm-app
OUT_NAME=ftarm_app
CORE_ONLY=0
case "${1:-}" in
    --core) CORE_ONLY=1 ;;
    "") ;;
    *) printf 'usage: web/build.sh [--core]\n' >&2; exit 2 ;;
esac

log() { printf '[web/build] %s\n' "$*" >&2; }

as_root() {
    if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi
}

apt_updated=0
apt_install() {
    if [ "$apt_updated" = 0 ]; then
        as_root apt-get update -qq
        apt_updated=1
    fi
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$@"
}

missing_pkgs() {
    local p out=()
    for p in "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || out+=("$p")
    done
    echo "${out[@]:-}"
}

# 1. Debian's wasm-capable compiler, std source and linker.
need=$(missing_pkgs rustc-web cargo-web rust-web-src rust-web-llvm lld-22)
if [ -n "$need" ]; then
    log "installing $need"
    apt_install $need
fi
[ -x /usr/bin/rustc ] && /usr/bin/rustc --print target-list | grep -qx wasm32-unknown-unknown || {
    log "error: /usr/bin/rustc does not know wasm32-unknown-unknown"; exit 1; }

# 2. The wasm build, always in the same environment.
LINKER_ENV=()
[ -e /usr/bin/rust-lld ] || LINKER_ENV=(CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_LINKER=/usr/bin/wasm-ld-22)
wasm_cargo() {
    env -u RUSTFLAGS -u CARGO_BUILD_RUSTFLAGS -u CARGO_ENCODED_RUSTFLAGS -u RUSTC_WRAPPER \
        -u CARGO_BUILD_TARGET -u CARGO_TARGET_DIR -u CARGO_PROFILE_RELEASE_DEBUG \
        RUSTC_BOOTSTRAP=1 RUSTC=/usr/bin/rustc RUSTDOC=/usr/bin/rustdoc RUSTFLAGS="$WASM_RUSTFLAGS" \
        CARGO_TARGET_DIR="$TARGET_DIR" CARGO_INCREMENTAL=0 "${LINKER_ENV[@]}" \
        /usr/bin/cargo build -Zbuild-std=std,panic_abort --target wasm32-unknown-unknown \
            --release "$@"
}
t0=$(date +%s)
if [ "$CORE_ONLY" = 1 ]; then
    log "cargo build -p ftarm --lib (wasm32, release, build-std) into $TARGET_DIR"
    wasm_cargo -p ftarm --lib
    log "the core crate builds for wasm32 ($(( $(date +%s) - t0 )) s)"
    exit 0
fi
log "cargo build (wasm32, release, build-std, RUSTFLAGS='$WASM_RUSTFLAGS') into $TARGET_DIR"
wasm_cargo -p ftarm-app --bin "$BIN"
log "cargo build took $(( $(date +%s) - t0 )) s"

# 3. wasm-bindgen-cli matching Cargo.lock.
WB_VERSION=$(awk '/^name = "wasm-bindgen"$/ {getline; gsub(/version = |"/, ""); print; exit}' Cargo.lock)
[ -n "$WB_VERSION" ] || { log "error: no wasm-bindgen in Cargo.lock"; exit 1; }
WB="$HOME/.cargo/bin/wasm-bindgen"
if ! { [ -x "$WB" ] && "$WB" --version | grep -q " $WB_VERSION\$"; }; then
    log "installing wasm-bindgen-cli $WB_VERSION (takes a few minutes)"
    RUSTUP_CARGO="$HOME/.cargo/bin/cargo"
    [ -x "$RUSTUP_CARGO" ] || RUSTUP_CARGO=cargo
    "$RUSTUP_CARGO" install wasm-bindgen-cli --version "$WB_VERSION" --locked \
        || "$RUSTUP_CARGO" install wasm-bindgen-cli --version "$WB_VERSION"
fi

# 4. JS glue and the page.
WASM_IN="$TARGET_DIR/wasm32-unknown-unknown/release/$BIN.wasm"
rm -rf "$DIST.tmp"
mkdir -p "$DIST.tmp"
WB_FLAGS=(--target web --no-typescript --out-dir "$DIST.tmp" --out-name "$OUT_NAME")
[ "${FTARM_WASM_KEEP_NAMES:-0}" = 1 ] || WB_FLAGS+=(--remove-name-section)
"$WB" "${WB_FLAGS[@]}" "$WASM_IN"
cp index.html "$DIST.tmp/index.html"
mkdir -p "$DIST.tmp/assets/robots"
cp assets/robots/*.json "$DIST.tmp/assets/robots/"
rm -rf "$DIST"
mv "$DIST.tmp" "$DIST"

WASM_OUT="$DIST/${OUT_NAME}_bg.wasm"
size=$(stat -c %s "$WASM_OUT")
gz=$(gzip -9 -c "$WASM_OUT" | wc -c)
log "dist/ ready: $(basename "$WASM_OUT") $size bytes ($(( size / 1024 )) KiB), gzip -9 $gz bytes ($(( gz / 1024 )) KiB)"
