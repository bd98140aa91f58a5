# GoogleTest unit tests of src/data: one executable per *_test.cpp.
pidail_add_gtests_in_directory()
# The HDF5 importer tests read the facts make_hdf5_fixtures.py wrote as JSON.
target_link_libraries(test_data_hdf5_minari_test PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(test_data_hdf5_d4rl_test PRIVATE nlohmann_json::nlohmann_json)

# The .npy/.npz tests read numpy-made reference data (JSON fixtures); the
# .npz tests also inspect the archives pidail writes with libzip.
target_link_libraries(test_data_npy_test PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(test_data_npz_test PRIVATE nlohmann_json::nlohmann_json PkgConfig::PIDAIL_ZIP)

# The error-handler test installs HDF5 error handlers of its own, so it alone
# sees HDF5's headers (pidail keeps them private to its sources).
target_link_libraries(test_data_hdf5_error_handler_test PRIVATE nlohmann_json::nlohmann_json PkgConfig::PIDAIL_HDF5)
