# raycast benchmarks (raycast issue)
