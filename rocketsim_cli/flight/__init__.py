"""Flights: config -> FlightModel (build), the numba kernel, and FlightResult."""
