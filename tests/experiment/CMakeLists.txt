# GoogleTest unit tests of src/experiment: the configuration, the runner, the reports.
pidail_add_gtests_in_directory()
