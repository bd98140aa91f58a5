# pidail's ODE ports of the v5 locomotion robots compared with MuJoCo itself
# (Debian's libmujoco-dev). MuJoCo is linked into these two programs only,
# never into pidail; without it they are skipped.
#
#   legged_vs_mujoco [OUT.json]    facts, masses and short trajectories; ctest
#                                  runs it as compare.legged_vs_mujoco
#   legged_speed_vs_mujoco [OUT.json] [--seconds S]
#                                  env steps/s on one core, pidail vs MuJoCo's
#                                  C API; a benchmark, not registered:
#     cmake --build build/release --target legged_speed_vs_mujoco
#     build/release/tests/compare/legged/legged_speed_vs_mujoco
find_path(PIDAIL_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(PIDAIL_MUJOCO_LIBRARY NAMES mujoco)
if(NOT PIDAIL_MUJOCO_INCLUDE_DIR OR NOT PIDAIL_MUJOCO_LIBRARY)
  message(STATUS "MuJoCo not found (mujoco/mujoco.h, libmujoco): the legged comparisons against MuJoCo are skipped")
  return()
endif()
message(STATUS "MuJoCo for the legged comparisons: ${PIDAIL_MUJOCO_LIBRARY}")

foreach(_program legged_vs_mujoco legged_speed_vs_mujoco)
  add_executable(${_program} ${_program}.cpp)
  target_include_directories(${_program} SYSTEM PRIVATE ${PIDAIL_MUJOCO_INCLUDE_DIR})
  target_link_libraries(${_program} PRIVATE pidail_internal pidail_warnings nlohmann_json::nlohmann_json
                        ${PIDAIL_MUJOCO_LIBRARY})
  target_compile_definitions(${_program} PRIVATE PIDAIL_LEGGED_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
endforeach()

add_test(NAME compare.legged_vs_mujoco
  COMMAND legged_vs_mujoco ${CMAKE_CURRENT_BINARY_DIR}/legged_vs_mujoco.json)
set_tests_properties(compare.legged_vs_mujoco PROPERTIES LABELS "compare;mujoco" TIMEOUT 60)
