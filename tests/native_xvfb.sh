#!/usr/bin/env bash
# Starts the native ftarm-app under Xvfb, lets it draw, takes a screenshot of the screen
# (`import -window root`) and checks that the app drew frames through wgpu without an error
# and that the screenshot is not blank.
#
# Every step waits on the app, not on the clock: the screenshot is taken once the app says it
# has drawn 20 frames, and the app (FTARM_EXIT_WHEN_FILE) keeps drawing until the screenshot
# is taken; the deadlines (seconds, FTARM_WAIT_SCALE times) only catch an app that stops
# drawing or never exits, and a dead app fails at once.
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
WAIT_SCALE="${FTARM_WAIT_SCALE:-1}"
# wait_for SECONDS WHAT CMD…: polls CMD until it succeeds; fails naming WHAT after SECONDS
# (times FTARM_WAIT_SCALE) or as soon as the app (once started) has exited.
wait_for() {
    local secs=$(( $1 * WAIT_SCALE )) what="$2"; shift 2
    local t0=$SECONDS
    until "$@"; do
        if [ -n "$APP_PID" ] && ! kill -0 "$APP_PID" 2>/dev/null; then
            "$@" && return 0
            log "FAIL ($BACKEND): the app exited while waiting for $what"; return 1
        fi
        if [ $(( SECONDS - t0 )) -ge "$secs" ]; then
            log "FAIL ($BACKEND): timed out after $secs s waiting for $what"; return 1
        fi
        sleep 0.1
    done
}
wait_for 60 "Xvfb's display :$DISPLAY_NUM" test -e "/tmp/.X11-unix/X$DISPLAY_NUM" || exit 1

FRAMES="${FTARM_XVFB_FRAMES:-150}"
# Start on the Table III arm away from eq. 18 and run the self-motion (restarting whenever it
# converges) so the run also reports the native steps/s while drawing.
LINK="${FTARM_XVFB_LINK:-#robot=optimized&theta=0,40,100,300,300,250,90&play=1&repeat=1&speed=2000}"
rm -f "$OUT/shot-$BACKEND.png" "$OUT/shot-$BACKEND.taken"
WGPU_BACKEND="$BACKEND" DISPLAY=":$DISPLAY_NUM" WAYLAND_DISPLAY= XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp}" \
    FTARM_EXIT_AFTER_FRAMES="$FRAMES" FTARM_EXIT_WHEN_FILE="$OUT/shot-$BACKEND.taken" RUST_BACKTRACE=1 \
    "$BIN" "$LINK" >"$OUT/app-$BACKEND.log" 2>&1 &
APP_PID=$!

# Wait until the app has drawn 20 frames (the layout settled), then take the screenshot; the
# app keeps drawing until the screenshot is taken.
ok=0
if wait_for 600 "the app's 20th frame (\"ftarm-app: 20 frames drawn\" in $OUT/app-$BACKEND.log)" \
    grep -q "ftarm-app: 20 frames drawn" "$OUT/app-$BACKEND.log"; then
    ok=1
    DISPLAY=":$DISPLAY_NUM" import -window root "$OUT/shot-$BACKEND.png" || true
fi
touch "$OUT/shot-$BACKEND.taken"
rc=0
if [ "$ok" = 1 ]; then
    wait_for 600 "the app to exit after $FRAMES frames" bash -c "! kill -0 $APP_PID 2>/dev/null" || true
fi
if kill -0 "$APP_PID" 2>/dev/null; then
    log "the app did not exit after $FRAMES frames"; kill "$APP_PID"; wait "$APP_PID" 2>/dev/null || true; rc=1
else
    wait "$APP_PID" || rc=$?
fi
APP_PID=""
cat "$OUT/app-$BACKEND.log" >&2

fail() { log "FAIL ($BACKEND): $*"; exit 1; }
[ "$rc" = 0 ] || fail "ftarm-app exited with status $rc"
[ "$ok" = 1 ] || fail "the app never drew 20 frames"
drew=$(sed -n "s/.*ftarm-app: drew \([0-9]*\) frames with renderer wgpu:$BACKEND,.*/\1/p" "$OUT/app-$BACKEND.log" | tail -1)
[ -n "$drew" ] && [ "$drew" -ge "$FRAMES" ] || fail "no wgpu frames reported (${drew:-none} of $FRAMES)"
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
