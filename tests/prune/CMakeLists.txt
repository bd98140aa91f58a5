# GoogleTest unit tests of src/prune, and its cross-check against numpy
# values made by tests/fixtures/make_prune_fixtures.py.
pidail_add_gtests_in_directory()
target_link_libraries(test_prune_reference_agreement_test PRIVATE nlohmann_json::nlohmann_json)
