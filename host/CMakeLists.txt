# Host controller: CAN link, foot driver, drift correction, hierarchical WBC, footd daemon.
if(CMAKE_CROSSCOMPILING)
  return()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)

# Binaries run straight from the build tree and from `make test` without LD_LIBRARY_PATH:
# the cmeel prefix's lib folder goes into the rpath of every host target.
foreach(prefix ${CMAKE_PREFIX_PATH})
  list(APPEND SF_HOST_RPATH ${prefix}/lib)
endforeach()

function(sf_host_target target)
  sf_project_warnings(${target})
  set_target_properties(${target} PROPERTIES BUILD_RPATH "${SF_HOST_RPATH}")
endfunction()

function(sf_host_gtest name)
  add_executable(${name} ${ARGN})
  sf_host_target(${name})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  sf_add_test(${name} LABEL unit KIND gtest)
endfunction()

# --- CAN links (SocketCAN, bench transport) ---------------------------------------------
add_library(sf_host_link STATIC src/link/socketcan_link.cpp src/link/bench_link.cpp
  src/link/errno_name.cpp)
target_include_directories(sf_host_link PUBLIC include)
target_link_libraries(sf_host_link PUBLIC sf_can_frame)
sf_host_target(sf_host_link)

sf_host_gtest(host_test_link tests/test_link.cpp)
target_link_libraries(host_test_link PRIVATE sf_host_link)

# --- estimation: drift correction (eq. 3-6), surface frames, plane fit --------------------
add_library(sf_host_estimation STATIC src/estimation/drift_correction.cpp src/estimation/plane_fit.cpp
            src/estimation/contact_estimator.cpp src/estimation/base_estimator.cpp
            src/estimation/stance_normal.cpp)
target_include_directories(sf_host_estimation PUBLIC include)
target_link_libraries(sf_host_estimation PUBLIC Eigen3::Eigen sf_protocol_consts)
sf_host_target(sf_host_estimation)

sf_host_gtest(host_test_estimation tests/test_estimation.cpp)
target_link_libraries(host_test_estimation PRIVATE sf_host_estimation)
sf_host_gtest(host_test_base_estimator tests/test_base_estimator.cpp tests/test_contact_estimator.cpp)
target_link_libraries(host_test_base_estimator PRIVATE sf_host_estimation)

# --- settings: robot parameters file, controller and solver names (no Pinocchio) ----------
# Apart from the controller so footd's configuration parser (and its fuzz target) links
# without the Pinocchio translation unit.
find_package(yaml-cpp REQUIRED)
list(GET CMAKE_PREFIX_PATH 0 SF_CMEEL_PREFIX)
add_library(sf_host_settings STATIC src/wbc/robot_params.cpp src/wbc/settings_names.cpp)
target_include_directories(sf_host_settings PUBLIC include)
target_link_libraries(sf_host_settings PUBLIC Eigen3::Eigen sf_protocol_consts PRIVATE yaml-cpp)
target_compile_definitions(sf_host_settings PRIVATE
  SF_DEFAULT_ROBOT_PARAMS="${CMAKE_CURRENT_SOURCE_DIR}/../hil_sim/world/robot/anymal_sf.yaml"
  SF_DEFAULT_SHARE_DIR="${SF_CMEEL_PREFIX}/share")
sf_host_target(sf_host_settings)

# --- strict hierarchical QP on eiquadprog / proxsuite ------------------------------------
find_package(eiquadprog REQUIRED)
find_package(proxsuite REQUIRED)
add_library(sf_host_hqp STATIC src/wbc/hqp.cpp src/wbc/qp_eiquadprog.cpp src/wbc/qp_proxsuite.cpp)
target_include_directories(sf_host_hqp PUBLIC include)
target_link_libraries(sf_host_hqp PUBLIC Eigen3::Eigen sf_host_settings PRIVATE eiquadprog::eiquadprog proxsuite::proxsuite)
sf_host_target(sf_host_hqp)

sf_host_gtest(host_test_hqp tests/test_hqp.cpp)
target_link_libraries(host_test_hqp PRIVATE sf_host_hqp proxsuite::proxsuite)
target_compile_definitions(host_test_hqp PRIVATE SF_HOST_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/tests/data")

# --- robot model (the one Pinocchio translation unit) and the whole-body controller --------
find_package(pinocchio REQUIRED)
add_library(sf_host_model STATIC src/wbc/robot_model.cpp)
target_include_directories(sf_host_model PUBLIC include)
target_link_libraries(sf_host_model PUBLIC Eigen3::Eigen sf_host_settings PRIVATE pinocchio::pinocchio)
# Pinocchio's target brings OpenMP; Eigen would then split large products over threads,
# which a 400 Hz loop on a shared 2-core machine must not do.
target_compile_definitions(sf_host_model PRIVATE EIGEN_DONT_PARALLELIZE)
sf_host_target(sf_host_model)

add_library(sf_host_wbc STATIC src/wbc/wbc.cpp src/wbc/wbc_tasks.cpp src/wbc/command_guard.cpp
  src/wbc/standing.cpp src/wbc/contact_relaxation.cpp)
target_include_directories(sf_host_wbc PUBLIC include)
target_link_libraries(sf_host_wbc PUBLIC sf_host_model sf_host_hqp sf_host_estimation)
sf_host_target(sf_host_wbc)

sf_host_gtest(host_test_wbc tests/test_wbc.cpp)
target_link_libraries(host_test_wbc PRIVATE sf_host_wbc)
sf_host_gtest(host_test_wbc_limits tests/test_wbc_limits.cpp)
target_link_libraries(host_test_wbc_limits PRIVATE sf_host_wbc)

# --- locomotion: velocity commands, trot timing, footholds, swing, walking reference -------
# Velocity commands on their own (no Pinocchio): footd's configuration parser validates the
# scripted profile with them.
add_library(sf_host_command STATIC src/locomotion/velocity_command.cpp)
target_include_directories(sf_host_command PUBLIC include)
sf_host_target(sf_host_command)

add_library(sf_host_locomotion STATIC src/locomotion/gait.cpp src/locomotion/swing.cpp
  src/locomotion/walking.cpp)
target_include_directories(sf_host_locomotion PUBLIC include)
target_link_libraries(sf_host_locomotion PUBLIC sf_host_wbc sf_host_command)
sf_host_target(sf_host_locomotion)

sf_host_gtest(host_test_locomotion tests/test_locomotion.cpp)
target_link_libraries(host_test_locomotion PRIVATE sf_host_locomotion)

add_executable(bench_walk perf/bench_walk.cpp)
target_link_libraries(bench_walk PRIVATE sf_host_locomotion)
sf_host_target(bench_walk)
sf_add_bench(bench_walk)

# --- benchmarks ---------------------------------------------------------------------------
# TSID (the weighted-QP comparison) only here: its own translation unit, linked into the
# benchmark alone, never into the controller.
find_package(tsid REQUIRED)
add_executable(bench_wbc perf/bench_wbc.cpp perf/bench_wbc_tsid.cpp)
target_link_libraries(bench_wbc PRIVATE sf_host_wbc tsid::tsid)
set_source_files_properties(perf/bench_wbc_tsid.cpp PROPERTIES COMPILE_DEFINITIONS EIGEN_DONT_PARALLELIZE)
sf_host_target(bench_wbc)
sf_add_bench(bench_wbc)

add_executable(bench_estimation perf/bench_estimation.cpp)
target_link_libraries(bench_estimation PRIVATE sf_host_wbc sf_host_driver)
sf_host_target(bench_estimation)
sf_add_bench(bench_estimation)

# --- foot driver and robot bus on the generated protocol codecs ---------------------------
add_library(sf_host_driver STATIC src/driver/message_codec.cpp src/driver/foot_driver.cpp
  src/driver/foot_supervisor.cpp src/driver/robot_bus.cpp)
target_include_directories(sf_host_driver PUBLIC include)
target_link_libraries(sf_host_driver PUBLIC sf_host_link sf_protocol Eigen3::Eigen)
sf_host_target(sf_host_driver)

sf_host_gtest(host_test_driver tests/test_driver.cpp)
target_link_libraries(host_test_driver PRIVATE sf_host_driver)

sf_host_gtest(host_test_foot_supervisor tests/test_foot_supervisor.cpp)
target_link_libraries(host_test_foot_supervisor PRIVATE sf_host_driver)

sf_host_gtest(host_test_supervision tests/test_supervision.cpp)
target_link_libraries(host_test_supervision PRIVATE sf_host_wbc)

# --- footd: the controller daemon ---------------------------------------------------------
add_library(sf_footd_config STATIC src/footd/footd_config.cpp)
target_include_directories(sf_footd_config PUBLIC include)
target_link_libraries(sf_footd_config PUBLIC sf_host_settings sf_host_command sf_protocol PRIVATE yaml-cpp)
sf_host_target(sf_footd_config)

add_library(sf_footd STATIC src/footd/footd.cpp src/footd/footd_locomotion.cpp src/footd/command_endpoint.cpp
            src/footd/command_log.cpp src/footd/csv_writer.cpp src/footd/state_estimation.cpp
            src/footd/estimate_log.cpp)
target_include_directories(sf_footd PUBLIC include)
target_link_libraries(sf_footd PUBLIC sf_footd_config sf_host_wbc sf_host_locomotion sf_host_driver)
sf_host_target(sf_footd)

add_executable(footd src/footd/main.cpp)
target_link_libraries(footd PRIVATE sf_footd)
sf_host_target(footd)

sf_host_gtest(host_test_footd tests/test_footd.cpp)
target_link_libraries(host_test_footd PRIVATE sf_footd)
target_compile_definitions(host_test_footd PRIVATE SF_FOOTD_PATH="$<TARGET_FILE:footd>")
add_dependencies(host_test_footd footd)

sf_host_gtest(host_test_no_alloc tests/test_no_alloc.cpp tests/alloc_counter.cpp)
target_link_libraries(host_test_no_alloc PRIVATE sf_host_wbc sf_host_locomotion sf_host_driver)

sf_host_gtest(host_test_command_endpoint tests/test_command_endpoint.cpp)
target_link_libraries(host_test_command_endpoint PRIVATE sf_footd)

sf_host_gtest(host_test_command_log tests/test_command_log.cpp)
target_link_libraries(host_test_command_log PRIVATE sf_footd)
