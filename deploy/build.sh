#!/usr/bin/env bash
# Configures and builds the project into build/ (executables in build/bin/). Idempotent.
# Usage: deploy/build.sh [Release|RelWithDebInfo|Debug]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build_type="${1:-RelWithDebInfo}"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE="$build_type" >/dev/null
cmake --build "$root/build" -j "$jobs"
