# Command-line tools over the libraries.
add_executable(teleop-kin teleop_kin/main.cpp teleop_kin/number_list.cpp)
target_link_libraries(teleop-kin PRIVATE teleop::config teleop::ik CLI11::CLI11 nlohmann_json::nlohmann_json)
