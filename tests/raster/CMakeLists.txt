# tests for raster/ (added with the raster issue)
