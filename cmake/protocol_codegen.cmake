# C codecs generated from the one DBC at build time (never committed).
#   sf_protocol_codec: cantools' pack/unpack per message + protocol/gen/msgtable output
# Used by the firmware (cross tree), the host and the tests (native tree) alike.
set(SF_DBC ${CMAKE_SOURCE_DIR}/protocol/foot_bus.dbc)
set(SF_GEN_DIR ${CMAKE_BINARY_DIR}/generated/protocol)
if(NOT SF_PYTHON)
  set(SF_PYTHON ${CMAKE_SOURCE_DIR}/.venv/bin/python)
endif()
if(NOT EXISTS ${SF_PYTHON})
  message(FATAL_ERROR "Python venv not found at ${SF_PYTHON}: run `make deps` first")
endif()
