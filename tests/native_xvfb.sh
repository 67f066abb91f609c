#!/usr/bin/env bash
# Starts the native ftarm-app under Xvfb, lets it draw, takes a screenshot of the screen
# (`import -window root`) and checks that the app drew frames through wgpu without an error
# and that the screenshot is not blank.
#
# Usage: tests/native_xvfb.sh            (builds target/release/ftarm-app if missing)
#        FTARM_APP_BIN=path tests/native_xvfb.sh
# Writes target/xvfb/shot-<backend>.png and target/xvfb/app-<backend>.log.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
OUT="$ROOT/target/xvfb"
mkdir -p "$OUT"
log() { printf '[native_xvfb] %s\n' "$*" >&2; }

as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }
PKGS=(xvfb xauth imagemagick libgl1 libegl1 libgl1-mesa-dri libegl-mesa0 mesa-vulkan-drivers
      libvulkan1 libxkbcommon-x11-0 libxcursor1 libxi6 libxrandr2)
missing=()
for p in "${PKGS[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    log "installing ${missing[*]}"
    as_root apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

BIN="${FTARM_APP_BIN:-$ROOT/target/release/ftarm-app}"
if [ ! -x "$BIN" ]; then
    log "building $BIN"
    cargo build --release -p ftarm-app --bin ftarm-app
fi

# Each wgpu backend in turn (lavapipe Vulkan, llvmpipe GL); FTARM_XVFB_BACKENDS overrides.
run_one() (
BACKEND="$1"
DISPLAY_NUM=$(( 90 + RANDOM % 400 ))
Xvfb ":$DISPLAY_NUM" -screen 0 1600x1000x24 -nolisten tcp >"$OUT/xvfb-$BACKEND.log" 2>&1 &
XVFB_PID=$!
APP_PID=""
cleanup() {
    [ -n "$APP_PID" ] && kill "$APP_PID" 2>/dev/null || true
    kill "$XVFB_PID" 2>/dev/null || true
}
trap cleanup EXIT
for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$DISPLAY_NUM" ] && break; sleep 0.1; done

FRAMES="${FTARM_XVFB_FRAMES:-150}"
# Start on the Table III arm away from eq. 18 and run the self-motion (restarting whenever it
# converges) so the run also reports the native steps/s while drawing.
LINK="${FTARM_XVFB_LINK:-#robot=optimized&theta=0,40,100,300,300,250,90&play=1&repeat=1&speed=2000}"
rm -f "$OUT/shot-$BACKEND.png"
WGPU_BACKEND="$BACKEND" DISPLAY=":$DISPLAY_NUM" WAYLAND_DISPLAY= XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp}" \
    FTARM_EXIT_AFTER_FRAMES="$FRAMES" RUST_BACKTRACE=1 \
    "$BIN" "$LINK" >"$OUT/app-$BACKEND.log" 2>&1 &
APP_PID=$!

# Wait for the first drawn frame, then take the screenshot while the app keeps drawing.
ok=0
for _ in $(seq 600); do
    if grep -q "ftarm-app: first frame" "$OUT/app-$BACKEND.log"; then ok=1; break; fi
    kill -0 "$APP_PID" 2>/dev/null || break
    sleep 0.1
done
if [ "$ok" = 1 ]; then
    sleep 1.5
    DISPLAY=":$DISPLAY_NUM" import -window root "$OUT/shot-$BACKEND.png" || true
fi
rc=0
for _ in $(seq 1200); do kill -0 "$APP_PID" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$APP_PID" 2>/dev/null; then
    log "the app did not exit after $FRAMES frames"; kill "$APP_PID"; rc=1
else
    wait "$APP_PID" || rc=$?
fi
APP_PID=""
cat "$OUT/app-$BACKEND.log" >&2

fail() { log "FAIL ($BACKEND): $*"; exit 1; }
[ "$rc" = 0 ] || fail "ftarm-app exited with status $rc"
grep -q "ftarm-app: drew $FRAMES frames with renderer wgpu:$BACKEND" "$OUT/app-$BACKEND.log" || fail "no wgpu frames reported"
if grep -Eiq "panicked|\bERROR\b|validation error" "$OUT/app-$BACKEND.log"; then fail "errors in the app's output"; fi
[ -s "$OUT/shot-$BACKEND.png" ] || fail "no screenshot"
colours=$(identify -format '%k' "$OUT/shot-$BACKEND.png")
sd=$(convert "$OUT/shot-$BACKEND.png" -colorspace gray -format '%[fx:standard_deviation]' info:)
log "screenshot $OUT/shot-$BACKEND.png: $colours colours, grey std-dev $sd"
[ "$colours" -gt 200 ] || fail "screenshot looks blank ($colours colours)"
# The self-motion ran (play=1 in the link): at least one stepper step per frame drawn, and a
# finite K.
steps=$(sed -n 's/.*self-motion \([0-9]*\) steps.*/\1/p' "$OUT/app-$BACKEND.log" | tail -1)
[ -n "$steps" ] && [ "$steps" -ge "$FRAMES" ] || fail "self-motion took ${steps:-no} steps in $FRAMES frames"
grep -Eq "K = [0-9]+\.[0-9]{4}, self-motion" "$OUT/app-$BACKEND.log" || fail "K is not a finite number"
log "PASS ($BACKEND): $(grep 'drew' "$OUT/app-$BACKEND.log")"
cleanup
trap - EXIT
)

for backend in ${FTARM_XVFB_BACKENDS:-vulkan gl}; do
    run_one "$backend"
done
log "all backends passed"
