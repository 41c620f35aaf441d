"""Benchmarks: each module here has a ``main()`` that measures and prints a table (``make bench``)."""
