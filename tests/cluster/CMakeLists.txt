# GoogleTest unit tests of src/cluster, and its cross-checks against the
# scikit-learn / scipy fixtures made by tests/fixtures/make_cluster_fixtures.py.
pidail_add_gtests_in_directory()
target_link_libraries(test_cluster_sklearn_agreement_test PRIVATE nlohmann_json::nlohmann_json)
