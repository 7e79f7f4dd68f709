name: estop_bench_hold
description: "the master holds still for 60 s (bench/estop: e-stop and reset rounds while every station runs)"
seed_reference: "-"
time_step_s: 0.01
start_delay_s: 0.5
settle_s: 1.0
trajectory:
  - {velocity_m_s: [0.0, 0.0, 0.0], duration_s: 60.0}
constraint: jvlc
