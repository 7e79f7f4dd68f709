# expect: setpoint_max_age_s is shorter than two of the station's cycles (rate_hz 100
description: a deployment with one defect (see the first line)

transport:
  domain_id: 42
  profiles_file: ../../../config/dds/profiles.xml
  participant_profile: teleop_participant
  topic_prefix: teleop

robots:
  master: ../../../config/robots/wam.yaml
  slave: ../../../config/robots/titan.yaml

master_station:
  rate_hz: 100
  driver: sim
  constraints: ../../../config/master/wam_constraints.yaml

mapper:
  scale_translation: 1.0
  scale_rotation: 1.0
  index_rpy_deg: [0, 0, 0]
  master_timeout_s: 0.1

slave_station:
  rate_hz: 100
  ik:
    method: dls
    damping: 3.5
  command_timeout_s: 0.25
  max_resume_jump_m: 0.005
  driver: sim
  driver_thread:
    rate_hz: 1000
    setpoint_max_age_s: 0.015
