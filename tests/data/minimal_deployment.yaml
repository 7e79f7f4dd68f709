# A deployment with only the required keys: every other key takes its declared default
# (tests/unit/parameter_table_test.cpp).
transport:
  domain_id: 80
  profiles_file: ../../config/dds/profiles.xml
  security: open
robots:
  master: ../../config/robots/wam.yaml
  slave: ../../config/robots/titan.yaml
master_station:
  constraints: ../../config/master/wam_constraints.yaml
mapper: {}
slave_station: {}
