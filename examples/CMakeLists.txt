# Small complete programs over the public C API; each is also run by ctest.
add_executable(dataset_roundtrip c/dataset_roundtrip.c)
target_link_libraries(dataset_roundtrip PRIVATE pidail)
target_compile_options(dataset_roundtrip PRIVATE -Wall -Wextra -pedantic -Werror)

if(PIDAIL_BUILD_TESTS)
  foreach(_kind discrete continuous)
    set(_file ${CMAKE_CURRENT_BINARY_DIR}/roundtrip-${_kind}.npz)
    add_test(NAME examples.dataset_roundtrip_${_kind}_write COMMAND dataset_roundtrip write ${_kind} ${_file})
    add_test(NAME examples.dataset_roundtrip_${_kind}_check COMMAND dataset_roundtrip check ${_kind} ${_file})
    set_tests_properties(examples.dataset_roundtrip_${_kind}_write PROPERTIES FIXTURES_SETUP roundtrip_${_kind})
    set_tests_properties(examples.dataset_roundtrip_${_kind}_check PROPERTIES FIXTURES_REQUIRED roundtrip_${_kind})
  endforeach()
endif()

add_executable(cluster_states c/cluster_states.c)
target_link_libraries(cluster_states PRIVATE pidail)
target_compile_options(cluster_states PRIVATE -Wall -Wextra -pedantic -Werror)
if(PIDAIL_BUILD_TESTS)
  # Three well-separated groups of 396 states: both clusterers must find them.
  add_test(NAME examples.cluster_states COMMAND cluster_states)
  set_tests_properties(examples.cluster_states PROPERTIES PASS_REGULAR_EXPRESSION
    "k-means, k = 3, standardised: +3 clusters, sizes 396 396 396.*re-cut into 3 clusters: +3 clusters, sizes 396 396 396")
endif()

add_executable(prune_demonstrations c/prune_demonstrations.c)
target_link_libraries(prune_demonstrations PRIVATE pidail m)
target_compile_options(prune_demonstrations PRIVATE -Wall -Wextra -pedantic -Werror)
if(PIDAIL_BUILD_TESTS)
  # Every pruner reports a kept share and scores; the pipeline keeps some, not all.
  add_test(NAME examples.prune_demonstrations COMMAND prune_demonstrations)
  set_tests_properties(examples.prune_demonstrations PROPERTIES PASS_REGULAR_EXPRESSION
    "8000 transitions, 64 k-means groups.*group dispersion +[1-9][0-9.]*% +0[.][0-9]+.*action frequency +[1-9][0-9.]*%.*pidail_prune_with_kmeans: [1-7][0-9][0-9][0-9] of 8000 transitions kept")
endif()

add_executable(clone_expert c/clone_expert.c)
target_link_libraries(clone_expert PRIVATE pidail)
target_compile_options(clone_expert PRIVATE -Wall -Wextra -pedantic -Werror)
if(PIDAIL_BUILD_TESTS)
  # CartPole: the clone must score the limit like its expert.
  add_test(NAME examples.clone_expert COMMAND clone_expert CartPole-v1 "" 10 6)
  set_tests_properties(examples.clone_expert PROPERTIES PASS_REGULAR_EXPRESSION
    "expert +500\\.0 .*clone +(4[89][0-9]|500)\\.[0-9]")
endif()

add_executable(learn_with_demonstrations c/learn_with_demonstrations.c)
target_link_libraries(learn_with_demonstrations PRIVATE pidail)
target_compile_options(learn_with_demonstrations PRIVATE -Wall -Wextra -pedantic -Werror)
if(PIDAIL_BUILD_TESTS)
  # A short DQfD run on CartPole with 5 expert episodes and 2,000
  # pretraining updates: the greedy policy must reach the 200s within 3,000
  # environment steps.
  add_test(NAME examples.learn_with_demonstrations COMMAND learn_with_demonstrations dqfd CartPole-v1 5 3000 1000 1 "" 2000)
  set_tests_properties(examples.learn_with_demonstrations PROPERTIES PASS_REGULAR_EXPRESSION
    "final policy over 100 episodes: (2[0-9][0-9]|3[0-9][0-9]|4[0-9][0-9]|500)[.]")
endif()

# The dlopen host links nothing of pidail: it loads the library at run time.
add_executable(dlopen_host dlopen_host/dlopen_host.c)
target_include_directories(dlopen_host PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(dlopen_host PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(dlopen_host PRIVATE -Wall -Wextra -pedantic -Werror)
if(PIDAIL_BUILD_TESTS)
  # Right of x = 0.5 the host's demonstrator dithers: the most dispersed groups
  # are there, so pruning removes nearly every deviated step.
  add_test(NAME examples.dlopen_host COMMAND dlopen_host $<TARGET_FILE:pidail>)
  set_tests_properties(examples.dlopen_host PROPERTIES PASS_REGULAR_EXPRESSION
    "loaded .*ABI [0-9]+.*kept [0-9]+ of [0-9]+ transitions; of the deviated steps, recall (0[.]9[0-9]|1[.]00), precision 0[.][4-9][0-9]")
  # It must really link nothing of pidail.
  add_test(NAME examples.dlopen_host_links_nothing
    COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:dlopen_host> -P ${CMAKE_CURRENT_SOURCE_DIR}/dlopen_host/check_no_pidail.cmake)
endif()

add_executable(quickstart c/quickstart.c)
target_link_libraries(quickstart PRIVATE pidail)
target_compile_options(quickstart PRIVATE -Wall -Wextra -pedantic -Werror)
if(PIDAIL_BUILD_TESTS)
  add_test(NAME examples.quickstart COMMAND quickstart 0)
  set_tests_properties(examples.quickstart PROPERTIES PASS_REGULAR_EXPRESSION
    "all +[0-9]+ +[0-9.]+ \\+- +[0-9.]+.*pruned +[0-9]+ +[0-9.]+ \\+- +[0-9.]+.*precision 0[.][0-9]+, recall 0[.][0-9]+")
endif()

add_executable(host_environment c/host_environment.c)
target_link_libraries(host_environment PRIVATE pidail)
target_compile_options(host_environment PRIVATE -Wall -Wextra -pedantic -Werror)
if(PIDAIL_BUILD_TESTS)
  # The host's demonstrator means "left" everywhere: the pruned clone walks
  # to the goal in every episode.
  add_test(NAME examples.host_environment COMMAND host_environment)
  set_tests_properties(examples.host_environment PROPERTIES PASS_REGULAR_EXPRESSION
    "action frequency kept [0-9]+ \\(removed: precision (0[.]9[0-9]|1[.]00).*, 1[.]00 from the pruned demonstrations")
endif()

add_executable(walk_robot c/walk_robot.c)
target_link_libraries(walk_robot PRIVATE pidail m)
target_compile_options(walk_robot PRIVATE -Wall -Wextra -pedantic -Werror)
if(PIDAIL_BUILD_TESTS)
  # HalfCheetahODE-v0 from seed 0: the hand-tuned gait must run at least 50 m
  # farther than zero action in the 1,000 steps (about 88 m against 0.04 m).
  add_test(NAME examples.walk_robot COMMAND walk_robot 0)
  set_tests_properties(examples.walk_robot PROPERTIES PASS_REGULAR_EXPRESSION
    "the gait ran ([5-9][0-9]|[1-9][0-9][0-9]+)[.][0-9]+ m farther than zero action" TIMEOUT 60)
endif()

# The same quickstart in the languages of bindings/: each prints the C
# quickstart's table. Not in sanitizer builds (see tests/bindings).
if(PIDAIL_BUILD_TESTS AND NOT PIDAIL_SANITIZE)
  set(_quickstart_table "all +[0-9]+ +[0-9.]+ \\+- +[0-9.]+.*pruned +[0-9]+ +[0-9.]+ \\+- +[0-9.]+.*precision 0[.][0-9]+, recall 0[.][0-9]+")
  if(PIDAIL_PYTHON)
    add_test(NAME examples.python_quickstart
      COMMAND ${CMAKE_COMMAND} -E env PIDAIL_LIBRARY=$<TARGET_FILE:pidail>
              PYTHONPATH=${PROJECT_SOURCE_DIR}/bindings/python PYTHONDONTWRITEBYTECODE=1
              ${PIDAIL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/quickstart.py 0)
    set_tests_properties(examples.python_quickstart PROPERTIES PASS_REGULAR_EXPRESSION "${_quickstart_table}")
  endif()
  if(PIDAIL_CARGO)
    # After bindings.rust has built the crates into the same target folder.
    add_test(NAME examples.rust_quickstart
      COMMAND ${CMAKE_COMMAND} -E env PIDAIL_LIB_DIR=$<TARGET_FILE_DIR:pidail>
              CARGO_TARGET_DIR=${PROJECT_BINARY_DIR}/tests/bindings/rust-target
              ${PIDAIL_CARGO} run --offline --quiet --manifest-path ${PROJECT_SOURCE_DIR}/bindings/rust/Cargo.toml
              -p pidail --example quickstart -- 0)
    set_tests_properties(examples.rust_quickstart PROPERTIES PASS_REGULAR_EXPRESSION "${_quickstart_table}"
      FIXTURES_REQUIRED rust_built TIMEOUT 900)
  endif()
  if(PIDAIL_JULIA)
    add_test(NAME examples.julia_quickstart
      COMMAND ${CMAKE_COMMAND} -E env PIDAIL_LIBRARY=$<TARGET_FILE:pidail>
              ${PIDAIL_JULIA} --project=${PROJECT_SOURCE_DIR}/bindings/julia/Pidail.jl
              ${CMAKE_CURRENT_SOURCE_DIR}/julia/quickstart.jl 0)
    set_tests_properties(examples.julia_quickstart PROPERTIES PASS_REGULAR_EXPRESSION "${_quickstart_table}")
  endif()
endif()

add_executable(train_sac c/train_sac.c)
target_link_libraries(train_sac PRIVATE pidail)
target_compile_options(train_sac PRIVATE -Wall -Wextra -pedantic -Werror)
if(PIDAIL_BUILD_TESTS)
  # Pendulum-v1 in 6,000 steps with 2 x 64 networks and rl-zoo's learning
  # rate: the deterministic policy must score better than -400 over 100
  # episodes (random play: about -1200). One OpenBLAS thread: these products
  # are small, and the run's time stays steady beside the other tests.
  add_test(NAME examples.train_sac COMMAND train_sac Pendulum-v1 6000 1e-3 64 1)
  set_tests_properties(examples.train_sac PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1"
    PASS_REGULAR_EXPRESSION "final policy over 100 episodes: -([1-3][0-9][0-9]|[0-9][0-9]?)[.][0-9]")
endif()

add_executable(imitate_expert c/imitate_expert.c)
target_link_libraries(imitate_expert PRIVATE pidail)
target_compile_options(imitate_expert PRIVATE -Wall -Wextra -pedantic -Werror)
if(PIDAIL_BUILD_TESTS)
  # A brief BC run on the Hopper's expert: the program runs end to end and
  # scores the expert and the imitation on the same episodes.
  add_test(NAME examples.imitate_expert
    COMMAND imitate_expert HopperODE-v0 bc --episodes=2 --steps=2 --final_episodes=2)
  set_tests_properties(examples.imitate_expert PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1"
    PASS_REGULAR_EXPRESSION "HopperODE-v0 expert: [0-9.]+ [+]- [0-9.]+ over 2 episodes; 2 demonstrated episodes.*bc seed 0: [-0-9.]+ [+]- [0-9.]+ over 2 episodes .* % of the expert")
  # The short version of docs/results.md's BC target on AntODE-v0 (25 episodes, 50 epochs: 103-111 %
  # of the expert): 5 episodes, 20 epochs, 10 scored episodes must reach half the expert's return
  # (71 % on the development VM).
  add_test(NAME examples.imitate_expert_bc_ant_short
    COMMAND imitate_expert AntODE-v0 bc --episodes=5 --steps=20 --final_episodes=10 --require_percent=50)
  set_tests_properties(examples.imitate_expert_bc_ant_short PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
endif()

add_executable(train_expert c/train_expert.c)
target_link_libraries(train_expert PRIVATE pidail)
target_compile_options(train_expert PRIVATE -Wall -Wextra -pedantic -Werror)
if(PIDAIL_BUILD_TESTS)
  # A short run with three evaluations: each one's lent policy is saved as a
  # checkpoint, and the saved files load back (the CTest script checks them).
  add_test(NAME examples.train_expert
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:train_expert> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/train_expert_test
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_train_expert.cmake)
  set_tests_properties(examples.train_expert PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
endif()
