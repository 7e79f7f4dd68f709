"""Whether a run was quiet: the master's scenario clock kept up with the wall clock.

The sim master advances its scenario by one time step per published sample (seq), at its rate in
real time. A master that was descheduled (a loaded machine) publishes late and its rate loop does
not burst to catch up, so from then on the scenario runs behind the wall clock: the recording's
events (a constraint's activation, the EE path) are then at other wall times than the scenario
says, and a figure of that run is not the scenario's. A run is stalled when, between the engage
and the end, the wall time exceeds the samples' scenario time by more than `max_drift_s`, or one
gap between two master samples exceeds `max_gap_steps` time steps.
"""
from dataclasses import dataclass

from .csv_table import INT, read_table

# ASSUMPTION: 5 steps (50 ms at the seed's 10 ms): far above the jitter of a quiet run (a few ms),
# far below the 0.3 s of the stall that drew a wrong figure (issue 25).
DEFAULT_MAX_GAP_STEPS = 5
DEFAULT_MAX_DRIFT_S = 0.05


@dataclass
class MasterClock:
    samples: int
    drift_s: float      # wall span - scenario span of the samples within [engage, end]
    max_gap_s: float    # largest wall time between two consecutive master samples
    time_step_s: float

    def stalled(self, max_drift_s=DEFAULT_MAX_DRIFT_S, max_gap_steps=DEFAULT_MAX_GAP_STEPS):
        return self.drift_s > max_drift_s or self.max_gap_s > max_gap_steps * self.time_step_s

    def describe(self):
        return (f"the master's scenario fell {self.drift_s * 1e3:.0f} ms behind the wall clock over "
                f"{self.samples} samples, largest gap {self.max_gap_s * 1e3:.0f} ms "
                f"({self.max_gap_s / self.time_step_s:.1f} steps of {self.time_step_s * 1e3:.0f} ms)")


def master_clock(master_csv, time_step_s, engage_ns, end_ns):
    """MasterClock of master_joint_state.csv between engage_ns and end_ns (wall clock, ns)."""
    table = read_table(master_csv, {"t_ns": INT, "seq": INT}, partial_last_row_ok=True)
    rows = sorted((t, s) for t, s in zip(table["t_ns"], table["seq"]) if engage_ns <= t <= end_ns)
    if len(rows) < 2:
        return MasterClock(len(rows), 0.0, 0.0, time_step_s)
    wall_s = (rows[-1][0] - rows[0][0]) * 1e-9
    scenario_s = (rows[-1][1] - rows[0][1]) * time_step_s
    gaps = [(b[0] - a[0]) * 1e-9 for a, b in zip(rows, rows[1:])]
    return MasterClock(len(rows), wall_s - scenario_s, max(gaps), time_step_s)
