# Emulated foot MCU: Cortex-M4F on Unicorn with register-level peripheral and sensor models.
#   sf_emu          library (public API: include/sf/emu/foot_mcu.hpp)
#   sf_emu_run      standalone runner: scripted motion, the bench's lockstep (sf_bench_feet), candump log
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
  src/mmio.cpp src/core.cpp src/cycle_model.cpp src/flash_timing.cpp src/core_silicon.cpp src/systick.cpp src/scs.cpp src/rcc.cpp src/pwr.cpp src/gpio.cpp src/spi.cpp src/dma.cpp src/dmamux.cpp src/crc_unit.cpp
  src/fdcan.cpp src/iwdg.cpp src/flash_ctrl.cpp src/mpu9250.cpp src/ads131m06.cpp
  src/config_page.cpp src/board.cpp src/image_file.cpp src/foot_mcu.cpp src/mcu_fault.cpp src/mcu_fault_apply.cpp
  src/core_debug.cpp src/gdb_packet.cpp src/gdb_server.cpp src/gdb_target.cpp)
target_include_directories(sf_emu PUBLIC include PRIVATE src)
target_link_libraries(sf_emu PUBLIC sf_unicorn sf_can_frame sf_protocol_consts)
sf_project_warnings(sf_emu)

add_library(sf_emu_runner STATIC runner/scenario.cpp runner/faults.cpp)
target_include_directories(sf_emu_runner PUBLIC runner)
target_link_libraries(sf_emu_runner PUBLIC sf_emu sf_bus sf_bench_feet)
sf_project_warnings(sf_emu_runner)

add_executable(sf_emu_run runner/main.cpp)
target_link_libraries(sf_emu_run PRIVATE sf_emu_runner)
sf_project_warnings(sf_emu_run)

# emu_probe.elf: the emulator's own test firmware (test_elf/probe.c), cross-compiled from
# the native tree (the cross tree skips hil_sim) with the same flags as the foot firmware.
find_program(SF_ARM_GCC arm-none-eabi-gcc REQUIRED)
set(SF_EMU_PROBE_ELF ${CMAKE_CURRENT_BINARY_DIR}/emu_probe.elf)
add_custom_command(
  OUTPUT ${SF_EMU_PROBE_ELF}
  COMMAND ${SF_ARM_GCC} -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -O2
          -Wall -Wextra -Werror -ffreestanding -nostartfiles -nostdlib
          -T ${CMAKE_CURRENT_SOURCE_DIR}/test_elf/probe.ld ${CMAKE_CURRENT_SOURCE_DIR}/test_elf/probe.c
          ${CMAKE_CURRENT_SOURCE_DIR}/test_elf/cycle_bench.S
          -o ${SF_EMU_PROBE_ELF}
  DEPENDS test_elf/probe.c test_elf/cycle_bench.S test_elf/probe.ld
  COMMENT "Cross-compiling the emulator test firmware emu_probe.elf"
  VERBATIM)
add_custom_target(sf_emu_probe ALL DEPENDS ${SF_EMU_PROBE_ELF})

find_package(GTest REQUIRED)
add_executable(test_emu tests/test_models.cpp tests/test_peripherals.cpp tests/test_probe.cpp
  tests/test_cycle_model.cpp tests/test_dma.cpp tests/test_crc_unit.cpp tests/test_gdb_packet.cpp
  tests/test_image_file.cpp)
target_include_directories(test_emu PRIVATE src)
target_compile_definitions(test_emu PRIVATE SF_EMU_PROBE_ELF="${SF_EMU_PROBE_ELF}"
                                            SF_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SF_PYTHON="${SF_PYTHON}")
target_link_libraries(test_emu PRIVATE sf_emu GTest::gtest_main)
add_dependencies(test_emu sf_emu_probe)
sf_project_warnings(test_emu)
sf_add_test(test_emu LABEL unit KIND gtest)

# Power-cut sweep of a firmware update on one emulated foot (update/README in the sweep's
# header; run by tests/hil/test_update_sweep.py and make soak).
add_executable(sf_update_sweep update/update_sweep.cpp update/update_host.cpp)
target_link_libraries(sf_update_sweep PRIVATE sf_emu sf_protocol)
sf_project_warnings(sf_update_sweep)
