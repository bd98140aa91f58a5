# GoogleTest unit tests of src/learn: behavior cloning and evaluation.
pidail_add_gtests_in_directory()
