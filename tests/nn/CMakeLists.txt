# GoogleTest unit tests of src/nn: gradient checks by finite differences for
# every layer and loss, Adam against a hand computation, initialisations.
pidail_add_gtests_in_directory()
