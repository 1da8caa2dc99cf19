# Simulated CAN FD buses (bit timing, arbitration, load, faults), candump logs, and the
# Unix-socket transport of struct canfd_frame.
add_library(sf_bus STATIC src/bit_timing.cpp src/sim_bus.cpp src/candump.cpp
            src/socket_port.cpp)
target_include_directories(sf_bus PUBLIC include)
target_link_libraries(sf_bus PUBLIC sf_can_frame)
sf_project_warnings(sf_bus)

find_package(GTest REQUIRED)
add_executable(test_bus tests/test_bit_timing.cpp tests/test_sim_bus.cpp tests/test_socket_port.cpp)
target_link_libraries(test_bus PRIVATE sf_bus GTest::gtest_main)
sf_project_warnings(test_bus)
sf_add_test(test_bus LABEL unit KIND gtest)
