# GoogleTest unit tests of src/env, and its cross-checks against numpy and
# Gymnasium (fixtures from tests/fixtures/make_env_fixtures.py and the
# golden recordings copied from the reference pages).
pidail_add_gtests_in_directory()
foreach(_t test_env_numpy_random_test test_env_cartpole_test test_env_lunar_lander_test test_env_pendulum_test)
  if(TARGET ${_t})
    target_link_libraries(${_t} PRIVATE nlohmann_json::nlohmann_json)
  endif()
endforeach()
