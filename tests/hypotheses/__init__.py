"""Makes the test modules of this folder a package, so that their names (test_bad_input)
may repeat in other folders."""
