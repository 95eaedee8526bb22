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
_ERRORS = ("RocketsimError", "ConfigError", "DesignError", "MotorNotFoundError", "MotorFileError",
           "EnvironmentModelError", "IntegrationError", "OutputError")
__all__ = list(_API + _ERRORS)


def __getattr__(name):
    if name in _API:
        from rocketsim_cli import api

        return getattr(api, name)
    if name in _ERRORS:
        from rocketsim_cli import errors

        return getattr(errors, name)
    raise AttributeError(f"module 'rocketsim_cli' has no attribute {name!r}")
