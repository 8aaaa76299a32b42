"""The robust tuning problem: which flights the tuner trains on, and which it is judged on.

Training flight i of a scenario is flight `TRAIN_OFFSET + i` of the sweep's seed scheme
(`tuning.montecarlo.flight_inputs`: plant drawn from the uncertainty spec, turbulence key), the
validation flights are flights 0 … N−1 of the same scheme: disjoint from training, and
`python -m tuning.sweep --seed S --seeds N` (same spec, horizon, scenario) re-flies them exactly.
Monitor flights (`--monitor`, an early stop) are flights `MONITOR_OFFSET + i`, disjoint from both.

By default the draws are fixed for the whole run (common random numbers): every step is judged on
the same flights, so the safeguard's "worse than the best point" is a statement about the gains,
not about a new batch of turbulence. With `--resample`, step s trains on flights
`train_start(s, seeds)` + i instead, fresh at every step (stochastic gradient descent on the spec's
distribution, which a fixed batch lets the descent overfit), and the safeguard judges the best
point again on each step's flights, so that its comparisons stay between gains on common flights.
Generalisation is checked where it matters, on the validation flights.

The failure is put inside the horizon: where the spec's onset t_fail can fall outside
[settle, settle + ONSET_SPAN·(horizon − settle)] (or the scenario's nominal onset does), it is
redrawn uniformly inside it (`fit_onset`), so every training and validation flight meets the
failure inside its late window and flies the last 30 % of that window after it. With
`--validate-horizon H` the gate flies H s flights instead, and only an onset past the end of the
late window is redrawn (`span` 1): with the sweep's horizon those are the sweep's own flights
0 … N−1, failure onsets and all.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp

from dobjax import scenarios
from dobjax.params import Config, Gains, Params
from tuning import cost, programs, uncertainty
from tuning.montecarlo import flight_inputs

TRAIN_OFFSET = 1 << 30  # training flights are sweep flights TRAIN_OFFSET + i: disjoint from 0…N−1
MONITOR_OFFSET = 3 << 29  # monitor flights (`--monitor`) MONITOR_OFFSET + i: disjoint from both
MAX_FLIGHTS = MONITOR_OFFSET - TRAIN_OFFSET  # training or monitor flights per scenario, at most
ONSET_SPAN = 0.7  # the failure starts within the first 70 % of the late window


def train_start(step: int, seeds: int) -> int:
    """First training flight of step `step` with resampling: its own block of `seeds` flights
    after TRAIN_OFFSET (step 0's are the fixed draws')."""
    return TRAIN_OFFSET + step * seeds


def fit_onset(spec: uncertainty.Spec, cfg: Config, nominal: Params, settle: float,
              span: float = ONSET_SPAN):
    """The spec with t_fail inside [settle, settle + span (horizon − settle)], where the
    scenario has a failure; settle < horizon."""
    if not cfg.failure:
        return spec
    lo, hi = settle, settle + span * (cfg.horizon - settle)
    entries = dict(spec)
    dist = entries.get("t_fail")
    support = dist.support() if dist is not None else (nominal.t_fail,) * 2
    if dist is not None and dist.relative:
        support = tuple(nominal.t_fail * s for s in support)
    if lo <= support[0] and support[1] <= hi:
        return spec
    entries["t_fail"] = uncertainty.Dist("uniform", lo, hi, False)
    return uncertainty.canonical(entries)


def late_window(cfg: Config, settle: float) -> float:
    """Start of the window a scenario's tracking is judged on: `settle`, or 0 (the whole flight)
    where nothing disturbs the flight after the set-point step (no wind, turbulence or failure,
    as scenario 2: its late error is float rounding, its test is the step under rotor lag)."""
    return settle if (cfg.wind or cfg.dryden or cfg.failure) else 0.0


def scenario_spec(name: str, entries: dict, horizon: float, dt: float, settle: float,
                  overrides: dict | None = None, law: str = "tanh", span: float = ONSET_SPAN):
    """(cfg with the training `law`, nominal Params, active spec, late window start) of a
    scenario, its failure onsets within the first `span` of the late window (`fit_onset`)."""
    cfg, nominal, _ = scenarios.get(name, horizon=horizon, dt=dt, disc=law,
                                    **(overrides or {}))
    spec, _ = uncertainty.active(entries, cfg)
    settle = late_window(cfg, settle)
    return cfg, nominal, fit_onset(spec, cfg, nominal, settle, span), settle


def draw_flights(spec, seed: int, start: int, count: int, nominal: Params):
    """(plants with a leading flight axis, turbulence keys) of flights start … start + count − 1."""
    idx = jnp.arange(count, dtype=jnp.int32) + start  # the sweep's index dtype
    _, plants, keys = jax.vmap(lambda i: flight_inputs(spec, seed, i, nominal))(idx)
    return plants, keys


_reference = programs.cached_jit(cost.reference, static_argnums=(0, 1))


def problem(cfg: Config, cc: cost.CostConfig, nominal: Params, spec, settle: float, seed: int,
            count: int, paper: Gains, start: int = TRAIN_OFFSET) -> cost.Problem:
    """Flights start … start + count − 1 of one scenario (by default the training flights), with
    the paper gains' reference figures on them."""
    plants, keys = draw_flights(spec, seed, start, count, nominal)
    settle = jnp.asarray(settle, dtype=jnp.zeros(()).dtype)
    ref = _reference(cfg, cc, nominal, plants, paper, keys, settle)
    return cost.Problem(nominal, plants, keys, settle, ref)
