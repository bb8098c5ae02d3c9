# Tests of benchmarks/ (filled in with the code they test).
