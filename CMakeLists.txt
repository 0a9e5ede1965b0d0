# The ROS 2 package `flexdyn` (colcon build in a workspace that contains
# this repository): the message package (msg/*.msg through rosidl) and the
# simulator, a Rust binary that cargo builds here, installed where ros2 run
# and launch_ros look for it.
#
# Installs:
#   lib/flexdyn/flexdyn                     the node (ros2 run flexdyn flexdyn run SCENE)
#   lib/flexdyn/*.py                        the user scripts of launch_scripts/
#   share/flexdyn/launch/*.launch.py        ros2 launch flexdyn flexdyn.launch.py
#   share/flexdyn/config/                   scenes, robots, DDS profiles, Foxglove layout
#   share/flexdyn/package.xml, the ament index marker, and the messages
#
# Options (colcon build --cmake-args -DNAME=VALUE):
#   FLEXDYN_BUILD_MESSAGES   ON: generate flexdyn/msg/* (needs rosidl_default_generators,
#                            std_msgs, geometry_msgs); OFF: the node and files only
#   FLEXDYN_CARGO_PROFILE    cargo profile of the binary (release; dev for a quick build)
#   FLEXDYN_CARGO_TARGET_DIR cargo's target directory (default: inside the build
#                            space; point it at the repository's target/ to reuse a build)
cmake_minimum_required(VERSION 3.8)
project(flexdyn NONE)

option(FLEXDYN_BUILD_MESSAGES "Generate the flexdyn message interfaces" ON)
set(FLEXDYN_CARGO_PROFILE "release" CACHE STRING "cargo profile of the flexdyn binary")
set(FLEXDYN_CARGO_TARGET_DIR "${CMAKE_CURRENT_BINARY_DIR}/cargo" CACHE PATH
  "cargo target directory of the flexdyn binary")

find_package(ament_cmake REQUIRED)
find_program(CARGO cargo HINTS "$ENV{CARGO_HOME}/bin" "$ENV{HOME}/.cargo/bin")
if(NOT CARGO)
  message(FATAL_ERROR "flexdyn: cargo not found: install Rust (https://rustup.rs or the distribution's cargo package)")
endif()

if(FLEXDYN_BUILD_MESSAGES)
  enable_language(C CXX)
  find_package(rosidl_default_generators REQUIRED)
  find_package(std_msgs REQUIRED)
  find_package(geometry_msgs REQUIRED)
  rosidl_generate_interfaces(${PROJECT_NAME}
    "msg/Deformation.msg"
    "msg/Deformations.msg"
    "msg/ConstraintResiduals.msg"
    "msg/SimulationStatus.msg"
    DEPENDENCIES std_msgs geometry_msgs
  )
  ament_export_dependencies(rosidl_default_runtime)
endif()

# cargo decides what is out of date, so the target runs on every build.
# Profile `dev` writes to target/debug, every other profile to target/<profile>.
if(FLEXDYN_CARGO_PROFILE STREQUAL "dev")
  set(cargo_out_dir "debug")
else()
  set(cargo_out_dir "${FLEXDYN_CARGO_PROFILE}")
endif()
set(flexdyn_binary "${FLEXDYN_CARGO_TARGET_DIR}/${cargo_out_dir}/flexdyn")
add_custom_target(flexdyn_binary ALL
  COMMAND "${CMAKE_COMMAND}" -E env "CARGO_TARGET_DIR=${FLEXDYN_CARGO_TARGET_DIR}"
    "${CARGO}" build --locked --profile "${FLEXDYN_CARGO_PROFILE}" --bin flexdyn
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
  BYPRODUCTS "${flexdyn_binary}"
  COMMENT "cargo build --profile ${FLEXDYN_CARGO_PROFILE} --bin flexdyn"
  USES_TERMINAL
  VERBATIM)

install(PROGRAMS "${flexdyn_binary}" DESTINATION lib/${PROJECT_NAME})
install(PROGRAMS
  launch_scripts/check_node.py
  launch_scripts/set_realtime_factor.py
  launch_scripts/watch_residuals.py
  launch_scripts/plot_recording.py
  launch_scripts/foxglove_layout.py
  DESTINATION lib/${PROJECT_NAME})
install(FILES
  launch_scripts/flexdyn_peer.py
  launch_scripts/flexdyn_cyclone.py
  launch_scripts/flexdyn_params.py
  launch_scripts/flexdyn_rclpy.py
  DESTINATION lib/${PROJECT_NAME})
install(DIRECTORY launch_scripts/
  DESTINATION share/${PROJECT_NAME}/launch
  FILES_MATCHING PATTERN "*.launch.py")
install(DIRECTORY config/ DESTINATION share/${PROJECT_NAME}/config)

ament_package()
