# Google Benchmark programs. They are built with the suite but never run as
# timed tests; run them directly, or through the comparison scripts.
add_executable(bench_dataset dataset_bench.cpp)
target_link_libraries(bench_dataset PRIVATE pidail_internal pidail_warnings benchmark::benchmark)
# Built in every configuration so it keeps compiling; ctest only checks that
# it starts and runs one quick case, not how fast.
add_test(NAME bench.dataset_smoke COMMAND bench_dataset --benchmark_filter=BM_Select --benchmark_min_time=0.01)

# Clustering through the public C API only, so it links the shared library.
# The 1M-point k-means case is registered only with --large.
add_executable(bench_cluster cluster_bench.cpp)
target_link_libraries(bench_cluster PRIVATE pidail pidail_warnings benchmark::benchmark)
add_test(NAME bench.cluster_smoke
  COMMAND bench_cluster --benchmark_filter=^BM_Agglomerative/single/10000x8/ --benchmark_min_time=0.01)

# Pruning 1M transitions in 1,000 groups through the public C API.
add_executable(bench_prune prune_bench.cpp)
target_link_libraries(bench_prune PRIVATE pidail pidail_warnings benchmark::benchmark)
add_test(NAME bench.prune_smoke
  COMMAND bench_prune --benchmark_filter=^BM_Prune/discrete4/group_dispersion/variance$ --benchmark_min_time=0.01)

# Environment stepping through the public C API.
add_executable(bench_env env_bench.cpp)
target_link_libraries(bench_env PRIVATE pidail pidail_warnings benchmark::benchmark)
add_test(NAME bench.env_smoke COMMAND bench_env --benchmark_filter=BM_CartPoleStep --benchmark_min_time=0.01)
add_test(NAME bench.legged_smoke COMMAND bench_env --benchmark_filter=BM_LeggedStep/0/0 --benchmark_min_time=0.01)

# Neural-network training steps and batch-1 inference (internal API).
add_executable(bench_nn nn_bench.cpp)
target_link_libraries(bench_nn PRIVATE pidail_internal pidail_warnings benchmark::benchmark)
add_test(NAME bench.nn_smoke COMMAND bench_nn --benchmark_filter=BM_ActOne --benchmark_min_time=0.01)

# DQfD and SQIL: gradient updates and training-loop steps per second.
add_executable(bench_value_learning value_learning_bench.cpp)
target_link_libraries(bench_value_learning PRIVATE pidail_internal pidail_warnings benchmark::benchmark)
add_test(NAME bench.value_learning_smoke
  COMMAND bench_value_learning --benchmark_filter=BM_SqilTrainingLoop --benchmark_min_time=0.01)

# One PPO minibatch update (internal API); compare/compare_ppo_torch.py runs it against PyTorch.
add_executable(bench_ppo ppo_bench.cpp)
target_link_libraries(bench_ppo PRIVATE pidail_internal pidail_warnings benchmark::benchmark)
add_test(NAME bench.ppo_smoke COMMAND bench_ppo --benchmark_filter=BM_PpoUpdate_discrete_64 --benchmark_min_time=0.01)
# SAC: one gradient step (SB3's networks, batch 256) and the training loop.
add_executable(bench_sac sac_bench.cpp)
target_link_libraries(bench_sac PRIVATE pidail_internal pidail_warnings benchmark::benchmark)
add_test(NAME bench.sac_smoke COMMAND bench_sac --benchmark_filter=BM_SacUpdate/3/1 --benchmark_min_time=0.01)
