#!/usr/bin/env bash
# The headless core's dependency contract (ARCHITECTURE.md): `ftarm`'s direct normal
# dependencies are exactly nalgebra, serde, serde_json, serde_path_to_error, roxmltree (URDF), rand, sha2 (the partial files' hash), mcap + cdr-encoding + byteorder (ROS 2 bags) and rayon (native only), and
# nothing of egui, eframe, wgpu, winit, clap or indicatif is anywhere in its tree.
set -euo pipefail
cd "$(dirname "$0")/.."

direct=$(cargo tree -p ftarm -e normal --depth 1 --prefix none --format '{p}' \
    | awk 'NR > 1 { print $1 }' | sort -u | tr '\n' ' ')
expected="byteorder cdr-encoding mcap nalgebra rand rayon roxmltree serde serde_json serde_path_to_error sha2 "
if [ "$direct" != "$expected" ]; then
    echo "error: the core crate ftarm depends directly on: $direct(expected: $expected)" >&2
    exit 1
fi
wasm_direct=$(cargo tree -p ftarm -e normal --depth 1 --prefix none --format '{p}' \
    --target wasm32-unknown-unknown | awk 'NR > 1 { print $1 }' | sort -u | tr '\n' ' ')
if [ "$wasm_direct" != "byteorder cdr-encoding mcap nalgebra rand roxmltree serde serde_json serde_path_to_error sha2 " ]; then
    echo "error: for wasm32 the core crate depends directly on: $wasm_direct" >&2
    exit 1
fi
if ui=$(cargo tree -p ftarm -e normal --prefix none --format '{p}' \
    | grep -E '^(egui|eframe|epaint|wgpu|winit|clap|indicatif|resvg|rfd|glam) ' | sort -u) \
    && [ -n "$ui" ]; then
    echo "error: the core crate pulls in front-end crates:" >&2
    echo "$ui" >&2
    exit 1
fi
echo "ftarm (core) depends on: $direct(wasm32: $wasm_direct)"
