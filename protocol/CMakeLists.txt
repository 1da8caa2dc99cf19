# protocol/: sf_protocol.yaml is the one description. The checked-in DBC and constants
# (sf/protocol.h, sf/protocol.hpp with sf/protocol/*.hpp, sf_protocol/generated.py with its
# _gen_*.py) are written by `make protocol`;
# at build time codegen/gen_protocol.py --codec writes the typed C codec (cantools, one struct
# and pack/unpack per message type: sf_protocol_codec.{c,h}) and the per-ID table over it
# (sf_protocol_msgtable.{c,h}); neither is committed. sf_protocol adds the E2E counter/CRC
# and frame-level checks.
set(SF_DESCRIPTION ${CMAKE_CURRENT_SOURCE_DIR}/sf_protocol.yaml)
file(GLOB sf_codegen_py CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/codegen/*.py)
set(gen_c ${SF_GEN_DIR}/sf_protocol_codec.c ${SF_GEN_DIR}/sf_protocol_msgtable.c)
set(gen_h ${SF_GEN_DIR}/sf_protocol_codec.h ${SF_GEN_DIR}/sf_protocol_msgtable.h)
add_custom_command(
  OUTPUT ${gen_c} ${gen_h}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${SF_GEN_DIR}
  COMMAND ${SF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/codegen/gen_protocol.py --codec ${SF_GEN_DIR}
  DEPENDS ${SF_DESCRIPTION} ${sf_codegen_py}
  COMMENT "Generating the protocol codecs from sf_protocol.yaml"
  VERBATIM)

# Generated code: built, not warning-policed.
add_library(sf_protocol_gen STATIC ${gen_c})
target_include_directories(sf_protocol_gen PUBLIC ${SF_GEN_DIR})
set_target_properties(sf_protocol_gen PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The one C++ CAN FD frame type (sf/can_frame.hpp), header only: the emulator, the buses, the
# bench and the host share it.
add_library(sf_can_frame INTERFACE)
target_include_directories(sf_can_frame INTERFACE cpp/include)

# The generated constants for C++ (sf/protocol.hpp: leg order, nodes, IDs, names, scales, the
# typed messages), header only: for code that needs the protocol's facts but not the codec
# (the host's robot parameters and estimation, the bench's world).
add_library(sf_protocol_consts INTERFACE)
target_include_directories(sf_protocol_consts INTERFACE cpp/include)
target_link_libraries(sf_protocol_consts INTERFACE sf_can_frame)

add_library(sf_protocol STATIC c/e2e.c c/frame.c)
target_include_directories(sf_protocol PUBLIC c/include)
target_link_libraries(sf_protocol PUBLIC sf_protocol_consts sf_protocol_gen m)
set_target_properties(sf_protocol PROPERTIES POSITION_INDEPENDENT_CODE ON)
sf_project_warnings(sf_protocol)

if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(tests)
endif()

if(NOT CMAKE_CROSSCOMPILING)
  add_executable(bench_protocol perf/bench_protocol.c)
  target_link_libraries(bench_protocol PRIVATE sf_protocol)
  sf_project_warnings(bench_protocol)
  sf_add_bench(bench_protocol)
endif()
