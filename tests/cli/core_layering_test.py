"""docs/architecture.md's rule for the station cores (the mapper core, the master drivers, the
slave controller and its parts, the slave drivers): no DDS, no transport, no station runtime, no
message types; config types only in the files listed in CONFIG_DEBT, which issue 22 is to empty.
The list is a ratchet: a core file that starts including config fails, and so does a listed file
that no longer does (take it off the list). Usage: core_layering_test.py SOURCE_DIR"""
import glob
import os
import re
import sys

CORE_FILES = (["mapper/mapper_core.hpp", "mapper/mapper_core.cpp", "master_station/master_core.hpp",
               "master_station/master_driver.hpp"]
              + glob.glob("master_station/*_master_driver.*", root_dir=sys.argv[1])
              + [f for f in glob.glob("slave_station/*.*", root_dir=sys.argv[1])
                 # the shell: the station, and the driver picked from the deployment's words
                 if os.path.basename(f) not in ("main.cpp", "slave_station.cpp", "slave_station.hpp",
                                                 "slave_drivers.cpp", "slave_drivers.hpp", "CMakeLists.txt")])
FORBIDDEN = re.compile(r'#include\s*[<"](teleop/(transport|process|station|console|msg)/|fastdds/|fastrtps/)')
CONFIG = re.compile(r'#include\s*[<"]teleop/config/')
# Known debt (issue 22): these still take config types (the slave station's whole config, the
# scenario, ConfigError for a bad replay file, the deployment's bounds for the warnings).
CONFIG_DEBT = {
    "slave_station/slave_controller.hpp",
    "slave_station/breach_history.hpp",
    "slave_station/bound_warnings.hpp",
    "slave_station/bound_warnings.cpp",
    "master_station/sim_master_driver.hpp",
    "master_station/replay_master_driver.cpp",
}


def main():
    root = sys.argv[1]
    failures = []
    config_users = set()
    for rel in sorted(set(CORE_FILES)):
        with open(os.path.join(root, rel), encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                if FORBIDDEN.search(line):
                    failures.append(f"{rel}:{number}: a core includes {line.strip()}")
                if CONFIG.search(line):
                    config_users.add(rel)
    for rel in sorted(config_users - CONFIG_DEBT):
        failures.append(f"{rel}: a core file includes teleop/config (cores take their own params, not config types)")
    for rel in sorted(CONFIG_DEBT - config_users):
        failures.append(f"{rel}: no longer includes teleop/config: take it off CONFIG_DEBT")
    print(f"{len(set(CORE_FILES))} core files checked; {len(config_users)} still include config: "
          + ", ".join(sorted(config_users)))
    for failure in failures:
        print("FAIL: " + failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
