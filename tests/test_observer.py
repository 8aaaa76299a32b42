"""Disturbance observer, eqs (27–31): matrix form, d̂(0) = 0, and the first-order lag of eq (31).

The plant is driven by `model.plant` plus a known external force and moment, integrated by a
small RK4 loop written here; the observer must then estimate d as a unity-DC-gain first-order lag
per channel with pole L_d,i — for a constant d, d̂ = d (1 − e^(−L_d t)).
"""

import functools

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from dobjax import controller, model, observer, scenarios
from dobjax.params import Params

P = Params()
LD = np.array([1.0, 2.0, 3.0, 5.0, 8.0, 13.0])  # a different pole per channel [1/s]
X0 = np.array([0.3, -0.2, 0.5, -0.4, 0.15, -0.1, 0.2, -0.3, 10.0, 0.7, 0.1, 0.25])
U0 = np.array([P.m * P.g * 1.02, 0.004, -0.003, 0.002])
DT = 1e-3


def Bd_by_hand():
    Bd = np.zeros((12, 6))
    for row, col, h in [(2, 0, 1 / P.m), (3, 1, 1 / P.m), (6, 2, 1 / P.I[0]),
                        (7, 3, 1 / P.I[1]), (10, 4, 1 / P.m), (11, 5, 1 / P.I[2])]:
        Bd[row, col] = h
    return Bd


def test_rate_and_estimate_are_eq27_with_L_equal_Ld_Bd_pinv():
    Bd = Bd_by_hand()
    rng = np.random.default_rng(0)
    for _ in range(10):
        X = X0 + rng.normal(0.0, 0.3, 12)
        z = rng.normal(0.0, 2.0, 6)
        U = U0 + rng.normal(0.0, 0.5, 4)
        Ld = rng.uniform(0.5, 20.0, 6)
        L = np.diag(Ld) @ np.linalg.pinv(Bd)  # eq 29
        f = np.asarray(model.f(jnp.asarray(X), jnp.asarray(U), P))
        zdot = -L @ Bd @ z - L @ (f + Bd @ L @ X)  # eq 27
        dhat = z + L @ X
        got_est = observer.estimate(jnp.asarray(z), jnp.asarray(X), jnp.asarray(Ld), P)
        got_rate = observer.rate(got_est, jnp.asarray(X), jnp.asarray(U), jnp.asarray(Ld), P)
        np.testing.assert_allclose(np.asarray(got_rate), zdot, rtol=1e-11, atol=1e-9)
        np.testing.assert_allclose(np.asarray(got_est), dhat, rtol=1e-12, atol=1e-10)


def test_the_controllers_dob_flies_eq27_and_evaluates_the_models_terms_once(monkeypatch):
    """In the closed loop's controller the DOB's ż is eq 27 at the state and the command U it
    returns, with d̂ = z + L x; the law and the DOB share one evaluation of the model's terms."""
    cfg, params, gains = scenarios.scenario1()
    X = jnp.asarray(X0)
    cs = controller.initial_state(X, gains, params, cfg)
    z = cs.z + jnp.asarray(np.random.default_rng(1).normal(0.0, 2.0, 6))
    calls = []
    terms = model.terms
    monkeypatch.setattr(model, "terms", lambda *a: calls.append(a) or terms(*a))
    U, rates, dhat = controller.control(X, cs._replace(z=z), gains, params, cfg)
    assert len(calls) == 1
    Bd = Bd_by_hand()
    L = np.diag(np.asarray(gains.Ld)) @ np.linalg.pinv(Bd)  # eq 29
    f = np.asarray(model.f(X, U, params))
    zdot = -L @ Bd @ np.asarray(z) - L @ (f + Bd @ L @ X0)  # eq 27
    np.testing.assert_allclose(np.asarray(dhat), np.asarray(z) + L @ X0, rtol=1e-12, atol=1e-10)
    np.testing.assert_allclose(np.asarray(rates.z), zdot, rtol=1e-11, atol=1e-9)


def test_initial_state_gives_zero_estimate():
    z0 = observer.initial_state(jnp.asarray(X0), jnp.asarray(LD), P)
    dhat0 = observer.estimate(z0, jnp.asarray(X0), jnp.asarray(LD), P)
    np.testing.assert_allclose(np.asarray(dhat0), np.zeros(6), atol=1e-13)


def constant(t, A):
    return A


def sinusoid(t, A):
    return A * jnp.sin(OMEGA * t)


OMEGA = 3.0  # [rad/s]


@functools.partial(jax.jit, static_argnums=(0, 2, 4))
def _fly(force_fn, F, moment_fn, M, n):
    Ld = jnp.asarray(LD)
    inertia = jnp.asarray(P.I)

    def field(t, s):
        X, z = s
        Xdot = model.plant(X, jnp.asarray(U0), force_fn(t, F), P)
        Xdot = Xdot.at[jnp.array([6, 7, 11])].add(moment_fn(t, M) / inertia)  # d_up, d_uq, d_ur
        return Xdot, observer.rate(observer.estimate(z, X, Ld, P), X, jnp.asarray(U0), Ld, P)

    def step(s, k):
        t = k * DT
        k1 = field(t, s)
        k2 = field(t + DT / 2, jax.tree.map(lambda a, b: a + DT / 2 * b, s, k1))
        k3 = field(t + DT / 2, jax.tree.map(lambda a, b: a + DT / 2 * b, s, k2))
        k4 = field(t + DT, jax.tree.map(lambda a, b: a + DT * b, s, k3))
        s = jax.tree.map(lambda a, b, c, d, e: a + DT / 6 * (b + 2 * c + 2 * d + e),
                         s, k1, k2, k3, k4)
        return s, observer.estimate(s[1], s[0], Ld, P)

    X = jnp.asarray(X0)
    s0 = (X, observer.initial_state(X, Ld, P))
    return jax.lax.scan(step, s0, jnp.arange(n))[1]


def fly_open_loop(force_fn, F, moment_fn, M, t_end):
    """RK4 of the plant (constant input U0) plus an external inertial force force_fn(t, F) and
    body moment moment_fn(t, M), with the DOB alongside. Returns t (n,), d̂ (n, 6)."""
    n = int(round(t_end / DT))
    dhat = _fly(force_fn, jnp.asarray(F, dtype=float), moment_fn, jnp.asarray(M, dtype=float), n)
    return DT * np.arange(1, n + 1), np.asarray(dhat)


def test_constant_disturbance_is_estimated_as_first_order_lag_eq31():
    F = np.array([1.5, -0.8, 2.5])  # N, inertial
    M = np.array([0.02, -0.015, 0.01])  # N m, body
    d = np.array([F[0], F[1], M[0], M[1], F[2], M[2]])  # eq 23 ordering
    t, dhat = fly_open_loop(constant, F, constant, M, 1.5)
    for t_check in (0.05, 0.2, 0.5, 1.0, 1.5):
        i = int(np.argmin(np.abs(t - t_check)))
        expected = d * (1.0 - np.exp(-LD * t[i]))
        np.testing.assert_allclose(dhat[i], expected, rtol=1e-6, atol=1e-9,
                                   err_msg=f"t = {t[i]:.3f} s")


def test_sinusoidal_disturbance_is_filtered_by_eq31():
    """d̂' = L_d (d − d̂) for a time-varying d: for d = A sin ωt, d̂(0) = 0,
    d̂ = A a/(a²+ω²) (a sin ωt − ω cos ωt + ω e^(−a t)) with a = L_d,i."""
    A = np.array([1.0, -2.0, 0.03, 0.02, 0.5, -0.01])
    omega = OMEGA
    t, dhat = fly_open_loop(sinusoid, A[[0, 1, 4]], sinusoid, A[[2, 3, 5]], 1.5)
    a = LD
    for t_check in (0.1, 0.4, 0.9, 1.5):
        i = int(np.argmin(np.abs(t - t_check)))
        ti = t[i]
        expected = A * a / (a**2 + omega**2) * (a * np.sin(omega * ti) - omega * np.cos(omega * ti)
                                                + omega * np.exp(-a * ti))
        np.testing.assert_allclose(dhat[i], expected, rtol=1e-6, atol=1e-9,
                                   err_msg=f"t = {ti:.3f} s")


@pytest.mark.parametrize("channel", range(6))
def test_estimate_responds_only_on_its_own_channel(channel):
    """A disturbance on one channel leaves the other five estimates at zero (L_d diagonal)."""
    d = np.zeros(6)
    d[channel] = 1.0 if channel in (0, 1, 4) else 0.01
    F, M = d[[0, 1, 4]], d[[2, 3, 5]]
    t, dhat = fly_open_loop(constant, F, constant, M, 0.3)
    others = [c for c in range(6) if c != channel]
    np.testing.assert_allclose(dhat[:, others], 0.0, atol=1e-10)
    assert dhat[-1, channel] == pytest.approx(d[channel] * (1 - np.exp(-LD[channel] * t[-1])),
                                              rel=1e-6)
