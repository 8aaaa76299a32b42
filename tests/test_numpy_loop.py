"""The NumPy baseline of the throughput benchmark flies the same scenario-1 flight as dobjax.

`benchmarks/numpy_loop.py` is written from the paper's equations and shares no code with `dobjax`,
so agreement to float64 round-off checks both (and makes the benchmark's ratio like for like).
"""

import jax
import numpy as np
import pytest

from benchmarks.numpy_loop import Scenario1
from dobjax import scenarios, simulate

H = 1.5
EARLY = dict(t_fail=0.5, gust_t=np.array([0.2, 0.6, 0.8, 1.2]))  # failure and both gusts in 1.5 s


def test_numpy_loop_matches_simulate_through_gusts_turbulence_and_failure():
    cfg, params, gains = scenarios.scenario1(horizon=H, **EARLY)
    key = jax.random.PRNGKey(3)
    n_noise = cfg.n_steps // cfg.noise_every + 1
    # The documented Dryden stream (dobjax/wind.py): sample j = normal(fold_in(key, j)).
    noise = np.asarray(jax.vmap(lambda j: jax.random.normal(jax.random.fold_in(key, j), (3,)))(
        np.arange(n_noise)))
    ref = Scenario1(**EARLY).fly(H, noise)
    traj = simulate(cfg, params, gains, key)
    assert not bool(traj.diverged)
    np.testing.assert_allclose(np.asarray(traj.t), ref["t"], rtol=0, atol=1e-12)
    for name in ("X", "U", "U_applied", "d", "dhat", "wind"):
        got, want = np.asarray(getattr(traj, name)), ref[name]
        assert got.shape == want.shape, name
        err = np.abs(got - want).max()
        assert err < 1e-11 * max(1.0, np.abs(want).max()), f"{name}: max |error| {err:.3e}"
    # The flight exercises what it claims: the failure changes the applied inputs after 0.5 s,
    # the turbulence is non-trivial, and the drone moves.
    after = ref["t"] >= 0.5
    assert np.abs(ref["U_applied"][after] - ref["U"][after]).max() > 0.1
    assert np.all(ref["U_applied"][~after] == ref["U"][~after])
    assert np.ptp(ref["X"][:, 0]) > 1e-3


def test_numpy_loop_rejects_an_unknown_parameter():
    with pytest.raises(ValueError, match="'mass'"):
        Scenario1(mass=2.0)
