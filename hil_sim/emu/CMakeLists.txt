# Emulated foot MCU: Cortex-M4F on Unicorn with register-level peripheral and sensor models.
#   sf_emu          library (public API: include/sf/emu/foot_mcu.hpp)
#   sf_emu_run      standalone runner: scripted motion, candump log
#   test_emu        gtest unit tests (peripherals, sensors, a small test ELF)
#   bench_emu       real-time factors and the firmware's tick cycles (make bench)
if(NOT UNICORN_DIR OR NOT EXISTS ${UNICORN_DIR}/lib/libunicorn.so.2)
  message(FATAL_ERROR "hil_sim/emu: UNICORN_DIR must point at the unicorn wheel (run `make deps`)")
endif()
add_library(sf_unicorn INTERFACE)
target_include_directories(sf_unicorn SYSTEM INTERFACE ${UNICORN_DIR}/include)
target_link_libraries(sf_unicorn INTERFACE ${UNICORN_DIR}/lib/libunicorn.so.2)
target_link_options(sf_unicorn INTERFACE -Wl,-rpath,${UNICORN_DIR}/lib)

add_library(sf_emu STATIC
  src/mmio.cpp src/core.cpp src/systick.cpp src/scs.cpp src/rcc.cpp src/gpio.cpp src/spi.cpp
  src/fdcan.cpp src/iwdg.cpp src/flash_ctrl.cpp src/mpu9250.cpp src/ads131m06.cpp
  src/config_page.cpp src/board.cpp src/foot_mcu.cpp)
target_include_directories(sf_emu PUBLIC include PRIVATE src)
target_link_libraries(sf_emu PUBLIC sf_unicorn)
sf_project_warnings(sf_emu)

add_library(sf_emu_runner STATIC runner/scenario.cpp runner/candump.cpp runner/lockstep.cpp)
target_include_directories(sf_emu_runner PUBLIC runner)
target_link_libraries(sf_emu_runner PUBLIC sf_emu)
sf_project_warnings(sf_emu_runner)

add_executable(sf_emu_run runner/main.cpp)
target_link_libraries(sf_emu_run PRIVATE sf_emu_runner)
sf_project_warnings(sf_emu_run)
