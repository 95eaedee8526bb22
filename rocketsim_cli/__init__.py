"""rocketsim: trajectory simulator for passively stable rockets.

Importing the package pulls in nothing heavy; numba, h5py, matplotlib and dask
are imported only by the modules that need them.
"""

__version__ = "0.1.0"
