# A short run for the viewer's tests (tests/viewer/): the demo's box path cut to two sides, under
# JVLC, so the committed recording (tests/data/recordings/viewer_short) stays a few seconds long.
name: viewer_short
description: two sides of the demo's box path under JVLC, for the viewer's tests
seed_reference: "chapter 6 (JVLC master, DLS slave), shortened"
time_step_s: 0.01
start_delay_s: 0.3
settle_s: 0.4
trajectory:
  - {velocity_m_s: [0.05, 0.0, 0.0], duration_s: 1.2}
  - {velocity_m_s: [0.0, 0.0, 0.04], duration_s: 1.2}
constraint: jvlc
