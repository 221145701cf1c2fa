# shot tests
