# Google Benchmark programs. They are built with the suite but never run as
# timed tests; run them directly, or through the comparison scripts.
add_executable(bench_dataset dataset_bench.cpp)
target_link_libraries(bench_dataset PRIVATE pidail_internal pidail_warnings benchmark::benchmark)
# Built in every configuration so it keeps compiling; ctest only checks that
# it starts and runs one quick case, not how fast.
add_test(NAME bench.dataset_smoke COMMAND bench_dataset --benchmark_filter=BM_Select --benchmark_min_time=0.01)
