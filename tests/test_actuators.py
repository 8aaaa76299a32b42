"""Motor saturation: the inverse mixer, the exact and smooth thrust limits, and saturating flights
whose rotor thrusts, recovered from U_applied by the inverse of the mixer matrix, stay within
[0, thrust_max] (the front rotor within [0, λ·thrust_max] after the failure)."""

import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from test_validation import assert_one_line_naming, no_compile  # noqa: F401  (fixture)

from dobjax import faults, scenarios, simulate
from dobjax.params import Params

P = Params()
TOL = 1e-9  # [N] round-off of mixing there and back


def inverse_mixer(params=P):
    return np.linalg.inv(np.asarray(faults.mixer(params)))


def test_unmix_is_the_inverse_of_the_mixer_matrix():
    p = P._replace(la=0.17, b=2.1e-5, kd=4.0e-7)
    U = np.random.default_rng(0).normal(size=(20, 4)) * [20.0, 1.0, 1.0, 0.2]
    got = np.stack([np.asarray(faults.unmix(u, p)) for u in U])
    np.testing.assert_allclose(got, U @ inverse_mixer(p).T, rtol=1e-12, atol=1e-12)


def test_hover_splits_evenly():
    T = np.asarray(faults.unmix(jnp.array([P.m * P.g, 0.0, 0.0, 0.0]), P))
    np.testing.assert_allclose(T, np.full(4, P.m * P.g / 4), rtol=1e-15)


def test_default_thrust_max_is_thrust_to_weight_two():
    assert 4 * P.thrust_max == pytest.approx(2 * P.m * P.g, rel=1e-15)


def test_exact_limit_is_a_clip():
    T = jnp.linspace(-5.0, 20.0, 101)
    np.testing.assert_array_equal(np.asarray(faults.limit_thrust(T, P, smooth=False)),
                                  np.clip(np.asarray(T), 0.0, P.thrust_max))


def test_smooth_limit_stays_inside_and_near_the_clip():
    """Bounds from the formula: inside [0, T_max] (to round-off), non-decreasing,
    |f − clip| ≤ w ln 2 everywhere and ≤ 2 w·exp(−δ/w) at a distance δ from the nearer corner
    (softplus(x) − max(x, 0) = log1p(e^−|x|) ≤ e^−|x|, one such term per corner); the slope
    σ(T/w) − σ((T − T_max)/w) is positive everywhere."""
    Tm, w = P.thrust_max, faults.SMOOTH_WIDTH * P.thrust_max
    T = np.linspace(-3 * Tm, 4 * Tm, 20001)
    f = np.asarray(faults.limit_thrust(jnp.asarray(T), P, smooth=True))
    clip = np.clip(T, 0.0, Tm)
    assert np.all(f >= 0) and np.all(f <= Tm + 1e-14) and np.all(np.diff(f) >= -1e-14)
    err = np.abs(f - clip)
    assert err.max() <= w * math.log(2) * (1 + 1e-12)
    assert err.max() > 0.9 * w * math.log(2)  # the bound is reached at the corners
    delta = np.minimum(np.abs(T), np.abs(T - Tm))
    bound = 2 * w * np.exp(-delta / w) + 1e-14 * (Tm + np.abs(T))  # + round-off
    assert np.all(err <= bound)  # one softplus term per corner
    slope = np.asarray(jax.vmap(jax.grad(lambda x: faults.limit_thrust(x, P, True)))(
        jnp.asarray([-1.0, 0.0, Tm / 2, Tm, Tm + 1.0])))
    def sigmoid(x):
        return 1 / (1 + math.exp(-x))

    expect = [sigmoid(x / w) - sigmoid((x - Tm) / w) for x in (-1.0, 0.0, Tm / 2, Tm, Tm + 1.0)]
    np.testing.assert_allclose(slope, expect, rtol=1e-12)
    assert np.all(slope > 0)


T_MAX = 9.0  # [N]: thrust-to-weight 1.63, enough to hover after the failure but not to manoeuvre
T_FAIL = 1.5  # [s]
SATURATING = dict(controller="paper", horizon=3.0, log_every=1, actuator_limits=True,
                  failure=True, t_fail=T_FAIL, thrust_max=T_MAX)


@pytest.mark.parametrize("lag, disc", [(True, "sat"), (False, "sat"), (False, "tanh")])
def test_rotor_thrusts_stay_within_their_limits_in_a_saturating_flight(lag, disc):
    """Scenario 2's set-point step with rotor limits and a failure at 1.5 s: rotors 1 and 3 are
    commanded above thrust_max, yet every thrust acting on the body lies within the limits."""
    cfg, params, gains = scenarios.scenario2(**SATURATING, rotor_lag=lag, disc=disc)
    traj = jax.tree.map(np.asarray, simulate(cfg, params, gains, jax.random.PRNGKey(0)))
    assert not traj.diverged
    cmd = traj.U @ inverse_mixer().T
    np.testing.assert_allclose(traj.rotor_cmd, cmd, rtol=1e-12, atol=1e-12)
    assert np.sum(cmd > T_MAX) > 100  # the flight does saturate
    T = traj.U_applied @ inverse_mixer().T
    after = traj.t >= T_FAIL
    assert T.min() >= -TOL and T.max() <= T_MAX + TOL
    assert T[after, 0].max() <= params.lam * T_MAX + TOL
    assert T[after, 0].max() > 0.95 * params.lam * T_MAX  # the front rotor's limit is reached
    if not lag:  # no lag: exactly the limited command, the front rotor scaled by λ after t_fail
        eff = np.where(after[:, None], [params.lam, 1, 1, 1], 1.0)
        clip = np.clip(cmd, 0.0, T_MAX)
        if disc == "sat":
            np.testing.assert_allclose(T, eff * clip, atol=TOL)
        else:  # the smooth limit: within w ln 2 of the clip
            w = faults.SMOOTH_WIDTH * T_MAX
            assert np.abs(T - eff * clip).max() <= w * math.log(2) + TOL


def test_negative_thrust_commands_are_cut_at_zero():
    """The baseline of ref. [32] asks for 2.5 N m of pitch moment: with limits some rotors are
    commanded below zero, and none pushes (the flight is measured up to its divergence)."""
    cfg, params, gains = scenarios.scenario2("baseline", horizon=2.0, log_every=1,
                                             actuator_limits=True)
    traj = jax.tree.map(np.asarray, simulate(cfg, params, gains, jax.random.PRNGKey(0)))
    cmd = traj.U @ inverse_mixer().T
    assert np.sum(cmd < 0) > 50
    T = traj.U_applied @ inverse_mixer().T
    assert T.min() >= -TOL and T.max() <= params.thrust_max + TOL


BAD = {
    "zero thrust_max": (dict(thrust_max=0.0), "thrust_max"),
    "negative thrust_max": (dict(thrust_max=-1.0), "thrust_max"),
    "thrust_max too small to hover": (dict(thrust_max=P.m * P.g / 4), "thrust_max"),
}


@pytest.mark.parametrize("case", list(BAD), ids=list(BAD))
def test_bad_thrust_max_is_rejected_before_compiling(case, no_compile):  # noqa: F811
    overrides, field = BAD[case]
    cfg, params, gains = scenarios.scenario1(horizon=1.0, actuator_limits=True, **overrides)
    with pytest.raises(ValueError) as excinfo:
        simulate(cfg, params, gains, jax.random.PRNGKey(0))
    assert_one_line_naming(excinfo, field)


def test_hover_check_needs_the_limits_on():
    """Without motor saturation thrust_max is unused: a heavier vehicle still validates."""
    from dobjax.params import validate

    cfg, params, gains = scenarios.scenario1(m=6.0)
    validate(cfg, params, gains)
    with pytest.raises(ValueError, match="thrust_max"):
        validate(cfg.__class__(**{**cfg.__dict__, "actuator_limits": True}), params, gains)
