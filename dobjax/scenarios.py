"""The paper's two test scenarios as (Config, Params, Gains), with keyword overrides.

Scenario 1 (§4): constant wind + gusts + Dryden, front rotor at 60 % from 30 s, `sat` law.
Scenario 2 (§4): no wind, no failure, rotor lag; paper controller vs the baseline of ref. [32].
Scenario 3 (not in the paper): scenario 1 in field conditions, every realism switch on.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from dobjax.params import Config, Gains, Params, paper_gains

_CFG = {f.name for f in dataclasses.fields(Config)}


def _floats(value):
    """A number or a nested sequence of numbers as float / float array; the rest as given."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return value  # left for `params.validate` to name
    return float(arr) if arr.ndim == 0 else arr


def _override(cfg: Config, params: Params, gains: Gains, overrides: dict):
    """Route each keyword to the Config, Params or Gains field of that name."""
    c, p, g = {}, {}, {}
    for name, value in overrides.items():
        if name in _CFG:
            c[name] = value
        elif name in Params._fields:
            p[name] = _floats(value)
        elif name in Gains._fields:
            g[name] = _floats(value)
        else:
            raise ValueError(f"unknown scenario override {name!r}")
    return dataclasses.replace(cfg, **c), params._replace(**p), gains._replace(**g)


def scenario1(**overrides):
    """Test scenario 1 of the paper (Figs 1–7)."""
    cfg = Config(disc="sat", wind=True, dryden=True, failure=True, rotor_lag=False)
    return _override(cfg, Params(), paper_gains(), overrides)


def baseline_gains() -> Gains:
    """Ref. [32] as the paper flies it: Table 4 with L_d = 20 I and no discontinuous terms."""
    return paper_gains()._replace(l=np.zeros(3), Ld=np.full(6, 20.0))


def scenario2(controller: str = "paper", **overrides):
    """Test scenario 2 of the paper (Figs 8–10): rotor lag as unmodeled dynamics."""
    if controller not in ("paper", "baseline"):
        raise ValueError(f"controller must be 'paper' or 'baseline', got {controller!r}")
    cfg = Config(disc="sat", wind=False, dryden=False, failure=False, rotor_lag=True,
                 controller=controller)
    params = Params(x1d=np.array([1.0, 1.0]), x5d=np.array([11.0, math.radians(30.0)]))
    gains = paper_gains() if controller == "paper" else baseline_gains()
    return _override(cfg, params, gains, overrides)


def scenario3(**overrides):
    """Field conditions: scenario 1's wind, gusts, Dryden turbulence and failure, plus rotor lag
    (20 rad/s), motor saturation (thrust-to-weight 2), sensor noise (`Params.noise_std`) and
    250 Hz discrete-time control with one sample of computation delay."""
    cfg = Config(disc="sat", wind=True, dryden=True, failure=True, rotor_lag=True,
                 actuator_limits=True, sensor_noise=True, control_rate=250.0, control_delay=1)
    return _override(cfg, Params(), paper_gains(), overrides)


SCENARIOS = {"scenario1": scenario1, "scenario2": scenario2, "scenario3": scenario3}


def get(name: str, **overrides):
    """A scenario by name, e.g. from a command line."""
    if name not in SCENARIOS:
        raise ValueError(f"unknown scenario {name!r}; choose from {sorted(SCENARIOS)}")
    return SCENARIOS[name](**overrides)
