# The sanitizer tree (build/sanitize, `make sanitize`): clang with AddressSanitizer and
# UndefinedBehaviorSanitizer on every translation unit, plus libFuzzer coverage, so the unit
# and protocol tests run once more under both sanitizers and the fuzz targets of tests/fuzz/
# can be built. Only the tests in SF_SANITIZE_TESTS are registered there (label `sanitize`):
# every test program but two, which run in build/native only:
#   host_test_no_alloc replaces operator new to count allocations, which ASan owns;
#   host_test_hqp drives proxsuite 0.7 directly, and its header-only dense solver, compiled
#   here in debug mode, reads an uninitialised bool mask (proxqp/dense/utils.hpp:549, UBSan)
#   and refuses a level whose inequality block is all zero ("C is zero, while n_in != 0",
#   a check Release builds skip): third-party findings, to be reported upstream.
# Any finding aborts the test (-fno-sanitize-recover).
option(SF_SANITIZE "ASan + UBSan + libFuzzer build (clang); see cmake/sanitize.cmake" OFF)

set(SF_SANITIZE_TESTS
  protocol_e2e_test protocol_robustness_test protocol_vectors_c_test protocol_vectors_cpp_test protocol_names_test
  firmware_test_mpu9250 firmware_test_ads131m06 firmware_test_quat firmware_test_comp_filter
  firmware_test_config firmware_test_ft_sensor firmware_test_contact firmware_test_frames
  firmware_test_app
  host_test_link host_test_estimation host_test_base_estimator host_test_driver host_test_foot_supervisor
  host_test_supervision host_test_command_log host_test_wbc host_test_wbc_limits host_test_footd host_test_locomotion
  host_test_command_endpoint
  test_bus test_world test_emu test_bench)

if(SF_SANITIZE)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang" OR NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SF_SANITIZE needs clang/clang++ (libFuzzer): configure with "
                        "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(SF_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
      -fno-omit-frame-pointer)
  add_compile_options("$<$<COMPILE_LANGUAGE:C,CXX>:${SF_SANITIZE_FLAGS};-fsanitize=fuzzer-no-link>")
  add_link_options(-fsanitize=address,undefined)
endif()

# True when test `name` is built and registered in this tree.
function(sf_sanitize_wants name out)
  if(NOT SF_SANITIZE OR name IN_LIST SF_SANITIZE_TESTS)
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

# The `sanitize` target: every test of SF_SANITIZE_TESTS and every fuzz target. Called once
# after all stages are added.
function(sf_sanitize_target)
  if(NOT SF_SANITIZE)
    return()
  endif()
  get_property(fuzzers GLOBAL PROPERTY SF_FUZZ_TARGETS)
  add_custom_target(sanitize)
  add_dependencies(sanitize ${SF_SANITIZE_TESTS} ${fuzzers})
endfunction()
