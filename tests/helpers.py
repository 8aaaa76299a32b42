"""Shared test helpers: pytree comparison and a per-process cache of whole flights."""

from __future__ import annotations

import functools
import math

import jax
import numpy as np

from dobjax import scenarios, simulate, simulate_batch
from dobjax.params import Params


def tree_allclose(a, b, rtol: float = 1e-7, atol: float = 0.0) -> bool:
    """True when `a` and `b` have the same pytree structure and every leaf pair is allclose.

    Shapes must agree exactly (no broadcasting) and NaNs compare unequal.
    """
    la, ta = jax.tree.flatten(a)
    lb, tb = jax.tree.flatten(b)
    if ta != tb:
        return False
    for x, y in zip(la, lb):
        x, y = np.asarray(x), np.asarray(y)
        if x.shape != y.shape or not np.allclose(x, y, rtol=rtol, atol=atol):
            return False
    return True


def tree_max_abs_diff(a, b) -> float:
    """Largest |a − b| over all leaves (for assertion messages)."""
    diffs = jax.tree.map(lambda x, y: float(np.max(np.abs(np.asarray(x, float)
                                                           - np.asarray(y, float)), initial=0.0)),
                         a, b)
    return max(jax.tree.leaves(diffs), default=0.0)


def _freeze(value):
    if isinstance(value, (list, tuple, np.ndarray)):
        return ("__array__", tuple(np.asarray(value, dtype=float).ravel().tolist()),
                np.shape(value))
    return value


def _thaw(value):
    if isinstance(value, tuple) and value and value[0] == "__array__":
        return np.asarray(value[1], dtype=float).reshape(value[2])
    return value


@functools.cache
def _flight(name: str, seed: int, items: tuple):
    overrides = {k: _thaw(v) for k, v in items}
    cfg, params, gains = scenarios.get(name, **overrides)
    traj = simulate(cfg, params, gains, jax.random.PRNGKey(seed))
    return jax.tree.map(np.asarray, traj)


def flight(name: str, seed: int = 0, **overrides):
    """`simulate(scenarios.get(name, **overrides), PRNGKey(seed))` as NumPy, computed once per
    process, so test modules share the few full-length flights they need."""
    items = tuple(sorted((k, _freeze(v)) for k, v in overrides.items()))
    return _flight(name, seed, items)


@functools.cache
def _batch(name: str, seeds: tuple, items: tuple):
    overrides = {k: _thaw(v) for k, v in items}
    cfg, params, gains = scenarios.get(name, **overrides)
    keys = jax.numpy.stack([jax.random.PRNGKey(s) for s in seeds])
    return jax.tree.map(np.asarray, simulate_batch(cfg, params, gains, keys))


def batch_flights(name: str, seeds=(0, 1, 2), **overrides):
    """`simulate_batch` over keys PRNGKey(s) for s in seeds (the keys `flight` uses), cached."""
    items = tuple(sorted((k, _freeze(v)) for k, v in overrides.items()))
    return _batch(name, tuple(seeds), items)


def time_to_enter(t, err, band: float) -> float:
    """First time after which `err` (N,) stays within `band` to the end; inf if it never does."""
    outside = np.nonzero(np.abs(err) > band)[0]
    if outside.size == 0:
        return float(t[0])
    if outside[-1] == len(t) - 1:
        return math.inf
    return float(t[outside[-1] + 1])


def eq17_by_hand(lam, la=Params().la, b=Params().b, d=Params().kd):
    """Eq (17) exactly as printed (d = rotor drag coefficient, `kd` in Params)."""
    return np.array([
        [(3 + lam) / 4, 0, (1 - lam) / (2 * la), (b - b * lam) / (4 * d)],
        [0, 1, 0, 0],
        [(la - la * lam) / 4, 0, (1 + lam) / 2, b * la * (-1 + lam) / (4 * d)],
        [(d - d * lam) / (4 * b), 0, d * (-1 + lam) / (2 * b * la), (3 + lam) / 4],
    ])
