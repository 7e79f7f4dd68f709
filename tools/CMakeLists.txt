# Command-line tools over the libraries.

# The URDF of a robot file's D-H chain: what teleop-kin urdf writes and the ROS 2 mirror's TF.
add_library(teleop_urdf STATIC urdf/urdf_tree.cpp urdf/urdf_writer.cpp)
target_include_directories(teleop_urdf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/urdf)
target_link_libraries(teleop_urdf PUBLIC teleop::config Eigen3::Eigen)

add_executable(teleop-kin teleop_kin/main.cpp teleop_kin/number_list.cpp)
target_link_libraries(teleop-kin PRIVATE teleop::config teleop::ik teleop_urdf CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(teleopctl teleopctl/main.cpp teleopctl/console_group.cpp)
target_link_libraries(teleopctl PRIVATE teleop::console CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(teleop-launch teleop_launch/main.cpp teleop_launch/launcher.cpp teleop_launch/child_process.cpp teleop_launch/recorder.cpp
                             teleop_launch/run_event.cpp teleop_launch/shm_cleanup.cpp)
target_link_libraries(teleop-launch PRIVATE teleop::console CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(teleop-launch PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The launcher starts the stations from its own folder: build them with it.
add_dependencies(teleop-launch teleop-master teleop-mapper teleop-slave teleop-robot-sim)

# teleop-shm-clean: the launcher's shared-memory clean-up for scripts that start DDS processes
# themselves (bench/latency/run_latency.sh).
add_executable(teleop-shm-clean teleop_launch/shm_clean_main.cpp teleop_launch/shm_cleanup.cpp)
target_link_libraries(teleop-shm-clean PRIVATE CLI11::CLI11)

# teleop-report: the Python analysis of a run folder, wrapped as build/bin/teleop-report.
configure_file(report/teleop-report.in ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/teleop-report
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE
               @ONLY)

# teleop-hostile: a foreign DDS participant for the hostile-input tests (tests/hostile/). It
# links Fast DDS, the generated types and the config loaders, not the project's publishers.
add_executable(teleop-hostile teleop_hostile/main.cpp teleop_hostile/hostile_participant.cpp teleop_hostile/attacks.cpp)
target_link_libraries(teleop-hostile PRIVATE teleop::station CLI11::CLI11)
target_compile_definitions(teleop-hostile PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_subdirectory(teleop_view)
add_subdirectory(teleop_mcap)

# teleop-params: docs/parameters.md from the one declaration of every config key.
add_executable(teleop-params teleop_params/main.cpp)
target_link_libraries(teleop-params PRIVATE teleop::config CLI11::CLI11 nlohmann_json::nlohmann_json)

# teleop-robot-sim: the robot side of an arm behind a wire (docs/drivers.md "The wire").
add_executable(teleop-robot-sim teleop_robot_sim/main.cpp teleop_robot_sim/wire_impairment.cpp
                                teleop_kin/number_list.cpp)
target_link_libraries(teleop-robot-sim PRIVATE teleop::config teleop_sim_arms teleop::master_core teleop::driver_wire CLI11::CLI11)

# teleop-driver-jitter: the driver thread's wake-up lateness (bench/driver_jitter/run.sh).
add_executable(teleop-driver-jitter teleop_driver_jitter/main.cpp)
target_link_libraries(teleop-driver-jitter PRIVATE teleop::station CLI11::CLI11 nlohmann_json::nlohmann_json)
add_dependencies(teleop-driver-jitter teleop_slave_kinematic)

# teleop-ros2-mirror: the system in ROS 2 naming on a domain of its own (docs/ros2.md).
# The conversion to ROS 2 messages is its own library: no DDS, unit-tested (ros2_conversion_test).
add_library(teleop_ros2_conversion STATIC teleop_ros2_mirror/ros2_conversion.cpp)
target_include_directories(teleop_ros2_conversion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/teleop_ros2_mirror)
target_link_libraries(teleop_ros2_conversion PUBLIC teleop::console teleop_urdf teleop_ros2_idl)
add_executable(teleop-ros2-mirror teleop_ros2_mirror/main.cpp teleop_ros2_mirror/ros2_mirror.cpp
                                  teleop_ros2_mirror/ros2_domain.cpp)
target_link_libraries(teleop-ros2-mirror PRIVATE teleop_ros2_conversion CLI11::CLI11)
