"""Fast DDS shared-memory files in /dev/shm, Python side. Which file belongs to which station of a
teleop-launch run is not derived here: teleop-launch records it in run.json (shm_files,
shm_left; its naming rule is tools/teleop_launch/shm_cleanup.cpp). This module lists the files,
tells which are in use, and gives what a process outside such a run holds (held_by)."""
import os
import re

# A port segment fastrtps_port<N> goes with its lock file <segment>_el and its named mutex
# sem.<segment>_mutex (the lock file is not mapped, so held_by adds it).
PORT_SEGMENT = re.compile(r"^fastrtps_port\d+$")

SHM_DIR = "/dev/shm"
PREFIXES = ("fastrtps_", "sem.fastrtps_", "fast_datasharing_", "sem.fast_datasharing_")


def names():
    """The Fast DDS files in /dev/shm now."""
    try:
        return {n for n in os.listdir(SHM_DIR) if n.startswith(PREFIXES)}
    except FileNotFoundError:
        return set()


def mapped_by(pid):
    """Names of the /dev/shm files the process maps now (empty when it is gone)."""
    mapped = set()
    try:
        with open(f"/proc/{pid}/maps") as f:
            for line in f:
                path = line.rstrip("\n").split(" ", 5)[-1].strip()
                if path.startswith(SHM_DIR + "/"):
                    mapped.add(path[len(SHM_DIR) + 1:].replace(" (deleted)", ""))
    except OSError:
        pass
    return mapped


def held_by(pid):
    """The Fast DDS files a process maps now, with each mapped port segment's lock file and mutex."""
    files = {n for n in mapped_by(pid) if n.startswith(PREFIXES)}
    for name in list(files):
        if PORT_SEGMENT.match(name):
            files |= {name + "_el", f"sem.{name}_mutex"}
    return files


def in_use():
    """Every /dev/shm file some live process maps."""
    used = set()
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            used |= mapped_by(entry)
    return used


def remove_unused(candidates):
    """Removes those of `candidates` (names) that exist and no live process maps; returns the
    names removed."""
    used = in_use()
    removed = []
    for name in sorted(set(candidates) - used):
        try:
            os.remove(os.path.join(SHM_DIR, name))
            removed.append(name)
        except OSError:
            pass
    return removed
