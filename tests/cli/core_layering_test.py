"""docs/architecture.md's rule for the station cores (the mapper core, the master drivers, the
slave controller and its parts, the slave drivers) and their params headers (<station>/include,
below config): no DDS, no transport, no station runtime, no message types, no config types (the
cores take their own params; the deployment's sections derive from them).
Usage: core_layering_test.py SOURCE_DIR"""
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
                                                 "slave_drivers.cpp", "slave_drivers.hpp", "bound_warnings.cpp",
                                                 "bound_warnings.hpp", "CMakeLists.txt")]
              + [f for station in ("master_station", "mapper", "slave_station")
                 for f in glob.glob(station + "/include/**/*.hpp", root_dir=sys.argv[1], recursive=True)])
FORBIDDEN = re.compile(r'#include\s*[<"](teleop/(transport|process|station|console|msg)/|fastdds/|fastrtps/)')
CONFIG = re.compile(r'#include\s*[<"]teleop/config/')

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
    for rel in sorted(config_users):
        failures.append(f"{rel}: a core file includes teleop/config (cores take their own params, not config types)")
    print(f"{len(set(CORE_FILES))} core files checked")
    for failure in failures:
        print("FAIL: " + failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
