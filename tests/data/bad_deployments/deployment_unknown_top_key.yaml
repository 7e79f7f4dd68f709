# expect: key 'mapper_placement': unknown key (expected one of: description, transport, robots, master_station, mapper, slave_station, ros2_mirror, force_feedback)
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
mapper_placement: slave
