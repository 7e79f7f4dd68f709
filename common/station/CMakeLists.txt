# What every station process shares: message <-> Eigen conversions, input stream guards,
# shutdown signals, fixed-rate loops, logging set-up.
find_package(spdlog REQUIRED)
file(GLOB station_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(teleop_station ${station_sources})
add_library(teleop::station ALIAS teleop_station)
target_include_directories(teleop_station PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_station PUBLIC teleop::transport teleop::config teleop::kinematics teleop::driver spdlog::spdlog
                                            CLI11::CLI11)
