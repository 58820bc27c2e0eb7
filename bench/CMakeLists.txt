# Google Benchmark suites (JSON output: --benchmark_format=json).
# Not run by CTest: timing is never a pass/fail test.
