find_package(PkgConfig REQUIRED)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
find_package(GTest REQUIRED)
find_package(nlohmann_json REQUIRED)

set(vec_json ${CMAKE_SOURCE_DIR}/protocol/vectors/vectors.json)
set(vec_h ${CMAKE_CURRENT_BINARY_DIR}/vectors.h)
add_custom_command(OUTPUT ${vec_h}
  COMMAND ${SF_PYTHON} ${CMAKE_SOURCE_DIR}/protocol/codegen/vectors_to_c.py ${vec_json} ${vec_h}
  DEPENDS ${vec_json} ${CMAKE_SOURCE_DIR}/protocol/codegen/vectors_to_c.py VERBATIM)

add_executable(protocol_e2e_test test_e2e.c)
target_link_libraries(protocol_e2e_test PRIVATE sf_protocol PkgConfig::CMOCKA)
sf_project_warnings(protocol_e2e_test)
sf_add_test(protocol_e2e_test LABEL unit KIND cmocka)

add_executable(protocol_vectors_c_test test_vectors.c ${vec_h})
target_include_directories(protocol_vectors_c_test PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(protocol_vectors_c_test PRIVATE sf_protocol PkgConfig::CMOCKA)
sf_project_warnings(protocol_vectors_c_test)
sf_add_test(protocol_vectors_c_test LABEL vectors KIND cmocka)

add_executable(protocol_vectors_cpp_test test_vectors.cpp)
target_compile_definitions(protocol_vectors_cpp_test PRIVATE SF_VECTORS_JSON="${vec_json}")
target_link_libraries(protocol_vectors_cpp_test PRIVATE sf_protocol GTest::gtest_main
  nlohmann_json::nlohmann_json)
sf_project_warnings(protocol_vectors_cpp_test)
sf_add_test(protocol_vectors_cpp_test LABEL vectors KIND gtest)

# The decoder under AddressSanitizer/UBSan: its own copy of the sources, instrumented.
add_executable(protocol_robustness_test test_decode_robustness.c
  ${CMAKE_SOURCE_DIR}/protocol/c/e2e.c ${CMAKE_SOURCE_DIR}/protocol/c/frame.c
  ${SF_GEN_DIR}/sf_protocol_codec.c ${SF_GEN_DIR}/sf_protocol_msgtable.c)
target_include_directories(protocol_robustness_test PRIVATE ${CMAKE_SOURCE_DIR}/protocol/c/include
  ${SF_GEN_DIR})
target_compile_options(protocol_robustness_test PRIVATE -fsanitize=address,undefined
  -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_link_options(protocol_robustness_test PRIVATE -fsanitize=address,undefined)
target_link_libraries(protocol_robustness_test PRIVATE PkgConfig::CMOCKA m)
# The generated sources come from the custom command in protocol/: build it first.
set_source_files_properties(${SF_GEN_DIR}/sf_protocol_codec.c ${SF_GEN_DIR}/sf_protocol_msgtable.c
  PROPERTIES GENERATED TRUE)
add_dependencies(protocol_robustness_test sf_protocol_gen)
sf_add_test(protocol_robustness_test LABEL unit KIND cmocka)

# The generated names (kName, kFootNames, kSignalNames, the C initializers) against the table.
add_executable(protocol_names_test test_names.cpp)
target_link_libraries(protocol_names_test PRIVATE sf_protocol GTest::gtest_main)
sf_project_warnings(protocol_names_test)
sf_add_test(protocol_names_test LABEL unit KIND gtest)
