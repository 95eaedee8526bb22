"""Result files: HDF5, CSV, JSON summary, KML, OpenRocket import."""
