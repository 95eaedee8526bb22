"""The kernel's altitude tables reproduce the exact environment profiles closely enough."""

import numpy as np

from rocketsim_cli.config.issues import load_config
from rocketsim_cli.flight.build_environment import H0_M, build_environment, profiles_at
from tests.conftest import CONFIGS


def test_tabulation_error_is_far_below_the_models_error():
    cfg, _ = load_config(CONFIGS / "thesis" / "model-rocket.yaml")
    env = build_environment(cfg)
    rng = np.random.default_rng(1)
    h = np.sort(np.concatenate([rng.uniform(0.1, 50, 2000), rng.uniform(50, 2000, 2000),
                                rng.uniform(2000, 100e3, 2000)]))
    exact = profiles_at(cfg, h)
    u = np.log1p(h / H0_M) / env.u_step

    def lookup(a):
        return np.interp(u, np.arange(len(a)), a)

    assert np.max(np.abs(lookup(env.density_kgm3) / exact["density_kgm3"] - 1)) < 1e-4
    assert np.max(np.abs(lookup(env.temperature_k) - exact["temperature_k"])) < 2e-3  # K
    assert np.max(np.abs(lookup(env.wind_east_mps) - exact["wind_east_mps"])) < 2e-3  # m/s
