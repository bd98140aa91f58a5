"""unittest suite of the pidail Python bindings (run with `python3 -m unittest discover`)."""
