"""Input and output at the edges: results as labelled Datasets and NetCDF files
(:mod:`cablebody.io.datasets`, which imports xarray) and the case files that ship inside
the package (:mod:`cablebody.io.embedded`).
"""
