# The pidail program as a user runs it.
set(_pidail $<TARGET_FILE:pidail_cli>)
set(_out ${CMAKE_CURRENT_BINARY_DIR})

# The demo in its quick form (2 seeds, 5 episodes, 3 epochs): both
# experiments finish every run, and the sample dataset is written.
add_test(NAME cli.demo COMMAND ${_pidail} demo --quick --no-plots --out ${_out}/demo)
set_tests_properties(cli.demo PROPERTIES
  PASS_REGULAR_EXPRESSION "cartpole-demonstrations.npz.*CartPole-v1, BC, 2 seeds; 18 of 18 runs finished.*\\| k-means k=50 \\| action_frequency \\|.*LunarLander-v3, BC, 2 seeds; 18 of 18 runs finished"
  FIXTURES_SETUP cli_demo_file)

add_test(NAME cli.dataset_info COMMAND ${_pidail} dataset info ${_out}/demo/cartpole-demonstrations.npz)
set_tests_properties(cli.dataset_info PROPERTIES
  PASS_REGULAR_EXPRESSION "episodes +5 .*discrete, 2 choices.*ground truth known"
  FIXTURES_REQUIRED cli_demo_file)

# An experiment from a file, and a config with a bad field (named by its path).
add_test(NAME cli.experiment COMMAND ${_pidail} experiment ${CMAKE_CURRENT_SOURCE_DIR}/small_experiment.json
  --out ${_out}/experiment --no-plots)
set_tests_properties(cli.experiment PROPERTIES
  PASS_REGULAR_EXPRESSION "4 of 4 runs finished.*\\| k-means k=10 \\| outcome_dispersion \\|.*Results: .*experiment/")
add_test(NAME cli.experiment_bad_config COMMAND ${_pidail} experiment ${CMAKE_CURRENT_SOURCE_DIR}/bad_experiment.json
  --out ${_out}/bad)
set_tests_properties(cli.experiment_bad_config PROPERTIES
  PASS_REGULAR_EXPRESSION "config.learner.epochs is 0; expected an integer 1 .. 1000000")
# Hostile configs: an endless file is refused at 4 MiB, a missing one says
# why, and a number past double's range names its field.
add_test(NAME cli.experiment_endless_config COMMAND ${_pidail} experiment /dev/zero --out ${_out}/zero)
set_tests_properties(cli.experiment_endless_config PROPERTIES
  PASS_REGULAR_EXPRESSION "'/dev/zero' is larger than 4 MiB")
add_test(NAME cli.experiment_missing_config COMMAND ${_pidail} experiment ${_out}/no-such-config.json)
set_tests_properties(cli.experiment_missing_config PROPERTIES
  PASS_REGULAR_EXPRESSION "cannot read '.*no-such-config.json': No such file or directory")
add_test(NAME cli.experiment_number_overflow COMMAND ${_pidail} experiment ${CMAKE_CURRENT_SOURCE_DIR}/overflow_experiment.json
  --out ${_out}/overflow)
set_tests_properties(cli.experiment_number_overflow PROPERTIES
  PASS_REGULAR_EXPRESSION "config.seeds holds a number out of range")

add_test(NAME cli.dataset_convert COMMAND ${_pidail} dataset convert ${_out}/demo/cartpole-demonstrations.npz ${_out}/converted.npz)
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
add_test(NAME cli.demo_bad_seeds COMMAND ${_pidail} demo --seeds 0)
set_tests_properties(cli.demo_bad_seeds PROPERTIES WILL_FAIL TRUE)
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
# The legged robots' trained experts act by default; Pendulum-v1 has none:
# random actions by default, --policy expert refused.
foreach(_robot HopperODE-v0 Walker2dODE-v0 HalfCheetahODE-v0 AntODE-v0)
  add_test(NAME cli.render_${_robot} COMMAND ${_pidail} render ${_robot} --frames 3 --size 90x60 --out ${_out}/${_robot})
  set_tests_properties(cli.render_${_robot} PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote 3 frames \\(90 x 60\\) of ${_robot}, seed 0, expert actions")
endforeach()
add_test(NAME cli.render_no_expert COMMAND ${_pidail} render Pendulum-v1 --policy expert --out ${_out}/pendulum_expert)
set_tests_properties(cli.render_no_expert PROPERTIES WILL_FAIL TRUE)
# pidail evaluate: a robot's checkpoint scored; bad arguments refused by name.
add_test(NAME cli.evaluate_checkpoint
  COMMAND ${_pidail} evaluate HopperODE-v0 --expert-options checkpoint=50000 --episodes 2 --seed 7)
set_tests_properties(cli.evaluate_checkpoint PROPERTIES
  PASS_REGULAR_EXPRESSION "HopperODE-v0, expert checkpoint=50000: mean return [0-9.]+ [+]- [0-9.]+ \\(std [0-9.]+\\) over 2 episodes from seed 7")
# The continuous lander's env options choose its expert's action space, as in pidail render.
add_test(NAME cli.evaluate_continuous_lander
  COMMAND ${_pidail} evaluate LunarLander-v3 --options continuous=1 --episodes 1 --seed 3)
set_tests_properties(cli.evaluate_continuous_lander PROPERTIES
  PASS_REGULAR_EXPRESSION "LunarLander-v3, expert continuous=1: mean return [-0-9.]+ [+]- [0-9.]+ \\(std [0-9.]+\\) over 1 episode from seed 3")
add_test(NAME cli.evaluate_missing_checkpoint COMMAND ${_pidail} evaluate HopperODE-v0 --expert-options checkpoint=3)
set_tests_properties(cli.evaluate_missing_checkpoint PROPERTIES
  PASS_REGULAR_EXPRESSION "checkpoint is 3; the HopperODE-v0 expert has checkpoints after")
add_test(NAME cli.evaluate_bad_episodes COMMAND ${_pidail} evaluate CartPole-v1 --episodes -4)
set_tests_properties(cli.evaluate_bad_episodes PROPERTIES PASS_REGULAR_EXPRESSION "--episodes is '-4'; expected 1 .. 1000000")
add_test(NAME cli.render_bad_policy COMMAND ${_pidail} render CartPole-v1 --policy clever --out ${_out}/frames)
set_tests_properties(cli.render_bad_policy PROPERTIES WILL_FAIL TRUE)
