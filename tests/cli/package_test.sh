#!/usr/bin/env bash
# The installable package (docs/packaging.md): `cmake --install` into a staging folder; the
# example driver (examples/example_arm_driver, C) built out of tree against it with
# find_package(teleop) and with pkg-config; the installed teleop-launch runs the demo with the
# installed stations, the installed built-in plugins, the installed config and the example driver
# behind the slave; `cpack -G DEB` makes the .deb, dpkg-deb lists what a user needs, lintian finds
# nothing but what docs/packaging.md explains.
#   package_test.sh BUILD_DIR SOURCE_DIR WORK_DIR DOMAIN_ID
set -euo pipefail
build=$1 source=$2 work=$3 domain=$4
rm -rf "$work"
mkdir -p "$work"
stage=$work/stage
fail() { echo "FAIL: $*" >&2; exit 1; }
# slave_followed RUN_DIR WHAT: the run ended ok, the slave moved (> 0.05 rad) and engaged, no fault.
slave_followed() {
  python3 - "$1" "$2" <<'PY'
import csv, json, sys
out, what = sys.argv[1], sys.argv[2]
run = json.load(open(f"{out}/run.json"))
assert run["result"] == "ok", run["result"]
rows = list(csv.DictReader(open(f"{out}/slave_joint_state.csv")))
q = [[float(r[f"q{j}"]) for j in range(1, 7)] for r in rows]
moved = max(abs(a - b) for row in q for a, b in zip(row, q[0]))
assert moved > 0.05, f"the slave moved {moved:.4f} rad at most"
states = {r["state"] for r in csv.DictReader(open(f"{out}/status.csv")) if r["station"] == "slave"}
assert "engaged" in states and "fault" not in states, states
print(f"the slave followed through {what}: {len(rows)} joint states, moved {moved:.3f} rad")
PY
}

echo "== cmake --install into $stage"
cmake --install "$build" --prefix "$stage" >"$work/install.log"
for f in bin/teleop-slave bin/teleop-launch bin/teleop-robot-sim lib/teleop/drivers/libteleop_slave_sim.so \
         lib/teleop/drivers/libteleop_slave_udp.so include/teleop/driver/driver_api.h lib/cmake/teleop/teleopConfig.cmake \
         lib/cmake/teleop/teleopConfigVersion.cmake lib/pkgconfig/teleop-driver.pc share/teleop/config/deployments/local_open.yaml; do
  [ -e "$stage/$f" ] || fail "the install has no $f"
done

echo "== the example driver, out of tree, with find_package(teleop)"
cmake -S "$source/examples/example_arm_driver" -B "$work/example" -DCMAKE_PREFIX_PATH="$stage" >"$work/example_configure.log"
cmake --build "$work/example" >"$work/example_build.log"
plugin=$work/example/libexample_arm.so
[ -f "$plugin" ] || fail "no $plugin"
nm -D --defined-only "$plugin" | grep -q " T teleop_driver_entry$" || fail "the example exports no teleop_driver_entry"
echo "== the example driver with pkg-config and cc"
flags=$(PKG_CONFIG_PATH="$stage/lib/pkgconfig" pkg-config --cflags teleop-driver)
cc -std=c11 -Wall -Wextra -Werror -fPIC -shared -fvisibility=hidden $flags \
   "$source/examples/example_arm_driver/example_arm_driver.c" -o "$work/libexample_arm_pc.so"

echo "== the installed launcher runs the demo with the example driver behind the slave"
cat >"$work/example_arm.yaml" <<YAML
base: $stage/share/teleop/config/deployments/local_open.yaml
slave_station:
  driver: plugin
  driver_plugin: $plugin
  driver_params:
    speed_fraction: 0.8
YAML
out=$work/run
if ! "$stage/bin/teleop-launch" --scenario "$stage/share/teleop/config/scenarios/demo.yaml" \
     --config "$work/example_arm.yaml" --out "$out" --domain-id "$domain" >"$work/launch.log" 2>&1; then
  tail -20 "$work/launch.log" >&2
  fail "the installed teleop-launch failed"
fi
grep -q "driver plugin example_arm ($plugin)" "$out/slave.log" || fail "the slave did not load the example driver"
slave_followed "$out" "the example driver" || fail "the slave did not follow the demo through the example driver"
# The installed stations found the installed built-in plugins (the master and mapper are unaffected;
# a slave on the sim driver shows the lookup).
timeout 5 "$stage/bin/teleop-slave" --config "$stage/share/teleop/config/deployments/local_open.yaml" \
  --domain-id "$domain" >"$work/slave_sim.log" 2>&1 || true
grep -q "driver plugin sim ($stage/lib/teleop/drivers/libteleop_slave_sim.so)" "$work/slave_sim.log" ||
  { cat "$work/slave_sim.log" >&2; fail "the installed slave did not load the installed sim plugin"; }

echo "== the example arm server, out of tree (config, wire, kinematics), behind the installed slave"
cmake -S "$source/examples/example_arm_server" -B "$work/server" -DCMAKE_PREFIX_PATH="$stage" >"$work/server_configure.log"
cmake --build "$work/server" >"$work/server_build.log" 2>&1 || { tail -20 "$work/server_build.log" >&2; fail "the example arm server does not build"; }
port=$((40000 + domain))
"$work/server/example_arm_server" "$stage/share/teleop/config/robots/titan.yaml" "$port" 60 >"$work/server.log" 2>&1 &
server_pid=$!
trap 'kill $server_pid 2>/dev/null || true' EXIT
cat >"$work/server_arm.yaml" <<YAML
base: $stage/share/teleop/config/deployments/local_open.yaml
slave_station:
  driver: plugin
  driver_plugin: teleop_slave_udp
  driver_params:
    robot: 127.0.0.1:$port
  driver_thread:
    rate_hz: 1000
  # This step checks the package (an out-of-tree server behind the installed slave), not timing:
  # a 50 ms stall of the build machine (seen on CI, the driver thread woke 42 ms late) must not
  # fault the run. The real-time bounds have their own tests (driver_thread_test, driver faults).
  driver_max_age_s: 0.25
YAML
if ! "$stage/bin/teleop-launch" --scenario "$stage/share/teleop/config/scenarios/demo.yaml" \
     --config "$work/server_arm.yaml" --out "$work/server_run" --domain-id "$domain" >"$work/server_launch.log" 2>&1; then
  tail -20 "$work/server_launch.log" >&2
  fail "the installed teleop-launch failed with the example arm server"
fi
kill $server_pid 2>/dev/null || true
wait $server_pid 2>/dev/null || true
trap - EXIT
grep -q "the driver runs on its own thread at 1000 Hz" "$work/server_run/slave.log" || fail "the slave's driver did not run on its own thread"
grep -q "example_arm_server: start, EE at" "$work/server.log" || fail "the example server printed no EE position"
grep -qE "example_arm_server: [1-9][0-9]* commands applied" "$work/server.log" || { cat "$work/server.log" >&2; fail "the example server applied no Command"; }
slave_followed "$work/server_run" "the example arm server" ||
  fail "the slave did not follow the demo through the example arm server"

echo "== the generated IDL types from the install (teleop::idl)"
mkdir -p "$work/idl_user"
cat >"$work/idl_user/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.16)
project(idl_user LANGUAGES CXX)
find_package(teleop 0.1 REQUIRED)
add_executable(idl_user idl_user.cpp)
target_link_libraries(idl_user PRIVATE teleop::idl)
CMAKE
cat >"$work/idl_user/idl_user.cpp" <<'CPP'
#include <cstdio>
#include "teleop/msg/JointState.h"
#include "teleop/msg/JointStatePubSubTypes.h"
int main() {
  teleop::msg::JointState state;
  state.station_id("lab");
  state.sequence_number(7);
  teleop::msg::JointStatePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  if (!type.serialize(&state, &payload)) return 1;
  teleop::msg::JointState back;
  if (!type.deserialize(&payload, &back) || back.sequence_number() != 7) return 1;
  std::printf("%s: %u bytes\n", type.getName(), payload.length);
  return 0;
}
CPP
cmake -S "$work/idl_user" -B "$work/idl_user/build" -DCMAKE_PREFIX_PATH="$stage" >"$work/idl_user.log" 2>&1 &&
  cmake --build "$work/idl_user/build" >>"$work/idl_user.log" 2>&1 || { tail -20 "$work/idl_user.log" >&2; fail "teleop::idl does not build from the install"; }
"$work/idl_user/build/idl_user" | grep -q "teleop::msg::JointState" || fail "the installed IDL types do not round-trip"

echo "== cpack -G DEB, dpkg-deb, lintian"
cpack --config "$build/CPackConfig.cmake" -B "$work/deb" >"$work/cpack.log" 2>&1 || { tail "$work/cpack.log" >&2; fail "cpack"; }
deb=$(ls "$work"/deb/teleop_*_amd64.deb)
dpkg-deb -c "$deb" | awk '{print $6}' >"$work/contents.txt"
for f in ./usr/bin/teleop-slave ./usr/bin/teleop-robot-sim ./usr/lib/teleop/drivers/libteleop_slave_sim.so \
         ./usr/include/teleop/driver/driver_api.h ./usr/lib/cmake/teleop/teleopConfig.cmake \
         ./usr/share/teleop/config/robots/titan.yaml ./usr/share/man/man1/teleop-slave.1.gz \
         ./usr/share/doc/teleop/copyright ./usr/share/doc/teleop/changelog.gz; do
  grep -qx "$f" "$work/contents.txt" || fail "the .deb has no $f"
done
if grep -E '^\./(usr/local|tmp|root|work)' "$work/contents.txt"; then fail "the .deb holds files outside /usr"; fi
dpkg-deb -f "$deb" Depends | grep -q libfastrtps || fail "the .deb does not depend on Fast DDS"
if ! command -v lintian >/dev/null; then
  echo "lintian not installed (deploy/install_deps.sh installs it): not run"
  exit 77
fi
lintian --no-tag-display-limit "$deb" >"$work/lintian.txt" 2>&1 || true
# Explained in docs/packaging.md: the .pc file is in /usr/lib/pkgconfig, beside the static
# libraries, which are not multiarch.
unexplained=$(grep -E '^[EW]: ' "$work/lintian.txt" | grep -v 'pkg-config-unavailable-for-cross-compilation' || true)
if [ -n "$unexplained" ]; then
  echo "$unexplained" >&2
  fail "lintian findings docs/packaging.md does not explain"
fi
echo "lintian: $(grep -cE '^[EWIN]: ' "$work/lintian.txt" || true) lines, none unexplained"
echo "package test passed"
