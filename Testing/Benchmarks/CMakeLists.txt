# Tests of Benchmarks
