"""rocketsim: trajectory simulator for passively stable rockets.

    import rocketsim_cli as rs
    flight = rs.fly("configs/examples/model-rocket.yaml", {"environment.wind.speed": "5 m/s"})
    flight.summary["apogee_m"], flight.to_dataframe()

The names below (load, fly, read, Case, Flight, Dispersion) are the Python API, `rocketsim_cli.api`.
Importing the package pulls in nothing heavy; numba, h5py, matplotlib and dask are imported only by the
modules that need them.
"""

from rocketsim_cli.version import __version__  # noqa: F401  (re-exported)

_API = ("Case", "Dispersion", "Flight", "fly", "load", "read")
__all__ = list(_API)


def __getattr__(name):
    if name in _API:
        from rocketsim_cli import api

        return getattr(api, name)
    raise AttributeError(f"module 'rocketsim_cli' has no attribute {name!r}")
