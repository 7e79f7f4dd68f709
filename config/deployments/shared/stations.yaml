# The station sections every deployment of config/deployments/ starts from (`base:`): robots,
# rates, mapping, safety limits and drivers. A deployment file adds its transport section and
# changes only what differs, key by key (docs/parameters.md, "Files built on a base"). Paths are
# relative to this file.

robots:
  master: ../../robots/wam.yaml
  slave: ../../robots/titan.yaml

master_station:
  rate_hz: 100                       # the seed's 10 ms time step
  driver: sim                        # sim: autonomous mode of chapter 6 | replay: a recorded CSV
  constraints: ../../master/wam_constraints.yaml
  status_rate_hz: 10

mapper:
  scale_translation: 1.0             # C of eq 4.3 (the seed uses 1)
  scale_rotation: 1.0
  index_rpy_deg: [0, 0, 0]           # ASSUMPTION: master base axes aligned with the slave base axes
  master_timeout_s: 0.25             # ASSUMPTION: master stalls of >100 ms were seen under load
  max_sample_age_s: 0.25             # ASSUMPTION: master/slave samples older at arrival are stale (as the slave's max_command_age_s)
  status_rate_hz: 10

slave_station:
  rate_hz: 100
  ik:
    method: dls                      # eq 4.11, iterated per cycle
    # The seed's 3.5 (chapter 6.2, used by the titan_dls_* scenarios) damps every direction of
    # the Titan's Jacobian: ~93 iterations and 540 us per cycle, 28 % of cycles short of the
    # tolerance (docs/benchmarks.md). 0.05 m converges in one iteration (7 us) and still bounds
    # the step near singularities; ASSUMPTION chosen for the default deployment.
    damping: 0.05
    max_iterations: 100
  command_timeout_s: 0.25            # ASSUMPTION: 25 missed master samples, then hold (0.1 s held spuriously under load on 2 cores)
  max_command_age_s: 0.25            # ASSUMPTION: older commands are stale
  max_resume_jump_m: 0.005           # ASSUMPTION: after a hold, refuse targets farther than 5 mm
  driver: sim
  time_constant_s: 0.03              # ASSUMPTION: hydraulic joint servo lag
  status_rate_hz: 10
  # The slave's own faults (docs/safety.md, rules 16-17), latched until an operator RESET:
  max_joint_divergence_rad: 0.05     # ASSUMPTION: a measured joint this far from its set-point (8 cm at 1.7 m reach; the sim arm lags <= 0.03 rad)
  divergence_fault_s: 0.25           # ASSUMPTION: ... for this long (a knock or a late cycle passes)
  breach_fault_count: 3              # ASSUMPTION: this many unsafe commands (too fast, outside, tracking) ...
  breach_fault_window_s: 10          # ASSUMPTION: ... within this window: the sender is wrong, not glitching
