"""The thrust-effectiveness estimate (`controller.effectiveness`, docs/effectiveness.md): its rate
by hand, and on a light airframe in a windless hover the DOB's altitude channel against its
hand-derived response (float64, as every test here).

In a hover the thrust is the airframe's weight, U1 = m g, and the DOB's altitude channel sees
h5 d5 = g (1 − ρ̂ / ρ), ρ = m_model / m. With d̂5 a first-order lag of d5 at L = L_d5 (eq 31) and
ρ̂̇ = ω h5 d̂5 / (g6(1,1) U1), the error e = ρ − ρ̂ and D = d̂5 / (m g) obey Ḋ = L (e − D),
ė = −ω D: both decay at the roots of s² + L s + L ω. Without the estimate (ω = 0) d̂5 settles at
(m_model − m) g, the thrust the model's mass asks for beyond the airframe's weight."""

import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from dobjax import model, paper_gains, scenarios, simulate
from dobjax import controller
from dobjax.controller import effectiveness
from dobjax.params import Params


def test_the_rate_is_omega_h5_dhat5_over_the_vertical_thrust_acceleration_by_hand():
    p = Params()
    X = jnp.zeros(12).at[4].set(0.2).at[5].set(-0.1)  # roll 0.2, pitch −0.1 rad
    t = model.terms(X, p)
    cc = math.cos(0.2) * math.cos(-0.1)
    dhat = jnp.array([0.0, 0.0, 0.0, 0.0, 3.0, 0.0])
    g = paper_gains()._replace(rho_w=0.7)
    got = float(effectiveness(dhat, 20.0, g, p, t))
    assert math.isclose(got, 0.7 * (3.0 / p.m) / (cc / p.m * 20.0), rel_tol=1e-6)
    # a thrust near zero is taken as a quarter of the hover's, m g / 4
    got = float(effectiveness(dhat, 0.01, g, p, t))
    assert math.isclose(got, 0.7 * 3.0 / (cc * p.m * p.g / 4), rel_tol=1e-6)
    assert float(effectiveness(dhat, 20.0, paper_gains(), p, t)) == 0.0  # off: ρ̂ stays 1


def test_the_law_computes_the_effective_thrust_and_the_motors_receive_it_over_rho():
    """The law is written for the thrust ρ̂ U1: at the same state and controller state, ρ̂ = 2
    sends half the thrust command of ρ̂ = 1 and the same moments (its g2 = ρ̂ U1 · g2u is the
    same effective thrust), and the controller's other rates are the same."""
    cfg, p, g = scenarios.scenario1()
    X = jnp.zeros(12).at[8].set(-0.3).at[4].set(0.05).at[0].set(0.2)  # off the set point
    cs = controller.initial_state(X, g, p, cfg)
    t = model.terms(X, p)
    one, two = (controller.law(X, t, cs._replace(rho=jnp.asarray(r)), g, p, cfg)
                for r in (1.0, 2.0))
    np.testing.assert_allclose(two[0][0], one[0][0] / 2, rtol=1e-12)
    np.testing.assert_allclose(two[0][1:], one[0][1:], rtol=1e-12)
    for a, b in zip(jax.tree.leaves(one[1:]), jax.tree.leaves(two[1:])):
        np.testing.assert_allclose(a, b, rtol=1e-12)


@pytest.fixture(scope="module")
def hover():
    """d̂5 over 8 s of scenario 1 without turbulence (before the failure at 30 s), on an airframe
    20 % lighter than its model, the estimate off and at ω = 0.5 rad/s."""
    cfg, nominal, gains = scenarios.scenario1(horizon=8.0, log_every=100, dryden=False)
    plant = nominal._replace(m=0.8 * nominal.m)
    out = {}
    for w in (0.0, 0.5):
        tr = simulate(cfg, plant, gains._replace(rho_w=w), jax.random.PRNGKey(0),
                      model_params=nominal)
        assert not bool(tr.diverged)
        out[w] = np.asarray(tr.t), np.asarray(tr.dhat)[:, 4], np.asarray(tr.d)[:, 4]
    return out, nominal, plant, float(gains.Ld[4])


def test_without_the_estimate_the_dob_carries_the_mass_the_model_adds(hover):
    out, nominal, plant, _ = hover
    t, dz, _ = out[0.0]
    want = (nominal.m - plant.m) * nominal.g
    late = t >= 4.0
    np.testing.assert_allclose(dz[late], want, rtol=0.03)


def test_the_estimate_takes_the_mass_off_the_dob_at_the_slow_root(hover):
    out, _, _, L = hover
    t, dz, d = out[0.5]
    slow = (L - math.sqrt(L * L - 4 * L * 0.5)) / 2  # 0.586 1/s for L = 4
    i4, i8 = np.searchsorted(t, [4.0, 8.0])
    rate = math.log(dz[i4] / dz[i8]) / (t[i8] - t[i4])
    assert rate == pytest.approx(slow, rel=0.03)
    assert abs(dz[i8]) < 0.02 * abs(out[0.0][1][i8])
    # the logged d is eq (23)'s for the model as the law takes it (thrust ρ̂ U1): the DOB's
    # estimate follows it within its lag, where d of the bare U1 would stay near (m_model − m) g
    late = t >= 4.0
    assert np.max(np.abs(d[late] - dz[late])) < 0.05 * abs(out[0.0][1][i8])
