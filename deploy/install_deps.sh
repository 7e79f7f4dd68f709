#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs, only those that are missing. Idempotent.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libeigen3-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libspdlog-dev nlohmann-json3-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  liborocos-kdl-dev python3-matplotlib iproute2
  faketime clang-14 libclang-rt-14-dev
  libboost-dev nodejs chromium
  openssl tzdata  # make_pki.sh; the time-zone tests (security_timezones)
  python3-yaml liburdfdom-tools  # tests reading config files; check_urdf (teleop_kin_urdf)
  dpkg-dev lintian file help2man  # the .deb package, its man pages and checks (package_install test)
  cyclonedds-dev cyclonedds-tools  # a second DDS: the ROS 2 mirror's interop test (tests/ros2)
  e2fsprogs util-linux mount  # mkfs.ext4, losetup, fsfreeze: the frozen state disk (integration_estop_frozen_state_disk)
)
# teleop-view's page is bundled with npm (tools/teleop_view/web, npm ci from its lock file).
# Debian's npm package; a nodejs from elsewhere (NodeSource) brings its own npm and conflicts with it.
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "[deps] all ${#packages[@]} packages present"
  exit 0
fi

echo "[deps] installing: ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "[deps] need root (or sudo) to install packages" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
