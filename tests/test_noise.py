"""Sensor noise: what the controller sees is X plus white noise of the requested standard deviation
per channel, drawn per control sample on a stream of its own (independent of the Dryden
turbulence), reproducible from the key; refused without a control rate or with a negative std."""

import functools

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from test_validation import assert_one_line_naming, no_compile  # noqa: F401  (fixture)

from dobjax import model, scenarios, simulate, simulate_batch, wind

STD = np.array([0.05, 0.1, 0.01, 0.02])  # position, velocity, angles, rates (not the defaults)
BLOCKS = (model.POS, model.VEL, model.ANG, model.RATE)
SEEDS = (0, 1, 2, 3)
NOISY = dict(control_rate=250.0, sensor_noise=True, log_every=4, horizon=4.0)  # log = samples


def setup(**overrides):
    return scenarios.scenario1(**(NOISY | {"noise_std": STD} | overrides))


@functools.cache
def noisy_batch(dryden: bool = True):
    """(keys, residuals (flights, samples, 12) = X_measured − X) of four 4 s flights."""
    cfg, params, gains = setup(dryden=dryden)
    keys = jnp.stack([jax.random.PRNGKey(s) for s in SEEDS])
    traj = jax.tree.map(np.asarray, simulate_batch(cfg, params, gains, keys))
    assert not traj.diverged.any()
    return keys, traj.X_measured - traj.X


def test_measured_minus_true_has_the_requested_std_per_channel():
    _, r = noisy_batch()
    r = r.reshape(-1, 12)
    n = len(r)
    for block, sigma in zip(BLOCKS, STD, strict=True):
        std = r[:, block].std(axis=0)
        # sampling error of a normal sample's std: σ/√(2n); of its mean: σ/√n (5 of them allowed)
        np.testing.assert_allclose(std, sigma, rtol=5 / np.sqrt(2 * n))
        np.testing.assert_allclose(r[:, block].mean(axis=0), 0.0, atol=5 * sigma / np.sqrt(n))


def test_noise_is_white_from_sample_to_sample_and_across_channels():
    _, r = noisy_batch()
    z = r / np.concatenate([np.full(len(b), s) for b, s in zip(BLOCKS, STD, strict=True)])[
        np.argsort(np.concatenate(BLOCKS))]
    n = z.shape[0] * (z.shape[1] - 1)
    lag1 = np.mean(z[:, 1:] * z[:, :-1], axis=(0, 1))
    assert np.all(np.abs(lag1) < 5 / np.sqrt(n)), lag1
    corr = np.corrcoef(z.reshape(-1, 12).T) - np.eye(12)
    assert np.abs(corr).max() < 5 / np.sqrt(z.shape[0] * z.shape[1])


def test_noise_is_independent_of_the_turbulence_stream():
    """The same key with and without Dryden turbulence draws the same sensor noise (the flights
    differ: the controller sees different states), and it is uncorrelated with the Dryden draws of
    that key at the same instants."""
    keys, with_turbulence = noisy_batch(True)
    _, without = noisy_batch(False)
    np.testing.assert_allclose(with_turbulence, without, rtol=0, atol=1e-12)
    steps = 4 * np.arange(with_turbulence.shape[1])
    dryden = np.stack([np.stack([np.asarray(wind.noise(k, int(s), 10)) for s in steps])
                       for k in keys])  # (flights, samples, 3), held 10 steps
    unique = steps % 20 == 0  # one sample per Dryden draw and no draw twice (Ts = 10 steps)
    a = with_turbulence[:, unique].reshape(-1, 12) / with_turbulence.reshape(-1, 12).std(axis=0)
    b = dryden[:, unique].reshape(-1, 3)
    corr = (a - a.mean(0)).T @ (b - b.mean(0)) / (len(a) * b.std(0))
    assert np.abs(corr).max() < 5 / np.sqrt(len(a)), np.abs(corr).max()


def test_the_same_key_flies_bitwise_the_same_flight():
    cfg, params, gains = setup(horizon=1.0)
    a, b = (jax.tree.map(np.asarray, simulate(cfg, params, gains, jax.random.PRNGKey(7)))
            for _ in range(2))
    for x, y in zip(a, b, strict=True):
        np.testing.assert_array_equal(x, y)
    c = jax.tree.map(np.asarray, simulate(cfg, params, gains, jax.random.PRNGKey(8)))
    assert np.abs(c.X_measured[1:] - c.X[1:] - (a.X_measured[1:] - a.X[1:])).min() > 0


def test_zero_std_measures_the_state_itself_at_every_sample():
    cfg, params, gains = setup(horizon=1.0)
    traj = simulate(cfg, params._replace(noise_std=np.zeros(4)), gains, jax.random.PRNGKey(7))
    np.testing.assert_array_equal(np.asarray(traj.X_measured), np.asarray(traj.X))


BAD = {
    "noise without a control rate": (dict(sensor_noise=True), "sensor_noise"),
    "negative noise": (dict(control_rate=250.0, sensor_noise=True,
                            noise_std=[0.02, -0.05, 0.005, 0.01]), "noise_std"),
    "wrong noise shape": (dict(control_rate=250.0, sensor_noise=True, noise_std=[0.02, 0.05]),
                          "noise_std"),
}


@pytest.mark.parametrize("case", list(BAD), ids=list(BAD))
def test_bad_noise_settings_are_rejected_before_compiling(case, no_compile):  # noqa: F811
    overrides, field = BAD[case]
    cfg, params, gains = scenarios.scenario1(horizon=1.0, **overrides)
    with pytest.raises(ValueError) as excinfo:
        simulate(cfg, params, gains, jax.random.PRNGKey(0))
    assert_one_line_naming(excinfo, field)
