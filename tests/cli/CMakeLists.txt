# The pidail program as a user runs it.
set(_pidail $<TARGET_FILE:pidail_cli>)
set(_out ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME cli.demo COMMAND ${_pidail} demo --out ${_out}/demo --episodes 50 --seed 3)
set_tests_properties(cli.demo PROPERTIES
  PASS_REGULAR_EXPRESSION "loaded it back: every column identical.*deviations removed +[0-9]+ +50 +0\\.0%"
  FIXTURES_SETUP cli_demo_file)

add_test(NAME cli.dataset_info COMMAND ${_pidail} dataset info ${_out}/demo/corridor-demos.npz)
set_tests_properties(cli.dataset_info PROPERTIES
  PASS_REGULAR_EXPRESSION "episodes +50 .*discrete, 2 choices.*ground truth known"
  FIXTURES_REQUIRED cli_demo_file)

add_test(NAME cli.dataset_convert COMMAND ${_pidail} dataset convert ${_out}/demo/corridor-demos.npz ${_out}/converted.npz)
set_tests_properties(cli.dataset_convert PROPERTIES
  PASS_REGULAR_EXPRESSION "wrote .*converted.npz" FIXTURES_REQUIRED cli_demo_file)

# Failures: a message naming the file and a non-zero exit status.
add_test(NAME cli.dataset_info_missing_file COMMAND ${_pidail} dataset info ${_out}/no-such-file.npz)
set_tests_properties(cli.dataset_info_missing_file PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.dataset_info_missing_file_message COMMAND ${_pidail} dataset info ${_out}/no-such-file.npz)
set_tests_properties(cli.dataset_info_missing_file_message PROPERTIES
  PASS_REGULAR_EXPRESSION "no file '.*no-such-file.npz'.*not found")
add_test(NAME cli.unknown_command COMMAND ${_pidail} frobnicate)
set_tests_properties(cli.unknown_command PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.demo_bad_episodes COMMAND ${_pidail} demo --episodes 0)
set_tests_properties(cli.demo_bad_episodes PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.version COMMAND ${_pidail} version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^pidail ${PROJECT_VERSION} \\(ABI [0-9]+\\)")

# render: an episode of a built-in env with its expert, one PNG per frame.
add_test(NAME cli.render_cartpole COMMAND ${_pidail} render CartPole-v1 --frames 5 --size 120x80 --out ${_out}/frames)
set_tests_properties(cli.render_cartpole PROPERTIES
  PASS_REGULAR_EXPRESSION "wrote 5 frames \\(120 x 80\\) of CartPole-v1, seed 0")
add_test(NAME cli.render_unknown_env COMMAND ${_pidail} render Pong-v5 --out ${_out}/frames)
set_tests_properties(cli.render_unknown_env PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.render_bad_size COMMAND ${_pidail} render CartPole-v1 --size 10by10)
set_tests_properties(cli.render_bad_size PROPERTIES WILL_FAIL TRUE)
