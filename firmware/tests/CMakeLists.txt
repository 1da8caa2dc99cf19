# Native unit tests of the firmware (cmocka), one file per module.
find_library(CMOCKA_LIBRARY cmocka REQUIRED)
find_path(CMOCKA_INCLUDE_DIR cmocka.h REQUIRED)

# foot_test(test_x extra.c ...) builds test_x.c (+ extras) as target/test firmware_test_x
# (prefixed: target and test names are global across the project).
function(foot_test name)
  set(target firmware_${name})
  add_executable(${target} ${name}.c ${ARGN})
  target_include_directories(${target} PRIVATE ${CMOCKA_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(${target} PRIVATE foot_core ${CMOCKA_LIBRARY} m)
  sf_project_warnings(${target})
  sf_add_test(${target} LABEL unit KIND cmocka)
endfunction()

foot_test(test_mpu9250 model_mpu9250.c)
foot_test(test_ads131m06 model_ads131m06.c)
foot_test(test_quat)
foot_test(test_comp_filter)
foot_test(test_config)
foot_test(test_ft_sensor)
foot_test(test_contact)
foot_test(test_boot ${CMAKE_CURRENT_SOURCE_DIR}/../boot/boot_flow.c)
target_include_directories(firmware_test_boot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../boot)

# Golden vectors of the protocol as a C header (same generator as protocol/tests).
set(FOOT_VEC_JSON ${CMAKE_SOURCE_DIR}/protocol/vectors/vectors.json)
set(FOOT_VEC_H ${CMAKE_CURRENT_BINARY_DIR}/vectors.h)
add_custom_command(OUTPUT ${FOOT_VEC_H}
  COMMAND ${SF_PYTHON} ${CMAKE_SOURCE_DIR}/protocol/codegen/vectors_to_c.py ${FOOT_VEC_JSON} ${FOOT_VEC_H}
  DEPENDS ${FOOT_VEC_JSON} ${CMAKE_SOURCE_DIR}/protocol/codegen/vectors_to_c.py VERBATIM)
foot_test(test_frames ${FOOT_VEC_H})
foot_test(test_app bench_rig.c model_mpu9250.c model_ads131m06.c)
foot_test(test_services bench_rig.c model_mpu9250.c model_ads131m06.c)
foot_test(test_update bench_rig.c model_mpu9250.c model_ads131m06.c ${CMAKE_CURRENT_SOURCE_DIR}/../boot/service.c
  ${CMAKE_CURRENT_SOURCE_DIR}/../boot/boot_flow.c)
target_include_directories(firmware_test_update PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../boot)
