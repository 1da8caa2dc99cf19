# MuJoCo world of the bench: model generated from the installed ANYmal C URDF + the robot
# parameters (never a committed copy of the robot), terrains, sensor truth.
if(NOT MUJOCO_DIR OR NOT EXISTS ${MUJOCO_DIR}/lib/libmujoco.so.2.2.2)
  message(FATAL_ERROR "hil_sim/world: MUJOCO_DIR must point at MuJoCo 2.2.2 (run `make deps`)")
endif()
add_library(sf_mujoco INTERFACE)
target_include_directories(sf_mujoco SYSTEM INTERFACE ${MUJOCO_DIR}/include)
target_link_directories(sf_mujoco INTERFACE ${MUJOCO_DIR}/lib)
target_link_libraries(sf_mujoco INTERFACE -l:libmujoco.so.2.2.2)
target_link_options(sf_mujoco INTERFACE -Wl,-rpath,${MUJOCO_DIR}/lib)

set(SF_URDF_REL share/example-robot-data/robots/anymal_c_simple_description/urdf/anymal.urdf)
find_file(SF_ANYMAL_URDF NAMES ${SF_URDF_REL} PATHS ${CMAKE_PREFIX_PATH} NO_DEFAULT_PATH)
if(NOT SF_ANYMAL_URDF)
  message(FATAL_ERROR "hil_sim/world: ANYmal C URDF not found under CMAKE_PREFIX_PATH "
                      "(${CMAKE_PREFIX_PATH}); run `make deps`")
endif()
set(SF_ROBOT_PARAMS ${CMAKE_CURRENT_SOURCE_DIR}/robot/anymal_sf.yaml)
set(SF_WORLD_MODEL_XML ${CMAKE_CURRENT_BINARY_DIR}/anymal_sf.xml)
add_custom_command(
  OUTPUT ${SF_WORLD_MODEL_XML}
  COMMAND ${SF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/model/build_mjcf.py
          --urdf ${SF_ANYMAL_URDF} --params ${SF_ROBOT_PARAMS} --out ${SF_WORLD_MODEL_XML}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/build_mjcf.py ${SF_ROBOT_PARAMS} ${SF_ANYMAL_URDF}
  COMMENT "Building the MuJoCo model of ANYmal C with sensorized feet"
  VERBATIM)
add_custom_target(sf_world_model DEPENDS ${SF_WORLD_MODEL_XML})

add_library(sf_world STATIC src/world.cpp src/foot_truth.cpp src/terrain.cpp src/pd_hold.cpp)
target_include_directories(sf_world PUBLIC include)
target_compile_definitions(sf_world PRIVATE SF_WORLD_MODEL_XML="${SF_WORLD_MODEL_XML}")
target_link_libraries(sf_world PUBLIC sf_mujoco sf_protocol_consts)
add_dependencies(sf_world sf_world_model)
sf_project_warnings(sf_world)

find_package(GTest REQUIRED)
add_executable(test_world tests/test_model.cpp tests/test_standing.cpp tests/test_terrain.cpp)
target_link_libraries(test_world PRIVATE sf_world GTest::gtest_main)
sf_project_warnings(test_world)
sf_add_test(test_world LABEL unit KIND gtest)
