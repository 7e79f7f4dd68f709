# expect: key 'trajectory': has 0 elements (expected between 1 and 100 elements)
name: bad_scenario
description: a scenario with one defect (see the first line)
seed_reference: "none"
time_step_s: 0.01
start_delay_s: 0.5
settle_s: 1.0
trajectory: []
constraint: jvlc
