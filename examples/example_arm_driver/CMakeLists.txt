# An example slave driver plugin built outside the project's tree, against the installed package:
#   cmake -S examples/example_arm_driver -B /tmp/example -DCMAKE_PREFIX_PATH=<teleop install prefix>
#   cmake --build /tmp/example     # -> libexample_arm.so; name it in a deployment (docs/drivers.md)
cmake_minimum_required(VERSION 3.16)
project(example_arm_driver LANGUAGES C)

find_package(teleop 0.1 REQUIRED)

add_library(example_arm MODULE example_arm_driver.c)
target_link_libraries(example_arm PRIVATE teleop::driver_sdk)
set_target_properties(example_arm PROPERTIES C_STANDARD 11 C_VISIBILITY_PRESET hidden)
target_compile_options(example_arm PRIVATE -Wall -Wextra)
