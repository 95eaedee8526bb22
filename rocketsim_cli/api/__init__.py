"""The Python interface: the engine of the command line, for scripts and notebooks.

    import rocketsim_cli as rs

    case = rs.load("configs/examples/model-rocket.yaml", {"environment.wind.speed": "5 m/s"})
    flight = case.fly()
    flight.summary["apogee_m"]          # the summary of `rocketsim fly --json`
    flight.to_dataframe()               # the series, one column per quantity, units in .attrs
    flight.plot("out/")                 # the figures of `rocketsim fly --plot`

Every command of the CLI is built on this module; what it accepts and returns is kept stable.
"""

from rocketsim_cli.api.case import Case, fly, load
from rocketsim_cli.api.dispersion import Dispersion
from rocketsim_cli.api.flight import Flight, read

__all__ = ["Case", "Dispersion", "Flight", "fly", "load", "read"]
