# DEM engine
