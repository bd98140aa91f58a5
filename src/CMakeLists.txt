# pidail_internal: every stage's C++ code as one static library. Unit tests
# and the shared library link it; it is built position-independent and with
# hidden visibility, so nothing in it leaks out of libpidail.so.
add_library(pidail_internal STATIC
  cluster/agglomerative.cpp
  cluster/center_panel.cpp
  cluster/clustering.cpp
  cluster/dendrogram.cpp
  cluster/feature_scaling.cpp
  cluster/kmeans.cpp
  cluster/kmeans_plus_plus.cpp
  cluster/matrix_linkage.cpp
  cluster/nearest_centre.cpp
  cluster/points.cpp
  cluster/single_linkage.cpp
  cluster/ward_linkage.cpp
  core/atomic_file.cpp
  core/blas_threads.cpp
  core/bounded_json.cpp
  core/file_status.cpp
  core/huge_pages.cpp
  core/random.cpp
  core/spin_pool.cpp
  core/system_memory.cpp
  core/thread_pool.cpp
  data/d4rl_import.cpp
  data/dataset.cpp
  data/hdf5_checks.cpp
  data/hdf5_file.cpp
  data/load.cpp
  data/load_options.cpp
  data/minari_import.cpp
  data/minari_metadata.cpp
  data/npy.cpp
  data/npz.cpp
  data/npz_archive.cpp
  data/zip_fd_sink.cpp
  data/python_json.cpp
  demo/cartpole_expert.cpp
  demo/collect.cpp
  demo/experts.cpp
  demo/lunar_lander_expert.cpp
  experiment/config.cpp
  experiment/report.cpp
  experiment/runner.cpp
  env/canvas.cpp
  env/cartpole.cpp
  env/env.cpp
  env/legged/kinematics.cpp
  env/legged/legged_env.cpp
  env/legged/legged_render.cpp
  env/legged/ode_robot.cpp
  env/legged/ode_runtime.cpp
  env/legged/robot_specs.cpp
  env/lunar_lander.cpp
  env/numpy_random.cpp
  env/options.cpp
  env/pendulum.cpp
  env/policy.cpp
  env/registry.cpp
  env/space.cpp
  env/vector_env.cpp
  learn/bc.cpp
  learn/dqfd.cpp
  learn/demo_checks.cpp
  learn/evaluate.cpp
  learn/fitted_q.cpp
  learn/gail.cpp
  learn/gail_presets.cpp
  learn/interaction.cpp
  learn/mlp_policy.cpp
  learn/off_policy.cpp
  learn/policy_file.cpp
  learn/ppo.cpp
  learn/ppo_model.cpp
  learn/ppo_rollout.cpp
  learn/ppo_trainer.cpp
  learn/q_learner.cpp
  learn/q_losses.cpp
  learn/q_network.cpp
  learn/replay_buffer.cpp
  learn/reward_net.cpp
  learn/running_norm.cpp
  learn/sac/continuous_replay.cpp
  learn/sac/sac.cpp
  learn/sac/sac_agent.cpp
  learn/sac/sac_losses.cpp
  learn/sac/sac_options.cpp
  learn/sac/sqil_sac.cpp
  learn/sac/squashed_gaussian.cpp
  learn/sac/twin_critic.cpp
  learn/sqil.cpp
  learn/sum_tree.cpp
  learn/tabular.cpp
  learn/training_monitor.cpp
  nn/adam.cpp
  nn/fast_math.cpp
  nn/gemm.cpp
  nn/losses.cpp
  nn/mlp.cpp
  prune/dispersion.cpp
  prune/episode_values.cpp
  prune/group_measures.cpp
  prune/groups.cpp
  prune/pipeline.cpp
  prune/prune.cpp
  prune/prune_quality.cpp
  prune/thinning.cpp
  prune/thresholds.cpp
)
# The network's batch products go to BLAS through nn/gemm.cpp (Debian's
# OpenBLAS picks its kernels for the CPU at run time: AVX2, AVX-512), which
# keeps BLAS on one thread; everything else, one observation's forward pass
# and the orthogonal initialisation included, stays in Eigen's own code, so
# that BLAS's threads never change a result.
# Adam's square roots vectorise only when they need not set errno (nothing
# here reads it).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/nn/adam.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
# Environments reproduce Gymnasium's float64 arithmetic operation for
# operation: no fused multiply-add contraction (and never fast-math).
file(GLOB _pidail_env_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/env/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/env/legged/*.cpp)
set_source_files_properties(${_pidail_env_sources} PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
# The trained experts: every demo/experts/ENV_ID.pidail (a final policy) and
# ENV_ID.stepN.pidail (a checkpoint after N environment steps), their bytes
# compiled into the library as they are (demo/embedded_policies.hpp).
file(GLOB _pidail_expert_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/demo/experts/*.pidail)
list(SORT _pidail_expert_files)
set(PIDAIL_EMBED_LINES "")
set(PIDAIL_EMBED_ENTRIES "")
set(_pidail_embed_index 0)
foreach(_file IN LISTS _pidail_expert_files)
  get_filename_component(_name ${_file} NAME)
  if(_name MATCHES "^(.+)\\.step([1-9][0-9]*)\\.pidail$")
    set(_env ${CMAKE_MATCH_1})
    set(_steps ${CMAKE_MATCH_2})
  elseif(_name MATCHES "^(.+)\\.pidail$")
    set(_env ${CMAKE_MATCH_1})
    set(_steps 0)
  endif()
  if(_file MATCHES "[\"\\]" OR NOT _env MATCHES "^[A-Za-z0-9_.-]+$")
    message(FATAL_ERROR "cannot embed ${_file}: its path or name has characters the build does not quote")
  endif()
  string(APPEND PIDAIL_EMBED_LINES "PIDAIL_EMBED(pidail_embedded_${_pidail_embed_index}, \"${_file}\")\n")
  string(APPEND PIDAIL_EMBED_ENTRIES
    "        {\"${_env}\", ${_steps}, pidail_embedded_${_pidail_embed_index}_begin,\n"
    "         static_cast<size_t>(pidail_embedded_${_pidail_embed_index}_end - pidail_embedded_${_pidail_embed_index}_begin)},\n")
  math(EXPR _pidail_embed_index "${_pidail_embed_index} + 1")
endforeach()
configure_file(demo/embedded_policies.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_policies.cpp @ONLY)
target_sources(pidail_internal PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_policies.cpp)
# The assembler reads the files; the compiler's dependency scan does not see them.
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_policies.cpp PROPERTIES
  OBJECT_DEPENDS "${_pidail_expert_files}")

target_include_directories(pidail_internal PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(pidail_internal
  PUBLIC Threads::Threads
  PUBLIC Eigen3::Eigen
  PRIVATE pidail_warnings BLAS::BLAS ${CMAKE_DL_LIBS} box2d::box2d PkgConfig::PIDAIL_ODE PkgConfig::PIDAIL_CAIRO PkgConfig::PIDAIL_LAPACKE PkgConfig::PIDAIL_ZIP ZLIB::ZLIB PkgConfig::PIDAIL_HDF5 nlohmann_json::nlohmann_json)
target_compile_definitions(pidail_internal PUBLIC PIDAIL_BUILDING_LIBRARY)

# The shared library: the C shims over pidail_internal. Only pidail_* is
# exported (hidden visibility plus a version script), and the SONAME carries
# the minor version while the major is 0, because 0.x minors may break the ABI.
add_library(pidail SHARED
  capi/barrier.cpp
  capi/base_api.cpp
  capi/callback_env.cpp
  capi/callback_policy.cpp
  capi/cluster_api.cpp
  capi/cluster_options.cpp
  capi/prune_api.cpp
  capi/dataset_api.cpp
  capi/demo_api.cpp
  capi/experiment_api.cpp
  capi/gail_api.cpp
  capi/env_api.cpp
  capi/learn_api.cpp
  capi/network_def.cpp
  capi/policy_api.cpp
  capi/ppo_api.cpp
)
add_library(pidail::pidail ALIAS pidail)
target_link_libraries(pidail PRIVATE pidail_internal pidail_warnings)
# Debug information for the shims alone: it describes every public type and
# function, which is what the ABI check (tests/abi, abidiff) compares; the
# rest of the library is unaffected.
target_compile_options(pidail PRIVATE -g)
target_include_directories(pidail PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(PIDAIL_SOVERSION 0.${PROJECT_VERSION_MINOR})
else()
  set(PIDAIL_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
set_target_properties(pidail PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PIDAIL_SOVERSION}
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/capi/exports.map)
target_link_options(pidail PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/capi/exports.map
  -Wl,--no-undefined)
set(PIDAIL_SOVERSION ${PIDAIL_SOVERSION} PARENT_SCOPE)

# The command-line program, a client of the public C API like any other host.
add_executable(pidail_cli
  cli/main.cpp
  cli/dataset_command.cpp
  cli/demo_command.cpp
  cli/experiment_command.cpp
  cli/progress_bar.cpp
  cli/evaluate_command.cpp
  cli/render_command.cpp
)
set_target_properties(pidail_cli PROPERTIES
  OUTPUT_NAME pidail
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(pidail_cli PRIVATE pidail pidail_warnings PkgConfig::PIDAIL_CAIRO)
target_include_directories(pidail_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Where the plotting script is: the source tree when run from a build, the
# installed data folder otherwise.
target_compile_definitions(pidail_cli PRIVATE PIDAIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PIDAIL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/pidail")
