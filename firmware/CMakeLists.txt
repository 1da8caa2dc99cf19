# Foot MCU firmware. Two trees (see the top-level CMakeLists.txt):
#   native: the portable library on the `native` HAL port + cmocka unit tests
#   cross:  foot.elf (+ foot.bin, foot.map) on the `stm32g4` port, linked at 0x0800_0000
set(FOOT_SOURCES
  src/app.c
  src/config.c
  src/crc32.c
  src/mpu9250.c
  src/ads131m06.c
  src/quat.c
  src/comp_filter.c
  src/ft_sensor.c
  src/contact.c
  src/frames.c
  src/frames_rx.c
  src/params.c
  src/fw_update.c
  src/fw_service.c
  src/app_rx.c
  src/app_tx.c
  src/reset_count.c
  src/image.c
  src/boot_journal.c
)
set(FOOT_FW_VERSION_MAJOR 0)
set(FOOT_FW_VERSION_MINOR 1)
set(FOOT_FW_VERSION_PATCH 0)

# Headers (HAL interface, drivers, app) shared by the core and both ports.
add_library(foot_headers INTERFACE)
target_include_directories(foot_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(foot_headers INTERFACE
  FOOT_FW_VERSION_MAJOR=${FOOT_FW_VERSION_MAJOR}
  FOOT_FW_VERSION_MINOR=${FOOT_FW_VERSION_MINOR}
  FOOT_FW_VERSION_PATCH=${FOOT_FW_VERSION_PATCH})
# errno is never read: let sqrtf compile to a single vsqrt.f32.
target_compile_options(foot_headers INTERFACE -fno-math-errno -fbuiltin)
# Debug information in foot.elf for GDB on the emulated foot (hil_sim/emu/README.md): the
# code is the same with or without it, and it is not part of what tools/flash writes.
if(CMAKE_CROSSCOMPILING)
  target_compile_options(foot_headers INTERFACE -g)
endif()

# Portable drivers and application; they call the HAL, which the port provides.
add_library(foot_core STATIC ${FOOT_SOURCES})
target_link_libraries(foot_core PUBLIC foot_headers sf_protocol)
sf_project_warnings(foot_core)

if(CMAKE_CROSSCOMPILING)
  # The port's objects go straight into the ELF so the core's HAL calls always resolve.
  set(FOOT_LD ${CMAKE_CURRENT_SOURCE_DIR}/hal/stm32g4/foot.ld)
  add_executable(foot src/main.c hal/stm32g4/startup.c hal/stm32g4/image_desc.c
    hal/stm32g4/system.c hal/stm32g4/spi.c hal/stm32g4/crc.c hal/stm32g4/fdcan.c hal/stm32g4/flash.c)
  target_include_directories(foot PRIVATE hal/stm32g4)
  target_link_libraries(foot PRIVATE foot_core m)
  sf_project_warnings(foot)
  target_link_options(foot PRIVATE -T${FOOT_LD} -Wl,-Map=${CMAKE_BINARY_DIR}/foot.map
    -Wl,--print-memory-usage)
  set_target_properties(foot PROPERTIES SUFFIX .elf LINK_DEPENDS ${FOOT_LD}
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  # The per-tick hot path (profile: sf_emu_run --profile) at -O2, the rest stays -Os for size.
  set_source_files_properties(src/quat.c src/comp_filter.c src/ft_sensor.c src/ads131m06.c
    src/mpu9250.c src/app.c hal/stm32g4/spi.c hal/stm32g4/crc.c
    PROPERTIES COMPILE_OPTIONS -O2)
  find_program(FOOT_NM arm-none-eabi-nm REQUIRED)
  add_custom_command(TARGET foot POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DNM=${FOOT_NM} -DELF=$<TARGET_FILE:foot>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_elf.cmake
    COMMAND ${SF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/boot/stamp_image.py $<TARGET_FILE:foot> --print
    COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:foot> ${CMAKE_BINARY_DIR}/foot.bin
    BYPRODUCTS ${CMAKE_BINARY_DIR}/foot.bin ${CMAKE_BINARY_DIR}/foot.map
    COMMENT "foot.elf: no-heap check, image descriptor stamped, foot.bin")

  # The bootloader: its own ELF in the first 32 KiB of flash (firmware/boot/README.md).
  set(BOOT_LD ${CMAKE_CURRENT_SOURCE_DIR}/boot/boot.ld)
  # On the bus it shares the application's CAN FD driver, frames and update transfer.
  add_executable(boot boot/main.c boot/boot_flow.c boot/service.c boot/crc32_fast.c src/boot_journal.c
    src/image.c src/config.c src/frames.c src/frames_rx.c src/fw_update.c src/fw_service.c
    hal/stm32g4/startup.c hal/stm32g4/system.c hal/stm32g4/flash.c hal/stm32g4/fdcan.c
    hal/stm32g4/crc.c hal/stm32g4/spi.c)
  target_include_directories(boot PRIVATE hal/stm32g4 boot)
  target_compile_definitions(boot PRIVATE FOOT_FLASH_WRITABLE_START=0x08008000u)
  target_link_libraries(boot PRIVATE foot_headers sf_protocol)
  sf_project_warnings(boot)
  target_link_options(boot PRIVATE -T${BOOT_LD} -Wl,-Map=${CMAKE_BINARY_DIR}/boot.map
    -Wl,--print-memory-usage)
  set_target_properties(boot PROPERTIES SUFFIX .elf LINK_DEPENDS ${BOOT_LD}
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  add_custom_command(TARGET boot POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DNM=${FOOT_NM} -DELF=$<TARGET_FILE:boot>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_elf.cmake
    COMMENT "boot.elf: no-heap check")
else()
  add_library(foot_hal_native STATIC hal/native/hal_native.c)
  target_include_directories(foot_hal_native PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/hal/native)
  target_link_libraries(foot_hal_native PUBLIC foot_headers sf_protocol)
  sf_project_warnings(foot_hal_native)
  target_link_libraries(foot_core PUBLIC foot_hal_native)
  add_subdirectory(tests)
endif()
