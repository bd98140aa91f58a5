# GoogleTest unit tests of src/core: one executable per *_test.cpp.
pidail_add_gtests_in_directory()
