# raster benchmarks (raster issue)
