"""teleop-launch's run record (run.json in the run folder, docs/recordings.md), read by the tools
and tests that need to know what a run started and left: its processes, their exit codes, the
shared-memory files each station held, the number of starts. Nothing here is re-derived from
/proc or /dev/shm."""
import json
import os

STATIONS = ("master", "mapper", "slave")


class RunRecord:
    def __init__(self, data):
        self.data = data

    @classmethod
    def load(cls, run_dir):
        """The record of a run folder; an empty record (no processes, no files) when teleop-launch
        wrote none (it refused its arguments or files before starting anything)."""
        try:
            with open(os.path.join(run_dir, "run.json")) as f:
                return cls(json.load(f))
        except FileNotFoundError:
            return cls({})

    @property
    def exists(self):
        return bool(self.data)

    @property
    def result(self):
        return self.data.get("result")

    @property
    def start_attempts(self):
        return int(self.data.get("start_attempts", 1))

    @property
    def exit_codes(self):
        return dict(self.data.get("exit_codes", {}))

    @property
    def launcher_pid(self):
        return self.data.get("launcher_pid")

    def processes(self, names=None):
        """[{"name", "pid", "start", "exit_code"}] of every station and run: command started, in
        start order (restarts and every start attempt included); only those named, if given."""
        return [p for p in self.data.get("processes", []) if names is None or p["name"] in names]

    def pids(self, names=None):
        return {p["pid"] for p in self.processes(names)}

    def station_pids(self):
        """{station: {pid, ...}} for master, mapper and slave (empty sets when none started)."""
        return {s: self.pids([s]) for s in STATIONS}

    def shm_files(self, names=None):
        """The /dev/shm files the named stations (or "launcher"; all when None) were seen to hold."""
        files = self.data.get("shm_files", {})
        return set().union(*(set(v) for k, v in files.items() if names is None or k in names))

    @property
    def shm_left(self):
        """The run's files still in /dev/shm after teleop-launch's clean-up (None: it did not get
        that far, e.g. killed)."""
        left = self.data.get("shm_left")
        return None if left is None else set(left)
