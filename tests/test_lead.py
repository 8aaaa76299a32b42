"""The actuator lead (`controller.lead`, docs/lead.md) against its hand-derived response, and the
closed loop it makes: motors of pole p̂ behind a lead L fly as motors of pole L p̂ without one."""

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from dobjax import scenarios, simulate
from dobjax.controller import lead
from dobjax.faults import lag_rate
from dobjax.params import Params


@pytest.mark.parametrize("L", [0.5, 2.0, np.array([0.5, 2.0, 1.0, 1.5])])
def test_motors_behind_the_lead_follow_a_step_with_pole_L_times_p(L):
    """From rest at 0, a step U_d: motors of the model's pole p̂ apply U_d (1 − e^(−L p̂ t)); the
    command starts at L U_d (the filter's high-frequency gain) and settles at U_d (DC gain 1).
    Per channel, each wrench channel follows its own L (the third, at 1, is not led)."""
    L = jnp.broadcast_to(jnp.asarray(L), (4,))
    params = Params()
    U_d = jnp.array([22.0, 0.3, -0.2, 0.05])

    def rates(s):
        U, du = lead(U_d, s[0], L, params)
        return jnp.stack([du, lag_rate(s[1], U, params)])

    def step(s, _):
        dt = 1e-4
        k1 = rates(s)
        k2 = rates(s + dt / 2 * k1)
        k3 = rates(s + dt / 2 * k2)
        k4 = rates(s + dt * k3)
        s = s + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        return s, s[1]

    _, applied = jax.lax.scan(step, jnp.zeros((2, 4)), None, length=3000)
    t = 1e-4 * np.arange(1, 3001)[:, None]
    exact = np.asarray(U_d) * (1 - np.exp(-np.asarray(L) * params.lag_pole * t))
    np.testing.assert_allclose(applied, exact, rtol=0, atol=1e-10)
    np.testing.assert_allclose(lead(U_d, jnp.zeros(4), L, params)[0], L * U_d, rtol=1e-15)
    np.testing.assert_allclose(lead(U_d, U_d, L, params)[0], U_d, rtol=1e-15)


def _flight(**overrides):
    cfg, params, gains = scenarios.scenario2(horizon=3.0, **overrides)
    return jax.tree.map(np.asarray, simulate(cfg, params, gains, jax.random.PRNGKey(0)))


def test_lead_flies_motors_of_pole_p_as_motors_of_pole_L_p():
    """Scenario 2 (rotor lag, no wind), DOB switched off (L_d → 0, so that both controllers see
    the same d̂ ≈ 0): motors of pole 20 rad/s behind a lead of 2 fly the same 3 s as motors of
    pole 40 rad/s with no lead, to RK4's error; and the lead is not inert (pole 20, no lead,
    flies visibly differently)."""
    off = np.full(6, 1e-9)
    with_lead = _flight(Ld=off, lead=np.full(4, 2.0), lag_pole=20.0)
    faster = _flight(Ld=off, lag_pole=40.0)
    slower = _flight(Ld=off, lag_pole=20.0)
    np.testing.assert_allclose(with_lead.U_applied, faster.U_applied, rtol=0, atol=1e-8)
    np.testing.assert_allclose(with_lead.X, faster.X, rtol=0, atol=1e-9)
    assert np.abs(slower.X - faster.X).max() > 1e-4
    assert np.abs(with_lead.U - faster.U).max() > 1e-2  # the command itself is led
