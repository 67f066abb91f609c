#!/usr/bin/env bash
# Builds the web app (web/build.sh) and serves dist/ on 127.0.0.1.
# Usage: web/serve.sh [PORT]   (default 8080; FTARM_NO_BUILD=1 skips the build)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PORT="${1:-${PORT:-8080}}"
[ "${FTARM_NO_BUILD:-0}" = 1 ] || "$ROOT/web/build.sh"
echo "ftarm web app: http://127.0.0.1:$PORT/"
exec python3 -m http.server "$PORT" --bind 127.0.0.1 --directory "$ROOT/dist"
