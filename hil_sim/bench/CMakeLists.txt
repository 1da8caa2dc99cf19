# The hil_sim CLI: scenarios, the run loop (world + buses on one virtual clock), lockstep with
# the host over the robot bus, logs.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# The emulated feet in lockstep on a foot bus (no world: sf_emu_run steps them too).
add_library(sf_bench_feet STATIC src/feet.cpp src/foot_health.cpp src/step_pool.cpp)
target_include_directories(sf_bench_feet PUBLIC src)
target_link_libraries(sf_bench_feet PUBLIC sf_bus sf_emu sf_protocol Threads::Threads)
sf_project_warnings(sf_bench_feet)

add_library(sf_bench STATIC src/scenario.cpp src/codec.cpp src/robot_node.cpp src/outputs.cpp
            src/slip.cpp src/proprioception.cpp src/bench.cpp)
target_include_directories(sf_bench PUBLIC src)
target_link_libraries(sf_bench PUBLIC sf_bench_feet sf_world sf_bus sf_emu sf_protocol yaml-cpp
                      nlohmann_json::nlohmann_json Threads::Threads)
sf_project_warnings(sf_bench)

add_executable(hil_sim src/main.cpp)
target_link_libraries(hil_sim PRIVATE sf_bench CLI11::CLI11)
sf_project_warnings(hil_sim)

find_package(GTest REQUIRED)
add_executable(test_bench tests/test_scenario.cpp tests/test_codec.cpp tests/test_step_pool.cpp
               tests/test_slip.cpp)
target_link_libraries(test_bench PRIVATE sf_bench GTest::gtest_main)
sf_project_warnings(test_bench)
sf_add_test(test_bench LABEL unit KIND gtest)

add_executable(bench_hil_rtf src/bench_rtf.cpp)
target_link_libraries(bench_hil_rtf PRIVATE sf_bench)
sf_project_warnings(bench_hil_rtf)
sf_add_bench(bench_hil_rtf)
