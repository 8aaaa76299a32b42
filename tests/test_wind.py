"""Wind: gust profile (eq 12, docs/corrections.md §5), Dryden intensities and filters (eqs 13–14),
drag.

References are derived by hand from the equations; the Dryden output standard deviation is
measured on a long standalone run driven by our own noise and compared with σ of eq 14.
"""

import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from dobjax import model, wind
from dobjax.params import Params

P = Params()


def sigma_L_by_hand(z):
    """Eq 14 with z in metres floored at 1 m, σ_w = σ_z = 0.1 W6 (docs/corrections.md §8)."""
    z = max(z, 1.0)
    sz = 0.1 * 20.0
    base = 0.177 + 0.000823 * z
    sxy, Lxy = sz / base**0.4, z / base**1.2
    return np.array([sxy, sxy, sz]), np.array([Lxy, Lxy, z])


# ---------------------------------------------------------------- mean wind, eq 12


@pytest.mark.parametrize("t, expected", [
    (0.0, [-4.0, -4.0, -2.0]),  # constant wind only
    (12.5, [-6.0, -6.0, -3.0]),  # midway up the first ramp: half of (−4, −4, −2) added
    (17.0, [-8.0, -8.0, -4.0]),  # hold between the ramps
    (22.5, [-10.0, -10.0, -5.0]),  # midway up the second ramp (−4 → −8 in the gust)
    (30.0, [-12.0, -12.0, -6.0]),  # both gusts done
    (50.0, [-12.0, -12.0, -6.0]),
])
def test_mean_wind_profile(t, expected):
    np.testing.assert_allclose(np.asarray(wind.mean_wind(t, P)), expected, rtol=0, atol=1e-12)


@pytest.mark.parametrize("t", [10.0, 11.3, 14.2, 15.0, 21.0, 23.7, 25.0])
def test_mean_wind_follows_the_one_minus_cosine_rule(t):
    """Eq 12 by hand, piecewise over Table 2 (10–15 s) then Table 3 (20–25 s)."""
    const = np.array([-4.0, -4.0, -2.0])
    if t <= 15.0:
        v1, v2, t1, t2 = np.zeros(3), np.array([-4.0, -4.0, -2.0]), 10.0, 15.0
    else:
        v1, v2, t1, t2 = np.array([-4.0, -4.0, -2.0]), np.array([-8.0, -8.0, -4.0]), 20.0, 25.0
    gust = v1 + (v2 - v1) / 2 * (1 - math.cos(math.pi * (t - t1) / (t2 - t1)))
    np.testing.assert_allclose(np.asarray(wind.mean_wind(t, P)), const + gust, atol=1e-12)


# ---------------------------------------------------------------- Dryden, eqs 13–14


@pytest.mark.parametrize("z", [10.0, 50.0, 1.0, 0.3, -2.0])
def test_intensities_and_scale_lengths_eq14(z):
    sigma, L = wind.intensities(z, P)
    s_ref, L_ref = sigma_L_by_hand(z)
    np.testing.assert_allclose(np.asarray(sigma), s_ref, rtol=1e-13)
    np.testing.assert_allclose(np.asarray(L), L_ref, rtol=1e-13)


def run_filters(noise_seq, z, V, dt, dt_noise):
    """RK4 of `wind.dryden_rates`, sample noise_seq[k] (3,) held over step k. Outputs (n, 3)."""

    def step(xi, n):
        def f(x):
            return wind.dryden_rates(x, n, z, V, dt_noise, P)[0]

        k1 = f(xi)
        k2 = f(xi + dt / 2 * k1)
        k3 = f(xi + dt / 2 * k2)
        k4 = f(xi + dt * k3)
        xi = xi + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        return xi, wind.dryden_rates(xi, n, z, V, dt_noise, P)[1]

    _, out = jax.lax.scan(step, jnp.zeros(wind.N_DRYDEN), noise_seq)
    return out


def test_dryden_step_response_matches_transfer_functions_eq13():
    """Constant noise sample n: the input is w = n √(π/Ts); the outputs are the step responses of
    G_x = K_x/(1 + T s) and G_{y,z} = K(1 + √3 T s)/(1 + T s)², T = L/V, with K from eq 13."""
    z, V, dt, Ts = 10.0, 5.0, 1e-3, 0.01
    n = np.array([0.7, -1.3, 0.4])
    w_in = n * np.sqrt(np.pi / Ts)
    sigma, L = sigma_L_by_hand(z)
    T = L / V
    K = np.array([sigma[0] * np.sqrt(2 * L[0] / (np.pi * V)),
                  sigma[1] * np.sqrt(L[1] / (np.pi * V)),
                  sigma[2] * np.sqrt(L[2] / (np.pi * V))])
    n_steps = 20000
    run = jax.jit(lambda seq: run_filters(seq, z, V, dt, Ts))
    out = np.asarray(run(jnp.tile(jnp.asarray(n), (n_steps, 1))))
    t = dt * np.arange(1, n_steps + 1)
    ref = [K[0] * w_in[0] * (1 - np.exp(-t / T[0]))]
    for i in (1, 2):
        tau = t / T[i]
        unit = 1 - (1 + tau) * np.exp(-tau) + np.sqrt(3) * tau * np.exp(-tau)
        ref.append(K[i] * w_in[i] * unit)
    ref = np.stack(ref, axis=1)
    np.testing.assert_allclose(out, ref, rtol=1e-7, atol=1e-9 * np.abs(ref).max())


def test_dryden_output_std_matches_sigma():
    """Band-limited white noise of intensity π/Ts (docs/values.md) makes std(output) = σ.

    z = 1 m gives L_z = 1 m and L_xy ≈ 7.9 m; V = 1 m/s makes T_z = 1 s and V = L_xy makes
    T_xy = 1 s. 8 seeds × 1000 s each (8000 time constants): the sampling error of the std is ≈ 1 %.
    The noise is drawn here, independently of `wind.noise`.
    """
    z, dt = 1.0, 0.01  # one fresh noise sample per step: Ts = dt
    sigma, L = sigma_L_by_hand(z)
    n_steps, n_seeds, burn = 100_000, 8, 1000

    run = jax.jit(jax.vmap(lambda seq, V: run_filters(seq, z, V, dt, dt), in_axes=(0, None)))
    noise_z, noise_xy = jax.random.normal(jax.random.PRNGKey(11), (2, n_seeds, n_steps, 3))
    out_z = np.asarray(run(noise_z, 1.0))[:, burn:, 2]
    out_xy = np.asarray(run(noise_xy, float(L[0])))[:, burn:, :2]
    assert out_z.std() == pytest.approx(sigma[2], rel=0.10), (out_z.std(), sigma[2])
    np.testing.assert_allclose(out_xy.std(axis=(0, 1)), sigma[:2], rtol=0.10)
    assert abs(out_z.mean()) < 0.1 * sigma[2]


def test_noise_is_held_over_its_sample_time_and_standard_normal():
    key = jax.random.PRNGKey(7)
    samples = np.stack([np.asarray(wind.noise(key, k, 10)) for k in range(40)])
    for j in range(4):
        block = samples[10 * j:10 * (j + 1)]
        assert np.all(block == block[0])
    assert not np.allclose(samples[0], samples[10])
    many = np.asarray(jax.vmap(lambda k: wind.noise(key, k, 1))(jnp.arange(20000)))
    assert abs(many.mean()) < 0.03
    assert many.std() == pytest.approx(1.0, rel=0.03)


def test_smooth_speed_is_a_smooth_floor():
    assert float(wind.smooth_speed(jnp.zeros(3), 1.0)) == pytest.approx(1.0)
    v = jnp.asarray([30.0, -40.0, 0.0])
    assert float(wind.smooth_speed(v, 1.0)) == pytest.approx(50.0, rel=1e-3)
    grad = jax.grad(lambda v: wind.smooth_speed(v, 1.0))(jnp.zeros(3))
    assert np.all(np.isfinite(np.asarray(grad)))


# ---------------------------------------------------------------- drag, eqs 15–16


def test_drag_matches_eqs_15_16_by_hand():
    rng = np.random.default_rng(0)
    for _ in range(10):
        v, vw = rng.normal(0, 3, 3), rng.normal(0, 6, 3)
        ang = rng.uniform(-0.8, 0.8, 3) * np.array([1, 1, 4])
        R = np.asarray(model.rotation(*ang))
        A = np.abs(R) @ P.Ab  # eq 16
        F = -0.5 * 1.225 * 1.0 * A * (v - vw) ** 2 * np.sign(v - vw)  # eq 15
        got = np.asarray(wind.drag(jnp.asarray(v), jnp.asarray(vw), jnp.asarray(ang), P))
        np.testing.assert_allclose(got, F, rtol=1e-13, atol=1e-15)


def test_drag_in_level_hover_pushes_along_the_wind():
    """Level attitude: A = A_b, so a wind v_w on a still drone gives F = ½ρ C_d A_b v_w|v_w|."""
    F = np.asarray(wind.drag(jnp.zeros(3), jnp.asarray([-4.0, 0.0, 2.0]), jnp.zeros(3), P))
    np.testing.assert_allclose(F, [-0.5 * 1.225 * 0.01 * 16.0, 0.0, 0.5 * 1.225 * 0.02 * 4.0],
                               rtol=1e-14)
