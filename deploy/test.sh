#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test. Idempotent.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/deploy/install_deps.sh"
"$root/deploy/build.sh"
ctest --test-dir "$root/build" --output-on-failure -j 2 --timeout 300
