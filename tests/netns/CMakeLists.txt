# Tests over Linux network namespaces (deploy/netns/run.sh): the stations on separate "hosts"
# connected by veth links, UDPv4 only. Each test needs root and `ip netns`; without them it
# exits 77 and ctest reports it as skipped. They run one at a time (RUN_SERIAL): each run keeps
# three 100 Hz stations busy, and the latency checks should not measure a neighbour's load.
set(netns_driver ${CMAKE_CURRENT_SOURCE_DIR}/netns_run_test.sh)
set(netns_bin $<TARGET_FILE_DIR:teleop-launch>)
set(netns_out ${CMAKE_CURRENT_BINARY_DIR}/runs)
set(netns_scenario ${PROJECT_SOURCE_DIR}/config/scenarios/titan_dls_plus_z.yaml)

function(add_netns_test name)
  add_test(NAME ${name} COMMAND ${netns_driver} ${PROJECT_SOURCE_DIR} ${netns_bin} ${netns_out}/${name} ${ARGN})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 200 LABELS netns)
endfunction()

# No impairment, both placements of the mapper. Bounds: tests/netns/check_run.py defaults
# (slave tracking <= 4 mm, lag-free mapping error <= 2 mm; docs/deployment.md "Tests").
add_netns_test(netns_mapper_on_master --scenario ${netns_scenario} --placement master)
add_netns_test(netns_mapper_on_slave --scenario ${netns_scenario} --placement slave)
# Other discovery set-ups (config/dds/unicast_peers.xml, discovery_server_client.xml).
add_netns_test(netns_unicast_discovery --scenario ${netns_scenario} --placement master --discovery unicast)
add_netns_test(netns_discovery_server --scenario ${netns_scenario} --placement slave --discovery server)
# 50 ms one-way delay, +-10 ms jitter, 5 % loss on the master-host <-> slave-host link (netem
# when the kernel has it, else the transport's built-in impairment).
foreach(placement master slave)
  add_netns_test(netns_impaired_mapper_on_${placement} --scenario ${netns_scenario} --placement ${placement}
                 --delay-ms 50 --jitter-ms 10 --loss-pct 5
                 -- --delay-ms 50 --jitter-ms 10 --max-slave-error-m 0.005)
endforeach()
# Mapper killed 1.0 s after the engage and started again at 1.5 s: the slave must apply the restarted
# mapper's commands within 4 s of its start and more than 50 of them in the 5 s left (usually it is
# back within 1 s; DDS Security's matching now and then takes 2-4 s, docs/restart_recovery.md).
# The console's recording of the new mapper is reported, not required (check_run.py --restart).
add_netns_test(netns_mapper_restart --scenario ${netns_scenario} --placement master
               --kill-mapper-at 1.0 --restart-mapper-at 1.5 -- --restart)

# DDS Security across hosts: an uncredentialed participant on the console host writes every topic
# and reads every topic during a secured run; it matches nothing, reads nothing, and the run
# tracks as without it.
add_netns_test(netns_intruder --scenario ${netns_scenario} --placement master
               --intruder $<TARGET_FILE:security_probe> -- --intruder)

add_test(NAME netns_run_sh_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_sh_cli_test.sh ${PROJECT_SOURCE_DIR} ${netns_bin} ${netns_out}/cli)
set_tests_properties(netns_run_sh_cli PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 200 LABELS netns)

# The latency benchmark's raw chain across the same namespaces (bench/latency/netns_baseline.py).
add_test(NAME netns_latency_baseline
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_baseline_test.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:teleop_dds_pingpong> ${netns_out}/latency_baseline)
set_tests_properties(netns_latency_baseline PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 120 LABELS netns)

# The profile files of config/dds keep the endpoint QoS of profiles.xml.
add_test(NAME netns_dds_profiles COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dds_profiles_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(netns_dds_profiles PROPERTIES LABELS netns)

# An open deployment stays on its host (docs/security.md, "Open deployments"): the shipped
# local_open.yaml on one namespace, an uncredentialed participant on another (a LAN host) that
# writes every topic and reads every topic: it matches nothing, reads nothing, nothing engages.
add_test(NAME netns_open_scope
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/open_scope_test.py ${netns_bin}
                 $<TARGET_FILE:security_probe> ${netns_out}/open_scope --domain-id 176)
set_tests_properties(netns_open_scope PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 200 LABELS netns)
