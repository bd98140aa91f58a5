# GoogleTest unit tests of src/demo: the built-in experts and collect().
pidail_add_gtests_in_directory()
