# GoogleTest unit tests of src/cluster, and its cross-checks against the
# scikit-learn / scipy fixtures made by tests/fixtures/make_cluster_fixtures.py.
pidail_add_gtests_in_directory()
target_link_libraries(test_cluster_sklearn_agreement_test PRIVATE nlohmann_json::nlohmann_json)
# The unit tests share cluster_fixtures.hpp's helpers (which include nlohmann/json).
foreach(_t test_cluster_kmeans_test test_cluster_agglomerative_test)
  if(TARGET ${_t})
    target_link_libraries(${_t} PRIVATE nlohmann_json::nlohmann_json)
  endif()
endforeach()
