#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/deploy/install_deps.sh"
"$root/deploy/build.sh"
"$root/deploy/kinematics_demo.sh"
