cmake_minimum_required(VERSION 3.16)
project(pioneer_tracking)

# C++17, no compiler extensions. Release unless told otherwise: the closed-loop tests and the
# benchmarks simulate many minutes of robot time.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# ROS is used by the nodes only (src/ros); the core and the io library never see these.
find_package(catkin REQUIRED COMPONENTS
  diagnostic_updater
  dynamic_reconfigure
  geometry_msgs
  message_generation
  nav_msgs
  nodelet
  pluginlib
  rosbag
  roscpp
  rosgraph_msgs
  sensor_msgs
  std_msgs
  std_srvs
  tf2
  tf2_ros
  visualization_msgs
)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
# The NMPC baseline's solver (Debian's coinor-libipopt-dev): linked by the core, not ROS.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_message_files(FILES CollisionEvent.msg TrackerStatus.msg)
add_service_files(FILES SetPose.srv)
generate_messages(DEPENDENCIES geometry_msgs std_msgs)
# Live tuning: generated from the core's tables (tracker_node --print-cfg; a test keeps them current).
generate_dynamic_reconfigure_options(cfg/Controller.cfg cfg/Safety.cfg cfg/Avoidance.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_sim ${PROJECT_NAME}_io
  CATKIN_DEPENDS diagnostic_updater dynamic_reconfigure geometry_msgs message_runtime nav_msgs nodelet pluginlib rosbag roscpp
                 rosgraph_msgs sensor_msgs std_msgs std_srvs tf2 tf2_ros visualization_msgs
  DEPENDS EIGEN3 YAML_CPP urdfdom
)

# Warnings are errors on the project's own code only (not on Eigen, gtest or ROS headers, which
# come in as SYSTEM include directories).
function(strict_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Werror)
endfunction()

###########################################################################
# The ROS-free core: Eigen and the standard library only. Nothing ROS is on its include path;
# test check-core_ros_free proves no ROS header is reachable from it (Debian installs ROS headers
# in /usr/include, so the include path alone would not stop one).
add_library(${PROJECT_NAME}_core
  src/core/baselines.cpp
  src/core/calibration.cpp
  src/core/controller.cpp
  src/core/dynamic_model.cpp
  src/core/footprint_guard.cpp
  src/core/force_field.cpp
  src/core/geometry.cpp
  src/core/identification.cpp
  src/core/input_pairing.cpp
  src/core/local_planners.cpp
  src/core/nmpc.cpp
  src/core/obstacle_tracking.cpp
  src/core/obstacles.cpp
  src/core/parameters.cpp
  src/core/scan_obstacles.cpp
  src/core/tracker.cpp
  src/core/trajectory.cpp
  src/core/types.cpp
  src/core/validators.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(${PROJECT_NAME}_core PUBLIC Eigen3::Eigen PRIVATE PkgConfig::IPOPT)
strict_warnings(${PROJECT_NAME}_core)

# The simulator (src/sim, include/pioneer_tracking/sim): the robot, the world, the laser, the
# closed loop and the scenario. ROS-free too (the same check), on top of the core; the core never
# includes it.
add_library(${PROJECT_NAME}_sim
  src/sim/closed_loop.cpp
  src/sim/laser.cpp
  src/sim/metrics.cpp
  src/sim/profile.cpp
  src/sim/scenario.cpp
  src/sim/sim_robot.cpp
  src/sim/simulator.cpp
  src/sim/world.cpp
)
target_include_directories(${PROJECT_NAME}_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(${PROJECT_NAME}_sim PUBLIC ${PROJECT_NAME}_core)
strict_warnings(${PROJECT_NAME}_sim)

# The scenario format (yaml-cpp) and the run outputs: ROS-free too, but not the core (which is
# Eigen + std only).
add_library(${PROJECT_NAME}_io
  src/io/calibration_file.cpp
  src/io/robot_description.cpp
  src/io/run_output.cpp
  src/io/scenario_loader.cpp
  src/io/scenario_overrides.cpp
  src/io/scenario_parser.cpp
  src/io/scenario_sections.cpp
  src/io/scenario_world.cpp
)
target_include_directories(${PROJECT_NAME}_io SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_io PUBLIC ${PROJECT_NAME}_sim yaml-cpp ${urdfdom_LIBRARIES})
strict_warnings(${PROJECT_NAME}_io)

# The headless runner: a scenario file in, log.csv and summary.json out.
add_executable(${PROJECT_NAME}_run src/tools/run.cpp)
target_link_libraries(${PROJECT_NAME}_run ${PROJECT_NAME}_io)
strict_warnings(${PROJECT_NAME}_run)
add_executable(${PROJECT_NAME}_identify src/tools/identify.cpp)
target_link_libraries(${PROJECT_NAME}_identify ${PROJECT_NAME}_io)
strict_warnings(${PROJECT_NAME}_identify)


###########################################################################
# The ROS nodes: thin shells around the core (message conversions in src/ros/conversions.cpp).
add_library(${PROJECT_NAME}_ros
  src/ros/conversions.cpp
  src/ros/reconfigure.cpp
  src/ros/tracker.cpp
  src/ros/tracker_messages.cpp
  src/ros/tracker_params_doc.cpp
  src/ros/tracker_setup.cpp
  src/ros/visualization.cpp
)
target_include_directories(${PROJECT_NAME}_ros SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_ros PUBLIC ${PROJECT_NAME}_io ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
strict_warnings(${PROJECT_NAME}_ros)

add_executable(simulator_node
  src/ros/simulator_init.cpp
  src/ros/simulator_node.cpp
  src/ros/simulator_params.cpp
  src/ros/simulator_publish.cpp
  src/ros/simulator_results.cpp
  src/ros/simulator_run.cpp
)
target_include_directories(simulator_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(simulator_node ${PROJECT_NAME}_ros)
add_dependencies(simulator_node ${PROJECT_NAME}_generate_messages_cpp)
strict_warnings(simulator_node)

add_executable(${PROJECT_NAME}_bag2run src/ros/bag_to_run.cpp)
target_include_directories(${PROJECT_NAME}_bag2run SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_bag2run ${PROJECT_NAME}_ros)
strict_warnings(${PROJECT_NAME}_bag2run)

add_executable(tracker_node src/ros/tracker_node.cpp)
target_include_directories(tracker_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(tracker_node ${PROJECT_NAME}_ros)
strict_warnings(tracker_node)

# Calibration in one command: excitation, θ and latency, the calibration file.
add_executable(calibrate_node src/ros/calibrate_node.cpp)
target_include_directories(calibrate_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(calibrate_node ${PROJECT_NAME}_ros)
strict_warnings(calibrate_node)

# Breaks odometry, scans and /clock on a schedule (docs/faults.md; the fault rostests use it).
add_executable(fault_injector src/ros/fault_injector.cpp)
target_include_directories(fault_injector SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(fault_injector ${catkin_LIBRARIES})
strict_warnings(fault_injector)

add_library(${PROJECT_NAME}_nodelets src/ros/latency_probe.cpp src/ros/tracker_nodelet.cpp)
target_include_directories(${PROJECT_NAME}_nodelets SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_nodelets ${PROJECT_NAME}_ros)
strict_warnings(${PROJECT_NAME}_nodelets)

# Benchmarks (Google Benchmark, Debian's libbenchmark-dev): speed figures, not tests. Built when
# the library is present; run with scripts/bench.sh.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(${PROJECT_NAME}_bench bench/bench_core.cpp bench/bench_cycle.cpp)
  target_link_libraries(${PROJECT_NAME}_bench ${PROJECT_NAME}_sim benchmark::benchmark)
  strict_warnings(${PROJECT_NAME}_bench)
  add_executable(${PROJECT_NAME}_bench_world bench/bench_world.cpp)
  target_link_libraries(${PROJECT_NAME}_bench_world ${PROJECT_NAME}_sim benchmark::benchmark)
  strict_warnings(${PROJECT_NAME}_bench_world)
  install(TARGETS ${PROJECT_NAME}_bench ${PROJECT_NAME}_bench_world
    RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

###########################################################################
# Install: the core library and headers are exported so that another package can link the
# controller (find_package(catkin REQUIRED COMPONENTS pioneer_tracking)).
install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_io ${PROJECT_NAME}_nodelets ${PROJECT_NAME}_ros ${PROJECT_NAME}_sim
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS calibrate_node fault_injector ${PROJECT_NAME}_bag2run ${PROJECT_NAME}_identify
  ${PROJECT_NAME}_run simulator_node tracker_node
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config launch urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
  FILES_MATCHING PATTERN "*.hpp"
)

###########################################################################
# Tests: gtest on the core (exact values from the equations), plus checks recorded as test
# results (scripts/junit_check.py): the core is ROS-free, catkin_lint is clean, the code is
# clang-formatted. scripts/test.sh runs them all and counts the result files.
if(CATKIN_ENABLE_TESTING)
  foreach(name parameters dynamic_model trajectory controller metrics closed_loop geometry laser
               world sim_robot tracker force_field obstacles obstacle_tracking identification calibration
               baselines local_planners nmpc)
    catkin_add_gtest(test_${name} test/core/test_${name}.cpp)
    target_link_libraries(test_${name} ${PROJECT_NAME}_sim GTest::gtest_main)
    strict_warnings(test_${name})
  endforeach()

  # The tracker's pairing of odometry with scans (core/input_pairing.hpp).
  catkin_add_gtest(test_input_pairing test/core/test_input_pairing.cpp)
  target_link_libraries(test_input_pairing ${PROJECT_NAME}_core GTest::gtest_main)
  strict_warnings(test_input_pairing)

  foreach(name scenario_loader runner robot_description calibration_file)
    catkin_add_gtest(test_${name} test/io/test_${name}.cpp)
    target_link_libraries(test_${name} ${PROJECT_NAME}_io GTest::gtest_main)
    target_compile_definitions(test_${name} PRIVATE
      PT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      PT_RUN_BINARY="$<TARGET_FILE:${PROJECT_NAME}_run>")
    strict_warnings(test_${name})
  endforeach()
  add_dependencies(test_runner ${PROJECT_NAME}_run)

  catkin_add_gtest(test_simulator_params test/ros/test_simulator_params.cpp
    src/ros/simulator_params.cpp)
  target_include_directories(test_simulator_params SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_simulator_params ${PROJECT_NAME}_ros GTest::gtest_main)
  target_compile_definitions(test_simulator_params PRIVATE PT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_simulator_params ${PROJECT_NAME}_generate_messages_cpp)
  strict_warnings(test_simulator_params)
  catkin_add_gtest(test_tracker_params test/ros/test_tracker_params.cpp)
  target_include_directories(test_tracker_params SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_tracker_params ${PROJECT_NAME}_ros GTest::gtest_main)
  target_compile_definitions(test_tracker_params PRIVATE PT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  strict_warnings(test_tracker_params)

  catkin_add_gtest(test_visualization test/ros/test_visualization.cpp)
  target_include_directories(test_visualization SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_visualization ${PROJECT_NAME}_ros GTest::gtest_main)
  strict_warnings(test_visualization)

  # The fuzz target's seed corpus replayed with gcc (scripts/fuzz.sh fuzzes it with clang).
  catkin_add_gtest(test_fuzz_replay test/fuzz/test_fuzz_replay.cpp test/fuzz/fuzz_tracker_cycle.cpp)
  target_include_directories(test_fuzz_replay SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_fuzz_replay ${PROJECT_NAME}_ros GTest::gtest_main)
  target_compile_definitions(test_fuzz_replay PRIVATE
    PT_FUZZ_REPLAY PT_FUZZ_CORPUS="${PROJECT_SOURCE_DIR}/test/fuzz/corpus")
  strict_warnings(test_fuzz_replay)

  # Every launch file resolves (packages, args, files): roslaunch's own check.
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/simulator.launch)
  roslaunch_add_file_check(launch/tracker.launch)
  roslaunch_add_file_check(launch/sim.launch)
  roslaunch_add_file_check(launch/sim_multi.launch)
  roslaunch_add_file_check(launch/robot.launch)
  roslaunch_add_file_check(launch/calibrate.launch)

  # rostests: the ROS nodes on sim time (lockstep), with a gtest client.
  find_package(rostest REQUIRED)
  add_executable(test_simulator_node EXCLUDE_FROM_ALL test/ros/test_simulator_node.cpp)
  target_include_directories(test_simulator_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_simulator_node ${PROJECT_NAME}_ros GTest::gtest)
  strict_warnings(test_simulator_node)
  add_dependencies(tests test_simulator_node)
  add_rostest(test/ros/simulator_ideal.test DEPENDENCIES test_simulator_node simulator_node)
  add_rostest(test/ros/simulator_lockstep.test DEPENDENCIES test_simulator_node simulator_node)

  add_executable(test_tracker_node EXCLUDE_FROM_ALL test/ros/test_tracker_node.cpp)
  target_include_directories(test_tracker_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_tracker_node ${PROJECT_NAME}_ros GTest::gtest)
  add_dependencies(test_tracker_node ${PROJECT_NAME}_generate_messages_cpp)
  strict_warnings(test_tracker_node)
  add_dependencies(tests test_tracker_node)
  foreach(t tracker_loop tracker_loop_circle tracker_adaptive tracker_nodelet tracker_faults
          tracker_bad_param tracker_reconfigure tracker_bag avoidance_line avoidance_vshape
          avoidance_crossing_left avoidance_crossing_right avoidance_line_dwa
          avoidance_line_potential_field)
    add_rostest(test/ros/${t}.test
      DEPENDENCIES test_tracker_node simulator_node tracker_node ${PROJECT_NAME}_nodelets)
  endforeach()

  # What a lab meets: robot.launch with its drivers elsewhere and other topic names; a run at
  # wall-clock pace judged like the tracker judges it.
  add_executable(test_lab EXCLUDE_FROM_ALL test/ros/test_lab.cpp)
  target_include_directories(test_lab SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_lab ${PROJECT_NAME}_ros GTest::gtest)
  add_dependencies(test_lab ${PROJECT_NAME}_generate_messages_cpp)
  strict_warnings(test_lab)
  add_dependencies(tests test_lab)
  add_rostest(test/ros/robot_launch.test DEPENDENCIES test_lab tracker_node)
  add_rostest(test/ros/sim_realtime.test DEPENDENCIES test_lab simulator_node tracker_node)

  # Calibration in one command against the simulator; a tracker afterwards uses the result.
  add_executable(test_calibrate EXCLUDE_FROM_ALL test/ros/test_calibrate.cpp)
  target_include_directories(test_calibrate SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_calibrate ${PROJECT_NAME}_ros GTest::gtest)
  add_dependencies(test_calibrate ${PROJECT_NAME}_generate_messages_cpp)
  strict_warnings(test_calibrate)
  add_dependencies(tests test_calibrate)
  foreach(t calibrate calibrate_obstacle)
    add_rostest(test/ros/${t}.test DEPENDENCIES test_calibrate calibrate_node simulator_node)
  endforeach()

  # Two robots in one world, a tracker each (sim.launch scenario_set:=two_robots).
  add_executable(test_two_robots EXCLUDE_FROM_ALL test/ros/test_two_robots.cpp)
  target_include_directories(test_two_robots SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_two_robots ${PROJECT_NAME}_ros GTest::gtest)
  add_dependencies(test_two_robots ${PROJECT_NAME}_generate_messages_cpp)
  strict_warnings(test_two_robots)
  add_dependencies(tests test_two_robots)
  add_rostest(test/ros/two_robots.test
    DEPENDENCIES test_two_robots simulator_node tracker_node)

  # One rostest per row of the fault table (docs/faults.md): fault_injector breaks the input,
  # test_fault_rows checks the row's promise.
  add_executable(test_fault_rows EXCLUDE_FROM_ALL test/ros/test_fault_rows.cpp)
  target_include_directories(test_fault_rows SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_fault_rows ${PROJECT_NAME}_ros GTest::gtest)
  add_dependencies(test_fault_rows ${PROJECT_NAME}_generate_messages_cpp)
  strict_warnings(test_fault_rows)
  add_dependencies(tests test_fault_rows)
  file(GLOB _fault_rows RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/test/ros/fault_*.test)
  foreach(t ${_fault_rows})
    add_rostest(${t} DEPENDENCIES test_fault_rows fault_injector simulator_node tracker_node)
  endforeach()

  set(_check "${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/junit_check.py")
  set(_results ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME})
  catkin_run_tests_target(check core_ros_free check-core_ros_free.xml
    COMMAND "${_check} ${_results}/check-core_ros_free.xml checks core_is_ros_free -- ${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_core_ros_free.py --self-test --cxx ${CMAKE_CXX_COMPILER} --eigen ${EIGEN3_INCLUDE_DIR} --allow-include ${IPOPT_INCLUDEDIR} --root ${PROJECT_SOURCE_DIR}")
  # catkin_lint on the repository itself: the directory this CMakeLists.txt really is in (the
  # workspace's src/pioneer_tracking is a farm of symlinks, which hides the files' modes and
  # more). Only the checkout's directory name is not checked: a clone or worktree may be called
  # anything.
  get_filename_component(_repo_cmakelists "${CMAKE_CURRENT_LIST_FILE}" REALPATH)
  get_filename_component(_repo_root "${_repo_cmakelists}" DIRECTORY)
  catkin_run_tests_target(check catkin_lint check-catkin_lint.xml
    COMMAND "${_check} ${_results}/check-catkin_lint.xml checks catkin_lint_clean -- catkin_lint -W2 --strict --ignore package_path_name ${_repo_root}")
  if(TARGET ${PROJECT_NAME}_bench)
    # Smoke run of the benchmarks: the harness works (speed is reported by scripts/bench.sh).
    catkin_run_tests_target(check bench_smoke check-bench_smoke.xml
      COMMAND "${_check} ${_results}/check-bench_smoke.xml checks bench_smoke -- $<TARGET_FILE:${PROJECT_NAME}_bench> --benchmark_min_time=0.001"
      DEPENDENCIES ${PROJECT_NAME}_bench)
  endif()
  catkin_run_tests_target(check clang_format check-clang_format.xml
    COMMAND "${_check} ${_results}/check-clang_format.xml checks clang_format_clean -- bash ${PROJECT_SOURCE_DIR}/scripts/format.sh --check")
endif()
