"""A sample -> a flight model, rebuilding only what the sample changed.

- wind and gust paths: only the wind columns of the altitude table (and the gust arrays) are recomputed;
- atmosphere paths: the environment tables are rebuilt, the rocket is kept;
- rail paths and `rocket.drag.scale`: kernel parameters and the drag tables' factor;
- anything else (geometry, masses, motors): the whole model is rebuilt.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from rocketsim_cli.flight.kernel import layout as L


def _kind(path: str) -> str:
    if path.startswith(("environment.wind", "environment.gusts", "environment.turbulence")):
        return "wind"
    if path.startswith(("environment.atmosphere", "environment.date", "environment.month")):
        return "atmosphere"
    if path.startswith("site.rail.") or path == "rocket.drag.scale":
        return "scalar"
    return "rebuild"


_ADAPTER = []


def _wind_adapter():
    if not _ADAPTER:
        from pydantic import TypeAdapter

        from rocketsim_cli.config.models.environment import Wind

        _ADAPTER.append(TypeAdapter(Wind))
    return _ADAPTER[0]


class ModelFactory:
    """Holds the base document and model; makes the model of each sample."""

    def __init__(self, doc, library=None):
        from rocketsim_cli.config.issues import validate
        from rocketsim_cli.flight.build import build_flight_model

        self.doc = doc
        self.library = library
        self.base_cfg = validate(doc)
        self.base = build_flight_model(self.base_cfg, library)

    def with_turbulence(self, overrides: list[str], paths: list[str], index: int):
        """A sample's own frozen gust field when the config has turbulence (and the sample does not set it):
        realization = the sample's index, so the same sample flies the same gusts again."""
        tb = self.base_cfg.environment.turbulence
        if tb.model == "none" or any(p.startswith("environment.turbulence") for p in paths):
            return overrides, paths
        return overrides + [f"environment.turbulence.realization={int(index)}"], \
            paths + ["environment.turbulence.realization"]

    def config_for(self, overrides: list[str], paths: list[str] | None = None):
        from rocketsim_cli.config.issues import validate
        from rocketsim_cli.config.loader import apply_overrides

        if paths and all(p.startswith("environment.wind.") for p in paths):
            # only the wind changed: set and validate that part, keep the rest of the validated base config
            import copy

            from pydantic import ValidationError

            from rocketsim_cli.config.loader import parse_scalar, parse_set_path, set_path

            wind_data = copy.deepcopy(self.doc.data.get("environment", {}).get("wind", {}))
            for text in overrides:
                path, value = text.split("=", 1)
                set_path(wind_data, parse_set_path(path)[2:], parse_scalar(value))
            try:
                wind = _wind_adapter().validate_python(wind_data)
            except ValidationError:
                return validate(apply_overrides(self.doc, overrides, origin="dispersion sample"))  # names the problem with its path
            env = self.base_cfg.environment.model_copy(update={"wind": wind})
            return self.base_cfg.model_copy(update={"environment": env})
        return validate(apply_overrides(self.doc, overrides, origin="dispersion sample"))

    def model_for(self, overrides: list[str], paths: list[str]):
        from rocketsim_cli.flight.build import build_flight_model, gust_arrays, launch_state
        from rocketsim_cli.flight.build_environment import build_environment, wind_vectors

        cfg = self.config_for(overrides, paths)
        kinds = {_kind(p) for p in paths}
        if "rebuild" in kinds:
            return build_flight_model(cfg, self.library)
        base = self.base
        km = base.kernel
        env = base.environment
        if "atmosphere" in kinds:
            env = build_environment(cfg)
            atm = np.empty_like(km.atm)
            for col, arr in ((L.A_T, env.temperature_k), (L.A_P, env.pressure_pa), (L.A_RHO, env.density_kgm3),
                             (L.A_SOUND, env.sound_speed_mps), (L.A_MU, env.viscosity_pas),
                             (L.A_WE, env.wind_east_mps), (L.A_WN, env.wind_north_mps)):
                atm[:, col] = arr
            km = km._replace(atm=atm)
        elif "wind" in kinds:
            atm = km.atm.copy()
            atm[:, L.A_WE], atm[:, L.A_WN] = wind_vectors(cfg, env.height_m)
            gt, ge, gn = gust_arrays(cfg, env)
            km = km._replace(atm=atm, gust_t=gt, gust_e=ge, gust_n=gn)
        liftoff, y0 = base.liftoff_s, base.y0
        if "scalar" in kinds:
            p = km.params.copy()
            y0, liftoff = launch_state(cfg, base.assembly, p)
            cd = km.cd
            if cfg.rocket.drag.scale != self.base_cfg.rocket.drag.scale:
                cd = km.cd * (cfg.rocket.drag.scale / self.base_cfg.rocket.drag.scale)
            km = km._replace(params=p, cd=cd)
        return dataclasses.replace(base, kernel=km, liftoff_s=liftoff, y0=y0)
