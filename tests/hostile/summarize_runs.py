#!/usr/bin/python3
"""Per hostile run, from its recording: the largest slave joint velocity over 20 ms windows (as a
fraction of config/robots/titan.yaml's limits) and the largest slave EE speed over 20 ms windows,
the figures docs/safety.md gives for "now".

    /usr/bin/python3 tests/hostile/summarize_runs.py [RUNS_DIR]   (default build/tests/hostile/runs)

Run `ctest --test-dir build -L hostile` first.
"""
import os
import sys

HERE = os.path.dirname(os.path.realpath(__file__))
SOURCE_DIR = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(SOURCE_DIR, "tests", "integration"))
sys.path.insert(0, HERE)

os.environ.setdefault("TELEOP_BIN_DIR", os.path.join(SOURCE_DIR, "build", "bin"))
os.environ.setdefault("TELEOP_ITEST_DOMAIN", "0")
import hostile_judge as judge  # noqa: E402
import launch_harness as lh  # noqa: E402


def first(value):
    return value[0] if isinstance(value, tuple) else value


def main():
    if len(sys.argv) > 1 and sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0
    runs_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(SOURCE_DIR, "build", "tests", "hostile", "runs")
    if not os.path.isdir(runs_dir):
        print(f"summarize_runs: no folder {runs_dir} (run ctest -L hostile first)", file=sys.stderr)
        return 2
    limits = judge.velocity_limits_rad_s(os.path.join(SOURCE_DIR, "config", "robots", "titan.yaml"))
    print("| run | max joint velocity / limit (20 ms) | max EE speed (20 ms) |")
    print("|---|---|---|")
    for name in sorted(os.listdir(runs_dir)):
        folder = os.path.join(runs_dir, name)
        if not os.path.isfile(os.path.join(folder, "slave_joint_state.csv")):
            continue
        run = lh.LaunchRun(name, "config/scenarios/demo.yaml", 0)
        run.out_dir = folder
        try:
            ratio = first(judge.max_joint_velocity_ratio(run, limits))
            speed = first(judge.max_ee_speed(run))
            print(f"| {name} | {ratio:.3f} | {speed:.3f} m/s |")
        except Exception as e:  # a cut or empty recording: say so, go on
            print(f"| {name} | unreadable: {e} | |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
